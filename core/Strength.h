#pragma once
// Compressive strength from composition: what a strength model reads of a
// recipe (cement, the supplementary binders, water, air), the interface of a
// model with named parameters, the calibrated models of data/strength_model.json
// and the prediction of a mix's 28-day strength with its uncertainty and the
// EN 206 compressive-strength class it meets (docs/strength.md).
//
// Strength in MPa (the custom), everything else SI. A model predicts the mean
// 28-day CUBE strength, the strength the reference mixes were measured in. The
// cylinder strength follows from EN 206's pairs of characteristic strengths
// (CompressiveClasses_EN206.h), never from the same number:
//   f_ck,cube = f_cm,cube - margin;  f_ck,cyl = cyl(f_ck,cube);  f_cm,cyl = f_ck,cyl + margin.
//
// Uncertainty of a prediction (1 sigma, MPa): the standard error of a new
// observation by the calibrated model, sqrt(s^2 + g' C g), with s the residual
// standard deviation of the fit, C the covariance of the fitted parameters and
// g the prediction's gradient in them (StrengthFit_NLopt.h).
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "CompressiveClasses_EN206.h"
#include "Recipe.h"

namespace sccmix::core {

/// What a strength model reads of 1 m3 of concrete.
struct StrengthComposition {
  double cement_kg_m3 = 0;
  double cement_volume_m3 = 0;
  double water_kg_m3 = 0;
  double water_volume_m3 = 0;
  double air_volume_m3 = 0;  ///< entrapped air, m3 per m3
  /// The supplementary binders by material (micro_silica, ggbs, fly_ash).
  struct Addition {
    std::string material;
    double mass_kg_m3 = 0;
    double volume_m3 = 0;
  };
  std::vector<Addition> additions;
  double fibres_volume_fraction = 0;  ///< informative: the models do not count fibres
};

/// Cement (kind binder), the cement replacements (kind crm) by material,
/// water and air of a recipe. Superplasticiser is not counted as water.
StrengthComposition strengthCompositionOf(const Recipe& recipe);

/// One named constant of a model.
struct StrengthParameter {
  std::string name;  ///< "K_mpa", "k_micro_silica"
  double value = 0;
  bool fit = true;  ///< fitted by `strength fit`; false: held at `value`
  double min = 0, max = 0;
  std::string unit;    ///< "MPa", "-"
  std::string source;  ///< where the value comes from
};

/// A strength model: mean 28-day cube strength from composition and parameters.
class StrengthModel {
 public:
  virtual ~StrengthModel() = default;
  /// Registry name, e.g. "feret1892".
  virtual std::string id() const = 0;
  virtual std::string title() const = 0;
  /// The law in plain text, e.g. "f_c = K (v_ce / (v_ce + v_w + v_a))^2".
  virtual std::string equation() const = 0;
  /// Names, defaults, bounds and sources of the parameters, in the order of `p` below.
  virtual std::vector<StrengthParameter> defaultParameters() const = 0;
  /// Index of the parameter the strength is proportional to (K, A).
  virtual size_t scaleParameter() const { return 0; }
  /// Mean cube strength, MPa, at parameters p; and its gradient in p if grad is given.
  virtual double cubeStrengthMpa(const StrengthComposition& c, const std::vector<double>& p,
                                 std::vector<double>* grad = nullptr) const = 0;
};

/// The registry: "feret1892", "bolomey1935". Throws InputError for another name.
std::unique_ptr<StrengthModel> makeStrengthModel(const std::string& id);
std::vector<std::string> strengthModelIds();

/// The efficiency factor of an addition in a parameter vector: "k_<material>",
/// or nullopt where the model has none (the addition then counts as k = 0).
std::optional<size_t> efficiencyIndex(const std::vector<StrengthParameter>& params,
                                      const std::string& material);

/// What a fit leaves for predictions (StrengthFit_NLopt.h computes it).
struct StrengthFitSummary {
  int mixes = 0;
  double rms_mpa = 0;                ///< of the residuals of the fit
  double residual_sd_mpa = 0;        ///< s = sqrt(SSR / (n - p))
  double loo_rms_mpa = 0;            ///< leave-one-out prediction error, RMS
  double min_cube_strength_mpa = 0;  ///< calibration range
  double max_cube_strength_mpa = 0;
  std::vector<std::string> covariance_parameters;  ///< the fitted parameters not at a bound
  std::vector<std::vector<double>> covariance;     ///< their covariance, in their units squared
};

/// A model with its constants and the statistics of its calibration.
struct CalibratedStrengthModel {
  std::shared_ptr<const StrengthModel> model;
  std::vector<StrengthParameter> parameters;
  StrengthFitSummary fit;
  std::vector<double> values() const;
};

/// What data/strength_model.json holds: the models, the one predictions use,
/// and the margin between mean and characteristic strength.
struct StrengthModels {
  std::string default_model;
  double margin_mpa = 8.0;
  std::string margin_reason;
  std::vector<std::string> calibration_mixes;
  std::vector<CalibratedStrengthModel> models;
  std::vector<CompressiveClass> classes;  ///< EN 206 C classes (cylinder/cube)
  /// A model by id ("" = the default). Throws InputError listing the known ones.
  const CalibratedStrengthModel& get(const std::string& id = "") const;
};

struct StrengthPrediction {
  std::string model;             ///< id
  double cube_strength_mpa = 0;  ///< mean 28-day cube strength
  double cube_strength_uncertainty_mpa = 0;
  double cylinder_strength_mpa = 0;  ///< mean 28-day cylinder strength
  double cylinder_strength_uncertainty_mpa = 0;
  double characteristic_cube_strength_mpa = 0;
  double characteristic_cylinder_strength_mpa = 0;
  double margin_mpa = 0;
  std::optional<std::string> strength_class;  ///< the EN 206 class met; none below the lowest
  /// The prediction lies outside the strengths the model was calibrated on.
  bool extrapolated = false;
  std::vector<std::string> notes;  ///< e.g. an addition the model does not count
};

/// The uncertainty (1 sigma, MPa) of the model's prediction for c.
double predictionUncertaintyMpa(const CalibratedStrengthModel& m, const StrengthComposition& c);

/// Predicts the strength of c with the calibrated model; classes from `classes`.
StrengthPrediction predictStrength(const CalibratedStrengthModel& m, const StrengthComposition& c,
                                   const std::vector<CompressiveClass>& classes, double margin_mpa);

/// predictStrength with the models' default model, margin and classes.
StrengthPrediction predictStrength(const StrengthModels& models, const Recipe& recipe,
                                   const std::string& model_id = "");

}  // namespace sccmix::core
