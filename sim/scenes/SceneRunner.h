// The run loop of every scene (Scene.h): steps, samples, progress, snapshots, interruption,
// wall time and the common part of the results.
#pragma once

#include "sim/scenes/Scene.h"

namespace sccmix::sim {

/// Builds the scene's solver (started at -settle_s) and runs it to until_s, or until the scene
/// is done or max_time_s; progress after every sample (false ends the run: interrupted),
/// snapshot after every step. The scene's own results are the scene's to hand out.
RunResult runScene(Scene& scene, const ProgressCallback& progress = {},
                   const SnapshotCallback& snapshot = {});

}  // namespace sccmix::sim
