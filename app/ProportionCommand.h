#pragma once
// `sccmix proportion`: the thesis's Ch. 7 hand method
// (core::Proportioning_DeebKarihaloo2013), all ten steps, every trial shown.
//
//   sccmix proportion [--target-viscosity PA_S] [--paste-viscosity PA_S]
//     [--cement KG] [--water KG] [--superplasticiser KG]
//     [--t PHASE=T,... | --t T1,T2,...] [--order PHASE,...]
//     [--water-binder R] [--sp-water R] [--fibres VF] [--fibre-length-mm 30]
//     [--fibre-diameter-mm 0.55] [--tolerance PCT] [--json]
//     [--table NAME[,NAME...]] [--model auto|gp|quadratic|monotone]
//
// --t takes `phase=value` pairs, or plain values in the order of --order;
// a value may be a fraction (`1/0.87`), so that the product is exactly 1.
// Without --t and --order: the worked example's phases (micro-silica 1.5,
// limestone powder 1/1.5, sand 0.87, coarse aggregate 1/0.87; order MS, LS,
// CA, sand). Defaults otherwise as the worked example: target 10 Pa s,
// cement 500, water 138, SP 19.32 kg, w/b 0.24, SP/w 0.14; the paste
// viscosity from the paste model unless given.
//
// JSON: u, x, phi {phase: value}, trials [{trial, cement_kg_m3, kg_per_m3,
// volume_m3, paste_viscosity_pa_s, plastic_viscosity_without_fibres_pa_s,
// plastic_viscosity_pa_s, error_pct, within_tolerance}], converged,
// predicted (step 10, from the flow-time source of FlowSource.h at the recipe's
// viscosity, fresh density and the engine's yield stress, with sds where known), classes,
// recipe (recipe v1 + provenance). Not converged: the output, then exit 4.
#include <CLI/CLI.hpp>
#include <optional>
#include <string>
#include <vector>

#include "AppContext.h"
#include "FlowSource.h"
#include "core/Proportioning_DeebKarihaloo2013.h"

namespace sccmix::app {

struct ProportionCommandOptions {
  double target_viscosity_pa_s = 10;
  std::optional<double> paste_viscosity_pa_s;
  double cement_kg_m3 = 500;
  double water_kg_m3 = 138;
  double superplasticiser_kg_m3 = 19.32;
  std::vector<std::string> t;
  std::vector<std::string> order;
  double water_to_binder = 0.24;
  double superplasticiser_to_water = 0.14;
  double fibres_volume_fraction = 0;
  double fibre_length_mm = 30;
  double fibre_diameter_mm = 0.55;
  double tolerance_pct = 5;
  bool json = false;
  FlowSourceOptions flow;  ///< step 10's source: --table, --model (FlowSource.h)
};

/// Parses --t entries against --order (see above). Throws core::UsageError.
std::vector<core::PhaseShare> parseTList(const std::vector<std::string>& t,
                                         const std::vector<std::string>& order);

/// The core input the options describe.
core::ProportioningInput proportioningInput(const ProportionCommandOptions& options,
                                            const AppContext& ctx);

void setupProportionCommand(CLI::App& parent, AppContext& ctx);
void runProportion(const ProportionCommandOptions& options, const AppContext& ctx);

}  // namespace sccmix::app
