#include "SimulateJRingCommand.h"

#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "DataFiles.h"
#include "Database.h"
#include "OptionChecks.h"
#include "SimulateSlumpCommand.h"
#include "core/Classes_EN206.h"
#include "core/Errors.h"

namespace sccmix::app {

namespace sim = sccmix::sim;

void setupSimulateJRingCommand(CLI::App& simulate, AppContext& ctx, const SimDefaults* help) {
  auto opt = std::make_shared<SimulateJRingOptions>();
  auto* cmd =
      simulate.add_subcommand("jring", "J-ring test (EN 12350-12): SF_J, t500J, blocking step P_J");
  addSlumpFlowOptions(*cmd, opt->scene, opt->inverted, help);
  const JRingDefaults* d = help ? &help->jring : nullptr;
  cmd->add_option("--bar-diameter-mm", opt->bar_diameter_mm,
                  "Bar diameter in mm (EN 12350-12: 18; the thesis: 16; " +
                      helpDefault(d != nullptr, d ? core::formatNumber(d->bar_diameter_mm) : "") +
                      ")")
      ->check(checks::range(4.0, 40.0, "mm"));
  cmd->add_option("--bars", opt->bars,
                  "Number of bars (EN: 16 narrow ring, 12 wide; " +
                      helpDefault(d != nullptr, d ? std::to_string(d->ring.bars) : "") + ")")
      ->check(checks::integerRange(4, 32));
  cmd->add_option("--slump-spread-mm", opt->slump_spread_mm,
                  "Slump-flow spread SF of the same recipe for the SF - SF_J rating (default: the "
                  "project database's last slump run of the recipe)")
      ->check(checks::range(200.0, 1500.0, "mm"));
  cmd->callback([opt, &ctx] { runSimulateJRing(*opt, ctx); });
}

namespace {

/// The slump-flow spread SF for the rating: the option, else the project database's last
/// slump run of the recipe (its final spread, else its spread); source: "option" or "run:ID".
std::optional<double> slumpSpread(const SimulateJRingOptions& o, const std::string& recipeId,
                                  const AppContext& ctx, std::string& source) {
  std::optional<double> sf = o.slump_spread_mm;
  source = sf ? "option" : "";
  if (sf) return sf;
  for (const auto& run : openProjectDatabase(ctx)->listSimulationRuns()) {
    if (run.scene != "slump") continue;
    const auto res = nlohmann::json::parse(run.results_json, nullptr, false);
    if (res.is_discarded() || res.value("recipe", std::string()) != recipeId) continue;
    const auto& key = res.contains("final_spread_mm") && res["final_spread_mm"].is_number()
                          ? "final_spread_mm"
                          : "spread_mm";
    if (!res.contains(key) || !res[key].is_number()) continue;
    sf = res[key].get<double>();
    source = "run:" + std::to_string(run.id);
  }
  return sf;
}

/// The J-ring's keys (EN 12350-12: SF_J is spread_mm, t500J the time to 500 mm; P_J [2.3]).
void putRingKeys(nlohmann::ordered_json& j, const SlumpFlowRun& run, const SimulateJRingOptions& o,
                 double barDiameter_mm, const AppContext& ctx) {
  const sim::SlumpFlowResult& r = run.result;
  if (!r.jring) return;
  const sim::JRingMeasure& m = *r.jring;
  const sim::JRing& ring = *run.params.ring;
  j["t500j_s"] = j["t500_s"];
  j["blocking_step_mm"] = 1e3 * m.blocking_step_m;
  j["centre_height_mm"] = 1e3 * m.centre_height_m;
  j["outside_heights_mm"] = {1e3 * m.outside_height_m[0], 1e3 * m.outside_height_m[1],
                             1e3 * m.outside_height_m[2], 1e3 * m.outside_height_m[3]};
  j["pj_class"] =
      optionalJson(core::classify(loadClassRules(ctx), "PJ", 1e3 * m.blocking_step_m, ring.bars));
  std::string sfSource;
  const std::optional<double> sf = slumpSpread(o, run.in.loaded.recipe.id, ctx, sfSource);
  const auto& limits = loadSimDefaults(ctx).jring.rating_limits_mm;
  const std::optional<double> sfMinusSfj =
      sf ? std::optional<double>(*sf - 1e3 * r.spread_m) : std::nullopt;
  j["slump_spread_mm"] = optionalJson(sf);
  j["slump_spread_source"] = optionalJson(sf ? std::optional<std::string>(sfSource) : std::nullopt);
  j["sf_minus_sfj_mm"] = optionalJson(sfMinusSfj);
  j["blocking_rating"] = optionalJson(
      sfMinusSfj
          ? std::optional<std::string>(core::jringBlockingRating(*sfMinusSfj, limits[0], limits[1]))
          : std::nullopt);
  j["bars"] = ring.bars;
  j["bar_diameter_mm"] = barDiameter_mm;
  j["ring_diameter_mm"] = 1e3 * ring.diameter_m;
  j["bar_height_mm"] = 1e3 * ring.bar_height_m;
}

/// The text output's J-ring line (empty without the J-ring's keys).
std::string ringLine(const nlohmann::ordered_json& j, const SlumpFlowRun& run,
                     double barDiameter_mm) {
  if (!j.contains("blocking_step_mm")) return "";
  std::ostringstream s;
  s << "  J-ring (" << run.params.ring->bars << " bars of " << barDiameter_mm << " mm): SF_J "
    << 1e3 * run.result.spread_m << " mm, blocking step P_J " << j["blocking_step_mm"].get<double>()
    << " mm, class "
    << (j["pj_class"].is_null() ? std::string("none") : j["pj_class"].get<std::string>())
    << ", rating "
    << (j["blocking_rating"].is_null()
            ? std::string("n/a (no slump-flow spread; --slump-spread-mm)")
            : j["blocking_rating"].get<std::string>())
    << "\n";
  return s.str();
}

}  // namespace

void runSimulateJRing(const SimulateJRingOptions& o, const AppContext& ctx) {
  double barDiameter_mm = 0;
  const RingSetup addRing = [&](sim::SlumpFlowParams& p, const SimDefaults& d) {
    p.ring = d.jring.ring;
    if (o.bars) p.ring->bars = *o.bars;
    barDiameter_mm = o.bar_diameter_mm.value_or(d.jring.bar_diameter_mm);
    p.ring->bar_diameter_m = 1e-3 * barDiameter_mm;
  };
  const SlumpFlowRun run = runSlumpFlowCommand(o.scene, o.inverted, "jring", addRing, ctx);
  nlohmann::ordered_json j = slumpFlowJson(
      run, [&](nlohmann::ordered_json& k) { putRingKeys(k, run, o, barDiameter_mm, ctx); });
  reportSlumpFlow(run, o.scene, "jring", j, ringLine(j, run, barDiameter_mm), ctx);
}

}  // namespace sccmix::app
