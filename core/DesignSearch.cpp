// The multi-mix designer: mix 1 by local solves from the start point, mixes
// 2..N by solves that push one variable beyond every earlier mix, each end
// point re-checked with the library's own models; the diagnosis of an
// infeasible request. The problem is DesignProblem's, the local solves
// DesignSolver_NLopt's.
#include "DesignSearch.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

#include "DesignProblem.h"
#include "DesignSolver_NLopt.h"
#include "Errors.h"
#include "Surrogate_Monotone1D.h"
#include "Viscosity.h"

namespace sccmix::core {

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

/// The solver's viscosity band lies inside the tolerance by this share of
/// it, so that the library's re-check passes.
constexpr double kBandInset = 1e-3;
/// In the hit-target pass a mix may miss the target by this many target
/// bands (slack for the library's re-check).
constexpr double kNarrowAcceptBands = 2.0;
/// Relative margin by which a later mix's bound clears the earlier mixes.
constexpr double kExclusionMargin = 1e-9;
/// Relative slack on min_distance between two mixes.
constexpr double kDistanceRelTol = 1e-6;
/// Random start points of the closest-viscosity search, besides x0.
constexpr int kRandomStarts = 4;
/// A bound or band edge counts as active within this relative distance.
constexpr double kActiveRelTol = 1e-6;
/// A lower bound counts as active within this absolute distance too (for a
/// bound of 0), kg/m3.
constexpr double kActiveAbsTolKg = 1e-9;
/// A phase counts as at the Einstein/Krieger-Dougherty switch within this
/// distance in phi.
constexpr double kSwitchTol = 1e-5;
/// Per cent per unit fraction.
constexpr double kPercent = 100.0;
/// Volume tolerances (m3) wide enough that the library's summary never
/// rejects a mix on its volume: the search checks the volume itself.
constexpr VolumeTolerance kNoVolumeCheck{1.0, 1.0};

struct Candidate {
  std::vector<double> x;  ///< masses, kg/m3
  double objective = std::numeric_limits<double>::infinity();
  DesignedMix mix;
};

/// Keeps c in best if it is a candidate with a lower objective.
void keepBetter(std::optional<Candidate>& best, std::optional<Candidate> c) {
  if (c && (!best || c->objective < best->objective)) best = std::move(c);
}

class Designer {
 public:
  explicit Designer(const DesignRequest& rq);
  DesignResult run();

 private:
  std::optional<Candidate> firstMix(const std::vector<double>& x0);
  std::optional<Candidate> nextMix(const std::vector<Candidate>& found);
  void report(std::vector<Candidate>& found, DesignResult& res) const;

  DesignSolver_NLopt makeSolver(const std::vector<SuspensionLaw>& br, const std::vector<double>& lb,
                                const std::vector<double>& ub, DesignAim aim,
                                bool narrow = false) const;
  std::vector<double> runSolver(DesignSolver_NLopt& s, const std::vector<double>& x0,
                                DesignAlgorithm algorithm);
  std::vector<std::vector<SuspensionLaw>> branchSets(const std::vector<double>& x) const;
  std::optional<Candidate> bestOf(const std::vector<double>& start, const std::vector<double>& lb,
                                  const std::vector<double>& ub,
                                  const std::vector<Candidate>& others);
  std::optional<std::vector<double>> hitViscosity(const std::vector<double>& x0);
  std::vector<double> closestViscosity(const std::vector<double>& x0);

  ViscosityOptions viscosityOptions() const;
  std::optional<Candidate> verify(const std::vector<double>& x,
                                  const std::vector<Candidate>& others,
                                  const std::vector<double>& lb, const std::vector<double>& ub,
                                  double accept_tolerance) const;
  void describe(const std::vector<double>& x, double eta_p, const ViscosityResult& vr,
                const RecipeSummary& sum, DesignedMix& m) const;

