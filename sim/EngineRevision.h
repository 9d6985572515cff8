// The engine's revision: raised whenever a change to the engine moves any result (even at the
// level of rounding), so that a checkpoint resumes, and a stored table run counts as done,
// only on the engine that computed it.
#pragma once

namespace sccmix::sim {

/// 1: the engine of 0.1.0. 2: neighbour lists in compressed rows, offsets from the positions.
constexpr int kEngineRevision = 2;

}  // namespace sccmix::sim
