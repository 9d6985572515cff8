#include "DesignSearch.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <memory>
#include <nlopt.hpp>
#include <random>
#include <set>

#include "Errors.h"
#include "Viscosity.h"

namespace core {

const char* toString(DesignObjective o) {
  switch (o) {
    case DesignObjective::Closest:
      return "closest";
    case DesignObjective::MinCement:
      return "min-cement";
    case DesignObjective::MinCost:
      return "min-cost";
    case DesignObjective::MinCo2:
      return "min-co2";
  }
  return "unknown";
}

DesignObjective designObjectiveFromString(const std::string& s) {
  for (auto o : {DesignObjective::Closest, DesignObjective::MinCement, DesignObjective::MinCost,
                 DesignObjective::MinCo2})
    if (s == toString(o)) return o;
  throw InputError("objective", "\"" + s + "\"",
                   "unknown objective; known: closest, min-cement, min-cost, min-co2");
}

double mixDistance(const Recipe& a, const Recipe& b, const std::vector<std::string>& vars) {
  double d = 0;
  for (const auto& v : vars) {
    const int ia = a.indexOf(v), ib = b.indexOf(v);
    const double ma = ia >= 0 ? a.constituents[static_cast<size_t>(ia)].mass_kg_m3 : 0.0;
    const double mb = ib >= 0 ? b.constituents[static_cast<size_t>(ib)].mass_kg_m3 : 0.0;
    const double big = std::max(ma, mb);
    if (big > 0) d = std::max(d, std::abs(ma - mb) / big);
  }
  return d;
}

namespace {

enum class Branch { Einstein, KriegerDougherty };

struct Var {
  std::string name;
  const Material* material = nullptr;
  double lb = 0, ub = 0, scale = 1;
  double reference = 0;  ///< kg/m3 in the reference mix (0: none)
};

/// The design problem in masses x (kg/m3); NLopt works on y = x / scale.
class Problem {
 public:
  explicit Problem(const DesignRequest& rq) : rq_(rq) { setUp(); }

  size_t n() const { return vars_.size(); }
  const std::vector<Var>& vars() const { return vars_; }
  const std::vector<std::string>& phases() const { return phases_; }
  double target() const { return target_; }
  int evaluations() const { return evals_; }

  // --- linear forms (volumes in m3) --------------------------------------
  double dot(const std::vector<double>& a, const double* x) const {
    double s = 0;
    for (size_t j = 0; j < n(); ++j) s += a[j] * x[j];
    return s;
  }
  double volume(const double* x) const { return dot(a_vol_, x) + fixed_volume_; }
  double volumeTarget() const { return 1.0; }
  double pasteToSolids(const double* x) const {
    const double s = dot(a_solids_, x);
    return s > 0 ? dot(a_paste_, x) / s : std::numeric_limits<double>::infinity();
  }
  double phi(size_t i, const double* x) const {
    const double v = dot(a_phase_[i], x), v0 = dot(a_before_[i], x);
    return v / (v + v0);
  }
  double psMin() const { return ps_min_; }
  double psMax() const { return ps_max_; }
  double einsteinLimit() const { return rq_.suspension.einstein_limit; }

  // --- paste viscosity and ln(eta_NF) --------------------------------------
  /// Paste viscosity at x; nullopt where the paste model does not apply.
  std::optional<double> pasteViscosity(const double* x) const {
    if (rq_.paste_viscosity_pa_s) return *rq_.paste_viscosity_pa_s;
    double binder = 0;
    for (size_t j = 0; j < n(); ++j)
      if (is_binder_[j]) binder += x[j];
    PasteComposition p;
    p.cement_kg_m3 = x[0];
    p.water_kg_m3 = rq_.grade.water_to_binder * binder;
    p.superplasticiser_kg_m3 = rq_.grade.superplasticiser_to_water * p.water_kg_m3;
    p.cement_density_kg_m3 = vars_[0].material->density_kg_m3;
    p.water_density_kg_m3 = water_->density_kg_m3;
    p.superplasticiser_density_kg_m3 = sp_->density_kg_m3;
    const PasteEstimate e = model_->estimate(p);
    if (!e.applies) return std::nullopt;
    return e.viscosity_pa_s;
  }

  /// ln eta_NF with every phase on its fixed branch; a C1 linear extension
  /// of ln f beyond 0.995 phi_m keeps the function finite for the solver.
  double lnEta(const double* x, const std::vector<Branch>& br) const {
    ++evals_;
    const auto eta_p = pasteViscosity(x);
    if (!eta_p) return kOutside;
    const double ie = rq_.suspension.intrinsic_viscosity, pm = rq_.suspension.max_packing;
    double ln = std::log(*eta_p);
    for (size_t i = 0; i < phases_.size(); ++i) {
      const double p = phi(i, x);
      if (br[i] == Branch::Einstein) {
        ln += std::log1p(ie * std::max(p, 0.0));  // [4.3]
      } else {
        const double pc = 0.995 * pm;
        if (p < pc) {
          ln += -ie * pm * std::log1p(-p / pm);  // [4.4]
        } else {
          const double l0 = -ie * pm * std::log1p(-pc / pm), d0 = ie / (1.0 - pc / pm);
          ln += l0 + d0 * (p - pc);
        }
      }
    }
    return ln;
  }

  std::vector<Branch> branchesAt(const double* x) const {
    std::vector<Branch> b;
    for (size_t i = 0; i < phases_.size(); ++i)
      b.push_back(phi(i, x) < einsteinLimit() ? Branch::Einstein : Branch::KriegerDougherty);
    return b;
  }
  /// Phases within branch_window of the Einstein limit at x.
  std::vector<size_t> nearSwitch(const double* x) const {
    std::vector<size_t> out;
    for (size_t i = 0; i < phases_.size(); ++i)
      if (std::abs(phi(i, x) - einsteinLimit()) < rq_.branch_window) out.push_back(i);
    return out;
  }

