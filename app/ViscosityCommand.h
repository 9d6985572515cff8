#pragma once
#include <CLI/CLI.hpp>
#include <optional>
#include <string>
#include <vector>

#include "AppContext.h"

namespace sccmix::app {

struct ViscosityCommandOptions {
  std::string recipe;
  std::optional<double> paste_viscosity_pa_s;
  std::vector<std::string> order;
  double phi_max = 0.63;
  double intrinsic_viscosity = 2.5;
  bool json = false;
};

/// `sccmix viscosity RECIPE`: the stepwise micromechanical model of the thesis's Ch. 4
/// ([4.1]-[4.5]) (core::estimateViscosity), a row per step.
void setupViscosityCommand(CLI::App& parent, AppContext& ctx);
void runViscosity(const ViscosityCommandOptions& options, const AppContext& ctx);

}  // namespace sccmix::app
