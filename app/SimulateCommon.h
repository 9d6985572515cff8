#pragma once
// What the `simulate` subcommands share: the options every scene takes, the recipe's
// material and the yield stress, the run with its progress display, Ctrl-C and VTK snapshots,
// the JSON and text helpers, and storing the run in the project database.
#include <CLI/CLI.hpp>
#include <cstdint>
#include <functional>
#include <initializer_list>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "AppContext.h"
#include "RecipeFile.h"
#include "sim/scenes/Scene.h"

namespace sccmix::app {

/// The options every `simulate` subcommand takes; those unset leave the scene's defaults
/// (data/sim/defaults.json, SimDefaults.h).
struct SceneOptions {
  std::string recipe;
  std::optional<int> particles;
  std::optional<double> spacing_mm;
  std::optional<double> until_s;
  std::optional<double> tau_y_pa;
  std::optional<double> spread_mm;
  bool recipe_tau_y = false;
  std::optional<double> friction_n_s_m;
  std::optional<double> friction_layer_mm;
  std::optional<std::uint64_t> seed;
  std::optional<std::string> generation;
  bool json = false;
  std::string csv;
  std::string vtk_dir;
  int every = 50;  ///< steps between VTK snapshots
};

/// How the help texts of one scene's options read.
struct SceneHelp {
  /// The scene's defaults; nullptr: the help texts say "from data/sim/defaults.json".
  const sccmix::sim::SceneParams* defaults = nullptr;
  std::string end;         ///< what ends a run without --until: "the flow stops"
  std::string layerWhere;  ///< where the friction layer lies: "on the plate"
  std::string layerNote;   ///< after the layer's default, e.g. ", calibrated on Mix 4"
};

/// "default X" from a scene's defaults, or "default from data/sim/defaults.json" without them.
std::string helpDefault(bool known, const std::string& value);

/// Adds the options of SceneOptions to cmd.
void addSceneOptions(CLI::App& cmd, SceneOptions& o, const SceneHelp& help);

/// What every scene takes from the recipe: the recipe, its fresh density and its plastic
/// viscosity by core's model (the context's paste model).
struct SceneInputs {
  LoadedRecipe loaded;
  double density_kg_m3 = 0;
  double plastic_viscosity_pa_s = 0;
};

/// Loads the recipe (its warnings printed) and derives the material.
SceneInputs loadSceneInputs(const std::string& recipe, const AppContext& ctx);

/// Sets p's material (the recipe's density and plastic viscosity, the yield stress from
/// --tau-y, --spread-mm by Roussel and Coussot's relation for a cone of coneVolume_m3, the
/// recipe with --recipe-tau-y, else p's default) and the options of SceneOptions that are set.
/// Returns where the yield stress came from: option, roussel-coussot, recipe or default.
std::string applySceneOptions(const SceneOptions& o, const SceneInputs& in, double coneVolume_m3,
                              sccmix::sim::SceneParams& p);

/// A scene's run: calls the scene's run function with these callbacks.
using SceneRun =
    std::function<void(const sccmix::sim::ProgressCallback&, const sccmix::sim::SnapshotCallback&)>;

/// Runs with the progress display on stderr (`what` names the measured length), Ctrl-C ending
/// the run cleanly with what it has, and the VTK snapshots of o (files named after `scene`).
void runWithDisplay(const AppContext& ctx, const SceneOptions& o, const std::string& scene,
                    const char* what, const SceneRun& run);

/// null, or scale * v.
nlohmann::json optionalJson(const std::optional<double>& v, double scale = 1.0);
nlohmann::json optionalJson(const std::optional<std::string>& v);
/// "null", or v * scale as a stream writes it (for the text output).
std::string optionalText(const std::optional<double>& v, double scale = 1.0);

/// The run's common figures: simulated_time_s, wall_time_s, particles, spacing_mm, steps.
void putRunFigures(nlohmann::ordered_json& j, const sccmix::sim::RunResult& r);
/// The solver's cost split and iterations per step (SolverStats), as "timing".
nlohmann::ordered_json timingJson(const sccmix::sim::SolverStats& st, int particles);
/// The material and the walls' friction, with their units.
void putMaterial(nlohmann::ordered_json& j, const sccmix::sim::SceneParams& p,
                 const std::string& yieldStressSource);

/// Stores the run (finished or interrupted) in the project database with the parameters
/// j has of parameterKeys; returns "run:ID". The keys of `stored` (histories, the last
/// particles: what `sccmix report` draws) go into the stored results only, not into j.
std::string storeRun(const AppContext& ctx, const std::string& scene, const LoadedRecipe& loaded,
                     const nlohmann::ordered_json& j,
                     std::initializer_list<const char*> parameterKeys, double wall_s,
                     const nlohmann::ordered_json& stored = nlohmann::ordered_json::object());

/// The fluid particles of the last step a snapshot callback saw, for the report: every k-th
/// by original index so that at most kMaxParticles are kept; positions in mm, speeds in m/s.
class ParticleKeeper {
 public:
  static constexpr int kMaxParticles = 4000;
  /// A snapshot callback that keeps the step's particles, then calls `inner` (if any).
  sccmix::sim::SnapshotCallback wrap(const sccmix::sim::SnapshotCallback& inner);
  /// {"stored", "total", "time_s", "x_mm": [[x, y, z], ...], "speed_m_s": [...]} in
  /// original order; null before any step.
  nlohmann::ordered_json json() const;

 private:
  struct Kept {
    int id;
    float x, y, z, speed;
  };
  std::vector<Kept> kept_;
  int total_ = 0;
  double time_s_ = 0;
};

/// Throws core::CommandFailed (exit 130) if the run was interrupted (after its output).
void throwIfInterrupted(const sccmix::sim::RunResult& r);

}  // namespace sccmix::app