  // --- objective -----------------------------------------------------------
  double objective(const double* x, double* grad_x) const {
    switch (rq_.objective) {
      case DesignObjective::Closest: {
        double s = 0;
        for (size_t j = 0; j < n(); ++j) {
          const double r = vars_[j].reference > 0 ? vars_[j].reference : vars_[j].scale;
          const double d = (x[j] - r) / r;
          s += d * d;
          if (grad_x) grad_x[j] = 2 * d / r;
        }
        return s;
      }
      case DesignObjective::MinCement:
        if (grad_x)
          for (size_t j = 0; j < n(); ++j) grad_x[j] = j == 0 ? 1.0 / vars_[0].scale : 0.0;
        return x[0] / vars_[0].scale;
      case DesignObjective::MinCost:
      case DesignObjective::MinCo2: {
        const auto& a = rq_.objective == DesignObjective::MinCost ? a_cost_ : a_co2_;
        if (grad_x)
          for (size_t j = 0; j < n(); ++j) grad_x[j] = a[j] / 100.0;
        return dot(a, x) / 100.0;
      }
    }
    return 0;
  }
  /// The objective in its own unit, for the report.
  double objectiveReport(const double* x) const {
    switch (rq_.objective) {
      case DesignObjective::Closest:
        return std::sqrt(objective(x, nullptr) / static_cast<double>(n()));
      case DesignObjective::MinCement:
        return x[0];
      case DesignObjective::MinCost:
        return dot(a_cost_, x) + fixed_cost_;
      case DesignObjective::MinCo2:
        return dot(a_co2_, x) + fixed_co2_;
    }
    return 0;
  }
  double cost(const double* x) const { return dot(a_cost_, x) + fixed_cost_; }
  double co2(const double* x) const { return dot(a_co2_, x) + fixed_co2_; }

  // --- linear constraint rows ----------------------------------------------
  const std::vector<double>& aVol() const { return a_vol_; }
  std::vector<double> psUpperRow() const { return combine(a_paste_, 1.0, a_solids_, -ps_max_); }
  std::vector<double> psLowerRow() const { return combine(a_solids_, ps_min_, a_paste_, -1.0); }
  /// phi_i <= L'  <=>  (1 - L') v_i - L' v0_i <= 0;  phi_i >= L  <=>  L v0_i - (1 - L) v_i <= 0
  std::vector<double> branchRow(size_t i, Branch b) const {
    const double L = einsteinLimit();
    if (b == Branch::Einstein) {
      const double Lp = L - 1e-6;
      return combine(a_phase_[i], 1.0 - Lp, a_before_[i], -Lp);
    }
    return combine(a_before_[i], L, a_phase_[i], -(1.0 - L));
  }

  /// The recipe of masses x.
  Recipe recipeOf(const double* x, double eta_p) const {
    Recipe r;
    auto add = [&](const std::string& name, const Material& m, double mass) {
      r.constituents.push_back(
          {name, m.name, m.kind, m.phase, m.phase_order, mass, m.density_kg_m3});
    };
    double binder = 0;
    for (size_t j = 0; j < n(); ++j) {
      add(vars_[j].name, *vars_[j].material, x[j]);
      if (is_binder_[j]) binder += x[j];
    }
    const double water = rq_.grade.water_to_binder * binder;
    add(water_->name, *water_, water);
    add(sp_->name, *sp_, rq_.grade.superplasticiser_to_water * water);
    if (fibres_) r.fibres = fibres_;
    r.air_content = rq_.air_content;
    r.paste_viscosity_pa_s = eta_p;
    r.cube_strength_mpa = rq_.grade.cube_strength_mpa;
    return r;
  }

  std::vector<double> startPoint() const {
    std::vector<double> x(n());
    bool have_ref = true;
    for (size_t j = 0; j < n(); ++j) {
      x[j] = vars_[j].reference;
      if (!(x[j] > 0)) have_ref = false;
    }
    if (!have_ref)
      for (size_t j = 0; j < n(); ++j) x[j] = 0.5 * (vars_[j].lb + vars_[j].ub);
    // Scale to the volume (eta is homogeneous of degree 0 in x), then clip.
    const double vx = dot(a_vol_, x.data());
    const double s = (1.0 - fixed_volume_) / vx;
    for (size_t j = 0; j < n(); ++j) x[j] = std::clamp(x[j] * s, vars_[j].lb, vars_[j].ub);
    return x;
  }

  const std::optional<Fibres>& fibres() const { return fibres_; }

  static constexpr double kOutside = 50.0;  ///< ln eta where the paste model does not apply

 private:
  static std::vector<double> combine(const std::vector<double>& a, double ca,
                                     const std::vector<double>& b, double cb) {
    std::vector<double> r(a.size());
    for (size_t j = 0; j < a.size(); ++j) r[j] = ca * a[j] + cb * b[j];
    return r;
  }

