#pragma once
// core::designMixes: N distinct SCC mixes of a strength grade that hit a
// target plastic viscosity, as proper recipes of exactly 1 m3: a search over
// the mixes that the thesis's Ch. 7 proportioning finds by hand iteration.
//
// Problem (DesignProblem.h). Variables: the masses of cement and of every
// solid phase of the grade (Grade::solid_phases), kg/m3, within the grade's
// bounds. Water and SP follow from them, so the grade's water/binder and
// SP/water hold exactly by construction:
//     water = (w/b) (cement + CRMs),  SP = (SP/w) water.
// Constraints:
//   volume:        sum of volumes + fibres + air = 1 m3            (|.| <= 1e-4 m3)
//   paste/solids:  (1 - band) ps_grade <= P/S <= (1 + band) ps_grade  (volumes, Table 4.4)
//   viscosity:     |eta_NF - target| <= tolerance x target, eta_NF by the stepwise
//                  model of the thesis's Ch. 4 ([4.1]-[4.4]) with the paste viscosity
//                  of the paste model (or a fixed value), phases finest first;
//   bounds:        per constituent, from data/grades.json;
//   strength:      with min_cube_strength_mpa, f_cm,cube(x) >= that, f_cm,cube by the
//                  default strength model (Strength.h) of the binder and water of x.
// The target is the viscosity WITHOUT fibres (as the thesis's targets are);
// the viscosity with fibres ([4.5]) is reported beside it.
//
// Objectives (by name): "closest" minimises sum_j ((x_j - r_j)/r_j)^2 over the
// variables, r = the grade's reference mix; "min-cement" the cement mass;
// "min-cost" / "min-co2" the sum of mass x price_eur_per_kg / co2_kg_per_kg
// of every constituent (water, SP and fibres included) from the
// MaterialLibrary.
//
// Solver (DesignSolver_NLopt.h). NLopt LD_SLSQP on masses scaled by their
// upper bounds. Volume, paste/solids and the phase conditions below are
// linear in the masses and get exact gradients; ln(eta_NF) gets
// forward-difference gradients (step `fd_step`, scaled units); objectives
// have exact gradients. NLopt's SLSQP can stop (xtol) outside the
// constraints, so a failed solve is restarted from where it stopped, and for
// mix 1 COBYLA is the last fallback. With hit_target, each solve first aims
// at the target itself and only then at the whole tolerance band. Every
// solution is re-checked with the library's own
// estimateViscosity/computeRecipeSummary: only mixes that pass all
// constraints are returned.
//
// The Einstein/Krieger-Dougherty switch at phi = 0.10 ([4.3]/[4.4]) makes
// eta_NF jump by about 5 % there (1.25 vs 1.313), and the CRM phases of the
// thesis mixes sit right at it (micro-silica 0.095, GGBS 0.101). A gradient
// method must not straddle it: each local solve fixes each phase's branch
// with the linear constraint phi_i <= 0.10 - 1e-6 (Einstein) or phi_i >= 0.10
// (Krieger-Dougherty), and both branches are tried for phases whose phi at
// the start is within `branch_window` of the switch.
//
// Distinct mixes. Distance between mixes a and b:
//     d(a, b) = max over the variables j of |a_j - b_j| / max(a_j, b_j),
// and every pair of returned mixes has d >= min_distance (default 0.05:
// some constituent differs by at least 5 %). Mix 1 is the optimum of the
// objective; mix k is the best of the local solves in which one variable j is
// pushed beyond every earlier mix (x_j >= max_p p_j / (1 - d), or
// x_j <= min_p p_j (1 - d)), i.e. successive solves excluding the
// neighbourhoods of the mixes found. Deterministic; the seeded RNG only
// jitters the extra start points of the infeasibility diagnosis.
//
// Infeasible requests are a result: feasible = false, and `binding` names the
// constraint that cannot be met and by how much (e.g. the viscosity: closest
// reachable 31.2 Pa s, 96.9 % below the target), followed by the constraints
// active at the closest point (a bound at its limit, the paste/solids band
// edge) that hold it back.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "Classes_EN206.h"
#include "Correlation.h"
#include "FlowTimeSurrogate.h"
#include "Grades.h"
#include "Materials.h"
#include "PasteViscosity.h"
#include "Recipe.h"
#include "Strength.h"
#include "Viscosity_GhanbariKarihaloo2009.h"

