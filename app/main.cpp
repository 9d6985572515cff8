// sccmix: proportioning and flow simulation of self-compacting concrete.
// main() parses once, runs the chosen subcommand, and maps every error to an
// exit code with one clear message:
//   0 ok, 1 input error (a field breaks a limit), 2 usage or syntax error,
//   3 file error, 4 infeasible or not converged, 130 interrupted, 70 internal.
#include <CLI/CLI.hpp>
#include <iostream>

#include "AppContext.h"
#include "Commands.h"
#include "core/Errors.h"

#ifndef SCCMIX_VERSION
#define SCCMIX_VERSION "0.0.0"
#endif

int main(int argc, char** argv) {
  CLI::App cli{"sccmix " SCCMIX_VERSION
               " - proportion self-compacting concrete by computation: plastic viscosity, "
               "mix design, and 3D SPH simulation of the slump-flow, L-box and J-ring tests"};
  cli.set_version_flag("--version", std::string("sccmix ") + SCCMIX_VERSION);
  cli.require_subcommand(1);
  // Global options (--db, --data-dir, -q) may also follow the subcommand.
  cli.fallthrough();
  sccmix::app::AppContext ctx;
  sccmix::app::GlobalOptions& global = ctx.parsedOptions();
  cli.add_option("--data-dir", global.data_dir,
                 "Directory with materials.json, mixes/, grades.json ... (default: "
                 "$SCCMIX_DATA_DIR, else the installed data)");
  cli.add_option("--db", global.db_path,
                 "Project database (default: $SCCMIX_DB, else ./sccmix.db)");
  cli.add_flag("-q,--quiet", global.quiet, "No warnings or progress on stderr");
  // Subcommands run from CLI11 callbacks after parsing, when `global` is filled;
  // each gets the one context explicitly.
  sccmix::app::setupRecipeCommand(cli, ctx);
  sccmix::app::setupViscosityCommand(cli, ctx);
  sccmix::app::setupDbCommand(cli, ctx);
  sccmix::app::setupExportCommand(cli, ctx);
  sccmix::app::setupProportionCommand(cli, ctx);
  sccmix::app::setupDesignCommand(cli, ctx);
  sccmix::app::setupMixTableCommand(cli, ctx);
  sccmix::app::setupSimulateCommand(cli, ctx);
  sccmix::app::setupStrengthCommand(cli, ctx);
  sccmix::app::setupReportCommand(cli, ctx);

  using sccmix::core::ExitCode;
  try {
    cli.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // --help and --version exit 0; every other parse error is a usage error.
    return cli.exit(e) == 0 ? static_cast<int>(ExitCode::Ok) : static_cast<int>(ExitCode::Usage);
  } catch (const sccmix::core::Error& e) {
    std::cerr << "sccmix: " << e.prefix() << e.what() << "\n";
    return e.exitCode();
  } catch (const std::exception& e) {
    std::cerr << "sccmix: internal error: " << e.what() << "\n";
    return static_cast<int>(ExitCode::Internal);
  }
  return 0;
}
