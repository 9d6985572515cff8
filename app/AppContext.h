#pragma once
// What every subcommand shares: the global options, where data/ is, the
// material library and the paste model read from it, the database path.
// main() owns the one AppContext and hands it to every subcommand; what it
// reads is loaded lazily, once.
#include <cstdint>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

#include "core/Errors.h"
#include "core/Materials.h"
#include "core/PasteViscosity.h"

namespace sccmix::app {

struct GlobalOptions {
  std::string data_dir;  ///< empty: $SCCMIX_DATA_DIR, then the built-in default
  std::string db_path;   ///< empty: $SCCMIX_DB, then ./sccmix.db
  bool quiet = false;
};

/// A run that `simulate resume` continues: what its checkpoint holds beyond the command line.
struct ResumedRun {
  std::string state;           ///< the run's state (sim::RunCheckpoints::resume_state)
  nlohmann::json recipe;       ///< the recipe as the run read it
  std::int64_t run_id = 0;     ///< the run's row in the project database
  double time_s = 0;           ///< simulated time of the checkpoint
  std::string checkpoint_dir;  ///< where its checkpoints are written
};

class AppContext {
 public:
  explicit AppContext(GlobalOptions options = {}) : options_(std::move(options)) {}

  const GlobalOptions& options() const { return options_; }
  /// For the argument parser, which fills the options before any command runs
  /// (nothing is read from them before then).
  GlobalOptions& parsedOptions() { return options_; }
  /// The data directory in use (resolved once).
  const std::string& dataDir() const;
  /// The project database path in use.
  std::string dbPath() const;
  const core::MaterialLibrary& materials() const;
  /// The paste model of data/paste_model.json; nullptr when it says "none".
  const core::PasteViscosityModel* pasteModel() const;

  /// The command line after the program name (a checkpoint records a run's, to continue it).
  void setCommandLine(std::vector<std::string> args) { commandLine_ = std::move(args); }
  const std::vector<std::string>& commandLine() const { return commandLine_; }
  /// Set while `simulate resume` runs a checkpointed run's command line again.
  void setResumedRun(std::shared_ptr<const ResumedRun> run) { resumed_ = std::move(run); }
  const ResumedRun* resumedRun() const { return resumed_.get(); }

 private:
  std::vector<std::string> commandLine_;
  std::shared_ptr<const ResumedRun> resumed_;
  GlobalOptions options_;
  mutable std::string dataDir_;
  mutable std::unique_ptr<core::MaterialLibrary> materials_;
  mutable std::unique_ptr<core::PasteViscosityModel> pasteModel_;
  mutable bool pasteModelLoaded_ = false;
};

}  // namespace sccmix::app
