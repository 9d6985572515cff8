#include "DesignProblem.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

#include "Errors.h"

namespace sccmix::core {

namespace {

/// Largest entrapped air (volume fraction) a request may give.
constexpr double kMaxAirContent = 0.2;
/// Largest fibre volume fraction a request may give.
constexpr double kMaxFibresVolumeFraction = 0.2;
/// Largest volume (m3) that air and fibres together may take of the 1 m3.
constexpr double kMaxFixedVolumeM3 = 0.5;

/// ca a + cb b, element by element.
std::vector<double> combine(const std::vector<double>& a, double ca, const std::vector<double>& b,
                            double cb) {
  std::vector<double> r(a.size());
  for (size_t j = 0; j < a.size(); ++j) r[j] = ca * a[j] + cb * b[j];
  return r;
}

}  // namespace

DesignProblem::DesignProblem(const DesignRequest& request)
    : rq_(request), model_(request.suspension) {
  validateRequest();
  setUpMaterials();
  setUpVariables();
  setUpPhases();
  setUpLinearForms();
  setUpStrength();
}

// --- set-up ------------------------------------------------------------------

void DesignProblem::validateRequest() {
  const Grade& g = rq_.grade;
  validateGrade(g, rq_.materials);
  if (rq_.count < 1) throw InputError("count", std::to_string(rq_.count), "must be >= 1");
  if (!(rq_.tolerance > 0 && rq_.tolerance < 1))
    throw InputError("tolerance", formatNumber(rq_.tolerance), "must be in (0, 1)");
  if (!(rq_.paste_to_solids_band > 0 && rq_.paste_to_solids_band < 1))
    throw InputError("paste_to_solids_band", formatNumber(rq_.paste_to_solids_band),
                     "must be in (0, 1)");
  if (!(rq_.min_distance >= 0 && rq_.min_distance < 1))
    throw InputError("min_distance", formatNumber(rq_.min_distance), "must be in [0, 1)");
  if (!(rq_.air_content >= 0 && rq_.air_content < kMaxAirContent))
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
}

void DesignProblem::setUpMaterials() {
  const MaterialLibrary& lib = rq_.materials;
  if (!rq_.paste_viscosity_pa_s) {
    pasteModel_ = rq_.paste_model;
    if (!pasteModel_) {
      ownPasteModel_ = std::make_unique<PasteViscosity_KriegerDoughertySP>();
      pasteModel_ = ownPasteModel_.get();
    }
  }
  water_ = &lib.get("water", "materials.water");
  sp_ = &lib.get("superplasticiser", "materials.superplasticiser");
  Grade gf = rq_.grade;
  if (rq_.fibres_volume_fraction) gf.fibres_volume_fraction = *rq_.fibres_volume_fraction;
  if (!(gf.fibres_volume_fraction >= 0 && gf.fibres_volume_fraction < kMaxFibresVolumeFraction))
    throw InputError("fibres_volume_fraction", formatNumber(gf.fibres_volume_fraction),
                     "must be in [0, 0.2)");
  fibres_ = gf.fibres();
  fibreMaterial_ = lib.find("steel_fibre");
  if (fibres_ && fibreMaterial_) fibres_->density_kg_m3 = fibreMaterial_->density_kg_m3;
}

void DesignProblem::setUpVariables() {
  // Cement, then the solid phases.
  const Grade& g = rq_.grade;
  std::vector<std::string> names = {g.cement()};
  for (const auto& s : g.solid_phases) names.push_back(s);
  for (const auto& name : names) {
    DesignVariable v;
    v.name = name;
    v.material = &rq_.materials.get(name, "grades[" + g.id + "]." + name);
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
}

void DesignProblem::setUpPhases() {
  // The request's order, else the materials' phase_order (finest first).
  const Grade& g = rq_.grade;
  std::map<std::string, int> phase_order;
  for (const auto& v : vars_)
    if (isSolidPhaseKind(v.material->kind))
      phase_order[v.material->phase] = v.material->phase_order;
  if (rq_.order.empty()) {
    std::vector<std::pair<int, std::string>> sorted;
    for (const auto& [p, o] : phase_order) sorted.push_back({o, p});
    std::sort(sorted.begin(), sorted.end());
    for (const auto& s : sorted) phases_.push_back(s.second);
    return;
  }
  for (const auto& p : rq_.order) {
    if (!phase_order.count(p))
      throw InputError("order", "\"" + p + "\"", "not a solid phase of grade " + g.id);
    if (std::find(phases_.begin(), phases_.end(), p) != phases_.end())
      throw InputError("order", "\"" + p + "\"", "phase listed twice");
    phases_.push_back(p);
  }
  if (phases_.size() != phase_order.size())
    throw InputError(
        "order", std::to_string(phases_.size()) + " phases",
        "must list all " + std::to_string(phase_order.size()) + " solid phases of grade " + g.id);
}

void DesignProblem::setUpLinearForms() {
  const Grade& g = rq_.grade;
  const size_t m = vars_.size();
  const double wb = g.water_to_binder, spw = g.superplasticiser_to_water;
  // Water and SP volume per kg of binder, m3/kg.
  const double liquid_per_binder = wb * (1.0 / water_->density_kg_m3 + spw / sp_->density_kg_m3);
  aVol_.assign(m, 0);
  aPaste_.assign(m, 0);
  aSolids_.assign(m, 0);
  aPv_.assign(m, 0);
  aCost_.assign(m, 0);
  aCo2_.assign(m, 0);
  isBinder_.assign(m, false);
  for (size_t j = 0; j < m; ++j) {
    const Material& mat = *vars_[j].material;
    isBinder_[j] = std::find(g.binder.begin(), g.binder.end(), vars_[j].name) != g.binder.end();
    const double own = 1.0 / mat.density_kg_m3;
    const double liq = isBinder_[j] ? liquid_per_binder : 0.0;
    aVol_[j] = own + liq;
    const bool agg =
        mat.kind == MaterialKind::FineAggregate || mat.kind == MaterialKind::CoarseAggregate;
    aSolids_[j] = agg ? own : 0.0;
    aPaste_[j] = (agg ? 0.0 : own) + liq;
    aPv_[j] = (j == 0 ? own : 0.0) + liq;  // the paste of the viscosity model: cement + liquid
    const double wprice =
        isBinder_[j] ? wb * (water_->price_eur_per_kg + spw * sp_->price_eur_per_kg) : 0.0;
    const double wco2 =
        isBinder_[j] ? wb * (water_->co2_kg_per_kg + spw * sp_->co2_kg_per_kg) : 0.0;
    aCost_[j] = mat.price_eur_per_kg + wprice;
    aCo2_[j] = mat.co2_kg_per_kg + wco2;
  }
  fixedVolume_ = rq_.air_content + (fibres_ ? fibres_->volume_fraction : 0.0);
  if (fixedVolume_ >= kMaxFixedVolumeM3)
    throw InputError("air_content + fibres", formatNumber(fixedVolume_), "must be < 0.5 m3");
  if (fibres_ && fibreMaterial_) {
    fixedCost_ = fibres_->massKgPerM3() * fibreMaterial_->price_eur_per_kg;
    fixedCo2_ = fibres_->massKgPerM3() * fibreMaterial_->co2_kg_per_kg;
  }
  // Phase i's volume, and the volume of the paste and the phases before it ([4.2]).
  std::vector<double> before = aPv_;
  for (const auto& ph : phases_) {
    std::vector<double> a(m, 0);
    for (size_t j = 0; j < m; ++j)
      if (isSolidPhaseKind(vars_[j].material->kind) && vars_[j].material->phase == ph)
        a[j] = 1.0 / vars_[j].material->density_kg_m3;
    aPhase_.push_back(a);
    aBefore_.push_back(before);
    for (size_t j = 0; j < m; ++j) before[j] += a[j];
  }
  psMin_ = g.paste_to_solids * (1.0 - rq_.paste_to_solids_band);
  psMax_ = g.paste_to_solids * (1.0 + rq_.paste_to_solids_band);
  bool any_solid = false;
  for (double s : aSolids_) any_solid = any_solid || s > 0;
  if (!any_solid)
    throw InputError("grades[" + g.id + "].solid_phases", "no aggregate",
                     "paste/solids needs a fine or coarse aggregate");
}

void DesignProblem::setUpStrength() {
  if (!rq_.min_cube_strength_mpa) return;
  if (!rq_.strength)
    throw InputError("min_cube_strength_mpa", formatNumber(*rq_.min_cube_strength_mpa),
                     "a strength constraint needs the strength models");
  if (!(*rq_.min_cube_strength_mpa > 0) || !std::isfinite(*rq_.min_cube_strength_mpa))
    throw InputError("min_cube_strength_mpa", formatNumber(*rq_.min_cube_strength_mpa),
                     "must be > 0 MPa");
  strengthModel_ = &rq_.strength->get();
  strengthValues_ = strengthModel_->values();
  minStrength_ = *rq_.min_cube_strength_mpa;
}

double DesignProblem::cubeStrength(const double* x) const {
  if (!strengthModel_) return 0;
  StrengthComposition c;
  double binder = 0;
  for (size_t j = 0; j < n(); ++j) {
    if (!isBinder_[j]) continue;
    binder += x[j];
    const Material& m = *vars_[j].material;
    if (m.kind == MaterialKind::Binder) {
      c.cement_kg_m3 += x[j];
      c.cement_volume_m3 += x[j] / m.density_kg_m3;
    } else {
      c.additions.push_back({m.name, x[j], x[j] / m.density_kg_m3});
    }
  }
  c.water_kg_m3 = rq_.grade.water_to_binder * binder;
  c.water_volume_m3 = c.water_kg_m3 / water_->density_kg_m3;
  c.air_volume_m3 = rq_.air_content;
  return strengthModel_->model->cubeStrengthMpa(c, strengthValues_);
}

// --- linear forms --------------------------------------------------------------

double DesignProblem::dot(const std::vector<double>& a, const double* x) const {
  double s = 0;
  for (size_t j = 0; j < n(); ++j) s += a[j] * x[j];
  return s;
}

double DesignProblem::pasteToSolids(const double* x) const {
  const double s = dot(aSolids_, x);
  return s > 0 ? dot(aPaste_, x) / s : std::numeric_limits<double>::infinity();
}

double DesignProblem::phi(size_t i, const double* x) const {
  const double v = dot(aPhase_[i], x), v0 = dot(aBefore_[i], x);
  return v / (v + v0);
}

std::vector<double> DesignProblem::psUpperRow() const {
  return combine(aPaste_, 1.0, aSolids_, -psMax_);
}

std::vector<double> DesignProblem::psLowerRow() const {
  return combine(aSolids_, psMin_, aPaste_, -1.0);
}

std::vector<double> DesignProblem::branchRow(size_t i, SuspensionLaw b) const {
  // phi_i <= L'  <=>  (1 - L') v_i - L' v0_i <= 0;  phi_i >= L  <=>  L v0_i - (1 - L) v_i <= 0
  const double L = einsteinLimit();
  if (b == SuspensionLaw::Einstein) {
    const double Lp = L - kEinsteinInset;
    return combine(aPhase_[i], 1.0 - Lp, aBefore_[i], -Lp);
  }
  return combine(aBefore_[i], L, aPhase_[i], -(1.0 - L));
}

// --- viscosity -----------------------------------------------------------------

std::optional<double> DesignProblem::pasteViscosity(const double* x) const {
  if (rq_.paste_viscosity_pa_s) return *rq_.paste_viscosity_pa_s;
  double binder = 0;
  for (size_t j = 0; j < n(); ++j)
    if (isBinder_[j]) binder += x[j];
  PasteComposition p;
  p.cement_kg_m3 = x[0];
  p.water_kg_m3 = rq_.grade.water_to_binder * binder;
  p.superplasticiser_kg_m3 = rq_.grade.superplasticiser_to_water * p.water_kg_m3;
  p.cement_density_kg_m3 = vars_[0].material->density_kg_m3;
  p.water_density_kg_m3 = water_->density_kg_m3;
  p.superplasticiser_density_kg_m3 = sp_->density_kg_m3;
  const PasteEstimate e = pasteModel_->estimate(p);
  if (!e.applies) return std::nullopt;
  return e.viscosity_pa_s;
}

double DesignProblem::lnEta(const double* x, const std::vector<SuspensionLaw>& br) const {
  ++evals_;
  const auto eta_p = pasteViscosity(x);
  if (!eta_p) return kOutside;
  double ln = std::log(*eta_p);
  for (size_t i = 0; i < phases_.size(); ++i) ln += model_.lnFactor(phi(i, x), br[i]);  // [4.1]
  return ln;
}

std::vector<SuspensionLaw> DesignProblem::branchesAt(const double* x) const {
  std::vector<SuspensionLaw> b;
  for (size_t i = 0; i < phases_.size(); ++i)
    b.push_back(phi(i, x) < einsteinLimit() ? SuspensionLaw::Einstein
                                            : SuspensionLaw::KriegerDougherty);
  return b;
}

std::vector<size_t> DesignProblem::nearSwitch(const double* x) const {
  std::vector<size_t> out;
  for (size_t i = 0; i < phases_.size(); ++i)
    if (std::abs(phi(i, x) - einsteinLimit()) < rq_.branch_window) out.push_back(i);
  return out;
}

// --- objectives ------------------------------------------------------------------

double DesignProblem::objective(const double* x, double* grad_x) const {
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
      const auto& a = rq_.objective == DesignObjective::MinCost ? aCost_ : aCo2_;
      if (grad_x)
        for (size_t j = 0; j < n(); ++j) grad_x[j] = a[j] / kLinearObjectiveUnit;
      return dot(a, x) / kLinearObjectiveUnit;
    }
  }
  return 0;
}

