// sccmix: proportioning and flow simulation of self-compacting concrete.
// main() parses once, runs the chosen subcommand, and maps every error to an
// exit code with one clear message:
//   0 ok, 1 input error (a field breaks a limit), 2 usage or syntax error,
//   3 file error (also a failed write to standard output), 4 infeasible or
//   not converged, 130 interrupted (SIGINT), 143 terminated (SIGTERM),
//   70 internal.
#include <CLI/CLI.hpp>
#include <iostream>
#include <string>
#include <vector>

#include "AppContext.h"
#include "Commands.h"
#include "JsonFile.h"
#include "core/Errors.h"

#ifndef SCCMIX_VERSION
#define SCCMIX_VERSION "0.0.0"
#endif

int main(int argc, char** argv) {
  CLI::App cli{"sccmix " SCCMIX_VERSION
               " - proportion self-compacting concrete by computation: plastic viscosity, "
               "mix design, and 3D SPH simulation of the slump-flow, L-box and J-ring tests"};
  sccmix::app::AppContext ctx;
  ctx.setCommandLine(std::vector<std::string>(argv + 1, argv + argc));
  sccmix::app::setupCommands(cli, ctx);

  using sccmix::core::ExitCode;
  try {
    cli.parse(argc, argv);
    sccmix::app::checkStandardOutput();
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
