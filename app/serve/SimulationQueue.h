#pragma once
// The simulations of `sccmix serve`: one run at a time (an SPH run takes both cores of this
// machine), later ones waiting in a bounded queue (a full queue is refused: the handler
// answers 429). Each run is `sccmix simulate SCENE RECIPE --json` in a child process of the
// same executable, so that a run is exactly the CLI's (its checks, its storing in the project
// database, its JSON) and a fault of a run cannot take the server down. Its progress (time,
// measured length, ETA) is read from the lines the CLI prints on stderr when stderr is no
// terminal; cancel sends SIGINT, on which the CLI stores the run so far and prints its JSON.
// stop() (Ctrl-C or SIGTERM of the server) drops the waiting runs and sends the running one
// the same signal, so that it is stored as the CLI stores an interrupted run.
#include <sys/types.h>

#include <condition_variable>
#include <cstdint>
#include <deque>
#include <mutex>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <thread>
#include <vector>

namespace sccmix::app::serve {

/// What a job is doing.
enum class JobState { Queued, Running, Done, Cancelled, Failed };
const char* toString(JobState s);

/// One simulation job, as the API shows it.
struct SimulationJob {
  std::int64_t id = 0;
  std::string scene;              ///< slump, jring, lbox
  std::string recipe;             ///< the recipe's id, for the list
  std::vector<std::string> args;  ///< after `simulate SCENE RECIPE`
  std::string recipe_json;        ///< written to a file of the server's own
  JobState state = JobState::Queued;
  // progress (from the CLI's lines)
  double time_s = 0;
  double length_mm = 0;  ///< the spread (slump, J-ring) or the front (L-box)
  std::string length_name;
  std::string eta;  ///< "12 s", or "—" until 1 % is done
  long steps = 0;
  double wall_time_s = 0;
  std::optional<double> end_time_s;  ///< --until, when given
  // outcome
  std::string run_id;             ///< "run:N" once stored
  nlohmann::ordered_json result;  ///< the CLI's --json output
  std::string error;              ///< the CLI's message when it failed
  int exit_code = -1;
  bool cancel_requested = false;

  nlohmann::ordered_json json(bool withResult) const;
};

class SimulationQueue {
 public:
  /// `exe` is sccmix itself; `global` its global options for every run (--db, --data-dir);
  /// `workDir` a directory of the server's own for the recipes; at most `maxQueued` wait.
  SimulationQueue(std::string exe, std::vector<std::string> global, std::string workDir,
                  std::size_t maxQueued);
  ~SimulationQueue();
  SimulationQueue(const SimulationQueue&) = delete;
  SimulationQueue& operator=(const SimulationQueue&) = delete;

  /// Queues a run; std::nullopt when the queue is full.
  std::optional<std::int64_t> submit(SimulationJob job);
  std::optional<SimulationJob> job(std::int64_t id) const;
  /// Every job of this launch, newest first.
  std::vector<SimulationJob> jobs() const;
  /// A waiting job is dropped, a running one gets SIGINT (and is stored as interrupted);
  /// false if the job is unknown or over.
  bool cancel(std::int64_t id);
  /// Drops the waiting jobs, sends `signal` to the running one and waits until it is stored.
  void stop(int signal);
  std::size_t maxQueued() const { return maxQueued_; }

 private:
  void work();
  void runJob(std::int64_t id);
  /// Reads the run's output until both pipes close: its stdout whole, its stderr as progress
  /// lines (into the job) and the last other line (an error message).
  void readRun(std::int64_t id, int outFd, int errFd, std::string& stdoutText,
               std::string& lastMessage);
  /// The job's result, state and message from the run's exit code and output.
  void recordEnd(std::int64_t id, int code, const std::string& stdoutText, std::string lastMessage);
  SimulationJob* find(std::int64_t id);

  std::string exe_;
  std::vector<std::string> global_;
  std::string workDir_;
  std::size_t maxQueued_;
  mutable std::mutex mutex_;
  std::condition_variable wake_;
  std::deque<SimulationJob> jobs_;  ///< newest at the back
  std::deque<std::int64_t> waiting_;
  std::int64_t nextId_ = 1;
  pid_t running_ = 0;  ///< the running child, 0 when none
  bool busy_ = false;  ///< the worker has a job (from taking it until it is over)
  bool stopping_ = false;
  std::thread worker_;
};

}  // namespace sccmix::app::serve
