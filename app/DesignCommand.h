#pragma once
// `sccmix design (--grade G | --strength-mpa F | --class C55/67)
//   [--target-viscosity PA_S | --t500 S [--t400 S] [--level-off S]] [--count N] [--fibres VF]
//   [--table NAME[,NAME...]] [--model auto|gp|quadratic|monotone]
//   [--objective closest|min-cement|min-cost|min-co2] [--air PCT] [--tolerance PCT]
//   [--json] [--out DIR]`
//
// --strength-mpa F (a characteristic cube strength f_ck,cube) or --class (its
// f_ck,cube) designs for any strength between the reference grades
// (core/GradeInterpolation.h): the target mean strength f_ck + margin is a
// constraint of the search; JSON then also has `strength_target`.
// Every mix has `strength` (its predicted strength, core/Strength.h).
//
// Design by flow target: --t500 (also --target-t500), --t400, --level-off give the target
// times; the flow-time surrogate (FlowSource.h) inverted at the grade's density (its
// reference mix's) and the engine's yield stress gives the viscosity target and its one-sigma
// range (core/FlowTargetInversion.h); JSON `flow_target` carries them. --verify runs the
// engine on each designed mix (DesignVerify.h; JSON `verification`).
//
// The NLopt design search (core::designMixes): N distinct mixes of exactly
// 1 m3 (minus air) at the grade's w/b and SP/w within the tolerance of the
// target viscosity. JSON: grade, objective, target_viscosity_pa_s, feasible,
// design_id, mixes [{...recipe v1..., kg_per_m3, volume_m3, water_to_binder,
// water_to_cement, superplasticiser_to_water, paste_to_solids,
// plastic_viscosity_without_fibres_pa_s, plastic_viscosity_pa_s,
// target_viscosity_pa_s, error_pct, predicted {t500_s, t200_s, t400_s,
// level_off_s, table}, classes {...}}]. Each mix is a recipe v1 (with its
// paste_viscosity_pa_s), so `sccmix viscosity` on it gives the same
// viscosity. The design is stored in the project database (design:N, its
// mixes as recipes); --out DIR also writes DIR/<grade>_mix<K>.json and
// DIR/design.json. Infeasible: the binding constraint on stderr, exit 4.
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "AppContext.h"
#include "Database.h"
#include "DesignVerify.h"
#include "FlowSource.h"
#include "TextTable.h"
#include "core/DesignSearch.h"
#include "core/FlowTargetInversion.h"
#include "core/GradeInterpolation.h"

namespace sccmix::app {

struct DesignCommandOptions {
  std::string grade;
  std::optional<double> strength_mpa;  ///< f_ck,cube, MPa
  std::string strength_class;          ///< EN 206, "C55/67"
  std::optional<double> target_viscosity_pa_s;
  std::optional<double> target_t500_s;  ///< --t500 (or --target-t500)
  std::optional<double> target_t400_s;
  std::optional<double> target_level_off_s;
  FlowSourceOptions flow;
  DesignVerifyOptions verify;  ///< --verify, --verify-particles, --verify-until
  int count = 4;
  std::optional<double> fibres_volume_fraction;
  std::string objective = "closest";
  double air_pct = 0;
  double tolerance_pct = 5;
  bool json = false;
  std::string out;
};

/// The core request for a grade: data/grades.json, the reference mix, the
/// material library, the paste model, the database's default correlation
/// table, data/classes.json and data/strength_model.json. For --strength-mpa
/// or --class the grade is interpolated (into `interpolated` if given).
core::DesignRequest makeDesignRequest(
    const DesignCommandOptions& options, const AppContext& ctx, const Database& db,
    std::optional<core::InterpolatedGrade>* interpolated = nullptr);

/// The viscosity of the flow target of the options (none without one): the request's
/// surrogate inverted at its grade's density and yield stress.
std::optional<core::FlowTargetViscosity> flowTargetViscosity(const DesignCommandOptions& options,
                                                             const core::DesignRequest& request);

/// `flow_target`: the targets, the density and yield stress, the implied viscosity and its
/// one-sigma range, the prediction there, the source.
nlohmann::ordered_json flowTargetJson(const DesignCommandOptions& options,
                                      const core::FlowTargetViscosity& target,
                                      const core::DesignRequest& request);

/// `strength_target` of an interpolated design: f_ck, target mean, margin,
/// model, neighbours, weight and the rule.
nlohmann::ordered_json strengthTargetJson(const core::InterpolatedGrade& g,
                                          const DesignCommandOptions& options);

/// One designed mix as JSON: a recipe v1 plus the design keys (docs/mix-design-cli.md).
nlohmann::ordered_json designedMixJson(const core::DesignedMix& mix,
                                       const core::DesignRequest& request, int rank,
                                       const nlohmann::ordered_json& inputs);

/// The whole design as JSON (without design_id).
nlohmann::ordered_json designResultJson(const core::DesignResult& result,
                                        const core::DesignRequest& request,
                                        const nlohmann::ordered_json& inputs);

/// The request flags as JSON (stored with the design, and as provenance).
nlohmann::ordered_json designInputsJson(const DesignCommandOptions& options,
                                        const core::DesignRequest& request);

/// The line under a mix table that names the predictions' source and marks.
std::string predictionSourceText(const core::FlowTimePrediction& p);

/// A thesis-style typical-mix table: a row per quantity, a column per mix.
TextTable designTable(const core::DesignResult& result);

/// Message for an infeasible result: the binding constraint(s), by how much.
std::string infeasibleMessage(const core::DesignResult& result, const core::DesignRequest& request);

/// Stores the design and its mixes; returns the design id.
std::int64_t storeDesign(Database& db, const core::DesignRequest& request,
                         const nlohmann::ordered_json& inputs, nlohmann::ordered_json& result_json);

/// One design search: the request, the interpolated grade (--strength-mpa, --class), the
/// inputs, the result and its JSON (designResultJson with `strength_target`, no design_id).
struct DesignRun {
  core::DesignRequest request;
  std::optional<core::InterpolatedGrade> interpolated;
  nlohmann::ordered_json inputs;
  core::DesignResult result;
  nlohmann::ordered_json json;
};
DesignRun runDesignSearch(const DesignCommandOptions& options, const AppContext& ctx,
                          const Database& db);

/// `design --json` of a stored design: design_id first, then the keys of j.
nlohmann::ordered_json withDesignId(std::int64_t id, const nlohmann::ordered_json& j);

void setupDesignCommand(CLI::App& parent, AppContext& ctx);
void runDesign(const DesignCommandOptions& options, const AppContext& ctx);

}  // namespace sccmix::app