double DesignProblem::objectiveReport(const double* x) const {
  switch (rq_.objective) {
    case DesignObjective::Closest:
      return std::sqrt(objective(x, nullptr) / static_cast<double>(n()));
    case DesignObjective::MinCement:
      return x[0];
    case DesignObjective::MinCost:
      return cost(x);
    case DesignObjective::MinCo2:
      return co2(x);
  }
  return 0;
}

// --- constraints -------------------------------------------------------------------

ConstraintCheck DesignProblem::check(const std::vector<double>& x, const std::vector<double>& lb,
                                     const std::vector<double>& ub,
                                     const std::vector<SuspensionLaw>& laws,
                                     double paste_to_solids_rel_tol) const {
  ConstraintCheck c;
  for (size_t j = 0; j < x.size(); ++j) {
    if (!std::isfinite(x[j])) c.finite = false;
    if (x[j] < lb[j] * (1 - kBoundRelTol) || x[j] > ub[j] * (1 + kBoundRelTol)) c.bounds = false;
  }
  c.volume =
      !(std::abs(volume(x.data()) - volumeTarget()) > kVolumeCheckShare * rq_.volume_tolerance_m3);
  const double ps = pasteToSolids(x.data());
  c.paste_to_solids = !(ps > psMax() * (1 + paste_to_solids_rel_tol) ||
                        ps < psMin() * (1 - paste_to_solids_rel_tol));
  for (size_t i = 0; i < laws.size(); ++i)
    if (dot(branchRow(i, laws[i]), x.data()) > kBranchRowTolM3) c.branches = false;
  for (size_t i = 0; i < phases_.size(); ++i)
    if (!(phi(i, x.data()) < rq_.suspension.max_packing * kPackingShare)) c.packing = false;
  return c;
}