  void diagnose(const std::vector<double>& x0, DesignResult& res);
  bool diagnoseVolume(const std::vector<double>& x0, DesignResult& res);
  bool diagnoseStrength(const std::vector<double>& x0, DesignResult& res);
  void diagnoseViscosity(const std::vector<double>& x0, DesignResult& res);
  void active(const std::vector<double>& x, DesignResult& res) const;

  const DesignRequest& rq_;
  DesignProblem p_;
  std::vector<double> lb_, ub_;  ///< the grade's bounds, kg/m3
  double lnHi_ = 0, lnLo_ = 0;
  double aimHi_ = 0, aimLo_ = 0;
  std::vector<std::string> varNames_;
  CorrelationTable table_;
  std::shared_ptr<const FlowTimeSurrogate> flow_;
  ClassRules classes_;
  int solves_ = 0;
};

Designer::Designer(const DesignRequest& rq) : rq_(rq), p_(rq) {
  const double tol_in = rq.tolerance * (1.0 - kBandInset);
  lnHi_ = std::log(p_.target() * (1.0 + tol_in));
  lnLo_ = std::log(p_.target() * (1.0 - tol_in));
  if (!(rq.target_band > 0))
    throw InputError("target_band", formatNumber(rq.target_band), "must be > 0");
  const double aim = std::min(rq.target_band, tol_in);
  aimHi_ = rq.hit_target ? std::log(p_.target() * (1.0 + aim)) : lnHi_;
  aimLo_ = rq.hit_target ? std::log(p_.target() * (1.0 - aim)) : lnLo_;
  for (const auto& v : p_.vars()) {
    varNames_.push_back(v.name);
    lb_.push_back(v.lb);
    ub_.push_back(v.ub);
  }
  table_ = rq.correlation ? *rq.correlation : thesisMix4Table();
  classes_ = rq.classes ? *rq.classes : en206Classes();
  validateCorrelationTable(table_);
  flow_ = rq.surrogate ? rq.surrogate : std::make_shared<const Surrogate_Monotone1D>(table_);
  validateClassRules(classes_);
}

// --- the mixes -----------------------------------------------------------------

DesignResult Designer::run() {
  DesignResult res;
  res.requested = rq_.count;
  res.distance_definition = "max over cement and the solid phases of |a - b| / max(a, b) >= " +
                            formatNumber(rq_.min_distance);
  const std::vector<double> x0 = p_.startPoint();
  const std::optional<Candidate> first = firstMix(x0);
  if (!first) {
    res.feasible = false;
    diagnose(x0, res);
    res.local_solves = solves_;
    res.evaluations = p_.evaluations();
    return res;
  }
  std::vector<Candidate> found = {*first};
  while (static_cast<int>(found.size()) < rq_.count) {
    std::optional<Candidate> next = nextMix(found);
    if (!next) break;
    found.push_back(*next);
  }
  report(found, res);
  return res;
}

/// The optimum from x0; failing that, from a point in the viscosity band.
std::optional<Candidate> Designer::firstMix(const std::vector<double>& x0) {
  std::optional<Candidate> first = bestOf(x0, lb_, ub_, {});
  if (first) return first;
  // Phase 1: get into the viscosity band, then optimise from there.
  const auto hit = hitViscosity(x0);
  if (hit) first = bestOf(*hit, lb_, ub_, {});
  if (!first && hit) first = verify(*hit, {}, lb_, ub_, rq_.tolerance);
  return first;
}

/// The best mix with one variable pushed beyond every mix found.
std::optional<Candidate> Designer::nextMix(const std::vector<Candidate>& found) {
  std::optional<Candidate> best;
  for (size_t j = 0; j < p_.n(); ++j) {
    for (int dir : {+1, -1}) {
      std::vector<double> l = lb_, u = ub_;
      double edge = dir > 0 ? -1.0 : std::numeric_limits<double>::infinity();
      for (const auto& c : found)
        edge = dir > 0 ? std::max(edge, c.x[j] / (1.0 - rq_.min_distance))
                       : std::min(edge, c.x[j] * (1.0 - rq_.min_distance));
      if (dir > 0)
        l[j] = std::max(l[j], edge * (1 + kExclusionMargin));
      else
        u[j] = std::min(u[j], edge * (1 - kExclusionMargin));
      if (l[j] > u[j]) continue;
      std::vector<double> start = found.back().x;
      start[j] = dir > 0 ? l[j] : u[j];
      keepBetter(best, bestOf(start, l, u, found));
    }
  }
  return best;
}

/// Distances, ids and names of the mixes found, into res.
void Designer::report(std::vector<Candidate>& found, DesignResult& res) const {
  res.feasible = true;
  double dmin = 1.0;
  for (size_t a = 0; a < found.size(); ++a) {
    double da = 1.0;
    for (size_t b = 0; b < found.size(); ++b)
      if (a != b)
        da = std::min(da, mixDistance(found[a].mix.recipe, found[b].mix.recipe, varNames_));
    found[a].mix.min_distance_to_others = da;
    dmin = std::min(dmin, da);
    found[a].mix.recipe.id = "design_" + rq_.grade.id + "_" + std::to_string(a + 1);
    found[a].mix.recipe.name = "Grade " + rq_.grade.id + " design " + std::to_string(a + 1) + " (" +
                               toString(rq_.objective) + ")";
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
}

// --- local solves ----------------------------------------------------------------

/// A solve on laws br within [lb, ub]; `narrow`: the viscosity band is the
/// hit-target band.
DesignSolver_NLopt Designer::makeSolver(const std::vector<SuspensionLaw>& br,
                                        const std::vector<double>& lb,
                                        const std::vector<double>& ub, DesignAim aim,
                                        bool narrow) const {
  return DesignSolver_NLopt(p_, aim, br, lb, ub, narrow ? aimLo_ : lnLo_, narrow ? aimHi_ : lnHi_);
}

std::vector<double> Designer::runSolver(DesignSolver_NLopt& s, const std::vector<double>& x0,
                                        DesignAlgorithm algorithm) {
  ++solves_;
  return s.solve(x0, rq_.max_evaluations, algorithm);
}

/// Law sets to try from x: its own, and each near-switch phase flipped.
std::vector<std::vector<SuspensionLaw>> Designer::branchSets(const std::vector<double>& x) const {
  std::vector<std::vector<SuspensionLaw>> sets = {p_.branchesAt(x.data())};
  for (size_t i : p_.nearSwitch(x.data())) {
    auto b = sets.front();
    b[i] =
        b[i] == SuspensionLaw::Einstein ? SuspensionLaw::KriegerDougherty : SuspensionLaw::Einstein;
    sets.push_back(b);
  }
  return sets;
}

/// The best verified mix of the local solves from `start` within [lb, ub],
/// at distance from `others`.
std::optional<Candidate> Designer::bestOf(const std::vector<double>& start,
                                          const std::vector<double>& lb,
                                          const std::vector<double>& ub,
                                          const std::vector<Candidate>& others) {
  std::optional<Candidate> best;
  const bool two = rq_.hit_target;
  for (int pass = 0; pass < (two ? 2 : 1) && !best; ++pass) {
    const bool narrow = two && pass == 0;
    // In the narrow pass a mix must hit the aim band itself (with a little
    // slack for the re-check), else it is not a success of that pass.
    const double accept =
        narrow ? kNarrowAcceptBands * std::min(rq_.target_band, rq_.tolerance) : rq_.tolerance;
    const auto sets = branchSets(start);
    std::vector<std::vector<double>> ends;
    for (const auto& br : sets) {  // SLSQP on every law set
      DesignSolver_NLopt s = makeSolver(br, lb, ub, DesignAim::Objective, narrow);
      ends.push_back(runSolver(s, start, DesignAlgorithm::SLSQP));
      keepBetter(best, verify(ends.back(), others, lb, ub, accept));
    }
    if (best) break;
    for (size_t k = 0; k < sets.size(); ++k) {
      // SLSQP may stop (xtol) outside the band: warm restart, then COBYLA.
      DesignSolver_NLopt s = makeSolver(sets[k], lb, ub, DesignAim::Objective, narrow);
      auto x = runSolver(s, ends[k], DesignAlgorithm::SLSQP);
      auto c = verify(x, others, lb, ub, accept);
      if (!c && others.empty()) {  // COBYLA only for mix 1: later mixes have
                                   // 2n directions to choose from anyway
        x = runSolver(s, x, DesignAlgorithm::COBYLA);
        c = verify(x, others, lb, ub, accept);
      }
      keepBetter(best, std::move(c));
    }
  }
  return best;
}

/// The closest point to the target viscosity, if it lies in the band.
std::optional<std::vector<double>> Designer::hitViscosity(const std::vector<double>& x0) {
  const std::vector<double> x = closestViscosity(x0);
  const double l = p_.lnEta(x.data(), p_.branchesAt(x.data()));
  if (l <= lnHi_ && l >= lnLo_) return x;
  return std::nullopt;
}

/// Minimises (ln eta - ln target)^2 from x0 and a few random starts; the
/// best end point that meets the linear constraints (x0 if none does).
std::vector<double> Designer::closestViscosity(const std::vector<double>& x0) {
  std::mt19937 rng(rq_.seed);
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  std::vector<std::vector<double>> starts = {x0};
  for (int k = 0; k < kRandomStarts; ++k) {
    std::vector<double> s(x0.size());
    for (size_t j = 0; j < s.size(); ++j) s[j] = lb_[j] + u01(rng) * (ub_[j] - lb_[j]);
    starts.push_back(s);
  }
  std::vector<double> best_x = x0;
  double best = std::numeric_limits<double>::infinity();
  const double lt = std::log(p_.target());
  for (const auto& st : starts) {
    for (const auto& br : branchSets(st)) {
      DesignSolver_NLopt s = makeSolver(br, lb_, ub_, DesignAim::HitViscosity);
      auto x = runSolver(s, st, DesignAlgorithm::SLSQP);
      if (!p_.check(x, lb_, ub_, br, kPasteToSolidsStartRelTol).linearHold()) continue;
      const double e = std::abs(p_.lnEta(x.data(), br) - lt);
      if (e < best) {
        best = e;
        best_x = x;
      }
    }
  }
  return best_x;
}

// --- verification ------------------------------------------------------------------

ViscosityOptions Designer::viscosityOptions() const {
  ViscosityOptions vo;
  vo.suspension = rq_.suspension;
  vo.order = p_.phases();
  return vo;
}

/// Full check of masses x within [lb, ub] with the library's own models; the
/// mix if every constraint holds, its viscosity within accept_tolerance
/// (relative) of the target.
std::optional<Candidate> Designer::verify(const std::vector<double>& x,
                                          const std::vector<Candidate>& others,
                                          const std::vector<double>& lb,
                                          const std::vector<double>& ub,
                                          double accept_tolerance) const {
  if (!p_.check(x, lb, ub, {}, kPasteToSolidsRelTol).allHold()) return std::nullopt;
  const auto eta_p = p_.pasteViscosity(x.data());
  if (!eta_p) return std::nullopt;

  Candidate c;
  c.x = x;
  DesignedMix& m = c.mix;
  m.recipe = p_.recipeOf(x.data(), *eta_p);
  ViscosityResult vr;
  RecipeSummary sum;
  try {
    vr = estimateViscosity(m.recipe, viscosityOptions());
    sum = computeRecipeSummary(m.recipe, kNoVolumeCheck);
  } catch (const InputError&) {
    return std::nullopt;
  }
  const double target = p_.target();
  m.error_pct = (vr.plastic_viscosity_without_fibres_pa_s - target) / target * kPercent;
  if (std::abs(m.error_pct) > accept_tolerance * kPercent) return std::nullopt;
  if (std::abs(sum.total_volume_m3 - kDesignVolumeM3) > rq_.volume_tolerance_m3)
    return std::nullopt;
  if (p_.hasStrengthConstraint() &&
      predictStrength(*rq_.strength, m.recipe).cube_strength_mpa < p_.minCubeStrength())
    return std::nullopt;
  for (const auto& o : others)
    if (mixDistance(m.recipe, o.mix.recipe, varNames_) < rq_.min_distance * (1 - kDistanceRelTol))
      return std::nullopt;
  describe(x, *eta_p, vr, sum, m);
  c.objective = p_.objective(x.data(), nullptr);
  return c;
}

/// The report's figures of a verified mix.
void Designer::describe(const std::vector<double>& x, double eta_p, const ViscosityResult& vr,
                        const RecipeSummary& sum, DesignedMix& m) const {
  for (const auto& cst : m.recipe.constituents) m.kg_per_m3.push_back({cst.name, cst.mass_kg_m3});
  m.volume_m3 = sum.total_volume_m3;
  m.water_to_binder = sum.water_to_binder;
  m.water_to_cement = sum.water_to_cement;
  m.superplasticiser_to_water = sum.superplasticiser_to_water;
  m.paste_to_solids = sum.paste_to_solids;
  m.paste_viscosity_pa_s = eta_p;
  m.paste_viscosity_source =
      rq_.paste_viscosity_pa_s ? "fixed"
                               : "model:" + (rq_.paste_model ? rq_.paste_model->name()
                                                             : std::string("krieger_dougherty_sp"));
  m.plastic_viscosity_without_fibres_pa_s = vr.plastic_viscosity_without_fibres_pa_s;
  m.plastic_viscosity_pa_s = vr.plastic_viscosity_pa_s;
  m.target_viscosity_pa_s = p_.target();
  m.cost_eur_m3 = p_.cost(x.data());
  m.co2_kg_m3 = p_.co2(x.data());
  m.objective = toString(rq_.objective);
  m.objective_value = p_.objectiveReport(x.data());
  m.predicted =
      flow_->predict(m.plastic_viscosity_pa_s, sum.fresh_density_kg_m3, rq_.yield_stress_pa);
  FreshProperties fp;
  fp.t500_s = m.predicted.t500_s;
  m.classes = classifyFresh(classes_, fp);
  if (rq_.strength) m.strength = predictStrength(*rq_.strength, m.recipe);
}

// --- diagnosis of an infeasible request ----------------------------------------------

void Designer::diagnose(const std::vector<double>& x0, DesignResult& res) {
  if (diagnoseVolume(x0, res)) return;
  if (diagnoseStrength(x0, res)) return;
  diagnoseViscosity(x0, res);
}

/// The highest strength the bounds, the volume and the paste/solids band
/// allow; true if it falls short of the constraint (reported into res).
bool Designer::diagnoseStrength(const std::vector<double>& x0, DesignResult& res) {
  if (!p_.hasStrengthConstraint()) return false;
  DesignSolver_NLopt s = makeSolver(p_.branchesAt(x0.data()), lb_, ub_, DesignAim::MaxStrength);
  const auto x = runSolver(s, x0, DesignAlgorithm::SLSQP);
  const double f = std::max(p_.cubeStrength(x.data()), p_.cubeStrength(x0.data()));
  if (!(f < p_.minCubeStrength())) return false;
  BindingConstraint b;
  b.name = "strength";
  b.value = f;
  b.limit = p_.minCubeStrength();
  b.violation = b.limit - f;
  b.message = "the highest predicted mean cube strength the bounds allow is " + formatNumber(f) +
              " MPa, " + formatNumber(b.violation) + " MPa below the target mean strength " +
              formatNumber(b.limit) + " MPa";
  res.binding.push_back(b);
  active(x, res);
  res.info = "infeasible: " + b.message;
  return true;
}

/// Volume with the bounds and the paste/solids band alone; true if that
/// already fails (reported into res).
bool Designer::diagnoseVolume(const std::vector<double>& x0, DesignResult& res) {
  DesignSolver_NLopt s = makeSolver(p_.branchesAt(x0.data()), lb_, ub_, DesignAim::HitVolume);
  const auto x = runSolver(s, x0, DesignAlgorithm::SLSQP);
  const double vol = p_.volume(x.data());
  if (!(std::abs(vol - kDesignVolumeM3) > rq_.volume_tolerance_m3)) return false;
  BindingConstraint b;
  b.name = "volume";
  b.value = vol;
  b.limit = kDesignVolumeM3;
  b.violation = std::abs(vol - kDesignVolumeM3);
  b.message = "the bounds and the paste/solids band allow at best " + formatNumber(vol) +
              " m3, not 1 m3 (" + formatNumber(b.violation) + " m3 short of it)";
  res.binding.push_back(b);
  active(x, res);
  res.info = "infeasible: " + b.message;
  return true;
}

/// The closest reachable viscosity and what holds it back, into res.
void Designer::diagnoseViscosity(const std::vector<double>& x0, DesignResult& res) {
  const std::vector<double> x = closestViscosity(x0);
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
  // The library's figure; the problem's own where the library rejects the mix.
  double eta = std::exp(p_.lnEta(x.data(), p_.branchesAt(x.data())));
  try {
    eta = estimateViscosity(p_.recipeOf(x.data(), *eta_p), viscosityOptions())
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
              formatNumber(std::abs(eta - t) / t * kPercent) + " % " +
              (eta > t ? "above" : "below") + " the target " + formatNumber(t) +
              " Pa s (tolerance " + formatNumber(rq_.tolerance * kPercent) + " %, " +
              formatNumber(b.violation) + " Pa s beyond it)";
  res.binding.push_back(b);
  active(x, res);
  res.info = "infeasible: " + b.message;
  if (res.binding.size() > 1) {
    res.info += "; held back by";
    for (size_t i = 1; i < res.binding.size(); ++i)
      res.info += (i > 1 ? ", " : " ") + res.binding[i].name;
  }
}

/// Constraints active at x (bounds at a limit, the paste/solids band edge, a
/// phase at the law switch), into res.binding.
void Designer::active(const std::vector<double>& x, DesignResult& res) const {
  const auto& v = p_.vars();
  for (size_t j = 0; j < x.size(); ++j) {
    if (x[j] >= ub_[j] * (1 - kActiveRelTol))
      res.binding.push_back({"bounds." + v[j].name + ".max", x[j], ub_[j], 0.0,
                             v[j].name + " at its upper bound " + formatNumber(ub_[j]) + " kg/m3"});
    else if (x[j] <= lb_[j] * (1 + kActiveRelTol) + kActiveAbsTolKg)
      res.binding.push_back({"bounds." + v[j].name + ".min", x[j], lb_[j], 0.0,
                             v[j].name + " at its lower bound " + formatNumber(lb_[j]) + " kg/m3"});
  }
  const double ps = p_.pasteToSolids(x.data());
  if (ps >= p_.psMax() * (1 - kActiveRelTol))
    res.binding.push_back({"paste_to_solids_max", ps, p_.psMax(), 0.0,
                           "paste/solids at the top of its band " + formatNumber(p_.psMax())});
  else if (ps <= p_.psMin() * (1 + kActiveRelTol))
    res.binding.push_back({"paste_to_solids_min", ps, p_.psMin(), 0.0,
                           "paste/solids at the bottom of its band " + formatNumber(p_.psMin())});
  for (size_t i = 0; i < p_.phases().size(); ++i) {
    const double phi = p_.phi(i, x.data());
    if (std::abs(phi - p_.einsteinLimit()) < kSwitchTol)
      res.binding.push_back({"phase_branch." + p_.phases()[i], phi, p_.einsteinLimit(), 0.0,
                             p_.phases()[i] + " at the Einstein/Krieger-Dougherty switch"});
  }
}

}  // namespace

DesignResult designMixes(const DesignRequest& request) {
  return Designer(request).run();
}

}  // namespace sccmix::core
