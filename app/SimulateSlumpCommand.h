#pragma once
// `sccmix simulate slump RECIPE`: the slump-flow test (EN 12350-8) in the ISPH solver
// (sim::SlumpFlowScene), and the part of it that `simulate jring`, the same scene with a ring
// of bars, shares.
#include <CLI/CLI.hpp>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>

#include "AppContext.h"
#include "SimDefaults.h"
#include "SimulateCommon.h"
#include "sim/scenes/SlumpFlowScene.h"

namespace sccmix::app {

struct SimulateSlumpOptions {
  SceneOptions scene;
  bool inverted = false;
};

void setupSimulateSlumpCommand(CLI::App& simulate, AppContext& ctx, const SimDefaults* help);
void runSimulateSlump(const SimulateSlumpOptions& o, const AppContext& ctx);

/// The options `simulate slump` and `simulate jring` share: SceneOptions and --inverted.
void addSlumpFlowOptions(CLI::App& cmd, SceneOptions& o, bool& inverted, const SimDefaults* help);

/// A slump-flow run: its inputs, its parameters, where its yield stress came from, its result.
struct SlumpFlowRun {
  SceneInputs in;
  sccmix::sim::SlumpFlowParams params;
  std::string yield_stress_source;
  sccmix::sim::SlumpFlowResult result;
  RunOutputs outputs;        ///< the .pvd and CSV, written once the run is stored
  ParticleKeeper particles;  ///< the last step's, for the report
};

/// Sets the J-ring's ring (SlumpFlowParams::ring) from the defaults and the options.
using RingSetup = std::function<void(sccmix::sim::SlumpFlowParams&, const SimDefaults&)>;

/// Runs the slump-flow scene for `scene` ("slump", or "jring" with addRing): the recipe, the
/// defaults and options, the run with its display and the cone-residue warning.
SlumpFlowRun runSlumpFlowCommand(const SceneOptions& o, bool inverted, const std::string& scene,
                                 const RingSetup& addRing, const AppContext& ctx);

/// The run's JSON; ringKeys adds the J-ring's keys after "interrupted".
nlohmann::ordered_json slumpFlowJson(
    const SlumpFlowRun& run, const std::function<void(nlohmann::ordered_json&)>& ringKeys = {});

/// Stores the run in the project database (j gets its run_id), writes its files (the .pvd and
/// the CSV) and prints j (--json) or the text, ringLine (the J-ring's line, or empty) before
/// the volume error; then throws if the run was interrupted.
void reportSlumpFlow(const SlumpFlowRun& run, const SceneOptions& o, const std::string& scene,
                     nlohmann::ordered_json& j, const std::string& ringLine, const AppContext& ctx);

}  // namespace sccmix::app
