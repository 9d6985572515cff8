#pragma once
// What every subcommand shares: the global options, where data/ is, the
// material library and the paste model read from it, the database path.
// main() owns the one AppContext and hands it to every subcommand; what it
// reads is loaded lazily, once.
#include <memory>
#include <string>
#include <utility>

#include "core/Errors.h"
#include "core/Materials.h"
#include "core/PasteViscosity.h"

namespace sccmix::app {

struct GlobalOptions {
  std::string data_dir;  ///< empty: $SCCMIX_DATA_DIR, then the built-in default
  std::string db_path;   ///< empty: $SCCMIX_DB, then ./sccmix.db
  bool quiet = false;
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

 private:
  GlobalOptions options_;
  mutable std::string dataDir_;
  mutable std::unique_ptr<core::MaterialLibrary> materials_;
  mutable std::unique_ptr<core::PasteViscosityModel> pasteModel_;
  mutable bool pasteModelLoaded_ = false;
};

}  // namespace sccmix::app
