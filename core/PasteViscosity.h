#pragma once
// Paste viscosity models: the viscosity of the cement paste (cement + water +
// SP + VMA) when the recipe gives no measured value. The model is replaceable
// and responds to w/c and SP/w, because the proportioning loop (the thesis's
// Ch. 7, step 7) re-estimates the paste at every trial.
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace sccmix::core {

struct PasteComposition {
  double cement_kg_m3 = 0;
  double water_kg_m3 = 0;
  double superplasticiser_kg_m3 = 0;
  double vma_kg_m3 = 0;
  double cement_density_kg_m3 = 2950;
  double water_density_kg_m3 = 1000;
  double superplasticiser_density_kg_m3 = 1070;
  double vma_density_kg_m3 = 1100;
  /// Volume fraction of cement in the paste.
  double cementFraction() const;
  double superplasticiserToWater() const;
};

struct PasteEstimate {
  bool applies = false;
  double viscosity_pa_s = 0;
  std::string reason;  ///< why the model does not apply, when it does not
};

class PasteViscosityModel {
 public:
  virtual ~PasteViscosityModel() = default;
  virtual std::string name() const = 0;
  virtual PasteEstimate estimate(const PasteComposition& paste) const = 0;
};

/// Krieger-Dougherty on the cement volume fraction of the paste with an
/// exponential superplasticiser term, anchored to one measured paste:
///
///   eta_p = eta_ref * KD(phi_c)/KD(phi_ref) * exp(-k_sp (s - s_ref)),
///   KD(phi) = (1 - phi/phi_m)^(-[eta] phi_m),  s = SP/water by mass.
///
/// Where the form comes from: KD [4.4] is the thesis's own law for
/// suspensions; cement grains in water are such a suspension, but flocculated
/// and dispersed by the SP, so [eta] and phi_m are effective values, and the
/// dispersing action of the SP is the usual exponential reduction. The
/// default parameters (data/paste_model.json) are fitted by least squares
/// (log error) to the six paste viscosities back-derived from the thesis
/// (Mix 1-5, 7), anchored to Mix 4's stated 0.40 Pa s: rms error
/// 7 %, and the thesis's example (w/c 0.276 -> 0.263) gives 0.40 -> 0.41.
/// It applies within the fitted range of phi_c and s (outside it, says so).
struct PasteModelParameters {
  double reference_viscosity_pa_s = 0.40;
  double reference_cement_fraction = 0.5206;
  double reference_sp_to_water = 0.14;
  double intrinsic_viscosity = 1.0;
  double max_packing = 0.9;
  double sp_coefficient = 1.0;
  double min_cement_fraction = 0.20;
  double max_cement_fraction = 0.62;
  double max_sp_to_water = 0.35;
};

class PasteViscosity_KriegerDoughertySP : public PasteViscosityModel {
 public:
  explicit PasteViscosity_KriegerDoughertySP(PasteModelParameters p = {}) : p_(p) {}
  std::string name() const override { return "krieger_dougherty_sp"; }
  PasteEstimate estimate(const PasteComposition& paste) const override;
  const PasteModelParameters& parameters() const { return p_; }

 private:
  PasteModelParameters p_;
};

/// The registry of paste models, picked by name.
std::unique_ptr<PasteViscosityModel> makePasteViscosityModel(const std::string& name,
                                                             const PasteModelParameters& p = {});
std::vector<std::string> pasteViscosityModelNames();

}  // namespace sccmix::core