namespace sccmix::core {

enum class DesignObjective { Closest, MinCement, MinCost, MinCo2 };
const char* toString(DesignObjective objective);
/// "closest", "min-cement", "min-cost", "min-co2"; throws InputError otherwise.
DesignObjective designObjectiveFromString(const std::string& name);

struct DesignRequest {
  Grade grade;
  MaterialLibrary materials;                     ///< densities, prices, CO2 (user-overridable)
  std::optional<Recipe> reference_mix;           ///< the grade's reference (needed for "closest")
  std::optional<double> target_viscosity_pa_s;   ///< overrides the grade's (without fibres)
  std::optional<double> fibres_volume_fraction;  ///< overrides the grade's
  int count = 4;
  DesignObjective objective = DesignObjective::Closest;
  double air_content = 0;              ///< volume fraction of entrapped air
  double tolerance = 0.05;             ///< on the viscosity, relative
  double paste_to_solids_band = 0.10;  ///< relative, around the grade's value
  double min_distance = 0.05;          ///< between any two mixes (see d above)
  /// true: every local solve aims at the target itself (|error| <= target_band),
  /// and falls back to the whole tolerance band only where that fails; false:
  /// any viscosity within the tolerance (linear objectives then sit at the
  /// band's edge, e.g. +4.99 %).
  bool hit_target = true;
  double target_band = 1e-5;  ///< relative, used when hit_target
  double volume_tolerance_m3 = 1e-4;
  /// Paste viscosity: fixed if given, else `paste_model`, else the default
  /// PasteViscosity_KriegerDoughertySP.
  std::optional<double> paste_viscosity_pa_s;
  const PasteViscosityModel* paste_model = nullptr;  ///< not owned
  SuspensionParameters suspension;
  std::vector<std::string> order;  ///< phases, finest first; empty: materials' phase_order
  std::optional<CorrelationTable> correlation;  ///< empty: thesisMix4Table()
  /// The flow times' source (FlowTimeSurrogate.h), at each mix's plastic viscosity, fresh
  /// density and `yield_stress_pa`; empty: the monotone interpolation of `correlation`.
  std::shared_ptr<const FlowTimeSurrogate> surrogate;
  double yield_stress_pa = 0;         ///< of every mix, for the surrogate
  std::optional<ClassRules> classes;  ///< empty: en206Classes()
  /// Strength models (Strength.h): every mix gets its predicted strength by
  /// the default model (DesignedMix::strength); none: no strength is reported.
  std::optional<StrengthModels> strength;
  /// With `strength`: the constraint predicted mean cube strength >= this, MPa.
  std::optional<double> min_cube_strength_mpa;
  unsigned seed = 20130101;
  int max_evaluations = 400;  ///< per local solve
  double fd_step = 1e-7;      ///< forward-difference step on the scaled masses
  double branch_window = 0.03;
};

struct DesignedMix {
  Recipe recipe;  ///< a recipe v1: constituents, fibres, air, paste_viscosity_pa_s set
  std::vector<std::pair<std::string, double>> kg_per_m3;  ///< cement, solids, water, SP
  double volume_m3 = 0;                                   ///< total incl. fibres and air
  double water_to_binder = 0;
  double water_to_cement = 0;
  double superplasticiser_to_water = 0;
  double paste_to_solids = 0;
  double paste_viscosity_pa_s = 0;
  std::string paste_viscosity_source;
  double plastic_viscosity_without_fibres_pa_s = 0;
  double plastic_viscosity_pa_s = 0;  ///< with fibres
  double target_viscosity_pa_s = 0;   ///< without fibres
  double error_pct = 0;               ///< (eta_NF - target)/target x 100
  double cost_eur_m3 = 0;
  double co2_kg_m3 = 0;
  std::string objective;
  double objective_value = 0;
  double min_distance_to_others = 0;           ///< d to the nearest other mix (1 if alone)
  FlowTimePrediction predicted;                ///< at the viscosity with fibres
  FreshClasses classes;                        ///< from the predicted t500 (VS)
  std::optional<StrengthPrediction> strength;  ///< with DesignRequest::strength
};

struct BindingConstraint {
  std::string name;  ///< "plastic_viscosity", "volume", "paste_model", "paste_to_solids_min/max",
                     ///< "bounds.<constituent>.min/max", "phase_branch.<phase>"
  double value = 0;  ///< at the closest point found
  double limit = 0;
  double violation = 0;  ///< how far beyond the limit (0: active but holding)
  std::string message;
};

struct DesignResult {
  bool feasible = false;
  int requested = 0;
  std::vector<DesignedMix> mixes;
  std::vector<BindingConstraint> binding;  ///< when infeasible
  std::string info;
  std::string distance_definition;
  double min_pairwise_distance = 0;  ///< over the returned mixes (1 if fewer than 2)
  int local_solves = 0;
  int evaluations = 0;
};

/// Distance between two mixes: max over `variables` of |a-b| / max(a, b).
double mixDistance(const Recipe& a, const Recipe& b, const std::vector<std::string>& variables);

/// Runs the design search. Throws InputError for bad input (unknown
/// materials, count < 1, tolerance outside (0, 1), ...); infeasibility and
/// fewer distinct mixes than asked are results.
DesignResult designMixes(const DesignRequest& request);

}  // namespace sccmix::core
