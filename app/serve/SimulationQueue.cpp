#include "serve/SimulationQueue.h"

#include <fcntl.h>
#include <poll.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <csignal>
#include <cstdio>
#include <filesystem>

#include "JsonFile.h"
#include "core/Errors.h"

extern char** environ;

namespace sccmix::app::serve {

namespace {

/// Jobs kept for the list beyond those waiting or running (the database keeps every run).
constexpr std::size_t kKeptJobs = 200;

/// Reads what is there on fd into out; false at the end of the stream.
bool drain(int fd, std::string& out) {
  char buf[4096];
  const ssize_t n = ::read(fd, buf, sizeof buf);
  if (n > 0) {
    out.append(buf, static_cast<std::size_t>(n));
    return true;
  }
  return n < 0 && (errno == EINTR || errno == EAGAIN);
}

/// A progress line of the CLI ("t 0.500 s, steps 120, spread 412 mm, 35.0 steps/s, ETA 9 s").
bool parseProgress(const std::string& line, SimulationJob& j) {
  double t = 0, len = 0, sps = 0;
  long steps = 0;
  char what[32] = {0}, eta[32] = {0};
  if (std::sscanf(line.c_str(), "t %lf s, steps %ld, %31s %lf mm, %lf steps/s, ETA %31[^\n]", &t,
                  &steps, what, &len, &sps, eta) != 6)
    return false;
  j.time_s = t;
  j.steps = steps;
  j.length_name = what;
  j.length_mm = len;
  j.eta = eta;
  j.wall_time_s = sps > 0 ? static_cast<double>(steps) / sps : j.wall_time_s;
  return true;
}

}  // namespace

const char* toString(JobState s) {
  switch (s) {
    case JobState::Queued:
      return "queued";
    case JobState::Running:
      return "running";
    case JobState::Done:
      return "done";
    case JobState::Cancelled:
      return "cancelled";
    case JobState::Failed:
      return "failed";
  }
  return "?";
}

nlohmann::ordered_json SimulationJob::json(bool withResult) const {
  nlohmann::ordered_json j;
  j["id"] = id;
  j["scene"] = scene;
  j["recipe"] = recipe;
  j["state"] = toString(state);
  j["time_s"] = time_s;
  j["end_time_s"] = end_time_s ? nlohmann::ordered_json(*end_time_s) : nlohmann::ordered_json();
  j["progress"] = end_time_s && *end_time_s > 0
                      ? nlohmann::ordered_json(std::min(1.0, time_s / *end_time_s))
                      : nlohmann::ordered_json();
  j["length_name"] = length_name;
  j["length_mm"] = length_mm;
  j["steps"] = steps;
  j["wall_time_s"] = wall_time_s;
  j["eta"] = eta;
  j["run_id"] = run_id.empty() ? nlohmann::ordered_json() : nlohmann::ordered_json(run_id);
  j["error"] = error.empty() ? nlohmann::ordered_json() : nlohmann::ordered_json(error);
  j["cancel_requested"] = cancel_requested;
  if (withResult) j["result"] = result;
  return j;
}

SimulationQueue::SimulationQueue(std::string exe, std::vector<std::string> global,
                                 std::string workDir, std::size_t maxQueued)
    : exe_(std::move(exe)),
      global_(std::move(global)),
      workDir_(std::move(workDir)),
      maxQueued_(maxQueued),
      worker_([this] { work(); }) {}

SimulationQueue::~SimulationQueue() {
  stop(SIGTERM);
}

SimulationJob* SimulationQueue::find(std::int64_t id) {
  for (auto& j : jobs_)
    if (j.id == id) return &j;
  return nullptr;
}

std::optional<std::int64_t> SimulationQueue::submit(SimulationJob job) {
  std::lock_guard<std::mutex> lock(mutex_);
  // one may run and maxQueued_ wait, whether or not the worker has taken the first yet
  if (stopping_ || waiting_.size() + (busy_ ? 1 : 0) >= maxQueued_ + 1) return std::nullopt;
  job.id = nextId_++;
  job.state = JobState::Queued;
  jobs_.push_back(std::move(job));
  waiting_.push_back(jobs_.back().id);
  // forget the oldest finished jobs
  while (jobs_.size() > kKeptJobs + maxQueued_ + 1 && jobs_.front().state != JobState::Queued &&
         jobs_.front().state != JobState::Running)
    jobs_.pop_front();
  wake_.notify_all();
  return jobs_.back().id;
}

std::optional<SimulationJob> SimulationQueue::job(std::int64_t id) const {
  std::lock_guard<std::mutex> lock(mutex_);
  for (const auto& j : jobs_)
    if (j.id == id) return j;
  return std::nullopt;
}

std::vector<SimulationJob> SimulationQueue::jobs() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return std::vector<SimulationJob>(jobs_.rbegin(), jobs_.rend());
}

