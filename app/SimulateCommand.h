#pragma once
#include <CLI/CLI.hpp>

#include "AppContext.h"
#include <cstdint>
#include <optional>
#include <string>

namespace app {

struct SimulateSlumpOptions {
  std::string recipe;
  std::optional<int> particles;
  std::optional<double> spacing_mm;
  std::optional<double> until_s;
  std::optional<double> tau_y_pa;
  std::optional<double> spread_mm;
  std::optional<double> friction_n_s_m;
  std::optional<double> friction_layer_mm;
  bool recipe_tau_y = false;
  bool inverted = false;
  std::uint64_t seed = 1;
  std::string generation = "lattice";
  bool json = false;
  std::string csv;
  std::string vtk_dir;
  int every = 50;
  // J-ring (`simulate jring`)
  std::string scene = "slump";         ///< "slump" or "jring"
  double bar_diameter_mm = 18.0;       ///< EN 12350-12: 18 mm; the thesis: 16 mm
  int bars = 16;
  std::optional<double> slump_spread_mm;  ///< SF of the same recipe, for the SF - SF_J rating
  // L-box (`simulate lbox`; bars: 2 or 3)
  std::optional<double> gate_speed_m_s;   ///< default data/sim/defaults.json (0: at once)
};

/// `sccmix simulate slump RECIPE` and `sccmix simulate jring RECIPE`: the 3D ISPH slump-flow
/// test, without or with the J-ring around the cone (sim::runSlumpTest).
void setupSimulateCommand(CLI::App& parent, AppContext& ctx);
void runSimulateSlump(const SimulateSlumpOptions& options, const AppContext& ctx);
/// `sccmix simulate lbox RECIPE`: the 3D ISPH L-box test (sim::runLBoxTest).
void runSimulateLBox(const SimulateSlumpOptions& options, const AppContext& ctx);

}  // namespace app