  void setUp() {
    const Grade& g = rq_.grade;
    const MaterialLibrary& lib = rq_.materials;
    validateGrade(g, lib);
    if (rq_.count < 1) throw InputError("count", std::to_string(rq_.count), "must be >= 1");
    if (!(rq_.tolerance > 0 && rq_.tolerance < 1))
      throw InputError("tolerance", formatNumber(rq_.tolerance), "must be in (0, 1)");
    if (!(rq_.paste_to_solids_band > 0 && rq_.paste_to_solids_band < 1))
      throw InputError("paste_to_solids_band", formatNumber(rq_.paste_to_solids_band),
                       "must be in (0, 1)");
    if (!(rq_.min_distance >= 0 && rq_.min_distance < 1))
      throw InputError("min_distance", formatNumber(rq_.min_distance), "must be in [0, 1)");
    if (!(rq_.air_content >= 0 && rq_.air_content < 0.2))
      throw InputError("air_content", formatNumber(rq_.air_content), "must be in [0, 0.2)");
    target_ = rq_.target_viscosity_pa_s ? *rq_.target_viscosity_pa_s : g.target_viscosity_pa_s;
    if (!(target_ > 0) || !std::isfinite(target_))
      throw InputError("target_viscosity_pa_s", formatNumber(target_), "must be > 0");
    if (rq_.paste_viscosity_pa_s && !(*rq_.paste_viscosity_pa_s > 0))
      throw InputError("paste_viscosity_pa_s", formatNumber(*rq_.paste_viscosity_pa_s),
                       "must be > 0");
    if (rq_.objective == DesignObjective::Closest && !rq_.reference_mix)
      throw InputError(
          "reference_mix", "missing",
          "objective \"closest\" needs the grade's reference mix (" + g.reference_mix + ")");
    if (!rq_.paste_viscosity_pa_s) {
      model_ = rq_.paste_model;
      if (!model_) {
        own_model_ = std::make_unique<PasteViscosity_KriegerDoughertySP>();
        model_ = own_model_.get();
      }
    }

    water_ = &lib.get("water", "materials.water");
    sp_ = &lib.get("superplasticiser", "materials.superplasticiser");
    Grade gf = g;
    if (rq_.fibres_volume_fraction) gf.fibres_volume_fraction = *rq_.fibres_volume_fraction;
    if (!(gf.fibres_volume_fraction >= 0 && gf.fibres_volume_fraction < 0.2))
      throw InputError("fibres_volume_fraction", formatNumber(gf.fibres_volume_fraction),
                       "must be in [0, 0.2)");
    fibres_ = gf.fibres();
    const Material* fibre_material = lib.find("steel_fibre");
    if (fibres_ && fibre_material) fibres_->density_kg_m3 = fibre_material->density_kg_m3;

    // Variables: cement, then the solid phases.
    std::vector<std::string> names = {g.cement()};
    for (const auto& s : g.solid_phases) names.push_back(s);
    for (const auto& name : names) {
      Var v;
      v.name = name;
      v.material = &lib.get(name, "grades[" + g.id + "]." + name);
      const auto& b = g.bounds.at(name);
      v.lb = b.min_kg_m3;
      v.ub = b.max_kg_m3;
      v.scale = b.max_kg_m3;
      if (rq_.reference_mix) {
        const int i = rq_.reference_mix->indexOf(name);
        if (i >= 0)
          v.reference = rq_.reference_mix->constituents[static_cast<size_t>(i)].mass_kg_m3;
        else if (rq_.objective == DesignObjective::Closest)
          throw InputError("reference_mix." + name, "missing",
                           "the reference mix has no " + name + " (needed by \"closest\")");
      }
      vars_.push_back(v);
    }

    // Phases in order.
    std::map<std::string, int> phase_order;
    for (const auto& v : vars_)
      if (isSolidPhaseKind(v.material->kind))
        phase_order[v.material->phase] = v.material->phase_order;
    if (rq_.order.empty()) {
      std::vector<std::pair<int, std::string>> sorted;
      for (const auto& [p, o] : phase_order) sorted.push_back({o, p});
      std::sort(sorted.begin(), sorted.end());
      for (const auto& s : sorted) phases_.push_back(s.second);
    } else {
      for (const auto& p : rq_.order) {
        if (!phase_order.count(p))
          throw InputError("order", "\"" + p + "\"", "not a solid phase of grade " + g.id);
        if (std::find(phases_.begin(), phases_.end(), p) != phases_.end())
          throw InputError("order", "\"" + p + "\"", "phase listed twice");
        phases_.push_back(p);
      }
      if (phases_.size() != phase_order.size())
        throw InputError("order", std::to_string(phases_.size()) + " phases",
                         "must list all " + std::to_string(phase_order.size()) +
                             " solid phases of grade " + g.id);
    }

    // Linear forms.
    const size_t m = vars_.size();
    const double wb = g.water_to_binder, spw = g.superplasticiser_to_water;
    const double liquid_per_binder = wb * (1.0 / water_->density_kg_m3 + spw / sp_->density_kg_m3);
    a_vol_.assign(m, 0);
    a_paste_.assign(m, 0);
    a_solids_.assign(m, 0);
    a_pv_.assign(m, 0);
    a_cost_.assign(m, 0);
    a_co2_.assign(m, 0);
    is_binder_.assign(m, false);
    for (size_t j = 0; j < m; ++j) {
      const Material& mat = *vars_[j].material;
      is_binder_[j] = std::find(g.binder.begin(), g.binder.end(), vars_[j].name) != g.binder.end();
      const double own = 1.0 / mat.density_kg_m3;
      const double liq = is_binder_[j] ? liquid_per_binder : 0.0;
      a_vol_[j] = own + liq;
      const bool agg =
          mat.kind == MaterialKind::FineAggregate || mat.kind == MaterialKind::CoarseAggregate;
      a_solids_[j] = agg ? own : 0.0;
      a_paste_[j] = (agg ? 0.0 : own) + liq;
      a_pv_[j] = (j == 0 ? own : 0.0) + liq;
      const double wprice =
          is_binder_[j] ? wb * (water_->price_eur_per_kg + spw * sp_->price_eur_per_kg) : 0.0;
      const double wco2 =
          is_binder_[j] ? wb * (water_->co2_kg_per_kg + spw * sp_->co2_kg_per_kg) : 0.0;
      a_cost_[j] = mat.price_eur_per_kg + wprice;
      a_co2_[j] = mat.co2_kg_per_kg + wco2;
    }
    fixed_volume_ = rq_.air_content + (fibres_ ? fibres_->volume_fraction : 0.0);
    if (fixed_volume_ >= 0.5)
      throw InputError("air_content + fibres", formatNumber(fixed_volume_), "must be < 0.5 m3");
    if (fibres_ && fibre_material) {
      fixed_cost_ = fibres_->massKgPerM3() * fibre_material->price_eur_per_kg;
      fixed_co2_ = fibres_->massKgPerM3() * fibre_material->co2_kg_per_kg;
    }
    std::vector<double> before = a_pv_;
    for (const auto& ph : phases_) {
      std::vector<double> a(m, 0);
      for (size_t j = 0; j < m; ++j)
        if (isSolidPhaseKind(vars_[j].material->kind) && vars_[j].material->phase == ph)
          a[j] = 1.0 / vars_[j].material->density_kg_m3;
      a_phase_.push_back(a);
      a_before_.push_back(before);
      for (size_t j = 0; j < m; ++j) before[j] += a[j];
    }
    ps_min_ = g.paste_to_solids * (1.0 - rq_.paste_to_solids_band);
    ps_max_ = g.paste_to_solids * (1.0 + rq_.paste_to_solids_band);
    bool any_solid = false;
    for (double s : a_solids_) any_solid = any_solid || s > 0;
    if (!any_solid)
      throw InputError("grades[" + g.id + "].solid_phases", "no aggregate",
                       "paste/solids needs a fine or coarse aggregate");
  }

