#include "SimulateCommand.h"

#include "SimDefaults.h"
#include "SimulateJRingCommand.h"
#include "SimulateLBoxCommand.h"
#include "SimulateResumeCommand.h"
#include "SimulateSlumpCommand.h"

namespace sccmix::app {

void setupSimulateCommand(CLI::App& parent, AppContext& ctx) {
  auto* simulate =
      parent.add_subcommand("simulate", "3D incompressible SPH simulation of the flow tests");
  simulate->require_subcommand(1);
  // the help texts give the defaults of the data directory found without the command line
  const SimDefaults* help = simDefaultsForHelp();
  setupSimulateSlumpCommand(*simulate, ctx, help);
  setupSimulateJRingCommand(*simulate, ctx, help);
  setupSimulateLBoxCommand(*simulate, ctx, help);
  setupSimulateResumeCommand(*simulate, ctx);
}

}  // namespace sccmix::app
