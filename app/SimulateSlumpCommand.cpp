#include "SimulateSlumpCommand.h"

#include <cmath>
#include <iostream>
#include <memory>
#include <sstream>

#include "JsonFile.h"
#include "OptionChecks.h"
#include "Warnings.h"

namespace sccmix::app {

namespace sim = sccmix::sim;

void addSlumpFlowOptions(CLI::App& cmd, SceneOptions& o, bool& inverted, const SimDefaults* help) {
  addSceneOptions(cmd, o,
                  {help ? &help->slump : nullptr, "the flow stops", "on the plate",
                   ", calibrated on Mix 4", "plate"});
  cmd.add_flag("--inverted", inverted, "Inverted cone (100 mm opening on the plate)");
  cmd.add_option("--end-spread-mm", o.end_spread_mm,
                 "End the run once the spread reaches this, mm (500: t500 alone; default: "
                 "at the stop)")
      ->check(checks::positive("mm"));
}

void setupSimulateSlumpCommand(CLI::App& simulate, AppContext& ctx, const SimDefaults* help) {
  auto opt = std::make_shared<SimulateSlumpOptions>();
  auto* cmd = simulate.add_subcommand("slump", "Slump-flow test (EN 12350-8): t500, spread, stop");
  addSlumpFlowOptions(*cmd, opt->scene, opt->inverted, help);
  cmd->callback([opt, &ctx] { runSimulateSlump(*opt, ctx); });
}

void runSimulateSlump(const SimulateSlumpOptions& o, const AppContext& ctx) {
  const SlumpFlowRun run = runSlumpFlowCommand(o.scene, o.inverted, "slump", {}, ctx);
  nlohmann::ordered_json j = slumpFlowJson(run);
  reportSlumpFlow(run, o.scene, "slump", j, "", ctx);
}

namespace {

/// What the database keeps beyond the JSON output: the spread's history, the final height
/// profile and the last particles (`sccmix report` draws them).
nlohmann::ordered_json slumpFlowStored(const SlumpFlowRun& run) {
  const sim::SlumpFlowResult& r = run.result;
  nlohmann::ordered_json t = nlohmann::ordered_json::array(), s = t, dx = t, dy = t, pr = t, ph = t;
  for (const auto& h : r.history) {
    t.push_back(h.time_s);
    s.push_back(1e3 * h.spread_m);
    dx.push_back(1e3 * h.diameter_x_m);
    dy.push_back(1e3 * h.diameter_y_m);
  }
  for (const auto& p : r.height_profile) {
    pr.push_back(1e3 * p.radius_m);
    ph.push_back(1e3 * p.height_m);
  }
  return {
      {"history", {{"time_s", t}, {"spread_mm", s}, {"diameter_x_mm", dx}, {"diameter_y_mm", dy}}},
      {"height_profile", {{"radius_mm", pr}, {"height_mm", ph}}},
      {"final_particles", run.particles.json()}};
}

std::string slumpFlowCsv(const sim::SlumpFlowResult& r) {
  // volume_error_pct is empty where it is not measured (too few particles with a full support)
  std::ostringstream f;
  f << "time_s,spread_mm,diameter_x_mm,diameter_y_mm,max_speed_m_s,volume_error_pct\n";
  for (const auto& h : r.history) {
    f << h.time_s << ',' << 1e3 * h.spread_m << ',' << 1e3 * h.diameter_x_m << ','
      << 1e3 * h.diameter_y_m << ',' << h.max_speed_m_s << ',';
    if (!std::isnan(h.volume_error)) f << 100 * h.volume_error;
    f << '\n';
  }
  return f.str();
}

}  // namespace

SlumpFlowRun runSlumpFlowCommand(const SceneOptions& o, bool inverted, const std::string& scene,
                                 const RingSetup& addRing, const AppContext& ctx) {
  SlumpFlowRun run{loadSceneInputs(o.recipe, ctx), {}, {}, {}, {}, {}};
  const SimDefaults& d = loadSimDefaults(ctx);
  sim::SlumpFlowParams& p = run.params;
  p = d.slump;
  run.yield_stress_source = applySceneOptions(o, run.in, sim::coneVolume_m3(p.cone), p);
  p.inverted = inverted;
  if (o.end_spread_mm) p.end_spread_m = 1e-3 * *o.end_spread_mm;
  if (addRing) addRing(p, d);

  sim::SlumpFlowResult& r = run.result;
  run.outputs = runWithDisplay(
      ctx, o, run.in, scene, "spread",
      [&](const auto& progress, const auto& snapshot, const auto& checkpoints) {
        r = sim::runSlumpFlow(p, progress, run.particles.wrap(snapshot), checkpoints);
      });
  if (r.cone_residue_pct > 1.0) {
    std::ostringstream w;
    w << r.cone_residue_pct
      << " % of the sample left with the cone (still hanging on it when it was taken away at "
      << (r.cone_removed_s ? *r.cone_removed_s : 0.0) << " s); the spread after that lacks it";
    printWarning(ctx, w.str());
  }
  return run;
}

nlohmann::ordered_json slumpFlowJson(const SlumpFlowRun& run,
                                     const std::function<void(nlohmann::ordered_json&)>& ringKeys) {
  const sim::SlumpFlowParams& p = run.params;
  const sim::SlumpFlowResult& r = run.result;
  nlohmann::ordered_json j;
  j["recipe"] = run.in.loaded.recipe.id;
  j["t500_s"] = optionalJson(r.t500_s);
  j["spread_mm"] = 1e3 * r.spread_m;
  j["final_spread_mm"] = optionalJson(r.final_spread_m, 1e3);
  j["stopped"] = r.stopped;
  j["stop_time_s"] = optionalJson(r.stop_time_s);
  // --end-spread-mm: the run ended at this spread, not at the stop
  j["end_spread_mm"] =
      p.end_spread_m > 0 ? nlohmann::ordered_json(1e3 * p.end_spread_m) : nlohmann::ordered_json();
  putRunFigures(j, r);
  j["cone_removed_s"] = optionalJson(r.cone_removed_s);
  j["cone_residue_pct"] = r.cone_residue_pct;
  j["late_step_from_s"] = optionalJson(r.late_step_from_s);
  j["volume_error_pct"] = r.volume_error_pct;
  j["volume_error_time_s"] = r.volume_error_time_s;
  j["max_volume_error_pct"] = r.max_volume_error_pct;
  j["interrupted"] = r.interrupted;
  if (ringKeys) ringKeys(j);
  j["timing"] = timingJson(r.stats, r.particles);
  putMaterial(j, p, run.yield_stress_source);
  j["cone_removal_height_mm"] = 1e3 * p.cone_removal_height_m;
  j["late_front_speed_mm_s"] = 1e3 * p.late_front_speed_m_s;
  j["late_time_step_max_s"] = p.late_dt_max_s;
  j["inverted"] = p.inverted;
  j["seed"] = p.seed;
  j["generation"] = p.generation;
  return j;
}

void reportSlumpFlow(const SlumpFlowRun& run, const SceneOptions& o, const std::string& scene,
                     nlohmann::ordered_json& j, const std::string& ringLine,
                     const AppContext& ctx) {
  const sim::SlumpFlowParams& p = run.params;
  const sim::SlumpFlowResult& r = run.result;
  nlohmann::ordered_json stored = slumpFlowStored(run);
  putInclusions(j, stored, run.in.inclusions, r, r.segregation,
                p.ring ? std::vector<std::string>{"inside ring", "outside ring"}
                       : std::vector<std::string>{"centre", "rim"},
                "y=0");
  // every run, finished or interrupted, goes into the project database
  j["run_id"] = storeRun(
      ctx, scene, run.in.loaded, j,
      {"density_kg_m3", "plastic_viscosity_pa_s", "yield_stress_pa", "yield_stress_source",
       "wall_friction_n_s_m", "wall_friction_layer_mm", "wall_law", "cone_removal_height_mm",
       "late_front_speed_mm_s", "late_time_step_max_s", "inverted", "seed", "generation",
       "particles", "spacing_mm", "bars", "bar_diameter_mm"},
      r.wall_time_s, run.outputs, stored);
  run.outputs.write(j["run_id"].get<std::string>(), o.csv, o.csv.empty() ? "" : slumpFlowCsv(r));
  if (o.json) {
    std::cout << j.dump(2) << "\n";
  } else {
    std::cout << (p.ring ? "J-ring flow of " : "Slump flow of ") << run.in.loaded.recipe.name
              << " (" << r.particles << " particles, " << r.steps << " steps, " << r.wall_time_s
              << " s wall time)\n";
    std::cout << "  density " << p.solver.density_kg_m3 << " kg/m3, plastic viscosity "
              << p.solver.plastic_viscosity_pa_s << " Pa s, yield stress "
              << p.solver.yield_stress_pa << " Pa (" << run.yield_stress_source << "), friction "
              << p.wall_friction_n_s_m << " N s/m\n";
    std::cout << "  t500 " << optionalText(r.t500_s, 1, "s") << ", spread " << 1e3 * r.spread_m
              << " mm at " << r.simulated_time_s << " s, final spread "
              << optionalText(r.final_spread_m, 1e3, "mm")
              << (r.stopped ? ", stopped at " + optionalText(r.stop_time_s, 1, "s")
                            : ", not stopped")
              << "\n";
    std::cout << ringLine;
    std::cout << "  volume error " << r.volume_error_pct << " % (at " << r.volume_error_time_s
              << " s; max " << r.max_volume_error_pct << " %)\n";
    std::cout << inclusionsText(j);
  }
  throwIfInterrupted(r, j["run_id"].get<std::string>());
}

}  // namespace sccmix::app