  const DesignRequest& rq_;
  std::vector<Var> vars_;
  std::vector<bool> is_binder_;
  std::vector<std::string> phases_;
  const Material* water_ = nullptr;
  const Material* sp_ = nullptr;
  std::optional<Fibres> fibres_;
  const PasteViscosityModel* model_ = nullptr;
  std::unique_ptr<PasteViscosityModel> own_model_;
  double target_ = 0;
  double ps_min_ = 0, ps_max_ = 0;
  double fixed_volume_ = 0, fixed_cost_ = 0, fixed_co2_ = 0;
  std::vector<double> a_vol_, a_paste_, a_solids_, a_pv_, a_cost_, a_co2_;
  std::vector<std::vector<double>> a_phase_, a_before_;
  mutable int evals_ = 0;
};

// ---------------------------------------------------------------------------
// One local solve.

enum class Aim { Objective, HitViscosity, HitVolume };

struct LocalSolve {
  const Problem* p = nullptr;
  Aim aim = Aim::Objective;
  std::vector<Branch> branches;
  std::vector<double> lb, ub;  ///< masses
  double ln_hi = 0, ln_lo = 0, ln_target = 0;
  bool viscosity_constraints = true;
  bool volume_constraint = true;
  double fd_step = 1e-7;
  // rows of the linear inequalities (masses)
  std::vector<std::vector<double>> rows;
};

void toX(const LocalSolve& s, const double* y, std::vector<double>& x) {
  const auto& v = s.p->vars();
  x.resize(v.size());
  for (size_t j = 0; j < v.size(); ++j) x[j] = y[j] * v[j].scale;
}

double objectiveCb(unsigned n, const double* y, double* grad, void* data) {
  const auto& s = *static_cast<const LocalSolve*>(data);
  const auto& v = s.p->vars();
  std::vector<double> x;
  toX(s, y, x);
  if (s.aim == Aim::Objective) {
    std::vector<double> gx(n);
    const double f = s.p->objective(x.data(), grad ? gx.data() : nullptr);
    if (grad)
      for (unsigned j = 0; j < n; ++j) grad[j] = gx[j] * v[j].scale;
    return f;
  }
  if (s.aim == Aim::HitVolume) {
    const double r = s.p->volume(x.data()) - s.p->volumeTarget();
    if (grad)
      for (unsigned j = 0; j < n; ++j) grad[j] = 2 * r * s.p->aVol()[j] * v[j].scale * 100;
    return r * r * 100;
  }
  // HitViscosity: (ln eta - ln target)^2
  const double l0 = s.p->lnEta(x.data(), s.branches);
  const double r = l0 - s.ln_target;
  if (grad) {
    for (unsigned j = 0; j < n; ++j) {
      std::vector<double> xh = x;
      xh[j] += s.fd_step * v[j].scale;
      grad[j] = 2 * r * (s.p->lnEta(xh.data(), s.branches) - l0) / s.fd_step;
    }
  }
  return r * r;
}

void inequalityCb(unsigned m, double* result, unsigned n, const double* y, double* grad,
                  void* data) {
  const auto& s = *static_cast<const LocalSolve*>(data);
  const auto& v = s.p->vars();
  std::vector<double> x;
  toX(s, y, x);
  unsigned k = 0;
  if (s.viscosity_constraints) {
    const double l0 = s.p->lnEta(x.data(), s.branches);
    result[0] = l0 - s.ln_hi;
    result[1] = s.ln_lo - l0;
    if (grad) {
      for (unsigned j = 0; j < n; ++j) {
        std::vector<double> xh = x;
        xh[j] += s.fd_step * v[j].scale;
        const double d = (s.p->lnEta(xh.data(), s.branches) - l0) / s.fd_step;
        grad[0 * n + j] = d;
        grad[1 * n + j] = -d;
      }
    }
    k = 2;
  }
  for (const auto& row : s.rows) {
    result[k] = s.p->dot(row, x.data());
    if (grad)
      for (unsigned j = 0; j < n; ++j) grad[k * n + j] = row[j] * v[j].scale;
    ++k;
  }
  (void)m;
}

double volumeCb(unsigned n, const double* y, double* grad, void* data) {
  const auto& s = *static_cast<const LocalSolve*>(data);
  const auto& v = s.p->vars();
  std::vector<double> x;
  toX(s, y, x);
  if (grad)
    for (unsigned j = 0; j < n; ++j) grad[j] = s.p->aVol()[j] * v[j].scale;
  return s.p->volume(x.data()) - s.p->volumeTarget();
}

/// Runs SLSQP (then COBYLA if asked) from x0; returns the final masses.
std::vector<double> solveLocal(LocalSolve& s, std::vector<double> x0, int max_eval,
                               nlopt::algorithm alg) {
  const auto& v = s.p->vars();
  const unsigned n = static_cast<unsigned>(v.size());
  std::vector<double> y(n), lb(n), ub(n);
  for (unsigned j = 0; j < n; ++j) {
    lb[j] = s.lb[j] / v[j].scale;
    ub[j] = s.ub[j] / v[j].scale;
    y[j] = std::clamp(x0[j] / v[j].scale, lb[j], ub[j]);
  }
  nlopt::opt opt(alg, n);
  opt.set_lower_bounds(lb);
  opt.set_upper_bounds(ub);
  opt.set_min_objective(objectiveCb, &s);
  const unsigned m = static_cast<unsigned>((s.viscosity_constraints ? 2 : 0) + s.rows.size());
  if (m > 0) opt.add_inequality_mconstraint(inequalityCb, &s, std::vector<double>(m, 1e-10));
  if (s.volume_constraint) opt.add_equality_constraint(volumeCb, &s, 1e-10);
  opt.set_xtol_rel(1e-10);
  // No ftol: NLopt's SLSQP stops on a stalled objective even while still infeasible.
  opt.set_ftol_abs(0.0);
  opt.set_maxeval(max_eval);
  double f = 0;
  try {
    opt.optimize(y, f);
  } catch (const std::exception&) {
    // roundoff-limited or failure: y holds the last point, checked below.
  }
  std::vector<double> x(n);
  for (unsigned j = 0; j < n; ++j) x[j] = std::clamp(y[j], lb[j], ub[j]) * v[j].scale;
  return x;
}

struct Candidate {
  std::vector<double> x;
  double objective = std::numeric_limits<double>::infinity();
  DesignedMix mix;
};

class Designer {
 public:
  explicit Designer(const DesignRequest& rq) : rq_(rq), p_(rq) {
    const double tol_in = rq.tolerance * (1.0 - 1e-3);
    ln_hi_ = std::log(p_.target() * (1.0 + tol_in));
    ln_lo_ = std::log(p_.target() * (1.0 - tol_in));
    if (!(rq.target_band > 0))
      throw InputError("target_band", formatNumber(rq.target_band), "must be > 0");
    const double aim = std::min(rq.target_band, tol_in);
    aim_hi_ = rq.hit_target ? std::log(p_.target() * (1.0 + aim)) : ln_hi_;
    aim_lo_ = rq.hit_target ? std::log(p_.target() * (1.0 - aim)) : ln_lo_;
    for (const auto& v : p_.vars()) var_names_.push_back(v.name);
    table_ = rq.correlation ? *rq.correlation : thesisMix4Table();
    classes_ = rq.classes ? *rq.classes : en206Classes();
    validateCorrelationTable(table_);
    validateClassRules(classes_);
  }

