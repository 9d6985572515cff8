#pragma once
#include <CLI/CLI.hpp>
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
};

/// `sccmix simulate slump RECIPE`: the 3D ISPH slump-flow test (sim::runSlumpTest).
void setupSimulateCommand(CLI::App& parent);
void runSimulateSlump(const SimulateSlumpOptions& options);

}  // namespace app
