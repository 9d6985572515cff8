#pragma once
// Proportioning of SCC to a target plastic viscosity: the hand method of the
// source thesis, Ch. 7, after
//   Deeb R., Karihaloo B.L. (2013) Mix proportioning of self-compacting
//   normal and high-strength concretes. Mag. Concr. Res. 65, 546-556.
//
// With every solid phase on Krieger-Dougherty ([eta] = 2.5, phi_m = 0.63) and
// n solid phases:
//
//   eta_NF = eta_p prod_i (1 - phi_i/phi_m)^(-[eta] phi_m)              [7.2]
//   prod_i (phi_m - phi_i) = u,  u = phi_m^n (eta_p/eta_NF)^(1/([eta] phi_m)) [7.3]
//   phi_i = phi_m - t_i x,  x = u^(1/n)                                 [7.4]
//   prod_i t_i = 1                                                      [7.5]
//
// The thesis's ten steps, as implemented here:
//   1. cement content assumed (input); water and SP of a reference mix (input);
//   2. t_i chosen (input), phi_i from [7.3]-[7.5] with the given eta_p;
//   3. v_i = phi_i/(1 - phi_i) v_0 for the first phase of `order`, with v_0 the
//      liquid (cement + reference water + reference SP); mass = v_i rho_i;
//   4. the same for every further phase, v_0 growing by each phase added;
//   5. water = water/binder x (cement + CRMs);
//   6. SP = SP/water x water;
//   7. paste viscosity re-estimated by the paste model for the new w/c and SP
//      (without a model the given eta_p is kept);
//   8. eta_NF recomputed with the stepwise model of Ch. 4 ([4.1]-[4.4],
//      Einstein below phi = 0.10 unless `check_model` says otherwise), then
//      the fibre factor [4.5];
//   9. if |eta_NF - target| > tolerance x target, the cement content is
//      changed and steps 3-8 are repeated (rule below);
//  10. flow times of the last trial from a correlation table (Correlation.h;
//      default the thesis's Mix 4 table), at its viscosity with fibres.
//
// Step 9's rule (the thesis changes cement by hand, 500 -> 495 kg): trial 2
// moves cement by `first_cement_step_kg` against the sign of the error (too
// viscous -> less cement, as the thesis does); from trial 3 on, a secant step
// on g(c) = ln(eta_NF(c)/target), limited to `max_cement_step_kg` per trial
// and to [min_cement_kg_m3, max_cement_kg_m3]. Each trial starts again from
// the reference water and SP (the thesis's second trial, cement 495, only
// reproduces so: MS 47.96 kg needs water 138 and SP 19.32 in v_0). It stops
// at the first trial within tolerance, or after max_trials with
// converged = false (a result, not an exception), or earlier when g no
// longer responds to cement (secant denominator below 1e-12).
//
// Known defects of the thesis's printed worked example, so that nobody
// chases them:
//  - its amounts only come out as printed with coarse aggregate added before
//    sand (order MS, LS, CA, FA) while t = 0.87 belongs to sand and 1/0.87 to
//    coarse aggregate: t is given per phase, the order separately;
//  - it rounds phi to four digits: CA 379.73 / FA 793.73 kg as printed,
//    380.26 / 793.12 kg exact (both within 0.5 %);
//  - its results table swaps sand and coarse aggregate in the second trial;
//  - its printed eta_NF for cement 500 (11.16 Pa s) is NOT reproducible
//    from its own amounts: the stepwise model gives 10.33 (Einstein for the
//    micro-silica, eta_p kept at 0.40), 10.55 (all Krieger-Dougherty) or
//    10.64 (paste model, eta_p 0.41). The second trial's 10.44 (cement 495)
//    does come out (10.447 with eta_p kept at 0.40, Einstein for MS), and
//    so does its fibre step 10.44 -> 45.04 Pa s (factor 4.3150 for
//    l/d = 30/0.55; the print implies 4.3142, 0.02 % apart). Note that the
//    model then says 495 kg is *more* viscous than 500 kg: the thesis's
//    direction of change is not what its own model predicts, which is why
//    step 9 here is a secant and not "always less cement";
//  - nothing in the method makes the volumes add up to 1 m3 (volume_m3 of
//    each trial says how far they are: 1.11 m3 at 15 Pa s from a 0.40 Pa s
//    paste). The trials are kept as the method gives them; the result's
//    recipe is the last trial scaled by 1/volume_m3 to exactly 1 m3. Scaling
//    every volume alike leaves every volume fraction of [4.1]-[4.4], and the
//    paste's w/c and SP/w, unchanged, so eta_NF is the trial's; the fibres'
//    share of the concrete does change (their volume fraction is divided by
//    volume_m3 too), so the viscosity with fibres is recomputed for the
//    scaled recipe and reported beside the trial's.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "Correlation.h"
#include "FlowTimeSurrogate.h"
#include "Materials.h"
#include "PasteViscosity.h"
#include "Recipe.h"
#include "Viscosity.h"
#include "Viscosity_GhanbariKarihaloo2009.h"

