#pragma once
// `sccmix strength RECIPE [--model ID] [--json]`
//   the predicted mean 28-day cube and cylinder strength of a recipe (a
//   reference mix id, a recipe file, or a database id recipe:N / design:N:K)
//   with its uncertainty (1 sigma), the characteristic strengths (mean -
//   margin) and the EN 206 compressive-strength class they meet, by the
//   default model of data/strength_model.json and by every other model in it.
//   JSON: recipe, source, the prediction's keys (strengthPredictionJson),
//   loo_rms_mpa, calibration_range_mpa, measured_cube_strength_mpa (null if
//   unknown), models {id: prediction}.
//
// `sccmix strength fit [--mixes mix1,...] [--default-model ID] [--out FILE] [--json]`
//   least-squares calibration of every model (core::StrengthFit_NLopt) on the
//   calibration mixes (data/strength_model.json's list, else every reference
//   mix with a measured cube strength): constants with their standard
//   errors, RMS, residual standard deviation and leave-one-out error per
//   model, and each mix's measured, fitted and leave-one-out strengths.
//   The parameters' fit flags, bounds and fixed values come from the current
//   strength_model.json (else the models' defaults). --out writes a strength
//   model file of the fit (atomically), e.g. data/strength_model.json.
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "AppContext.h"

namespace sccmix::app {

struct StrengthCommandOptions {
  std::string recipe;
  std::string model;  ///< empty: the file's default
  bool json = false;
};

struct StrengthFitOptions {
  std::vector<std::string> mixes;
  std::string default_model;  ///< empty: the current file's, else the lowest LOO error
  std::string out;
  bool json = false;
};

/// The strength model file's JSON that `strength fit` writes.
nlohmann::ordered_json strengthFitJson(const StrengthFitOptions& options, const AppContext& ctx);

void setupStrengthCommand(CLI::App& parent, AppContext& ctx);
void runStrength(const StrengthCommandOptions& options, const AppContext& ctx);
void runStrengthFit(const StrengthFitOptions& options, const AppContext& ctx);

}  // namespace sccmix::app
