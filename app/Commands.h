#pragma once
// The registry of subcommands: each is one file pair (XCommand.h/.cpp) with
// an options struct, setupX (declares flags, validators) and runX (calls one
// library function). main() calls every setup function listed here.
#include <CLI/CLI.hpp>

namespace app {

void setupRecipeCommand(CLI::App& parent);     // recipe show
void setupViscosityCommand(CLI::App& parent);  // viscosity
void setupDbCommand(CLI::App& parent);         // db list|show|export|import
void setupExportCommand(CLI::App& parent);     // export
void setupProportionCommand(CLI::App& parent); // proportion
void setupDesignCommand(CLI::App& parent);     // design
void setupMixTableCommand(CLI::App& parent);   // mix-table
void setupSimulateCommand(CLI::App& parent);   // simulate slump

}  // namespace app