namespace sccmix::core {

/// t_i of one solid phase [7.4]; `phase` names a material of the library
/// (a solid: CRM, filler, sand, coarse aggregate).
struct PhaseShare {
  std::string phase;
  double t = 1;
};

struct ProportioningInput {
  double target_viscosity_pa_s = 10;  ///< eta_NF, without fibres
  /// eta_p for step 2 (and step 7 when no paste model); when absent, the
  /// paste model's estimate for the step-1 paste.
  std::optional<double> paste_viscosity_pa_s;
  const PasteViscosityModel* paste_model = nullptr;  ///< step 7 (not owned)
  double cement_kg_m3 = 500;                         ///< step 1
  double water_kg_m3 = 138;                          ///< step 1, reference mix
  double superplasticiser_kg_m3 = 19.32;             ///< step 1, reference mix
  std::vector<PhaseShare> t;                ///< step 2, one per solid phase; product 1 [7.5]
  std::vector<std::string> order;           ///< steps 3-4, finest first; empty: the order of t
  double water_to_binder = 0.24;            ///< step 5 (binder = cement + CRMs)
  double superplasticiser_to_water = 0.14;  ///< step 6, by mass
  double fibres_volume_fraction = 0;        ///< [4.5]; 0: no fibres
  double fibre_length_m = 0.030;            ///< thesis: 30 mm
  double fibre_diameter_m = 0.00055;        ///< thesis: 0.55 mm
  double fibre_density_kg_m3 = 7800;
  /// Step 10: the correlation table for the flow times; empty: thesisMix4Table().
  std::optional<CorrelationTable> correlation;
  /// Step 10 from a surrogate (FlowTimeSurrogate.h) at the recipe's viscosity, fresh density
  /// and `yield_stress_pa`; empty: the monotone interpolation of `correlation`.
  std::shared_ptr<const FlowTimeSurrogate> surrogate;
  double yield_stress_pa = 0;
  double tolerance = 0.05;  ///< step 9, relative to the target
  int max_trials = 20;
  double first_cement_step_kg = 5;  ///< step 9, trial 2 (the thesis: 500 -> 495)
  double max_cement_step_kg = 50;   ///< step 9, secant step limit
  double min_cement_kg_m3 = 150;
  double max_cement_kg_m3 = 1000;
  double product_tolerance = 1e-6;                    ///< |prod t_i - 1| allowed [7.5]
  SuspensionParameters design_model{2.5, 0.63, 0.0};  ///< [7.2]: Krieger-Dougherty for all
  SuspensionParameters check_model{};                 ///< step 8: [4.1]-[4.4] as they stand
  std::string cement = "cement";
  std::string water = "water";
  std::string superplasticiser = "superplasticiser";
};

struct PhasePhi {
  std::string phase;
  double t = 1;
  double phi = 0;  ///< [7.4]
};

struct ProportioningTrial {
  int trial = 1;
  double cement_kg_m3 = 0;
  /// Every constituent after steps 3-6: cement, the solid phases in `order`,
  /// water, SP (kg per nominal m3).
  std::vector<std::pair<std::string, double>> kg_per_m3;
  double volume_m3 = 0;  ///< sum of the volumes (+ fibres): the method does not hold 1 m3
  double paste_viscosity_pa_s = 0;                   ///< step 7
  std::string paste_viscosity_source;                ///< "input" or "model:<name>"
  double plastic_viscosity_without_fibres_pa_s = 0;  ///< step 8
  double fibre_factor = 1;                           ///< [4.5], 1 without fibres
  double plastic_viscosity_pa_s = 0;                 ///< with fibres
  double error_pct = 0;                              ///< (eta_NF - target)/target x 100, signed
  bool within_tolerance = false;
  std::vector<ViscosityStep> steps;  ///< step 8 in detail
  Recipe recipe;                     ///< the trial as a recipe (paste_viscosity_pa_s set)
};

struct ProportioningResult {
  double u = 0;               ///< [7.3]
  double x = 0;               ///< [7.4]
  std::vector<PhasePhi> phi;  ///< in the order of t
  std::vector<ProportioningTrial> trials;
  bool converged = false;
  int iterations = 0;  ///< trials run
  std::string info;    ///< why it stopped
  /// The last trial's recipe (the final one when converged) scaled to exactly 1 m3.
  Recipe recipe;
  double unscaled_volume_m3 = 0;  ///< the last trial's volume, before scaling
  /// The scaled recipe's viscosities by [4.1]-[4.5] (eta_NF as the trial's, up to rounding).
  double recipe_viscosity_without_fibres_pa_s = 0;
  double recipe_viscosity_pa_s = 0;
  FlowTimePrediction predicted;  ///< step 10, at recipe_viscosity_pa_s
};

/// Steps 2 alone: u, x and phi_i from [7.3]-[7.5]. Throws InputError for
/// t_i <= 0, a product of t_i away from 1, or phi_i outside (0, phi_m).
void phasesFromT(double target_viscosity_pa_s, double paste_viscosity_pa_s,
                 const std::vector<PhaseShare>& t, const SuspensionParameters& model,
                 double product_tolerance, double& u, double& x, std::vector<PhasePhi>& phi);

class Proportioning_DeebKarihaloo2013 {
 public:
  /// Validates the input (InputError naming field, value, limit).
  Proportioning_DeebKarihaloo2013(ProportioningInput input, const MaterialLibrary& materials);

  /// Steps 1-9, every trial reported.
  ProportioningResult run() const;

  /// Steps 3-8 for one cement content (the thesis's trials), with the phi of
  /// step 2. trial_number only labels the trial.
  ProportioningTrial trial(double cement_kg_m3, int trial_number = 1) const;

  double u() const { return u_; }
  double x() const { return x_; }
  const std::vector<PhasePhi>& phi() const { return phi_; }
  const ProportioningInput& input() const { return in_; }

 private:
  /// Step 8's model and order of phases.
  ViscosityOptions checkOptions() const;

  ProportioningInput in_;
  const MaterialLibrary& lib_;
  double etaP_ = 0;
  double u_ = 0, x_ = 0;
  std::vector<PhasePhi> phi_;
  std::vector<std::string> order_;
};

/// Convenience: construct and run.
ProportioningResult proportionToViscosity(const ProportioningInput& input,
                                          const MaterialLibrary& materials);

}  // namespace sccmix::core
