#pragma once
// The runs of a `tables build` on several workers (--jobs N): N runs at once, each worker with
// its share of the OpenMP threads, each run stored in the project database as it finishes
// (one connection, used by one worker at a time), the progress lines with the runs done and
// the build's ETA, and a stop (SIGINT, SIGTERM, a worker's error) that keeps every finished
// run and stops the others at their next sample, their checkpoints kept. The engine's results
// do not depend on its thread count, and the table is assembled from the runs in the plan's
// order, so the table does not depend on N.
#include <cstddef>
#include <cstdint>
#include <functional>
#include <nlohmann/json.hpp>
#include <vector>

#include "AppContext.h"
#include "Database.h"
#include "TableBuild.h"
#include "TablesCommand.h"

namespace sccmix::app {

/// The largest --jobs: far more workers than cores only divides the cores finer.
inline constexpr int kMaxTableJobs = 64;

/// The OpenMP threads each of `workers` workers takes: max(1, omp_get_max_threads() / workers)
/// of the calling thread.
int threadsPerWorker(int workers);

/// Calls work(worker) for worker = 0 .. workers - 1 on as many threads at once, each of which
/// sets its own OpenMP thread count to threadsPerWorker(workers) (omp_set_num_threads acts on
/// the calling thread only) before it calls work. One worker runs on the calling thread, whose
/// thread count is left as it is. Waits for every worker and rethrows the first exception that
/// one threw.
void runOnWorkers(int workers, const std::function<void(int worker)>& work);

/// The runs of the plan, as a build fills them in (indices as the plan's).
struct TableBuildRuns {
  std::vector<nlohmann::json> results;
  std::vector<std::int64_t> ids;
  std::vector<double> walls;
};

/// What the workers did.
struct TableBuildOutcome {
  int ran = 0;                       ///< runs run and stored now
  int resumed = 0;                   ///< of them or the stopped ones: from a checkpoint
  int workers = 0;                   ///< started: min(--jobs, runs to run)
  int threads_per_worker = 0;        ///< OpenMP threads of each
  std::vector<std::size_t> stopped;  ///< runs started but not finished (plan indices)
};

/// Runs the runs `pending` (plan indices, in order) of `runs` on min(o.jobs, pending) workers,
/// each taking the next pending run when it is free, and stores each finished run in db with
/// its id and wall time in `into`. `stored` runs (the plan's already stored ones) count as
/// done in the progress lines. A stop signal makes every worker stop its run and take no
/// other; the outcome then lists the runs stopped. Rethrows the first error of a run after
/// every worker has stopped.
TableBuildOutcome runPendingTableRuns(const TablesCommandOptions& o, const AppContext& ctx,
                                      const TableFamily& f, const std::vector<TableRun>& runs,
                                      const std::vector<std::size_t>& pending, std::size_t stored,
                                      Database& db, TableBuildRuns& into);

}  // namespace sccmix::app
