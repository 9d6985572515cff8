#include "sim/scenes/SceneRunner.h"

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <stdexcept>
#include <utility>

namespace sccmix::sim {

namespace {
/// First value of a run's state: which layout follows (changed whenever the state changes).
constexpr std::uint32_t kRunStateLayout = 0x53430001;
}  // namespace

RunResult runScene(Scene& scene, const ProgressCallback& progress, const SnapshotCallback& snapshot,
                   const RunCheckpoints& checkpoints) {
  const auto wall0 = std::chrono::steady_clock::now();
  double wallBefore = 0;  // of the run before it was resumed
  const auto wallTime = [&wall0, &wallBefore] {
    return wallBefore +
           std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  };
  const RunControl& rc = scene.control();
  SceneSetup setup = scene.build();
  Solver solver(setup.solver, std::move(setup.particles), std::move(setup.walls), -rc.settle_s);

  RunResult res;
  res.particles = static_cast<int>(solver.particles().size());
  res.spacing_m = solver.params().spacing_m;
  const double endTime = rc.until_s > 0 ? rc.until_s : rc.max_time_s;
  double nextSample = 0.0;
  double nextCheckpoint = checkpoints.every_s;
  if (!checkpoints.resume_state.empty()) {
    StateReader r(checkpoints.resume_state);
    std::uint32_t layout = 0;
    r.get(layout);
    if (layout != kRunStateLayout) throw std::runtime_error("run state of another layout");
    r.get(nextSample);
    r.get(nextCheckpoint);
    r.get(wallBefore);
    solver.loadState(r);
    scene.loadState(r);
    if (!r.atEnd()) throw std::runtime_error("run state damaged (bytes left over)");
  }
  while (solver.time_s() < endTime - 1e-12) {
    solver.step();
    if (snapshot) snapshot(solver, solver.stats().steps);
    const double t = solver.time_s();
    if (t < 0) continue;
    scene.afterStep(solver, t);
    if (t + 1e-12 < nextSample) continue;
    nextSample += rc.sample_interval_s;
    const SampleFigures f = scene.sample(solver, t);
    if (progress && !progress(RunProgress{t, endTime, solver.stats().steps, wallTime(), f.length_m,
                                          f.max_speed_m_s, solver.dt_s()})) {
      res.interrupted = true;
      break;
    }
    scene.schedule(solver, t);
    if (scene.done(solver, t) && rc.until_s <= 0) break;
    // a checkpoint between this step and the next: what the next iteration reads
    if (checkpoints.every_s > 0 && checkpoints.write && t + 1e-12 >= nextCheckpoint) {
      while (nextCheckpoint <= t + 1e-12) nextCheckpoint += checkpoints.every_s;
      StateWriter w;
      w.put(kRunStateLayout);
      w.put(nextSample);
      w.put(nextCheckpoint);
      w.put(wallTime());
      solver.saveState(w);
      scene.saveState(w);
      checkpoints.write(w.bytes(), t, solver.stats().steps);
    }
  }
  scene.finish(solver);
  res.simulated_time_s = std::max(0.0, solver.time_s());
  res.steps = solver.stats().steps;
  res.stats = solver.stats();
  res.wall_time_s = wallTime();
  return res;
}

}  // namespace sccmix::sim
