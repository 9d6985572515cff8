#pragma once
// `sccmix simulate resume DIR | run:N`: continues a checkpointed run (--checkpoint-dir) from
// its last complete checkpoint, as the same run of the project database, to the same end as
// if it had never stopped (sim::RunCheckpoints).
#include <CLI/CLI.hpp>
#include <string>

#include "AppContext.h"

namespace sccmix::app {

struct SimulateResumeOptions {
  std::string what;  ///< the checkpoint directory, or run:N of the project database
};

void setupSimulateResumeCommand(CLI::App& simulate, AppContext& ctx);
void runSimulateResume(const SimulateResumeOptions& o, const AppContext& ctx);

}  // namespace sccmix::app
