#pragma once
// `sccmix report ITEM... --html FILE [--title TEXT]`
//
// One self-contained HTML file (no network, no external files; inline SVG;
// laid out for A4) of the items, in order (app/report/):
//   recipe  (mixN, a recipe file, recipe:N, design:N:K): composition (table and
//           stacked bar by volume), the viscosity steps (bar chart), strength and
//           EN 206 classes, predicted flow times on the correlation curves of the
//           database's default table with the paste model's uncertainty;
//   design  (design:N, or a `design --json` / `--out DIR/design.json` file): its
//           header (target, interpolation, provenance) and the same for all its
//           mixes side by side;
//   run     (run:N, stored by `simulate`): its figures, spread or front against
//           time, the L-box depths, height profiles, top and side views of the
//           particles the run stored, fibre orientation distributions when present;
//   mix table (a `mix-table --format json` file): every grade as a design.
// IDs resolve as in `db show` and `export` (DbCommand.h). Every figure's
// caption says what was computed and by which command; the footer names this
// command and the version. The file is written atomically.
#include <CLI/CLI.hpp>
#include <string>
#include <vector>

#include "AppContext.h"
#include "FlowSource.h"

namespace sccmix::app {

struct ReportCommandOptions {
  std::vector<std::string> items;
  std::string html;
  std::string title;
  FlowSourceOptions flow;  ///< --table, --model: the flow times' source, as the design's
};

/// The report's HTML text (for tests; runReport writes it).
std::string reportHtml(const ReportCommandOptions& options, const AppContext& ctx);

void setupReportCommand(CLI::App& parent, AppContext& ctx);
void runReport(const ReportCommandOptions& options, const AppContext& ctx);

}  // namespace sccmix::app
