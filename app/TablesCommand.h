#pragma once
// `sccmix tables build|list|show|export|delete`: correlation tables built by the engine. A
// build runs the slump-flow and L-box scenes over a grid of plastic viscosities for one family
// of mixes (a density and a yield stress) and stores the table in the project database. Each
// run is keyed by a hash of everything that determines its result (engine version, scene,
// material, resolution, seed, end); a run whose key is stored is never repeated, and a run
// that was stopped or killed goes on from its checkpoint, so that building again continues
// where it stopped, and a finished build is a no-op.
#include <CLI/CLI.hpp>
#include <optional>
#include <string>
#include <vector>

#include "AppContext.h"

namespace sccmix::app {

struct TablesCommandOptions {
  std::string name;
  std::string family = "mix4";  ///< the recipe whose density the family takes
  std::optional<double> density_kg_m3;
  std::optional<double> yield_stress_pa;
  std::string viscosities = "6:14:2";  ///< A:B:STEP or a comma list, Pa s
  std::string tests = "slump,lbox";
  int bars = 3;
  std::optional<int> particles;
  std::optional<double> until_s;  ///< every run to this simulated time (default: its end)
  double checkpoint_every_s = 1.0;
  bool json = false;
};

void setupTablesCommand(CLI::App& parent, AppContext& ctx);
/// The options of a table's grid (NAME, --family ... --checkpoint-every), as `tables build` and
/// `tables plan` take them.
void addTableGridOptions(CLI::App* cmd, TablesCommandOptions* o);
void runTablesBuild(const TablesCommandOptions& o, const AppContext& ctx);

/// The viscosities of "A:B:STEP" (A, A + STEP, ... up to B) or "V1,V2,..." in Pa s.
std::vector<double> parseViscosityGrid(const std::string& text);

}  // namespace sccmix::app
