#pragma once
// The JSON API of `sccmix serve`, one registration function per area (docs/serve.md, "API").
// Every handler calls the functions the CLI's commands call and answers with their JSON keys.
#include <httplib.h>

#include "serve/ApiSupport.h"

namespace sccmix::app::serve {

/// /api/materials, /api/mixes, /api/recipe/evaluate, /api/viscosity, /api/recipe/export,
/// /api/recipes (save).
void addRecipeApi(httplib::Server& server, const ServeContext& ctx);
/// /api/design, /api/mix-table.
void addDesignApi(httplib::Server& server, const ServeContext& ctx);
/// /api/simulations (start, list, status, cancel).
void addSimulationApi(httplib::Server& server, const ServeContext& ctx);
/// /api/project (recipes, designs, runs, tables: list, show, delete, export), /api/report.
void addProjectApi(httplib::Server& server, const ServeContext& ctx);

}  // namespace sccmix::app::serve
