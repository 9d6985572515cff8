// Cost of checkpoints (not a test; prints figures): the state's size per particle, the time
// to take it (Solver::saveState and the scene's) and to write it to disk (temporary file,
// fsync, rename), each timed directly, and the overhead they make at the default interval on
// an L-box run at the default resolution, whose wall time per simulated second is measured
// by the same program (a run to until_s with checkpoints every every_s, the same steps as
// without them).
// usage: bench_checkpoint [particles=59568] [until_s=0.3] [every_s=0.05] [dir=/tmp]
#include <fcntl.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "sim/scenes/LBoxScene.h"

using namespace sccmix::sim;
using Clock = std::chrono::steady_clock;

namespace {

double since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

/// Writes bytes as the application does: a temporary file, fsync, rename over the target.
double writeDurably(const std::string& dir, const std::string& bytes) {
  const auto t0 = Clock::now();
  const std::string tmp = dir + "/bench_checkpoint.tmp", target = dir + "/bench_checkpoint.bin";
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  if (fd < 0) return -1;
  for (std::size_t done = 0; done < bytes.size();) {
    const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
    if (n <= 0) break;
    done += static_cast<std::size_t>(n);
  }
  ::fsync(fd);
  ::close(fd);
  ::rename(tmp.c_str(), target.c_str());
  return since(t0);
}

}  // namespace

int main(int argc, char** argv) {
  LBoxParams p;
  p.particles = argc > 1 ? std::atoi(argv[1]) : 59568;
  p.run.until_s = argc > 2 ? std::atof(argv[2]) : 0.3;
  const double every_s = argc > 3 ? std::atof(argv[3]) : 0.05;
  const std::string dir = argc > 4 ? argv[4] : "/tmp";
  constexpr double kDefaultEvery_s = 1.0;  // the application's default interval

  // the state's cost, timed where the run loop takes it: after the first samples
  LBoxScene scene(p);
  SceneSetup setup = scene.build();
  Solver solver(setup.solver, std::move(setup.particles), std::move(setup.walls), 0.0);
  for (int k = 0; k < 3; ++k) solver.step();
  constexpr int kRepeats = 10;
  double stateTime = 0, writeTime = 0, bytes = 0;
  for (int k = 0; k < kRepeats; ++k) {
    const auto t0 = Clock::now();
    StateWriter w;
    solver.saveState(w);
    scene.saveState(w);
    stateTime += since(t0);
    bytes = static_cast<double>(w.bytes().size());
    writeTime += writeDurably(dir, w.bytes());
  }
  std::remove((dir + "/bench_checkpoint.bin").c_str());
  stateTime /= kRepeats;
  writeTime /= kRepeats;

  // the run's wall time per simulated second, with checkpoints (which must not change it)
  long count = 0;
  RunCheckpoints cp;
  cp.every_s = every_s;
  cp.write = [&](const std::string&, double, long) { ++count; };
  auto t0 = Clock::now();
  const LBoxResult checked = runLBox(p, {}, {}, cp);
  const double wall = since(t0);
  const double wallPerSimS = wall / std::max(1e-9, checked.simulated_time_s);
  const double perCheckpoint = stateTime + writeTime;
  std::printf(
      "L-box, %d particles, %.2f s simulated, %ld steps, %ld checkpoints, %.2f s wall "
      "(%.1f s per simulated s)\n",
      checked.particles, checked.simulated_time_s, checked.steps, count, wall, wallPerSimS);
  std::printf("  state: %.0f bytes, %.1f bytes per particle\n", bytes, bytes / checked.particles);
  std::printf(
      "  taking it: %.1f ms; writing it (temporary file, fsync, rename): %.1f ms "
      "(mean of %d)\n",
      1e3 * stateTime, 1e3 * writeTime, kRepeats);
  std::printf("  overhead at the default interval (%.0f s simulated): %.3f %%\n", kDefaultEvery_s,
              100.0 * perCheckpoint / (kDefaultEvery_s * wallPerSimS));
  return count > 0 ? 0 : 1;
}
