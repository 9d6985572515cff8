#pragma once
// `sccmix simulate`: the flow tests in the 3D ISPH solver, one subcommand each (slump, jring,
// lbox; SimulateSlumpCommand.h, SimulateJRingCommand.h, SimulateLBoxCommand.h).
#include <CLI/CLI.hpp>

#include "AppContext.h"

namespace sccmix::app {

void setupSimulateCommand(CLI::App& parent, AppContext& ctx);

}  // namespace sccmix::app
