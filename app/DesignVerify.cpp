#include "DesignVerify.h"

#include <cmath>
#include <filesystem>

#include "Database.h"
#include "DbCommand.h"
#include "JsonFile.h"
#include "SimDefaults.h"
#include "SimulateCommon.h"
#include "SimulateSlumpCommand.h"
#include "TextTable.h"
#include "sim/scenes/LBoxScene.h"
#include "sim/scenes/SlumpFlowScene.h"

namespace sccmix::app {

namespace sim = sccmix::sim;
using nlohmann::ordered_json;

namespace {

/// predicted {mean, sd} against simulated: the difference, in s and in sd, and whether it is
/// within one and two sd.
ordered_json comparison(const std::optional<double>& mean, const std::optional<double>& sd,
                        const std::optional<double>& simulated) {
  auto opt = [](const std::optional<double>& v) { return v ? ordered_json(*v) : ordered_json(); };
  ordered_json j;
  j["predicted_s"] = opt(mean);
  j["predicted_sd_s"] = opt(sd);
  j["simulated_s"] = opt(simulated);
  const bool both = mean && simulated;
  j["difference_s"] = both ? ordered_json(*simulated - *mean) : ordered_json();
  const bool scaled = both && sd && *sd > 0;
  const double z = scaled ? (*simulated - *mean) / *sd : 0.0;
  j["within_one_sd"] =
      both && sd ? ordered_json(std::abs(*simulated - *mean) <= *sd) : ordered_json();
  j["difference_in_sd"] = scaled ? ordered_json(z) : ordered_json();
  j["within_two_sd"] = scaled ? ordered_json(std::abs(z) <= 2.0) : ordered_json();
  return j;
}

/// How many of the compared times lie within one and within two sd of their prediction.
struct Coverage {
  int compared = 0, withinOne = 0, withinTwo = 0;
  void add(const ordered_json& c) {
    if (c["difference_in_sd"].is_null()) return;
    ++compared;
    withinOne += c["within_one_sd"].get<bool>() ? 1 : 0;
    withinTwo += c["within_two_sd"].get<bool>() ? 1 : 0;
  }
  /// "Within 1 sd: a of n times; within 2 sd: b of n (of a calibrated sd about 68 % and 95 %)."
  std::string text() const {
    if (compared == 0) return "";
    return "\nWithin 1 sd: " + std::to_string(withinOne) + " of " + std::to_string(compared) +
           " times; within 2 sd: " + std::to_string(withinTwo) + " of " + std::to_string(compared) +
           " (a calibrated sd has about 68 % and 95 % of the engine's times within them).\n";
  }
};

SceneOptions sceneOptions(const std::string& recipe, const DesignVerifyOptions& o) {
  SceneOptions so;
  so.recipe = recipe;
  so.particles = o.particles;
  so.until_s = o.until_s;
  // the slump flow is compared by its t500 alone: without --verify-until it ends at 500 mm
  if (!o.until_s) so.end_spread_mm = 1e3 * sim::kT500Spread_m;
  // the homogeneous continuum, as the tables the surrogate reads were built
  so.inclusions.aggregates = false;
  so.inclusions.no_fibres = true;
  return so;
}

/// The slump flow of a stored mix; returns {t500, run id}.
std::pair<std::optional<double>, std::string> slump(const std::string& recipe,
                                                    const DesignVerifyOptions& o,
                                                    const AppContext& ctx) {
  const SceneOptions so = sceneOptions(recipe, o);
  const SlumpFlowRun run = runSlumpFlowCommand(so, false, "slump", {}, ctx);
  const ordered_json j = slumpFlowJson(run);
  const std::string id =
      storeRun(ctx, "slump", run.in.loaded, j,
               {"density_kg_m3", "plastic_viscosity_pa_s", "yield_stress_pa", "yield_stress_source",
                "seed", "generation", "particles", "spacing_mm"},
               run.result.wall_time_s, run.outputs);
  throwIfInterrupted(run.result, id);
  return {run.result.t500_s, id};
}

/// The L-box of a stored mix; returns the result and the run id.
std::pair<sim::LBoxResult, std::string> lboxRun(const std::string& recipe,
                                                const DesignVerifyOptions& o,
                                                const AppContext& ctx) {
  const SceneOptions so = sceneOptions(recipe, o);
  SceneInputs in = loadSceneInputs(recipe, ctx);
  const SimDefaults& d = loadSimDefaults(ctx);
  sim::LBoxParams p = d.lbox;
  const std::string source = applySceneOptions(so, in, sim::coneVolume_m3(d.slump.cone), p);
  sim::LBoxResult r;
  const RunOutputs outputs =
      runWithDisplay(ctx, so, in, "lbox", "front",
                     [&](const auto& progress, const auto& snapshot, const auto& checkpoints) {
                       r = sim::runLBox(p, progress, snapshot, checkpoints);
                     });
  ordered_json j;
  j["t200_s"] = optionalJson(r.t200_s);
  j["t400_s"] = optionalJson(r.t400_s);
  j["level_off_s"] = optionalJson(r.level_off_s);
  putRunFigures(j, r);
  putMaterial(j, p, source);
  j["bars"] = p.bars;
  const std::string id = storeRun(ctx, "lbox", in.loaded, j,
                                  {"density_kg_m3", "plastic_viscosity_pa_s", "yield_stress_pa",
                                   "yield_stress_source", "bars", "particles", "spacing_mm"},
                                  r.wall_time_s, outputs);
  throwIfInterrupted(r, id);
  return {r, id};
}

std::string cell(const ordered_json& c, const char* key) {
  return c[key].is_null() ? std::string("-") : fixed(c[key].get<double>(), 2);
}

void addRow(TextTable& t, Coverage& coverage, int k, const std::string& test,
            const ordered_json& c) {
  t.addRow({std::to_string(k), test, cell(c, "predicted_s"), cell(c, "predicted_sd_s"),
            cell(c, "simulated_s"), cell(c, "difference_s"), cell(c, "difference_in_sd"),
            c["within_one_sd"].is_null() ? "-" : (c["within_one_sd"].get<bool>() ? "yes" : "no")});
  coverage.add(c);
}

}  // namespace

DesignVerification verifyDesign(const core::DesignResult& r, std::int64_t design_id, bool lbox,
                                const DesignVerifyOptions& o, const AppContext& ctx) {
  DesignVerification v;
  v.json = ordered_json::array();
  TextTable t({"mix", "time", "predicted (s)", "sd (s)", "simulated (s)", "difference (s)",
               "difference / sd", "within 1 sd"});
  Coverage coverage;
  const auto db = openProjectDatabase(ctx, DbUse::Read);
  const std::string dir = ctx.dbPath() + ".verify";
  std::filesystem::create_directories(dir);
  int k = 1;
  for (const core::DesignedMix& m : r.mixes) {
    // the stored mix, as a file the simulate code reads (kept beside the database)
    DbRef ref;
    ref.kind = "design";
    ref.id = design_id;
    ref.mix = k;
    const std::string recipe = (std::filesystem::path(dir) / ("design" + std::to_string(design_id) +
                                                              "_mix" + std::to_string(k) + ".json"))
                                   .string();
    writeFileAtomically(recipe, recipeJsonFromDb(*db, ref).dump(2) + "\n");
    ordered_json j;
    j["mix"] = k;
    j["recipe"] = "design:" + std::to_string(design_id) + ":" + std::to_string(k);
    j["recipe_file"] = recipe;
    const auto [t500, slumpId] = slump(recipe, o, ctx);
    j["slump_run_id"] = slumpId;
    j["t500_s"] = comparison(m.predicted.t500_s, m.predicted.t500_sd_s, t500);
    addRow(t, coverage, k, "t500", j["t500_s"]);
    if (lbox) {
      const auto [res, lboxId] = lboxRun(recipe, o, ctx);
      j["lbox_run_id"] = lboxId;
      j["t400_s"] = comparison(m.predicted.t400_s, m.predicted.t400_sd_s, res.t400_s);
      j["level_off_s"] =
          comparison(m.predicted.level_off_s, m.predicted.level_off_sd_s, res.level_off_s);
      addRow(t, coverage, k, "L-box t400", j["t400_s"]);
      addRow(t, coverage, k, "L-box level-off", j["level_off_s"]);
    }
    v.json.push_back(j);
    ++k;
  }
  v.text =
      "Verification by the engine (simulated - predicted; runs stored in the project "
      "database):\n\n" +
      t.str() + coverage.text();
  return v;
}

}  // namespace sccmix::app
