#include "SimulateCommand.h"

#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>
#include <vector>

#include "AppContext.h"
#include "DataFiles.h"
#include "Database.h"
#include "core/Errors.h"
#include "JsonFile.h"
#include "RecipeFile.h"
#include "Warnings.h"
#include "core/Classes_EN206.h"
#include "core/Recipe.h"
#include "core/Viscosity.h"
#include "sim/RousselCoussot2005.h"
#include "sim/io/VtkWriter.h"
#include "sim/scenes/LBoxTest.h"
#include "sim/scenes/SlumpTest.h"

namespace app {

namespace {
std::atomic<bool> gInterrupted{false};
extern "C" void onSigint(int) { gInterrupted = true; }

nlohmann::json readSimDefaults(const std::string& dataDir) {
  const std::filesystem::path p = std::filesystem::path(dataDir) / "sim" / "defaults.json";
  if (!std::filesystem::exists(p)) return nlohmann::json::object();
  return readJsonFile(p.string(), "simulation defaults");
}

std::string jsonOrNull(const std::optional<double>& v, double scale = 1.0) {
  if (!v) return "null";
  std::ostringstream s;
  s << *v * scale;
  return s.str();
}

/// What every scene needs from the recipe: the recipe, its fresh density, its plastic
/// viscosity from core's model, and the simulation defaults (data/sim/defaults.json).
struct SceneInputs {
  LoadedRecipe loaded;
  double density_kg_m3 = 0;
  double plastic_viscosity_pa_s = 0;
  nlohmann::json defaults;
};

SceneInputs loadSceneInputs(const SimulateSlumpOptions& o, const AppContext& ctx) {
  SceneInputs in{loadRecipeFile(o.recipe, ctx), 0, 0, readSimDefaults(ctx.dataDir())};
  printWarnings(ctx, in.loaded.warnings);
  in.density_kg_m3 = core::computeRecipeSummary(in.loaded.recipe).fresh_density_kg_m3;
  core::ViscosityOptions vo;
  vo.paste_model = ctx.pasteModel();
  in.plastic_viscosity_pa_s = core::estimateViscosity(in.loaded.recipe, vo).plastic_viscosity_pa_s;
  return in;
}

/// The yield stress from --tau-y, --spread-mm (Roussel-Coussot, SPEC §8, for the slump cone's
/// 5.5 L), the recipe (--recipe-tau-y) or data/sim/defaults.json, and where it came from.
double resolveYieldStress(const SimulateSlumpOptions& o, const LoadedRecipe& loaded, double density_kg_m3,
                          const nlohmann::json& defaults, std::string& source) {
  const double coneVolume = M_PI * 0.3 / 3 * (0.01 + 0.005 + 0.0025);
  if (o.tau_y_pa) {
    source = "option";
    return *o.tau_y_pa;
  }
  if (o.spread_mm) {
    source = "roussel-coussot";
    return sccmix::sim::rousselCoussotYieldStress_pa(density_kg_m3, coneVolume, 0.5e-3 * *o.spread_mm);
  }
  if (o.recipe_tau_y && loaded.recipe.yield_stress_pa) {
    source = "recipe";
    return *loaded.recipe.yield_stress_pa;
  }
  source = "default";
  return defaults.value("yield_stress_pa", 12.0);
}

/// Progress on stderr: a bar on a terminal, plain lines otherwise; Ctrl-C (gInterrupted)
/// makes it return false, which ends the run cleanly. `what` names the measured length.
sccmix::sim::SlumpProgressCallback makeProgress(bool quiet, const char* what) {
  const bool tty = isatty(STDERR_FILENO) != 0;
  auto lastLine = std::make_shared<double>(-1.0);
  return [=](const sccmix::sim::SlumpProgress& g) {
    if (!quiet) {
      const double frac = g.end_time_s > 0 ? std::min(1.0, g.time_s / g.end_time_s) : 0.0;
      const double sps = g.wall_time_s > 0 ? static_cast<double>(g.steps) / g.wall_time_s : 0.0;
      const double eta = frac > 0 ? g.wall_time_s * (1 - frac) / frac : 0.0;
      if (tty) {
        const int w = 30, fill = static_cast<int>(frac * w);
        std::fprintf(stderr, "\r[%.*s%*s] t %6.3f s  %s %5.0f mm  %5.1f steps/s  ETA %4.0f s ", fill,
                     "##############################", w - fill, "", g.time_s, what, 1e3 * g.spread_m, sps, eta);
      } else if (g.time_s - *lastLine >= 0.1) {
        *lastLine = g.time_s;
        std::fprintf(stderr, "t %.3f s, steps %ld, %s %.0f mm, %.1f steps/s, ETA %.0f s\n", g.time_s, g.steps, what,
                     1e3 * g.spread_m, sps, eta);
      }
    }
    return !gInterrupted.load();
  };
}

/// VTK snapshots every o.every steps into o.vtk_dir (none without --vtk); frames collects
/// (time, file) for the .pvd written at the end.
sccmix::sim::SnapshotCallback makeVtkSnapshots(const SimulateSlumpOptions& o,
                                               std::vector<std::pair<double, std::string>>& frames) {
  if (o.vtk_dir.empty()) return {};
  std::filesystem::create_directories(o.vtk_dir);
  return [&o, &frames](const sccmix::sim::Solver& s, long step) {
    if (step % o.every != 0) return;
    char name[64];
    std::snprintf(name, sizeof name, "%s_%06ld.vtp", o.scene.c_str(), step);
    std::ofstream f(std::filesystem::path(o.vtk_dir) / name);
    if (!f) throw core::FileError("cannot write " + (std::filesystem::path(o.vtk_dir) / name).string());
    sccmix::sim::writeVtp(f, s.particles());
    frames.emplace_back(s.time_s(), name);
  };
}

void writePvdIfAny(const SimulateSlumpOptions& o, const std::vector<std::pair<double, std::string>>& frames) {
  if (o.vtk_dir.empty()) return;
  std::ofstream f(std::filesystem::path(o.vtk_dir) / (o.scene + ".pvd"));
  sccmix::sim::writePvd(f, frames);
}

/// Runs a scene with the progress display (`what` names the measured length), Ctrl-C
/// handling (the run ends cleanly and returns what it has) and the VTK snapshots of `o`.
template <class Result, class Run>
Result runScene(const AppContext& ctx, const SimulateSlumpOptions& o, const char* what, const Run& run) {
  gInterrupted = false;
  auto previous = std::signal(SIGINT, onSigint);
  const bool quiet = ctx.options().quiet;
  const auto progress = makeProgress(quiet, what);
  std::vector<std::pair<double, std::string>> frames;
  const auto snapshot = makeVtkSnapshots(o, frames);
  Result r;
  try {
    r = run(progress, snapshot);
  } catch (...) {
    std::signal(SIGINT, previous);
    throw;
  }
  std::signal(SIGINT, previous);
  if (isatty(STDERR_FILENO) != 0 && !quiet) std::fprintf(stderr, "\n");
  writePvdIfAny(o, frames);
  return r;
}

/// Stores the run (finished or interrupted) in the project database; returns "run:ID".
std::string storeRun(const AppContext& ctx, const std::string& scene, const LoadedRecipe& loaded,
                     const nlohmann::ordered_json& j, std::initializer_list<const char*> parameterKeys, double wall_s) {
  SimulationRunRecord rec;
  rec.scene = scene;
  rec.recipe_json = recipeToJson(loaded.recipe).dump();
  nlohmann::ordered_json params;
  for (const char* key : parameterKeys)
    if (j.contains(key)) params[key] = j[key];
  rec.parameters_json = params.dump();
  rec.results_json = j.dump();
  rec.wall_time_s = wall_s;
  return "run:" + std::to_string(openProjectDatabase(ctx)->storeSimulationRun(rec));
}

/// The material and wall parameters of a run, as JSON keys with their units.
void putMaterial(nlohmann::ordered_json& j, double density_kg_m3, double viscosity_pa_s, double yield_stress_pa,
                 const std::string& yieldSource, double friction_n_s_m, double frictionLayer_m) {
  j["density_kg_m3"] = density_kg_m3;
  j["plastic_viscosity_pa_s"] = viscosity_pa_s;
  j["yield_stress_pa"] = yield_stress_pa;
  j["yield_stress_source"] = yieldSource;
  j["wall_friction_n_s_m"] = friction_n_s_m;
  j["wall_friction_layer_mm"] = 1e3 * frictionLayer_m;
}

/// Solver cost split (SolverStats) for speed reports.
nlohmann::ordered_json timingJson(const sccmix::sim::SolverStats& st, int particles) {
  const double steps = std::max<double>(1.0, static_cast<double>(st.steps));
  nlohmann::ordered_json t;
  t["neighbour_search_s"] = st.neighbour_s;
  t["corrections_rheology_s"] = st.correction_s;
  t["viscosity_s"] = st.viscosity_s;
  t["pressure_s"] = st.pressure_s;
  t["rest_s"] = st.rest_s;
  t["total_s"] = st.total_s;
  t["pressure_iterations_per_step"] = static_cast<double>(st.pressure_iterations) / steps;
  t["viscosity_iterations_per_step"] = static_cast<double>(st.viscosity_iterations) / steps;
  t["particle_steps_per_s"] = st.total_s > 0 ? particles * steps / st.total_s : 0.0;
  return t;
}
}  // namespace

/// The options `simulate slump` and `simulate jring` share.
void addSlumpOptions(CLI::App* cmd, const std::shared_ptr<SimulateSlumpOptions>& opt);

void setupSimulateCommand(CLI::App& parent, AppContext& ctx) {
  auto* sim = parent.add_subcommand("simulate", "3D incompressible SPH simulation of the flow tests");
  sim->require_subcommand(1);
  auto opt = std::make_shared<SimulateSlumpOptions>();
  auto* cmd = sim->add_subcommand("slump", "Slump-flow test (EN 12350-8): t500, spread, stop");
  addSlumpOptions(cmd, opt);
  cmd->add_flag("--inverted", opt->inverted, "Inverted cone (100 mm opening on the plate)");
  cmd->callback([opt, &ctx] { runSimulateSlump(*opt, ctx); });

  auto jopt = std::make_shared<SimulateSlumpOptions>();
  jopt->scene = "jring";
  auto* jr = sim->add_subcommand("jring", "J-ring test (EN 12350-12): SF_J, t500J, blocking step P_J");
  addSlumpOptions(jr, jopt);
  jr->add_flag("--inverted", jopt->inverted, "Inverted cone (100 mm opening on the plate)");
  jr->add_option("--bar-diameter-mm", jopt->bar_diameter_mm, "Bar diameter in mm (EN 12350-12: 18; the thesis: 16)")
      ->check(CLI::Range(4.0, 40.0))
      ->capture_default_str();
  jr->add_option("--bars", jopt->bars, "Number of bars (EN: 16 narrow ring, 12 wide)")
      ->check(CLI::Range(4, 32))
      ->capture_default_str();
  jr->add_option("--slump-spread-mm", jopt->slump_spread_mm,
                 "Slump-flow spread SF of the same recipe for the SF - SF_J rating (default: the project "
                 "database's last slump run of the recipe)")
      ->check(CLI::Range(200.0, 1500.0));
  jr->callback([jopt, &ctx] { runSimulateSlump(*jopt, ctx); });

  auto lopt = std::make_shared<SimulateSlumpOptions>();
  lopt->scene = "lbox";
  lopt->bars = 3;
  auto* lb = sim->add_subcommand("lbox", "L-box test (EN 12350-10): t200, t400, level-off, H2/H1");
  addSlumpOptions(lb, lopt);
  lb->add_option("--bars", lopt->bars, "Bars across the opening: 2 (gaps 59 mm) or 3 (gaps 41 mm)")
      ->check(CLI::IsMember({2, 3}))
      ->capture_default_str();
  lb->add_option("--gate-speed", lopt->gate_speed_m_s, "Gate lifting speed in m/s (0: at once; default from data/sim/defaults.json)")
      ->check(CLI::NonNegativeNumber);
  lb->callback([lopt, &ctx] { runSimulateLBox(*lopt, ctx); });
}

void addSlumpOptions(CLI::App* cmd, const std::shared_ptr<SimulateSlumpOptions>& opt) {
  cmd->add_option("RECIPE", opt->recipe, "Reference mix id (mix1 ... mix8) or recipe file")->required();
  auto* np = cmd->add_option("--particles", opt->particles, "Number of particles (default: slump and J-ring 23581, L-box 59568; data/sim/defaults.json)")
                 ->check(CLI::Range(200, 5000000));
  cmd->add_option("--spacing-mm", opt->spacing_mm, "Particle spacing in mm (instead of --particles)")
      ->check(CLI::PositiveNumber)
      ->excludes(np);
  cmd->add_option("--until", opt->until_s, "Simulated time in s (default: until the flow stops or levels off, at most 30 s; L-box 15 s)")
      ->check(CLI::PositiveNumber);
  auto* ty = cmd->add_option("--tau-y", opt->tau_y_pa, "Yield stress in Pa")->check(CLI::NonNegativeNumber);
  cmd->add_option("--spread-mm", opt->spread_mm,
                  "Measured spread in mm: the yield stress from Roussel & Coussot's relation")
      ->check(CLI::Range(250.0, 1500.0))
      ->excludes(ty);
  cmd->add_flag("--recipe-tau-y", opt->recipe_tau_y, "Use the recipe's yield stress (the thesis's 200 Pa for the reference mixes)");
  cmd->add_option("--friction", opt->friction_n_s_m, "Wall friction coefficient in N s/m (default 0.55)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--friction-layer-mm", opt->friction_layer_mm,
                  "Thickness of the wall-friction layer in mm (slump and J-ring: on the plate, default from data/sim/defaults.json (30), calibrated on Mix 4; L-box: on the box, default none)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--seed", opt->seed, "Seed of the random particle generation")->capture_default_str();
  cmd->add_option("--generation", opt->generation, "Particle generation: lattice or random (as in the thesis)")
      ->check(CLI::IsMember({"lattice", "random"}))
      ->capture_default_str();
  cmd->add_flag("--json", opt->json, "JSON output");
  cmd->add_option("--csv", opt->csv, "Write the measured history (every 0.01 s) to this CSV file");
  auto* vtk = cmd->add_option("--vtk", opt->vtk_dir, "Write VTK snapshots (.vtp + .pvd) to this directory");
  cmd->add_option("--every", opt->every, "Steps between VTK snapshots")->check(CLI::PositiveNumber)->needs(vtk)->capture_default_str();
}

void runSimulateSlump(const SimulateSlumpOptions& o, const AppContext& ctx) {
  const SceneInputs in = loadSceneInputs(o, ctx);
  const LoadedRecipe& loaded = in.loaded;
  const nlohmann::json& defaults = in.defaults;

  sccmix::sim::SlumpParams p;
  p.density_kg_m3 = in.density_kg_m3;
  p.plastic_viscosity_pa_s = in.plastic_viscosity_pa_s;
  p.inverted = o.inverted;
  p.seed = o.seed;
  p.generation = o.generation;
  p.particles = o.particles.value_or(defaults.value("particles", 23581));
  if (o.spacing_mm) p.spacing_m = *o.spacing_mm * 1e-3;
  p.wall_friction_n_s_m = o.friction_n_s_m.value_or(defaults.value("wall_friction_n_s_m", 0.55));
  p.wall_friction_layer_m = 1e-3 * o.friction_layer_mm.value_or(defaults.value("wall_friction_layer_mm", 30.0));
  p.lift_speed_m_s = defaults.value("lift_speed_m_s", 0.15);
  p.cone_removal_height_m = 1e-3 * defaults.value("cone_removal_height_mm", 300.0);
  p.max_time_s = defaults.value("max_time_s", 30.0);
  p.stop_front_speed_m_s = 1e-3 * defaults.value("stop_front_speed_mm_s", 1.0);
  p.stop_window_s = defaults.value("stop_window_s", 2.0);
  p.late_front_speed_m_s = 1e-3 * defaults.value("late_front_speed_mm_s", 10.0);
  p.late_dt_max_s = defaults.value("late_time_step_max_s", 0.02);
  if (o.until_s) p.until_s = *o.until_s;
  const bool jring = o.scene == "jring";
  const nlohmann::json jringDefaults = defaults.value("jring", nlohmann::json::object());
  if (jring) {
    p.ring_bars = o.bars;
    p.ring_bar_diameter_m = 1e-3 * o.bar_diameter_mm;
    p.ring_diameter_m = 1e-3 * jringDefaults.value("ring_diameter_mm", 300.0);
    p.ring_bar_height_m = 1e-3 * jringDefaults.value("bar_height_mm", 100.0);
    p.ring_outside_offset_m = 1e-3 * jringDefaults.value("outside_offset_mm", 10.0);
  }
  std::string tauSource;
  p.yield_stress_pa = resolveYieldStress(o, loaded, p.density_kg_m3, defaults, tauSource);

  const auto r = runScene<sccmix::sim::SlumpResult>(ctx, o, "spread", [&](const auto& progress, const auto& snapshot) {
    return sccmix::sim::runSlumpTest(p, progress, snapshot);
  });
  if (r.cone_residue_pct > 1.0) {
    std::ostringstream w;
    w << r.cone_residue_pct << " % of the sample left with the cone (still hanging on it when it was taken away at "
      << (r.cone_removed_s ? *r.cone_removed_s : 0.0) << " s); the spread after that lacks it";
    printWarning(ctx, w.str());
  }
  if (!o.csv.empty()) {
    // volume_error_pct is empty where it is not measured (too few particles with a full support)
    std::ostringstream f;
    f << "time_s,spread_mm,diameter_x_mm,diameter_y_mm,max_speed_m_s,volume_error_pct\n";
    for (const auto& h : r.history) {
      f << h.time_s << ',' << 1e3 * h.spread_m << ',' << 1e3 * h.diameter_x_m << ',' << 1e3 * h.diameter_y_m << ','
        << h.max_speed_m_s << ',';
      if (!std::isnan(h.volume_error)) f << 100 * h.volume_error;
      f << '\n';
    }
    writeFileAtomically(o.csv, f.str());
  }
  nlohmann::ordered_json j;
  {
    j["recipe"] = loaded.recipe.id;
    j["t500_s"] = r.t500_s ? nlohmann::json(*r.t500_s) : nlohmann::json(nullptr);
    j["spread_mm"] = 1e3 * r.spread_m;
    j["final_spread_mm"] = r.final_spread_m ? nlohmann::json(1e3 * *r.final_spread_m) : nlohmann::json(nullptr);
    j["stopped"] = r.stopped;
    j["stop_time_s"] = r.stop_time_s ? nlohmann::json(*r.stop_time_s) : nlohmann::json(nullptr);
    j["simulated_time_s"] = r.simulated_time_s;
    j["wall_time_s"] = r.wall_time_s;
    j["particles"] = r.particles;
    j["spacing_mm"] = 1e3 * r.spacing_m;
    j["steps"] = r.steps;
    j["cone_removed_s"] = r.cone_removed_s ? nlohmann::json(*r.cone_removed_s) : nlohmann::json(nullptr);
    j["cone_residue_pct"] = r.cone_residue_pct;
    j["late_step_from_s"] = r.late_step_from_s ? nlohmann::json(*r.late_step_from_s) : nlohmann::json(nullptr);
    j["volume_error_pct"] = r.volume_error_pct;
    j["volume_error_time_s"] = r.volume_error_time_s;
    j["max_volume_error_pct"] = r.max_volume_error_pct;
    j["interrupted"] = r.interrupted;
    if (jring && r.jring) {
      // EN 12350-12: SF_J is spread_mm, t500J the time to 500 mm; P_J [2.3]
      const auto& m = *r.jring;
      j["t500j_s"] = j["t500_s"];
      j["blocking_step_mm"] = 1e3 * m.blocking_step_m;
      j["centre_height_mm"] = 1e3 * m.centre_height_m;
      j["outside_heights_mm"] = {1e3 * m.outside_height_m[0], 1e3 * m.outside_height_m[1], 1e3 * m.outside_height_m[2],
                                 1e3 * m.outside_height_m[3]};
      const auto pj = core::classify(loadClassRules(ctx), "PJ", 1e3 * m.blocking_step_m, o.bars);
      j["pj_class"] = pj ? nlohmann::json(*pj) : nlohmann::json(nullptr);
      // SF - SF_J: the slump spread given, or the database's last slump run of this recipe
      std::optional<double> sf = o.slump_spread_mm;
      std::string sfSource = sf ? "option" : "";
      if (!sf) {
        for (const auto& run : openProjectDatabase(ctx)->listSimulationRuns()) {
          if (run.scene != "slump") continue;
          const auto res = nlohmann::json::parse(run.results_json, nullptr, false);
          if (res.is_discarded() || res.value("recipe", std::string()) != loaded.recipe.id) continue;
          const auto& key = res.contains("final_spread_mm") && res["final_spread_mm"].is_number() ? "final_spread_mm" : "spread_mm";
          if (!res.contains(key) || !res[key].is_number()) continue;
          sf = res[key].get<double>();
          sfSource = "run:" + std::to_string(run.id);
        }
      }
      const nlohmann::json limits = jringDefaults.value("rating_limits_mm", nlohmann::json::array({25.0, 50.0}));
      j["slump_spread_mm"] = sf ? nlohmann::json(*sf) : nlohmann::json(nullptr);
      j["slump_spread_source"] = sf ? nlohmann::json(sfSource) : nlohmann::json(nullptr);
      j["sf_minus_sfj_mm"] = sf ? nlohmann::json(*sf - 1e3 * r.spread_m) : nlohmann::json(nullptr);
      j["blocking_rating"] = sf ? nlohmann::json(core::jringBlockingRating(*sf - 1e3 * r.spread_m, limits.at(0).get<double>(),
                                                                         limits.at(1).get<double>()))
                                : nlohmann::json(nullptr);
      j["bars"] = o.bars;
      j["bar_diameter_mm"] = o.bar_diameter_mm;
      j["ring_diameter_mm"] = 1e3 * p.ring_diameter_m;
      j["bar_height_mm"] = 1e3 * p.ring_bar_height_m;
    }
    j["timing"] = timingJson(r.stats, r.particles);
    putMaterial(j, p.density_kg_m3, p.plastic_viscosity_pa_s, p.yield_stress_pa, tauSource, p.wall_friction_n_s_m,
                p.wall_friction_layer_m);
    j["cone_removal_height_mm"] = 1e3 * p.cone_removal_height_m;
    j["late_front_speed_mm_s"] = 1e3 * p.late_front_speed_m_s;
    j["late_time_step_max_s"] = p.late_dt_max_s;
    j["inverted"] = p.inverted;
    j["seed"] = p.seed;
    j["generation"] = p.generation;
  }
  // Every run, finished or interrupted, goes into the project database.
  j["run_id"] = storeRun(ctx, o.scene, loaded, j,
                         {"density_kg_m3", "plastic_viscosity_pa_s", "yield_stress_pa", "yield_stress_source",
                          "wall_friction_n_s_m", "wall_friction_layer_mm", "cone_removal_height_mm",
                          "late_front_speed_mm_s", "late_time_step_max_s", "inverted", "seed", "generation",
                          "particles", "spacing_mm", "bars", "bar_diameter_mm"},
                         r.wall_time_s);
  if (o.json) {
    std::cout << j.dump(2) << "\n";
  } else {
    std::cout << (jring ? "J-ring flow of " : "Slump flow of ") << loaded.recipe.name << " (" << r.particles << " particles, "
              << r.steps << " steps, " << r.wall_time_s << " s wall time)\n";
    std::cout << "  density " << p.density_kg_m3 << " kg/m3, plastic viscosity " << p.plastic_viscosity_pa_s
              << " Pa s, yield stress " << p.yield_stress_pa << " Pa (" << tauSource << "), friction "
              << p.wall_friction_n_s_m << " N s/m\n";
    std::cout << "  t500 " << jsonOrNull(r.t500_s) << " s, spread " << 1e3 * r.spread_m << " mm at "
              << r.simulated_time_s << " s, final spread " << jsonOrNull(r.final_spread_m, 1e3) << " mm"
              << (r.stopped ? ", stopped at " + jsonOrNull(r.stop_time_s) + " s" : ", not stopped") << "\n";
    if (jring && j.contains("blocking_step_mm")) {
      std::cout << "  J-ring (" << o.bars << " bars of " << o.bar_diameter_mm << " mm): SF_J " << 1e3 * r.spread_m
                << " mm, blocking step P_J " << j["blocking_step_mm"].get<double>() << " mm, class "
                << (j["pj_class"].is_null() ? std::string("none") : j["pj_class"].get<std::string>()) << ", rating "
                << (j["blocking_rating"].is_null() ? std::string("n/a (no slump-flow spread; --slump-spread-mm)")
                                                   : j["blocking_rating"].get<std::string>())
                << "\n";
    }
    std::cout << "  volume error " << r.volume_error_pct << " % (at " << r.volume_error_time_s << " s; max "
              << r.max_volume_error_pct << " %)\n";
  }
  if (r.interrupted) throw core::CommandFailed("interrupted; results so far were written", core::ExitCode::Interrupted);
}

void runSimulateLBox(const SimulateSlumpOptions& o, const AppContext& ctx) {
  const SceneInputs in = loadSceneInputs(o, ctx);
  const LoadedRecipe& loaded = in.loaded;
  const nlohmann::json& defaults = in.defaults;
  const nlohmann::json lboxDefaults = defaults.value("lbox", nlohmann::json::object());

  sccmix::sim::LBoxParams p;
  p.density_kg_m3 = in.density_kg_m3;
  p.plastic_viscosity_pa_s = in.plastic_viscosity_pa_s;
  std::string tauSource;
  p.yield_stress_pa = resolveYieldStress(o, loaded, p.density_kg_m3, defaults, tauSource);
  p.seed = o.seed;
  p.generation = o.generation;
  p.particles = o.particles.value_or(lboxDefaults.value("particles", 59568));
  if (o.spacing_mm) p.spacing_m = *o.spacing_mm * 1e-3;
  p.wall_friction_n_s_m = o.friction_n_s_m.value_or(defaults.value("wall_friction_n_s_m", 0.55));
  p.wall_friction_layer_m = 1e-3 * o.friction_layer_mm.value_or(lboxDefaults.value("wall_friction_layer_mm", 0.0));
  p.bars = o.bars;
  p.bar_diameter_m = 1e-3 * lboxDefaults.value("bar_diameter_mm", 12.0);
  p.gate_speed_m_s = o.gate_speed_m_s.value_or(lboxDefaults.value("gate_speed_m_s", 0.0));
  p.fill_volume_m3 = 1e-6 * lboxDefaults.value("fill_volume_l", 12.9) * 1e3;
  p.leg_depth_m = 1e-3 * lboxDefaults.value("leg_depth_mm", 100.0);
  p.width_m = 1e-3 * lboxDefaults.value("width_mm", 200.0);
  p.leg_height_m = 1e-3 * lboxDefaults.value("leg_height_mm", 700.0);
  p.trough_length_m = 1e-3 * lboxDefaults.value("trough_length_mm", 700.0);
  p.opening_height_m = 1e-3 * lboxDefaults.value("opening_height_mm", 150.0);
  p.max_time_s = lboxDefaults.value("max_time_s", 15.0);
  p.level_speed_m_s = 1e-3 * lboxDefaults.value("level_speed_mm_s", 1.0);
  p.level_window_s = lboxDefaults.value("level_window_s", 1.0);
  p.depth_region_length_m = 1e-3 * lboxDefaults.value("depth_region_length_mm", 1e3 * p.depth_region_length_m);
  p.depth_wall_margin_spacings = lboxDefaults.value("depth_wall_margin_spacings", p.depth_wall_margin_spacings);
  p.late_time_step_max_s = lboxDefaults.value("late_time_step_max_s", p.late_time_step_max_s);
  p.late_a3 = lboxDefaults.value("late_a3", p.late_a3);
  p.late_isolated_neighbours = lboxDefaults.value("late_isolated_neighbours", p.late_isolated_neighbours);
  p.late_a1_isolated = lboxDefaults.value("late_a1_isolated", p.late_a1_isolated);
  if (o.until_s) p.until_s = *o.until_s;

  const auto r = runScene<sccmix::sim::LBoxResult>(ctx, o, "front", [&](const auto& progress, const auto& snapshot) {
    return sccmix::sim::runLBoxTest(p, progress, snapshot);
  });
  if (!o.csv.empty()) {
    std::ostringstream f;
    f << "time_s,front_mm,h1_mm,h2_mm,max_speed_m_s\n";
    for (const auto& h : r.history)
      f << h.time_s << ',' << 1e3 * h.front_m << ',' << 1e3 * h.h1_m << ',' << 1e3 * h.h2_m << ',' << h.max_speed_m_s
        << '\n';
    writeFileAtomically(o.csv, f.str());
  }
  auto optJson = [](const std::optional<double>& v) { return v ? nlohmann::json(*v) : nlohmann::json(nullptr); };
  nlohmann::ordered_json j;
  j["recipe"] = loaded.recipe.id;
  j["t200_s"] = optJson(r.t200_s);
  j["t400_s"] = optJson(r.t400_s);
  j["level_off_s"] = optJson(r.level_off_s);
  j["passing_ratio"] = r.passing_ratio;
  j["h1_mm"] = 1e3 * r.h1_m;
  j["h2_mm"] = 1e3 * r.h2_m;
  const auto pl = core::classify(loadClassRules(ctx), "PL", r.passing_ratio, o.bars);
  j["pl_class"] = pl ? nlohmann::json(*pl) : nlohmann::json(nullptr);
  j["front_mm"] = 1e3 * r.front_m;
  j["late_step_from_s"] = optJson(r.late_step_from_s);
  j["behind_bars_pct"] = r.behind_bars_pct;
  j["simulated_time_s"] = r.simulated_time_s;
  j["wall_time_s"] = r.wall_time_s;
  j["particles"] = r.particles;
  j["spacing_mm"] = 1e3 * r.spacing_m;
  j["steps"] = r.steps;
  j["interrupted"] = r.interrupted;
  j["timing"] = timingJson(r.stats, r.particles);
  putMaterial(j, p.density_kg_m3, p.plastic_viscosity_pa_s, p.yield_stress_pa, tauSource, p.wall_friction_n_s_m,
              p.wall_friction_layer_m);
  j["bars"] = p.bars;
  j["bar_diameter_mm"] = 1e3 * p.bar_diameter_m;
  j["gate_speed_m_s"] = p.gate_speed_m_s;
  j["fill_volume_l"] = 1e3 * r.fill_volume_m3;
  j["depth_region_length_mm"] = 1e3 * r.depth_region_length_m;  // where H1 and H2 were read
  j["depth_wall_margin_mm"] = 1e3 * r.depth_wall_margin_m;
  j["seed"] = p.seed;
  j["generation"] = p.generation;
  j["run_id"] = storeRun(ctx, "lbox", loaded, j,
                         {"density_kg_m3", "plastic_viscosity_pa_s", "yield_stress_pa", "yield_stress_source",
                          "wall_friction_n_s_m", "wall_friction_layer_mm", "bars", "bar_diameter_mm", "gate_speed_m_s",
                          "fill_volume_l", "seed", "generation", "particles", "spacing_mm"},
                         r.wall_time_s);
  if (o.json) {
    std::cout << j.dump(2) << "\n";
  } else {
    std::cout << "L-box flow of " << loaded.recipe.name << " (" << r.particles << " particles, " << o.bars
              << " bars, " << r.steps << " steps, " << r.wall_time_s << " s wall time)\n";
    std::cout << "  t200 " << jsonOrNull(r.t200_s) << " s, t400 " << jsonOrNull(r.t400_s) << " s, level-off "
              << jsonOrNull(r.level_off_s) << " s\n";
    std::cout << "  H1 " << 1e3 * r.h1_m << " mm, H2 " << 1e3 * r.h2_m << " mm, PL = H2/H1 " << r.passing_ratio
              << " (" << (pl ? *pl : std::string("no PL class")) << "), " << r.behind_bars_pct
              << " % of the sample behind the bars\n";
  }
  if (r.interrupted) throw core::CommandFailed("interrupted; results so far were written", core::ExitCode::Interrupted);
}

}  // namespace app
