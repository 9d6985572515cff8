#pragma once
// What the `simulate` subcommands share: the options every scene takes, the recipe's
// material and the yield stress, the run with its progress display, Ctrl-C and VTK snapshots,
// the JSON and text helpers, and storing the run in the project database.
#include <CLI/CLI.hpp>
#include <csignal>
#include <cstdint>
#include <functional>
#include <initializer_list>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "AppContext.h"
#include "RecipeFile.h"
#include "SimulateInclusions.h"
#include "sim/scenes/Scene.h"

namespace sccmix::app {

/// The options every `simulate` subcommand takes; those unset leave the scene's defaults
/// (data/sim/defaults.json, SimDefaults.h).
struct SceneOptions {
  std::string recipe;
  std::optional<int> particles;
  std::optional<double> spacing_mm;
  std::optional<double> until_s;
  /// slump flow: the run ends once the spread reaches this, mm (e.g. 500 for t500 alone)
  std::optional<double> end_spread_mm;
  std::optional<double> tau_y_pa;
  std::optional<double> spread_mm;
  bool recipe_tau_y = false;
  std::optional<double> friction_n_s_m;
  std::optional<double> friction_layer_mm;
  std::optional<std::string> wall_law;  ///< "friction", "no-slip" or "free-slip"
  std::optional<std::uint64_t> seed;
  std::optional<std::string> generation;
  bool json = false;
  std::string csv;
  std::string vtk_dir;
  int every = 50;                            ///< steps between VTK snapshots
  std::optional<double> checkpoint_every_s;  ///< simulated s between checkpoints
  std::string checkpoint_dir;                ///< where the checkpoint is kept; empty: none
  InclusionOptions inclusions;               ///< aggregates and fibres as particles
};

/// Simulated time between checkpoints when only --checkpoint-dir is given, s: at the default
/// resolution a slump-flow second costs about 10 s of wall time, a checkpoint a few
/// milliseconds.
inline constexpr double kDefaultCheckpointEvery_s = 1.0;

/// Catches SIGINT and SIGTERM while it lives (stopSignal() then says which came) and restores
/// the previous handlers when it goes out of scope.
class StopSignals {
 public:
  StopSignals();
  ~StopSignals();
  StopSignals(const StopSignals&) = delete;
  StopSignals& operator=(const StopSignals&) = delete;

 private:
  void (*int_)(int) = SIG_DFL;
  void (*term_)(int) = SIG_DFL;
};

/// The signal that asked the running work to stop (SIGINT, SIGTERM), 0 while none has.
int stopSignal();

/// How the help texts of one scene's options read.
struct SceneHelp {
  /// The scene's defaults; nullptr: the help texts say "from data/sim/defaults.json".
  const sccmix::sim::SceneParams* defaults = nullptr;
  std::string end;         ///< what ends a run without --until: "the flow stops"
  std::string layerWhere;  ///< where the friction layer lies: "on the plate"
  std::string layerNote;   ///< after the layer's default, e.g. ", calibrated on Mix 4"
  std::string wallsWhere;  ///< the walls --wall-law sets: "plate"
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
  const AppContext* ctx = nullptr;  ///< what loaded it (the data files of the inclusions)
  InclusionSetup inclusions;        ///< set by applySceneOptions
};

/// Loads the recipe (its warnings printed) and derives the material.
SceneInputs loadSceneInputs(const std::string& recipe, const AppContext& ctx);

/// Sets p's material (the recipe's density and plastic viscosity, the yield stress from
/// --tau-y, --spread-mm by Roussel and Coussot's relation for a cone of coneVolume_m3, the
/// recipe with --recipe-tau-y, else p's default) and the options of SceneOptions that are set,
/// and the inclusions (in.inclusions; with aggregates the continuum is the carrier).
/// Returns where the yield stress came from: option, roussel-coussot, recipe or default.
std::string applySceneOptions(const SceneOptions& o, SceneInputs& in, double coneVolume_m3,
                              sccmix::sim::SceneParams& p);

/// A scene's run: calls the scene's run function with these callbacks and checkpoints.
using SceneRun =
    std::function<void(const sccmix::sim::ProgressCallback&, const sccmix::sim::SnapshotCallback&,
                       const sccmix::sim::RunCheckpoints&)>;

/// What a run writes besides standard output: the VTK series (--vtk) and the CSV history
/// (--csv). Their paths are checked before the run starts; the .pvd and the CSV are written
/// after the run is stored, so that a failed write never loses a run.
struct RunOutputs {
  std::string vtk_dir;
  std::string pvd_name;                                ///< "<scene>.pvd"
  std::vector<std::pair<double, std::string>> frames;  ///< (time, .vtp file) written
  std::string vtk_error;  ///< the first snapshot that could not be written; later ones skipped
  /// With checkpoints: the run's row, stored when it starts (or the resumed run's), and
  /// where its checkpoint is.
  std::optional<std::int64_t> run_id;
  std::string checkpoint_dir;

  /// Writes the .pvd (with --vtk) and the CSV text to csvPath (if not empty). Throws
  /// core::FileError naming the stored run (runId) if a file, or a snapshot, failed.
  void write(const std::string& runId, const std::string& csvPath,
             const std::string& csvText) const;
};

/// Runs with the progress display on stderr (`what` names the measured length), Ctrl-C
/// (SIGINT) or SIGTERM ending the run cleanly with what it has, and the VTK snapshots of o
/// (files named after `scene`), and the checkpoints of o (a run that checkpoints is stored
/// when it starts, so that a resumed run is the same run). The output paths of o are checked
/// first (core::FileError); a scene that refuses its parameters (std::invalid_argument) is an
/// input error (exit 1). A run of `simulate resume` (ctx.resumedRun()) starts from its
/// checkpoint.
RunOutputs runWithDisplay(const AppContext& ctx, const SceneOptions& o, const SceneInputs& in,
                          const std::string& scene, const char* what, const SceneRun& run);

/// null, or scale * v.
nlohmann::json optionalJson(const std::optional<double>& v, double scale = 1.0);
nlohmann::json optionalJson(const std::optional<std::string>& v);
/// For the text output: "—" (not measured), or v * scale as a stream writes it, then unit.
std::string optionalText(const std::optional<double>& v, double scale = 1.0,
                         const std::string& unit = "");

/// The run's common figures: simulated_time_s, wall_time_s, particles, spacing_mm, steps.
void putRunFigures(nlohmann::ordered_json& j, const sccmix::sim::RunResult& r);
/// The solver's cost split and iterations per step (SolverStats), as "timing".
nlohmann::ordered_json timingJson(const sccmix::sim::SolverStats& st, int particles);
/// The material and the walls' friction, with their units.
void putMaterial(nlohmann::ordered_json& j, const sccmix::sim::SceneParams& p,
                 const std::string& yieldStressSource);

/// Stores the run (finished or interrupted) in the project database with the parameters
/// j has of parameterKeys (in the row of outputs.run_id when the run checkpoints); returns
/// "run:ID". The keys of `stored` (histories, the last particles: what `sccmix report` draws)
/// go into the stored results only, not into j.
std::string storeRun(const AppContext& ctx, const std::string& scene, const LoadedRecipe& loaded,
                     const nlohmann::ordered_json& j,
                     std::initializer_list<const char*> parameterKeys, double wall_s,
                     const RunOutputs& outputs,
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

/// Throws core::CommandFailed (exit 130 after SIGINT, 143 after SIGTERM) if the run was
/// interrupted (after its output); runId names where it is stored.
void throwIfInterrupted(const sccmix::sim::RunResult& r, const std::string& runId);

}  // namespace sccmix::app
