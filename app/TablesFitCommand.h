#pragma once
// `sccmix tables fit NAME [NAME...] [--model gp|quadratic|monotone|both|all] [--json]`: fits
// the flow-time surrogates (core/FlowTimeSurrogate.h) to the rows of the tables (each a table
// of the project database, else data/tables/NAME.json, else a file) and reports, per model
// and output, the rows used, the leave-one-out errors (RMS and max, in s and % of the row's
// time) and the hyperparameters or coefficients. "both": gp and quadratic; "all": also
// monotone where it applies (one table of one family). Deterministic (seeded starts).
#include <CLI/CLI.hpp>
#include <string>
#include <vector>

#include "AppContext.h"

namespace sccmix::app {

struct TablesFitOptions {
  std::vector<std::string> tables;
  std::string model = "both";
  bool json = false;
};

/// Adds `fit` to the `tables` subcommand.
void setupTablesFitCommand(CLI::App& tables, AppContext& ctx);
void runTablesFit(const TablesFitOptions& options, const AppContext& ctx);

}  // namespace sccmix::app
