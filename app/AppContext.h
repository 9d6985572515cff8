#pragma once
// What every subcommand shares: where data/ is, the material library and the
// paste model read from it, the database path. Loaded lazily, once.
#include <memory>
#include <stdexcept>
#include <string>

#include "core/Materials.h"
#include "core/PasteViscosity.h"

namespace app {

/// An error at the application edge (files, arguments): exit code 2.
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A file that cannot be read or written: exit code 3.
class FileError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct GlobalOptions {
  std::string data_dir;  ///< empty: $SCCMIX_DATA_DIR, then the built-in default
  std::string db_path;   ///< empty: $SCCMIX_DB, then ./sccmix.db
  bool quiet = false;
};

class AppContext {
 public:
  explicit AppContext(GlobalOptions options) : options_(std::move(options)) {}

  const GlobalOptions& options() const { return options_; }
  /// The data directory in use (resolved once).
  const std::string& dataDir() const;
  /// The project database path in use.
  std::string dbPath() const;
  const core::MaterialLibrary& materials() const;
  /// The paste model of data/paste_model.json; nullptr when it says "none".
  const core::PasteViscosityModel* pasteModel() const;

 private:
  GlobalOptions options_;
  mutable std::string data_dir_;
  mutable std::unique_ptr<core::MaterialLibrary> materials_;
  mutable std::unique_ptr<core::PasteViscosityModel> paste_model_;
  mutable bool paste_model_loaded_ = false;
};

/// The process-wide context, built on first use from the global options that
/// main registered (filled by the argument parser by then).
AppContext& context();
void setGlobalOptions(const GlobalOptions* options);

}  // namespace app