  DesignResult run() {
    DesignResult res;
    res.requested = rq_.count;
    res.distance_definition = "max over cement and the solid phases of |a - b| / max(a, b) >= " +
                              formatNumber(rq_.min_distance);
    const size_t n = p_.n();
    std::vector<double> lb(n), ub(n);
    for (size_t j = 0; j < n; ++j) {
      lb[j] = p_.vars()[j].lb;
      ub[j] = p_.vars()[j].ub;
    }
    const std::vector<double> x0 = p_.startPoint();

    // Mix 1.
    std::optional<Candidate> first = bestOf(x0, lb, ub, {});
    if (!first) {
      // Phase 1: get into the viscosity band, then optimise from there.
      auto hit = hitViscosity(x0, lb, ub);
      if (hit) first = bestOf(*hit, lb, ub, {});
      if (!first && hit) first = verify(*hit, {});
    }
    if (!first) {
      res.feasible = false;
      diagnose(x0, lb, ub, res);
      res.local_solves = solves_;
      res.evaluations = p_.evaluations();
      return res;
    }
    std::vector<Candidate> found = {*first};

    // Mixes 2..N: push one variable beyond every earlier mix.
    while (static_cast<int>(found.size()) < rq_.count) {
      std::optional<Candidate> best;
      for (size_t j = 0; j < n; ++j) {
        for (int dir : {+1, -1}) {
          std::vector<double> l = lb, u = ub;
          double edge = dir > 0 ? -1.0 : std::numeric_limits<double>::infinity();
          for (const auto& c : found)
            edge = dir > 0 ? std::max(edge, c.x[j] / (1.0 - rq_.min_distance))
                           : std::min(edge, c.x[j] * (1.0 - rq_.min_distance));
          if (dir > 0)
            l[j] = std::max(l[j], edge * (1 + 1e-9));
          else
            u[j] = std::min(u[j], edge * (1 - 1e-9));
          if (l[j] > u[j]) continue;
          std::vector<double> start = found.back().x;
          start[j] = dir > 0 ? l[j] : u[j];
          auto c = bestOf(start, l, u, found);
          if (c && (!best || c->objective < best->objective)) best = c;
        }
      }
      if (!best) break;
      found.push_back(*best);
    }

    res.feasible = true;
    double dmin = 1.0;
    for (size_t a = 0; a < found.size(); ++a) {
      double da = 1.0;
      for (size_t b = 0; b < found.size(); ++b)
        if (a != b)
          da = std::min(da, mixDistance(found[a].mix.recipe, found[b].mix.recipe, var_names_));
      found[a].mix.min_distance_to_others = da;
      dmin = std::min(dmin, da);
      found[a].mix.recipe.id = "design_" + rq_.grade.id + "_" + std::to_string(a + 1);
      found[a].mix.recipe.name = "Grade " + rq_.grade.id + " design " + std::to_string(a + 1) +
                                 " (" + toString(rq_.objective) + ")";
      res.mixes.push_back(found[a].mix);
    }
    res.min_pairwise_distance = dmin;
    res.info =
        "found " + std::to_string(found.size()) + " of " + std::to_string(rq_.count) + " mixes";
    if (static_cast<int>(found.size()) < rq_.count)
      res.info += "; no further mix at distance >= " + formatNumber(rq_.min_distance) +
                  " from the others meets every constraint";
    res.local_solves = solves_;
    res.evaluations = p_.evaluations();
    return res;
  }

