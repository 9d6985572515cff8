#include "Checkpoint.h"

#include <cstdio>
#include <filesystem>

#include "JsonFile.h"
#include "core/Errors.h"
#include "sim/EngineRevision.h"

#ifndef SCCMIX_VERSION
#define SCCMIX_VERSION "0.0.0"
#endif

namespace sccmix::app {

namespace fs = std::filesystem;

namespace {

std::uint64_t fnv1a64(const std::string& a, const std::string& b) {
  std::uint64_t h = 1469598103934665603ull;
  for (const std::string* s : {&a, &b})
    for (unsigned char c : *s) {
      h ^= c;
      h *= 1099511628211ull;
    }
  return h;
}

std::string hex16(std::uint64_t v) {
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(v));
  return buf;
}

[[noreturn]] void refuse(const std::string& path, const std::string& why) {
  throw core::FileError("cannot resume from checkpoint " + path + ": " + why);
}

}  // namespace

std::string checkpointEngineVersion() {
  // the release and the engine's revision (semantic-versioning build metadata)
  return std::string(SCCMIX_VERSION) + "+engine." + std::to_string(sim::kEngineRevision);
}

void writeCheckpoint(const std::string& dir, const CheckpointHeader& h, const std::string& state) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw core::FileError("--checkpoint-dir " + dir + ": cannot create it: " + ec.message());
  nlohmann::json j;
  j["format"] = kCheckpointFormat;
  j["engine_version"] = checkpointEngineVersion();
  j["scene"] = h.scene;
  j["command_line"] = h.command_line;
  j["recipe"] = h.recipe;
  j["run_id"] = h.run_id;
  j["time_s"] = h.time_s;
  j["steps"] = h.steps;
  j["state_bytes"] = state.size();
  const std::string header = j.dump() + "\n";
  writeFileAtomically((fs::path(dir) / kCheckpointFile).string(),
                      header + state + "\n" + hex16(fnv1a64(header, state)) + "\n");
}

Checkpoint readCheckpoint(const std::string& dir) {
  const std::string path = (fs::path(dir) / kCheckpointFile).string();
  const std::string text = readTextFile(path, "checkpoint");
  const std::size_t eol = text.find('\n');
  if (eol == std::string::npos) refuse(path, "no header (truncated?)");
  const std::string header = text.substr(0, eol + 1);
  nlohmann::json j;
  try {
    j = parseJsonText(header, "checkpoint header");
  } catch (const core::Error& e) {
    refuse(path, std::string("damaged header: ") + e.what());
  }
  if (!j.is_object() || j.value("format", "") != kCheckpointFormat)
    refuse(path, "not a checkpoint of format " + std::string(kCheckpointFormat));
  if (j.value("engine_version", "") != checkpointEngineVersion())
    refuse(path, "written by engine version " + j.value("engine_version", std::string("?")) +
                     ", this is " + checkpointEngineVersion() +
                     " (a run resumes only on the engine it started on)");
  const auto bytes = j.value("state_bytes", std::uint64_t{0});
  constexpr std::size_t kTrailer = 18;  // "\n" + 16 hex digits + "\n"
  if (text.size() != header.size() + bytes + kTrailer)
    refuse(path, "truncated or damaged: " + std::to_string(text.size()) +
                     " bytes, the header says " + std::to_string(header.size() + bytes + kTrailer));
  Checkpoint c;
  c.state = text.substr(header.size(), bytes);
  const std::string trailer = text.substr(header.size() + bytes);
  if (trailer != "\n" + hex16(fnv1a64(header, c.state)) + "\n")
    refuse(path, "checksum mismatch (the file is damaged)");
  try {
    c.header.scene = j.at("scene").get<std::string>();
    c.header.command_line = j.at("command_line").get<std::vector<std::string>>();
    c.header.recipe = j.at("recipe");
    c.header.run_id = j.at("run_id").get<std::int64_t>();
    c.header.time_s = j.at("time_s").get<double>();
    c.header.steps = j.at("steps").get<long>();
  } catch (const nlohmann::json::exception& e) {
    refuse(path, std::string("damaged header: ") + e.what());
  }
  return c;
}

}  // namespace sccmix::app
