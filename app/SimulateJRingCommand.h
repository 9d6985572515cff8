#pragma once
// `sccmix simulate jring RECIPE`: the J-ring test (EN 12350-12), the slump-flow scene with a
// ring of bars around the cone: SF_J, t500J, the blocking step P_J [2.3], its class and the
// SF - SF_J rating against the recipe's slump-flow spread.
#include <CLI/CLI.hpp>
#include <optional>

#include "AppContext.h"
#include "SimDefaults.h"
#include "SimulateCommon.h"

namespace sccmix::app {

struct SimulateJRingOptions {
  SceneOptions scene;
  bool inverted = false;
  std::optional<double> bar_diameter_mm;
  std::optional<int> bars;
  /// SF of the same recipe for the SF - SF_J rating; unset: the database's last slump run of it.
  std::optional<double> slump_spread_mm;
};

void setupSimulateJRingCommand(CLI::App& simulate, AppContext& ctx, const SimDefaults* help);
void runSimulateJRing(const SimulateJRingOptions& o, const AppContext& ctx);

}  // namespace sccmix::app
