#pragma once
// JSON pieces shared by proportion, design and mix-table: predictions (which
// always name their table), EN 206 classes, and a recipe v1 with provenance.
#include <nlohmann/json.hpp>
#include <string>

#include "core/Classes_EN206.h"
#include "core/Correlation.h"
#include "core/Recipe.h"

namespace sccmix::app {

/// {t500_s, t200_s, t400_s, level_off_s, table, extrapolated[, table_range_pa_s], model,
/// t500_sd_s, t200_sd_s, t400_sd_s, level_off_sd_s, uncertainty_known, plastic_viscosity_pa_s,
/// density_kg_m3, yield_stress_pa, extrapolated_inputs, inputs_not_modelled}; absent times
/// and sds are null.
nlohmann::ordered_json predictionJson(const core::FlowTimePrediction& p);
/// {"VS": "VS2", ...}: only the families whose quantity is known.
nlohmann::ordered_json classesJson(const core::FreshClasses& c);
/// Recipe JSON v1 (schema, id, name first) plus `provenance` {tool, method,
/// target, inputs}.
nlohmann::ordered_json recipeJsonWithProvenance(const core::Recipe& recipe,
                                                const std::string& method,
                                                const nlohmann::ordered_json& target,
                                                const nlohmann::ordered_json& inputs);
/// EN 206 classes known from a prediction (VS from t500).
core::FreshClasses classesFromPrediction(const core::ClassRules& rules,
                                         const core::FlowTimePrediction& p);

}  // namespace sccmix::app
