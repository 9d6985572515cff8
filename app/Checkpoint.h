#pragma once
// The checkpoint file of a simulation: DIR/checkpoint.sccmix, replaced atomically (a
// temporary file, flushed to disk, renamed over the previous one, which stays until the new
// one is complete). It holds one line of JSON (the header), the run's state, and a trailer
// line with the FNV-1a 64 checksum of both:
//   {"format": "sccmix.checkpoint/1", "engine_version": "0.1.0+engine.2", "scene": "slump",
//    "command_line": [...], "recipe": {...}, "run_id": 7, "time_s": 1.2, "steps": 480,
//    "state_bytes": 1234567}
//   <state_bytes bytes of state>
//   \n<16 hex digits>\n
// A checkpoint of another format or engine version, or one that is damaged or truncated,
// is refused (core::FileError, exit 3) and nothing is written.
#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace sccmix::app {

inline constexpr const char* kCheckpointFormat = "sccmix.checkpoint/1";
inline constexpr const char* kCheckpointFile = "checkpoint.sccmix";

struct CheckpointHeader {
  std::string scene;                      ///< "slump", "jring", "lbox"
  std::vector<std::string> command_line;  ///< the run's, from "simulate" on
  nlohmann::json recipe;                  ///< the recipe as read (recipe JSON v1)
  std::int64_t run_id = 0;                ///< its row in the project database
  double time_s = 0;                      ///< simulated time of the checkpoint
  long steps = 0;
};

struct Checkpoint {
  CheckpointHeader header;
  std::string state;
};

/// The engine version a checkpoint (and a table run) must match: sccmix's version and the
/// engine's revision (sim/EngineRevision.h), e.g. "0.1.0+engine.2".
std::string checkpointEngineVersion();

/// Writes DIR/checkpoint.sccmix atomically (DIR is created if missing).
void writeCheckpoint(const std::string& dir, const CheckpointHeader& header,
                     const std::string& state);

/// Reads and checks DIR/checkpoint.sccmix.
Checkpoint readCheckpoint(const std::string& dir);

}  // namespace sccmix::app
