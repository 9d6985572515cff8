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
  std::string densities;  ///< A:B:STEP or a comma list, kg/m3 (instead of family, density_kg_m3)
  std::optional<std::string> yield_stress_pa;  ///< one value, A:B:STEP or a comma list, Pa
  std::string viscosities = "6:14:2";          ///< A:B:STEP or a comma list, Pa s
  std::string tests = "slump,lbox";
  int bars = 3;
  std::optional<int> particles;
  std::optional<double> spacing_mm;  ///< instead of particles
  std::optional<double> until_s;     ///< every run to this simulated time (default: its end)
  double checkpoint_every_s = 1.0;
  int jobs = 1;  ///< `tables build`: runs at once, each with its share of the OpenMP threads
  bool json = false;
};

void setupTablesCommand(CLI::App& parent, AppContext& ctx);
/// The options of a table's grid (NAME, --family ... --checkpoint-every), as `tables build` and
/// `tables plan` take them.
void addTableGridOptions(CLI::App* cmd, TablesCommandOptions* o);
void runTablesBuild(const TablesCommandOptions& o, const AppContext& ctx);

/// How one grid option reads: its flag, what a value is (for the message), its range and the
/// fewest values.
struct GridSpec {
  std::string flag, what;
  double min = 0;
  bool min_exclusive = false;
  double max = 0;
  std::size_t min_count = 1;
};

/// The values of "A:B:STEP" (A, A + STEP, ... up to B) or "V1,V2,...", increasing; UsageError
/// naming the flag, the text and the value otherwise.
std::vector<double> parseGrid(const std::string& text, const GridSpec& spec);

/// The viscosities of "A:B:STEP" or "V1,V2,..." in Pa s (two or more).
std::vector<double> parseViscosityGrid(const std::string& text);

/// The values as a comma list that parseGrid reads back to the same doubles.
std::string gridText(const std::vector<double>& values);

}  // namespace sccmix::app
