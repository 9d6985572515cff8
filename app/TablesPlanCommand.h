#pragma once
// `sccmix tables plan|run|merge`: a table build split into independent runs, for a batch
// scheduler (scripts/slurm/build-tables.sbatch).
//
//   tables plan NAME [the options of tables build] --out plan.json
//     writes the plan: the build's options (the family's density and yield stress resolved)
//     and its tasks, one per run, each with its key (format sccmix.table-plan/1);
//   tables run plan.json --task K [--db run-K.db]
//     runs task K (0-based; a Slurm array's $SLURM_ARRAY_TASK_ID) into the database given,
//     from its checkpoint (DB.tables/KEY/) if one is there; a task whose key is stored there
//     is not run again. The plan's keys must be the ones this sccmix computes from the plan's
//     options (the same engine version and data/sim/defaults.json), else exit 3;
//   tables merge NAME DB... [--db project.db]
//     copies the runs of table NAME from the task databases into the project database (a run
//     already there by its key is not copied twice) and stores the table, as `tables build`
//     would have: the same columns, to the bit. Every task of the plan must be in one of the
//     databases given (or the project database), else exit 3 naming the missing tasks.
//
// SQLite over a network file system is not safe in WAL mode: each task writes its own local
// database, and only the merge writes the project database.
#include <CLI/CLI.hpp>

#include "AppContext.h"

namespace sccmix::app {

/// Adds plan, run and merge to the `tables` subcommand.
void setupTablesPlanCommands(CLI::App& tables, AppContext& ctx);

}  // namespace sccmix::app
