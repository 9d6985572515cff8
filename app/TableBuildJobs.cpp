#include "TableBuildJobs.h"

#include <omp.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>

#include "Checkpoint.h"
#include "SimulateCommon.h"
#include "core/Errors.h"

namespace sccmix::app {

namespace fs = std::filesystem;
using nlohmann::json;
using Clock = std::chrono::steady_clock;

int threadsPerWorker(int workers) {
  return std::max(1, omp_get_max_threads() / std::max(1, workers));
}

void runOnWorkers(int workers, const std::function<void(int worker)>& work) {
  if (workers <= 1) {
    work(0);
    return;
  }
  const int threads = threadsPerWorker(workers);
  std::mutex m;
  std::exception_ptr first;
  std::vector<std::thread> pool;
  auto joinAll = [&] {
    for (std::thread& t : pool) t.join();
  };
  try {
    for (int w = 0; w < workers; ++w)
      pool.emplace_back([&, w] {
        try {
          omp_set_num_threads(threads);  // this thread's teams only
          work(w);
        } catch (...) {
          const std::lock_guard<std::mutex> lock(m);
          if (!first) first = std::current_exception();
        }
      });
  } catch (...) {  // a thread that could not be started: the started ones end the work
    joinAll();
    throw;
  }
  joinAll();
  if (first) std::rethrow_exception(first);
}

namespace {

/// The build's count of finished runs and its ETA: each run taken to last the mean wall time
/// of the runs this build finished, a running one less the time it has run, and the runs not
/// yet started given in turn to the worker that is free first (with one worker: the rest of
/// the current run and the mean times the runs after it).
class BuildClock {
 public:
  BuildClock(std::size_t total, std::size_t done, int workers)
      : total_(total), done_(done), running_(static_cast<std::size_t>(workers)) {}

  void started(int worker) {
    const std::lock_guard<std::mutex> lock(m_);
    running_[static_cast<std::size_t>(worker)] = Clock::now();
  }
  /// The worker's run ended: finished (stored) or stopped.
  void ended(int worker, bool finished) {
    const std::lock_guard<std::mutex> lock(m_);
    auto& start = running_[static_cast<std::size_t>(worker)];
    if (finished) {
      ++done_;
      ++ran_;
      sum_s_ += std::chrono::duration<double>(Clock::now() - *start).count();
    }
    start.reset();
  }
  std::size_t done() const {
    const std::lock_guard<std::mutex> lock(m_);
    return done_;
  }
  std::size_t total() const { return total_; }
  /// "—" until a run of this build has finished.
  std::string eta() const {
    const std::lock_guard<std::mutex> lock(m_);
    if (ran_ == 0) return "—";
    const double mean_s = sum_s_ / ran_;
    const Clock::time_point now = Clock::now();
    std::vector<double> free_s;  // when each worker is free, from now
    std::size_t queued = total_ - done_;
    for (const auto& start : running_) {
      free_s.push_back(
          start ? std::max(0.0, mean_s - std::chrono::duration<double>(now - *start).count()) : 0);
      if (start && queued > 0) --queued;
    }
    for (; queued > 0; --queued) *std::min_element(free_s.begin(), free_s.end()) += mean_s;
    return std::to_string(std::lround(*std::max_element(free_s.begin(), free_s.end()))) + " s";
  }

 private:
  mutable std::mutex m_;
  std::size_t total_, done_;
  std::vector<std::optional<Clock::time_point>> running_;  ///< per worker: its run's start
  int ran_ = 0;
  double sum_s_ = 0;
};

/// The progress of one run: a line every 0.5 s of simulated time with the build's runs done
/// and ETA; false (stop the run) once a stop signal came or `abort` is set.
sim::ProgressCallback runProgress(bool quiet, const BuildClock& clock, std::size_t k,
                                  const TableRun& r, const std::atomic<bool>& abort) {
  auto last = std::make_shared<double>(-1.0);
  return [=, &clock, &abort](const sim::RunProgress& g) {
    if (!quiet && g.time_s - *last >= 0.5) {
      *last = g.time_s;
      std::fprintf(stderr,
                   "run %zu/%zu (%s, %.4g Pa s): t %.2f s, %.0f mm; %zu/%zu runs done, build "
                   "ETA %s\n",
                   k + 1, clock.total(), r.scene.c_str(), r.viscosity_pa_s, g.time_s,
                   1e3 * g.length_m, clock.done(), clock.total(), clock.eta().c_str());
    }
    return stopSignal() == 0 && !abort.load();
  };
}

}  // namespace

TableBuildOutcome runPendingTableRuns(const TablesCommandOptions& o, const AppContext& ctx,
                                      const TableFamily& f, const std::vector<TableRun>& runs,
                                      const std::vector<std::size_t>& pending, std::size_t stored,
                                      Database& db, TableBuildRuns& into) {
  TableBuildOutcome out;
  if (pending.empty()) return out;
  out.workers = std::min(std::max(1, o.jobs), static_cast<int>(pending.size()));
  out.threads_per_worker = out.workers > 1 ? threadsPerWorker(out.workers) : omp_get_max_threads();
  const std::string checkpoints = ctx.dbPath() + ".tables";
  const bool quiet = ctx.options().quiet;
  BuildClock clock(runs.size(), stored, out.workers);
  std::mutex m;  // the queue, the outcome, `into` and the database connection
  std::size_t next = 0;
  std::atomic<bool> abort{false};

  runOnWorkers(out.workers, [&](int worker) {
    try {
      while (stopSignal() == 0 && !abort.load()) {
        std::size_t k = 0;
        {
          const std::lock_guard<std::mutex> lock(m);
          if (next == pending.size()) return;
          k = pending[next++];
        }
        const TableRun& r = runs[k];
        const std::string dir = (fs::path(checkpoints) / r.key).string();
        const bool fromCheckpoint = fs::exists(fs::path(dir) / kCheckpointFile);
        clock.started(worker);
        double wall_s = 0;
        long steps = 0;
        const auto result = runTableRun(r, f, dir, o.checkpoint_every_s,
                                        runProgress(quiet, clock, k, r, abort), wall_s, steps);
        const std::lock_guard<std::mutex> lock(m);
        out.resumed += fromCheckpoint ? 1 : 0;
        if (!result) {
          clock.ended(worker, false);
          out.stopped.push_back(k);
          return;
        }
        into.ids[k] = storeTableRun(db, r, o.name, *result, steps, wall_s);
        into.results[k] = *result;
        into.walls[k] = wall_s;
        ++out.ran;
        clock.ended(worker, true);
        std::error_code ec;
        fs::remove_all(dir, ec);  // the run is stored: its checkpoint is no longer needed
        if (!quiet)
          std::fprintf(stderr,
                       "run %zu/%zu (%s, %.4g Pa s) stored as run:%lld; %zu/%zu runs "
                       "done, build ETA %s\n",
                       k + 1, runs.size(), r.scene.c_str(), r.viscosity_pa_s,
                       static_cast<long long>(into.ids[k]), clock.done(), runs.size(),
                       clock.eta().c_str());
      }
    } catch (...) {
      abort = true;  // the other workers stop their runs at the next sample
      throw;
    }
  });
  std::sort(out.stopped.begin(), out.stopped.end());
  return out;
}

}  // namespace sccmix::app