// --- the mix -----------------------------------------------------------------------

Recipe DesignProblem::recipeOf(const double* x, double eta_p) const {
  Recipe r;
  auto add = [&](const std::string& name, const Material& m, double mass) {
    r.constituents.push_back({name, m.name, m.kind, m.phase, m.phase_order, mass, m.density_kg_m3});
  };
  double binder = 0;
  for (size_t j = 0; j < n(); ++j) {
    add(vars_[j].name, *vars_[j].material, x[j]);
    if (isBinder_[j]) binder += x[j];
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

std::vector<double> DesignProblem::startPoint() const {
  std::vector<double> x(n());
  bool have_ref = true;
  for (size_t j = 0; j < n(); ++j) {
    x[j] = vars_[j].reference;
    if (!(x[j] > 0)) have_ref = false;
  }
  if (!have_ref)
    for (size_t j = 0; j < n(); ++j) x[j] = 0.5 * (vars_[j].lb + vars_[j].ub);
  // Scale to the volume (eta is homogeneous of degree 0 in x), then clip.
  const double vx = dot(aVol_, x.data());
  const double s = (volumeTarget() - fixedVolume_) / vx;
  for (size_t j = 0; j < n(); ++j) x[j] = std::clamp(x[j] * s, vars_[j].lb, vars_[j].ub);
  return x;
}

}  // namespace sccmix::core
