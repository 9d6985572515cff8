#pragma once
// `sccmix simulate lbox RECIPE`: the L-box test (EN 12350-10) in the ISPH solver
// (sim::LBoxScene): t200, t400, the level-off, H1, H2 and PL = H2/H1 with its class.
#include <CLI/CLI.hpp>
#include <optional>

#include "AppContext.h"
#include "SimDefaults.h"
#include "SimulateCommon.h"

namespace sccmix::app {

struct SimulateLBoxOptions {
  SceneOptions scene;
  std::optional<int> bars;
  std::optional<double> gate_speed_m_s;
};

void setupSimulateLBoxCommand(CLI::App& simulate, AppContext& ctx, const SimDefaults* help);
void runSimulateLBox(const SimulateLBoxOptions& o, const AppContext& ctx);

}  // namespace sccmix::app