 private:
  LocalSolve makeSolve(const std::vector<Branch>& br, const std::vector<double>& lb,
                       const std::vector<double>& ub, Aim aim, bool narrow = false) const {
    LocalSolve s;
    s.p = &p_;
    s.aim = aim;
    s.branches = br;
    s.lb = lb;
    s.ub = ub;
    s.ln_hi = narrow ? aim_hi_ : ln_hi_;
    s.ln_lo = narrow ? aim_lo_ : ln_lo_;
    s.ln_target = std::log(p_.target());
    s.fd_step = rq_.fd_step;
    s.viscosity_constraints = aim == Aim::Objective;
    s.volume_constraint = aim != Aim::HitVolume;
    s.rows.push_back(p_.psUpperRow());
    s.rows.push_back(p_.psLowerRow());
    if (aim != Aim::HitVolume)
      for (size_t i = 0; i < br.size(); ++i) s.rows.push_back(p_.branchRow(i, br[i]));
    return s;
  }

  /// Branch sets to try from x: its own, and each near-switch phase flipped.
  std::vector<std::vector<Branch>> branchSets(const std::vector<double>& x) const {
    std::vector<std::vector<Branch>> sets = {p_.branchesAt(x.data())};
    for (size_t i : p_.nearSwitch(x.data())) {
      auto b = sets.front();
      b[i] = b[i] == Branch::Einstein ? Branch::KriegerDougherty : Branch::Einstein;
      sets.push_back(b);
    }
    return sets;
  }

  std::optional<Candidate> bestOf(const std::vector<double>& start, const std::vector<double>& lb,
                                  const std::vector<double>& ub,
                                  const std::vector<Candidate>& others) {
    std::optional<Candidate> best;
    const bool two = rq_.hit_target;
    for (int pass = 0; pass < (two ? 2 : 1) && !best; ++pass) {
      const bool narrow = two && pass == 0;
      // In the narrow pass a mix must hit the aim band itself (with a little
      // slack for the re-check), else it is not a success of that pass.
      const double accept = narrow ? 2.0 * std::min(rq_.target_band, rq_.tolerance) : rq_.tolerance;
      const auto sets = branchSets(start);
      std::vector<std::vector<double>> ends;
      for (const auto& br : sets) {  // SLSQP on every branch set
        LocalSolve s = makeSolve(br, lb, ub, Aim::Objective, narrow);
        ++solves_;
        ends.push_back(solveLocal(s, start, rq_.max_evaluations, nlopt::LD_SLSQP));
        auto c = verify(ends.back(), others, &lb, &ub, accept);
        if (c && (!best || c->objective < best->objective)) best = c;
      }
      if (best) break;
      for (size_t k = 0; k < sets.size(); ++k) {
        // SLSQP may stop (xtol) outside the band: warm restart, then COBYLA.
        LocalSolve s = makeSolve(sets[k], lb, ub, Aim::Objective, narrow);
        ++solves_;
        auto x = solveLocal(s, ends[k], rq_.max_evaluations, nlopt::LD_SLSQP);
        auto c = verify(x, others, &lb, &ub, accept);
        if (!c && others.empty()) {  // COBYLA only for mix 1: later mixes have
          ++solves_;                 // 2n directions to choose from anyway
          x = solveLocal(s, x, rq_.max_evaluations, nlopt::LN_COBYLA);
          c = verify(x, others, &lb, &ub, accept);
        }
        if (c && (!best || c->objective < best->objective)) best = c;
      }
    }
    return best;
  }

  /// Minimises (ln eta - ln target)^2 from a few starts; the best point.
  std::optional<std::vector<double>> hitViscosity(const std::vector<double>& x0,
                                                  const std::vector<double>& lb,
                                                  const std::vector<double>& ub) {
    auto [x, err] = closestViscosity(x0, lb, ub);
    (void)err;
    const double l = p_.lnEta(x.data(), p_.branchesAt(x.data()));
    if (l <= ln_hi_ && l >= ln_lo_) return x;
    return std::nullopt;
  }

