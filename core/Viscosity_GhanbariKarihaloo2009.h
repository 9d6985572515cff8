#pragma once
// Micromechanical plastic viscosity of SCC as a succession of two-phase
// suspensions, the thesis's Ch. 4 after Ghanbari and Karihaloo (2009).
//
//   eta_i = eta_(i-1) f_i(phi_i),  eta_0 = eta_p                        [4.1]
//   phi_i = v_i / (v_i + v_0)                                           [4.2]
//   f(phi) = 1 + [eta] phi                   phi <  phi_E  (Einstein)   [4.3]
//   f(phi) = (1 - phi/phi_m)^(-[eta] phi_m)  phi >= phi_E  (Krieger-Dougherty) [4.4]
//   eta    = eta_NF ((1 - phi_f) + pi phi_f l_d^2 / (3 ln(2 l_d)))      [4.5]
//
// References:
//   Ghanbari A., Karihaloo B.L. (2009) Prediction of the plastic viscosity of
//   self-compacting steel fibre reinforced concrete. Cem. Concr. Res. 39, 1209-1216.
//   Krieger I.M., Dougherty T.J. (1959) Trans. Soc. Rheol. 3, 137-152.
#include <string>
#include <vector>

namespace sccmix::core {

/// Model constants, named so that a user can change them.
struct SuspensionParameters {
  double intrinsic_viscosity = 2.5;  ///< [eta], rigid spheres
  double max_packing = 0.63;         ///< phi_m, random close packing (0.74 hexagonal, 0.524 cubic)
  double einstein_limit = 0.10;      ///< phi below which Einstein's dilute law [4.3] is used
};

/// The law of f(phi): Einstein's [4.3] or Krieger-Dougherty's [4.4].
enum class SuspensionLaw { Einstein, KriegerDougherty };

struct PhaseVolume {
  std::string phase;
  double volume_m3 = 0;
};

struct ViscosityStep {
  std::string phase;
  double volume_m3 = 0;       ///< v_i of the phase (fibres: their volume fraction per m3)
  double phi = 0;             ///< [4.2], or the fibre volume fraction
  double factor = 1;          ///< f_i
  std::string model;          ///< "einstein", "krieger_dougherty" or "fibres_rods"
  double viscosity_pa_s = 0;  ///< after the step
};

class Viscosity_GhanbariKarihaloo2009 {
 public:
  explicit Viscosity_GhanbariKarihaloo2009(SuspensionParameters p = {}) : p_(p) {}

  /// f(phi) of [4.3]/[4.4]; throws InputError (field `field`) for phi >= phi_m
  /// or phi outside [0, 1).
  double factor(double phi, const std::string& field = "phi") const;
  /// "einstein" or "krieger_dougherty", the law factor() applies at phi.
  const char* modelName(double phi) const;
  /// ln f(phi) of the given law at any phi, for a solver that keeps each phase
  /// on one law: ln [4.3] with phi clipped at 0, ln [4.4] up to
  /// kLnFactorLinearFrom phi_m and its tangent beyond, so it stays finite.
  double lnFactor(double phi, SuspensionLaw law) const;
  /// Share of phi_m beyond which lnFactor() continues ln [4.4] linearly.
  static constexpr double kLnFactorLinearFrom = 0.995;
  /// Fibre factor of [4.5] for volume fraction phi_f and length/diameter l_d.
  static double fibreFactor(double volume_fraction, double aspect_ratio);

  /// The stepwise model [4.1]-[4.2]: phases in the given order (finest
  /// first), starting from a paste of volume paste_volume_m3 and viscosity
  /// paste_viscosity_pa_s. Returns one step per phase.
  std::vector<ViscosityStep> stepwise(double paste_volume_m3, double paste_viscosity_pa_s,
                                      const std::vector<PhaseVolume>& phases) const;

  const SuspensionParameters& parameters() const { return p_; }

 private:
  SuspensionParameters p_;
};

}  // namespace sccmix::core
