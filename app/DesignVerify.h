#pragma once
// `design --verify`: each designed mix run in the engine through the `simulate` code paths
// (SimulateCommon.h: the mix's density and plastic viscosity, the engine's default yield
// stress) - the slump flow always, the L-box (3 bars, data/sim/defaults.json) when the flow
// target has a t400 or a level-off time - and its simulated times set beside the predicted
// ones with the difference and whether it lies within one predicted sd. Every run is stored
// in the project database (run:N); the mix it ran (design:N:K) is written as a recipe file
// beside the database (DB.verify/designN_mixK.json), the input the simulate code reads.
#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "AppContext.h"
#include "core/DesignSearch.h"

namespace sccmix::app {

struct DesignVerifyOptions {
  bool verify = false;
  std::optional<int> particles;   ///< per run (default: the scenes')
  std::optional<double> until_s;  ///< every run to this simulated time (default: its end)
};

struct DesignVerification {
  nlohmann::ordered_json json;  ///< [{mix, recipe, slump_run_id, t500_s: {...}, ...}]
  std::string text;             ///< a table per test
};

DesignVerification verifyDesign(const core::DesignResult& result, std::int64_t design_id, bool lbox,
                                const DesignVerifyOptions& options, const AppContext& ctx);

}  // namespace sccmix::app