bool SimulationQueue::cancel(std::int64_t id) {
  std::lock_guard<std::mutex> lock(mutex_);
  SimulationJob* j = find(id);
  if (!j) return false;
  if (j->state == JobState::Queued) {
    j->state = JobState::Cancelled;
    j->cancel_requested = true;
    for (auto it = waiting_.begin(); it != waiting_.end(); ++it)
      if (*it == id) {
        waiting_.erase(it);
        break;
      }
    return true;
  }
  if (j->state != JobState::Running) return false;
  j->cancel_requested = true;
  if (running_ > 0) ::kill(running_, SIGINT);  // the CLI stores the run so far
  return true;
}

void SimulationQueue::stop(int signal) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!stopping_) {
      stopping_ = true;
      for (std::int64_t id : waiting_)
        if (SimulationJob* j = find(id)) j->state = JobState::Cancelled;
      waiting_.clear();
      if (running_ > 0) ::kill(running_, signal);
    }
    wake_.notify_all();
  }
  if (worker_.joinable() && worker_.get_id() != std::this_thread::get_id()) worker_.join();
}

void SimulationQueue::work() {
  for (;;) {
    std::int64_t id = 0;
    {
      std::unique_lock<std::mutex> lock(mutex_);
      wake_.wait(lock, [this] { return stopping_ || !waiting_.empty(); });
      if (stopping_) return;
      id = waiting_.front();
      waiting_.pop_front();
      find(id)->state = JobState::Running;
      busy_ = true;
    }
    runJob(id);
    std::lock_guard<std::mutex> lock(mutex_);
    busy_ = false;
  }
}

void SimulationQueue::readRun(std::int64_t id, int outFd, int errFd, std::string& stdoutText,
                              std::string& lastMessage) {
  std::string stderrText;
  std::size_t lineStart = 0;
  bool outOpen = true, errOpen = true;
  while (outOpen || errOpen) {
    pollfd fds[2] = {{outFd, POLLIN, 0}, {errFd, POLLIN, 0}};
    if (::poll(fds, 2, 1000) < 0 && errno != EINTR) break;
    if (outOpen && (fds[0].revents & (POLLIN | POLLHUP | POLLERR)))
      outOpen = drain(outFd, stdoutText);
    if (errOpen && (fds[1].revents & (POLLIN | POLLHUP | POLLERR))) {
      errOpen = drain(errFd, stderrText);
      for (std::size_t nl; (nl = stderrText.find('\n', lineStart)) != std::string::npos;
           lineStart = nl + 1) {
        const std::string line = stderrText.substr(lineStart, nl - lineStart);
        std::lock_guard<std::mutex> lock(mutex_);
        if (!parseProgress(line, *find(id)) && !line.empty()) lastMessage = line;
      }
    }
  }
  ::close(outFd);
  ::close(errFd);
}

