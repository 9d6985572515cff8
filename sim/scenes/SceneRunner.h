// The run loop of every scene (Scene.h): steps, samples, progress, snapshots, interruption,
// wall time and the common part of the results.
#pragma once

#include "sim/scenes/Scene.h"

namespace sccmix::sim {

/// Builds the scene's solver (started at -settle_s) and runs it to until_s, or until the scene
/// is done or max_time_s; progress after every sample (false ends the run: interrupted),
/// snapshot after every step, checkpoints as `checkpoints` says (and a resume from its
/// resume_state: std::runtime_error when that state is damaged or of another layout). The
/// scene's own results are the scene's to hand out.
RunResult runScene(Scene& scene, const ProgressCallback& progress = {},
                   const SnapshotCallback& snapshot = {}, const RunCheckpoints& checkpoints = {});

/// Runs a scene whose results (`result()`) derive from RunResult, and returns them with the
/// common part filled in by the run loop.
template <class SceneT>
auto runSceneResult(SceneT& scene, const ProgressCallback& progress,
                    const SnapshotCallback& snapshot, const RunCheckpoints& checkpoints = {}) {
  const RunResult run = runScene(scene, progress, snapshot, checkpoints);
  auto r = scene.result();
  static_cast<RunResult&>(r) = run;
  return r;
}

}  // namespace sccmix::sim
