// Cost of checkpoints (not a test; prints figures): the state's size per particle, the time
// to take it and to write it to disk (temporary file, fsync, rename), and the overhead on an
// L-box run at the default resolution, measured by running it with and without checkpoints.
// usage: bench_checkpoint [particles=59568] [until_s=0.3] [every_s=0.05] [dir=/tmp]
// The overhead is measured at `every_s` (denser than the default 1 s, so that it can be seen
// in a short run) and scaled to the default interval by the number of checkpoints.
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

  auto t0 = Clock::now();
  const LBoxResult plain = runLBox(p);
  const double plainWall = since(t0);

  long count = 0;
  double writeTime = 0, bytes = 0;
  RunCheckpoints cp;
  cp.every_s = every_s;
  cp.write = [&](const std::string& state, double, long) {
    ++count;
    bytes = static_cast<double>(state.size());
    writeTime += writeDurably(dir, state);
  };
  t0 = Clock::now();
  const LBoxResult checked = runLBox(p, {}, {}, cp);
  const double checkedWall = since(t0);
  std::remove((dir + "/bench_checkpoint.bin").c_str());

  const double perParticle = bytes / plain.particles;
  const double perCheckpoint = (checkedWall - plainWall) / std::max<long>(1, count);
  const double wallPerSimS = plainWall / std::max(1e-9, plain.simulated_time_s);
  std::printf("L-box, %d particles, %.2f s simulated, %ld steps (%ld with checkpoints)\n",
              plain.particles, plain.simulated_time_s, plain.steps, checked.steps);
  std::printf("  without checkpoints: %.2f s wall (%.1f s per simulated s)\n", plainWall,
              wallPerSimS);
  std::printf("  with %ld checkpoints (every %.3f s): %.2f s wall\n", count, every_s, checkedWall);
  std::printf("  state: %.0f bytes, %.1f bytes per particle\n", bytes, perParticle);
  std::printf("  writing (temporary file, fsync, rename): %.1f ms per checkpoint\n",
              1e3 * writeTime / std::max<long>(1, count));
  std::printf("  whole cost per checkpoint (state + write, from the two runs): %.1f ms\n",
              1e3 * perCheckpoint);
  std::printf("  overhead at the default interval (%.0f s): %.3f %%\n", kDefaultEvery_s,
              100.0 * std::max(0.0, perCheckpoint) / (kDefaultEvery_s * wallPerSimS));
  return plain.steps == checked.steps ? 0 : 1;
}