void SimulationQueue::recordEnd(std::int64_t id, int code, const std::string& stdoutText,
                                std::string lastMessage) {
  nlohmann::ordered_json result = nlohmann::ordered_json::parse(stdoutText, nullptr, false);
  if (result.is_discarded()) result = nullptr;
  std::lock_guard<std::mutex> lock(mutex_);
  SimulationJob* j = find(id);
  j->exit_code = code;
  j->result = result;
  if (result.is_object() && result.contains("run_id") && result["run_id"].is_string())
    j->run_id = result["run_id"].get<std::string>();
  if (result.is_object() && result.contains("simulated_time_s"))
    j->time_s = result.value("simulated_time_s", j->time_s);
  if (result.is_object() && result.contains("wall_time_s"))
    j->wall_time_s = result.value("wall_time_s", j->wall_time_s);
  const std::string prefix = "sccmix: ";
  if (lastMessage.rfind(prefix, 0) == 0) lastMessage = lastMessage.substr(prefix.size());
  if (code == 0) {
    j->state = JobState::Done;
  } else if (code == static_cast<int>(core::ExitCode::Interrupted) ||
             code == static_cast<int>(core::ExitCode::Terminated)) {
    j->state = JobState::Cancelled;
    j->error = lastMessage;
  } else {
    j->state = JobState::Failed;
    j->error =
        lastMessage.empty() ? "the run ended with exit code " + std::to_string(code) : lastMessage;
  }
  running_ = 0;
}

void SimulationQueue::runJob(std::int64_t id) {
  SimulationJob copy;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    copy = *find(id);
  }
  const std::string recipePath =
      (std::filesystem::path(workDir_) / ("job-" + std::to_string(id) + ".json")).string();
  auto finish = [&](JobState state, const std::string& error) {
    std::lock_guard<std::mutex> lock(mutex_);
    SimulationJob* j = find(id);
    j->state = state;
    j->error = error;
    running_ = 0;
  };
  try {
    writeFileAtomically(recipePath, copy.recipe_json);
  } catch (const std::exception& e) {
    return finish(JobState::Failed, e.what());
  }
  std::vector<std::string> args = {exe_};
  args.insert(args.end(), global_.begin(), global_.end());
  args.insert(args.end(), {"simulate", copy.scene, recipePath, "--json"});
  args.insert(args.end(), copy.args.begin(), copy.args.end());
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);

  int out[2], err[2];
  if (::pipe2(out, O_CLOEXEC) != 0) return finish(JobState::Failed, "cannot make a pipe");
  if (::pipe2(err, O_CLOEXEC) != 0) {
    ::close(out[0]);
    ::close(out[1]);
    return finish(JobState::Failed, "cannot make a pipe");
  }
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, 0, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_adddup2(&fa, out[1], 1);
  posix_spawn_file_actions_adddup2(&fa, err[1], 2);
  posix_spawn_file_actions_addclosefrom_np(&fa, 3);  // not the server's sockets
  // the run's signals as from a shell: the server ignores SIGPIPE, its runs do not
  posix_spawnattr_t attr;
  posix_spawnattr_init(&attr);
  sigset_t defaults;
  sigemptyset(&defaults);
  sigaddset(&defaults, SIGPIPE);
  sigaddset(&defaults, SIGINT);
  sigaddset(&defaults, SIGTERM);
  posix_spawnattr_setsigdefault(&attr, &defaults);
  sigset_t none;
  sigemptyset(&none);
  posix_spawnattr_setsigmask(&attr, &none);
  posix_spawnattr_setflags(&attr, POSIX_SPAWN_SETSIGDEF | POSIX_SPAWN_SETSIGMASK);
  pid_t pid = 0;
  int rc = 0;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (stopping_) {
      rc = -1;
    } else {
      rc = ::posix_spawn(&pid, exe_.c_str(), &fa, &attr, argv.data(), environ);
      if (rc == 0) running_ = pid;
      // cancelled between being taken from the queue and starting
      if (rc == 0 && find(id)->cancel_requested) ::kill(pid, SIGINT);
    }
  }
  posix_spawn_file_actions_destroy(&fa);
  posix_spawnattr_destroy(&attr);
  ::close(out[1]);
  ::close(err[1]);
  if (rc != 0) {
    ::close(out[0]);
    ::close(err[0]);
    std::filesystem::remove(recipePath);
    return finish(rc < 0 ? JobState::Cancelled : JobState::Failed,
                  rc < 0 ? "the server stopped" : "cannot start " + exe_);
  }

  std::string stdoutText, lastMessage;
  readRun(id, out[0], err[0], stdoutText, lastMessage);
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  std::error_code ec;
  std::filesystem::remove(recipePath, ec);

  recordEnd(id, WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status), stdoutText,
            lastMessage);
}

}  // namespace sccmix::app::serve