  std::pair<std::vector<double>, double> closestViscosity(const std::vector<double>& x0,
                                                          const std::vector<double>& lb,
                                                          const std::vector<double>& ub) {
    std::mt19937 rng(rq_.seed);
    std::uniform_real_distribution<double> u01(0.0, 1.0);
    std::vector<std::vector<double>> starts = {x0};
    for (int k = 0; k < 4; ++k) {
      std::vector<double> s(x0.size());
      for (size_t j = 0; j < s.size(); ++j) s[j] = lb[j] + u01(rng) * (ub[j] - lb[j]);
      starts.push_back(s);
    }
    std::vector<double> best_x = x0;
    double best = std::numeric_limits<double>::infinity();
    const double lt = std::log(p_.target());
    for (const auto& st : starts) {
      for (const auto& br : branchSets(st)) {
        LocalSolve s = makeSolve(br, lb, ub, Aim::HitViscosity);
        ++solves_;
        auto x = solveLocal(s, st, rq_.max_evaluations, nlopt::LD_SLSQP);
        if (!linearFeasible(x, lb, ub, br)) continue;
        const double e = std::abs(p_.lnEta(x.data(), br) - lt);
        if (e < best) {
          best = e;
          best_x = x;
        }
      }
    }
    return {best_x, best};
  }

  bool linearFeasible(const std::vector<double>& x, const std::vector<double>& lb,
                      const std::vector<double>& ub, const std::vector<Branch>& br) const {
    if (std::abs(p_.volume(x.data()) - p_.volumeTarget()) > 0.1 * rq_.volume_tolerance_m3)
      return false;
    const double ps = p_.pasteToSolids(x.data());
    if (ps > p_.psMax() * (1 + 1e-7) || ps < p_.psMin() * (1 - 1e-7)) return false;
    for (size_t j = 0; j < x.size(); ++j)
      if (x[j] < lb[j] * (1 - 1e-9) || x[j] > ub[j] * (1 + 1e-9)) return false;
    for (size_t i = 0; i < br.size(); ++i)
      if (p_.dot(p_.branchRow(i, br[i]), x.data()) > 1e-9) return false;
    return true;
  }

  /// Full check of masses x with the library's own models; the mix if every
  /// constraint holds.
  std::optional<Candidate> verify(const std::vector<double>& x,
                                  const std::vector<Candidate>& others,
                                  const std::vector<double>* lb = nullptr,
                                  const std::vector<double>* ub = nullptr,
                                  double accept_tolerance = -1) const {
    if (accept_tolerance < 0) accept_tolerance = rq_.tolerance;
    const auto& v = p_.vars();
    for (size_t j = 0; j < x.size(); ++j) {
      if (!std::isfinite(x[j])) return std::nullopt;
      const double lo = lb ? (*lb)[j] : v[j].lb, hi = ub ? (*ub)[j] : v[j].ub;
      if (x[j] < lo * (1 - 1e-9) || x[j] > hi * (1 + 1e-9)) return std::nullopt;
    }
    if (std::abs(p_.volume(x.data()) - p_.volumeTarget()) > 0.1 * rq_.volume_tolerance_m3)
      return std::nullopt;
    const double ps = p_.pasteToSolids(x.data());
    if (ps > p_.psMax() * (1 + 1e-9) || ps < p_.psMin() * (1 - 1e-9)) return std::nullopt;
    for (size_t i = 0; i < p_.phases().size(); ++i)
      if (!(p_.phi(i, x.data()) < rq_.suspension.max_packing * 0.999)) return std::nullopt;
    const auto eta_p = p_.pasteViscosity(x.data());
    if (!eta_p) return std::nullopt;

    Candidate c;
    c.x = x;
    DesignedMix& m = c.mix;
    m.recipe = p_.recipeOf(x.data(), *eta_p);
    ViscosityOptions vo;
    vo.suspension = rq_.suspension;
    vo.order = p_.phases();
    ViscosityResult vr;
    RecipeSummary sum;
    try {
      vr = estimateViscosity(m.recipe, vo);
      sum = computeRecipeSummary(m.recipe, VolumeTolerance{1.0, 1.0});
    } catch (const InputError&) {
      return std::nullopt;
    }
    const double target = p_.target();
    m.error_pct = (vr.plastic_viscosity_without_fibres_pa_s - target) / target * 100.0;
    if (std::abs(m.error_pct) > accept_tolerance * 100.0) return std::nullopt;
    if (std::abs(sum.total_volume_m3 - 1.0) > rq_.volume_tolerance_m3) return std::nullopt;
    for (const auto& o : others)
      if (mixDistance(m.recipe, o.mix.recipe, var_names_) < rq_.min_distance * (1 - 1e-6))
        return std::nullopt;

    for (const auto& cst : m.recipe.constituents) m.kg_per_m3.push_back({cst.name, cst.mass_kg_m3});
    m.volume_m3 = sum.total_volume_m3;
    m.water_to_binder = sum.water_to_binder;
    m.water_to_cement = sum.water_to_cement;
    m.superplasticiser_to_water = sum.superplasticiser_to_water;
    m.paste_to_solids = sum.paste_to_solids;
    m.paste_viscosity_pa_s = *eta_p;
    m.paste_viscosity_source =
        rq_.paste_viscosity_pa_s
            ? "fixed"
            : "model:" +
                  (rq_.paste_model ? rq_.paste_model->name() : std::string("krieger_dougherty_sp"));
    m.plastic_viscosity_without_fibres_pa_s = vr.plastic_viscosity_without_fibres_pa_s;
    m.plastic_viscosity_pa_s = vr.plastic_viscosity_pa_s;
    m.target_viscosity_pa_s = target;
    m.cost_eur_m3 = p_.cost(x.data());
    m.co2_kg_m3 = p_.co2(x.data());
    m.objective = toString(rq_.objective);
    m.objective_value = p_.objectiveReport(x.data());
    m.predicted = predictFlowTimes(table_, m.plastic_viscosity_pa_s);
    FreshProperties fp;
    fp.t500_s = m.predicted.t500_s;
    m.classes = classifyFresh(classes_, fp);
    c.objective = p_.objective(x.data(), nullptr);
    return c;
  }

