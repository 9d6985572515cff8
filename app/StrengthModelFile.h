#pragma once
// data/strength_model.json <-> core::StrengthModels (core/Strength.h), the
// calibration mixes (data/mixes/*.json with a cube_strength_mpa), and the
// EN 206 compressive-strength classes of data/classes.json.
//
// JSON format of data/strength_model.json (docs/strength.md):
//   {
//    "about": "...",
//    "default_model": "bolomey1935",     // the model predictions use
//    "margin_mpa": 8,                    // f_cm = f_ck + margin
//    "margin_reason": "...",
//    "calibration_mixes": ["mix1", ...], // what `strength fit` fits on
//    "fitted_by": "sccmix strength fit (sccmix 0.1.0)",
//    "models": {
//     "feret1892": {
//      "title": "...", "equation": "...",
//      "parameters": {
//       "K_mpa": {"value": 247.5, "fit": true, "min": 1, "max": 2000, "unit": "MPa",
//                 "source": "...", "standard_error": 30.1, "at_bound": false}, ...},
//      "fit": {"mixes": 8, "rms_mpa": ..., "residual_sd_mpa": ..., "loo_rms_mpa": ...,
//              "calibration_range_mpa": [35, 160],
//              "covariance_parameters": [...], "covariance": [[...]],
//              "residuals_mpa": {"mix1": ...}, "loo_errors_mpa": {"mix1": ...}}
//     }, ...}
//   }
// Every model of the registry must have its parameters listed by name; the
// reader checks them against the model (names, bounds) and names the field.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "AppContext.h"
#include "core/CompressiveClasses_EN206.h"
#include "core/Strength.h"
#include "core/StrengthFit_NLopt.h"

namespace sccmix::app {

/// Parses a strength model file; `classes` are put into the result.
core::StrengthModels strengthModelsFromJson(const nlohmann::json& j, const std::string& source,
                                            std::vector<core::CompressiveClass> classes);

/// data/strength_model.json of the context (read once); throws core::FileError if absent.
const core::StrengthModels& loadStrengthModels(const AppContext& ctx);
/// The same, or nullptr when the data directory has no strength_model.json.
const core::StrengthModels* findStrengthModels(const AppContext& ctx);

/// data/classes.json's "compressive_strength_classes" (read once); EN 206's if absent.
const std::vector<core::CompressiveClass>& loadCompressiveClasses(const AppContext& ctx);

/// The calibration mixes: `ids` (reference mix ids or recipe files), each with
/// its measured cube_strength_mpa; every reference mix that has one if empty.
std::vector<core::StrengthSample> loadCalibrationSamples(const std::vector<std::string>& ids,
                                                         const AppContext& ctx);

/// One fitted model as the file's "models.<id>" entry.
nlohmann::ordered_json fittedModelJson(const core::StrengthModel& model,
                                       const core::StrengthFitResult& fit,
                                       const std::vector<core::StrengthSample>& samples);

/// A prediction as JSON: cube_strength_mpa, cube_strength_uncertainty_mpa, ...
nlohmann::ordered_json strengthPredictionJson(const core::StrengthPrediction& p);

}  // namespace sccmix::app