  void diagnose(const std::vector<double>& x0, const std::vector<double>& lb,
                const std::vector<double>& ub, DesignResult& res) {
    // Volume with bounds and the paste/solids band alone.
    {
      LocalSolve s = makeSolve(p_.branchesAt(x0.data()), lb, ub, Aim::HitVolume);
      ++solves_;
      auto x = solveLocal(s, x0, rq_.max_evaluations, nlopt::LD_SLSQP);
      const double vol = p_.volume(x.data());
      if (std::abs(vol - 1.0) > rq_.volume_tolerance_m3) {
        BindingConstraint b;
        b.name = "volume";
        b.value = vol;
        b.limit = 1.0;
        b.violation = std::abs(vol - 1.0);
        b.message = "the bounds and the paste/solids band allow at best " + formatNumber(vol) +
                    " m3, not 1 m3 (" + formatNumber(b.violation) + " m3 short of it)";
        res.binding.push_back(b);
        active(x, lb, ub, res);
        res.info = "infeasible: " + b.message;
        return;
      }
    }
    auto [x, err] = closestViscosity(x0, lb, ub);
    (void)err;
    const auto eta_p = p_.pasteViscosity(x.data());
    if (!eta_p) {
      BindingConstraint b;
      b.name = "paste_model";
      b.message =
          "the paste viscosity model does not apply to the pastes the bounds allow (its fitted "
          "range of cement fraction and SP/water); give a fixed paste viscosity";
      res.binding.push_back(b);
      res.info = "infeasible: " + b.message;
      return;
    }
    double eta = std::exp(p_.lnEta(x.data(), p_.branchesAt(x.data())));
    try {
      ViscosityOptions vo;
      vo.suspension = rq_.suspension;
      vo.order = p_.phases();
      eta = estimateViscosity(p_.recipeOf(x.data(), *eta_p), vo)
                .plastic_viscosity_without_fibres_pa_s;
    } catch (const InputError&) {
    }
    const double t = p_.target();
    BindingConstraint b;
    b.name = "plastic_viscosity";
    b.value = eta;
    b.limit = eta > t ? t * (1 + rq_.tolerance) : t * (1 - rq_.tolerance);
    b.violation = std::abs(eta - b.limit);
    b.message = "closest reachable plastic viscosity " + formatNumber(eta) + " Pa s is " +
                formatNumber(std::abs(eta - t) / t * 100) + " % " + (eta > t ? "above" : "below") +
                " the target " + formatNumber(t) + " Pa s (tolerance " +
                formatNumber(rq_.tolerance * 100) + " %, " + formatNumber(b.violation) +
                " Pa s beyond it)";
    res.binding.push_back(b);
    active(x, lb, ub, res);
    res.info = "infeasible: " + b.message;
    if (res.binding.size() > 1) {
      res.info += "; held back by";
      for (size_t i = 1; i < res.binding.size(); ++i)
        res.info += (i > 1 ? ", " : " ") + res.binding[i].name;
    }
  }

  /// Constraints active at x (bounds at a limit, the paste/solids band edge).
  void active(const std::vector<double>& x, const std::vector<double>& lb,
              const std::vector<double>& ub, DesignResult& res) const {
    const auto& v = p_.vars();
    for (size_t j = 0; j < x.size(); ++j) {
      if (x[j] >= ub[j] * (1 - 1e-6))
        res.binding.push_back(
            {"bounds." + v[j].name + ".max", x[j], ub[j], 0.0,
             v[j].name + " at its upper bound " + formatNumber(ub[j]) + " kg/m3"});
      else if (x[j] <= lb[j] * (1 + 1e-6) + 1e-9)
        res.binding.push_back(
            {"bounds." + v[j].name + ".min", x[j], lb[j], 0.0,
             v[j].name + " at its lower bound " + formatNumber(lb[j]) + " kg/m3"});
    }
    const double ps = p_.pasteToSolids(x.data());
    if (ps >= p_.psMax() * (1 - 1e-6))
      res.binding.push_back({"paste_to_solids_max", ps, p_.psMax(), 0.0,
                             "paste/solids at the top of its band " + formatNumber(p_.psMax())});
    else if (ps <= p_.psMin() * (1 + 1e-6))
      res.binding.push_back({"paste_to_solids_min", ps, p_.psMin(), 0.0,
                             "paste/solids at the bottom of its band " + formatNumber(p_.psMin())});
    for (size_t i = 0; i < p_.phases().size(); ++i) {
      const double phi = p_.phi(i, x.data());
      if (std::abs(phi - p_.einsteinLimit()) < 1e-5)
        res.binding.push_back({"phase_branch." + p_.phases()[i], phi, p_.einsteinLimit(), 0.0,
                               p_.phases()[i] + " at the Einstein/Krieger-Dougherty switch"});
    }
  }

  const DesignRequest& rq_;
  Problem p_;
  double ln_hi_ = 0, ln_lo_ = 0;
  double aim_hi_ = 0, aim_lo_ = 0;
  std::vector<std::string> var_names_;
  CorrelationTable table_;
  ClassRules classes_;
  int solves_ = 0;
};

}  // namespace

DesignResult designMixes(const DesignRequest& request) {
  return Designer(request).run();
}

}  // namespace core
