// Checkpoint and resume end to end: a coarse slump-flow run killed with SIGKILL (at a moment
// drawn after its first checkpoint, and while it writes a checkpoint every sample) resumes
// with `simulate resume` to the same JSON, to the bit, as the run that never stopped, as the
// same run of the database; damaged, truncated or foreign checkpoints are refused (exit 3)
// and nothing is overwritten.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <random>
#include <string>
#include <thread>

#include "CliRunner.h"
#include "Database.h"

namespace fs = std::filesystem;
using nlohmann::json;
using sccmix_test::runShell;
using sccmix_test::shellQuote;
using sccmix_test::tempDir;

namespace {

const char* const kRun = "simulate slump mix4 --particles 1200 --until 2.3 --json -q";

/// The JSON of a run without what differs between runs by nature (wall times).
json comparable(const std::string& text) {
  json j = json::parse(text);
  j.erase("wall_time_s");
  j.erase("timing");
  return j;
}

std::string fresh(const std::string& name) {
  const std::string d = tempDir() + "/" + name;
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

/// Starts the run with checkpoints into dir, kills it with SIGKILL `delay_s` after its first
/// checkpoint appears; returns the shell's result (137 when the kill landed).
CliResult runAndKill(const std::string& dir, const std::string& db, double every_s,
                     double delay_s) {
  const std::string ck = shellQuote(dir + "/ck");
  const std::string script =
      "$SCCMIX " + std::string(kRun) + " --checkpoint-every " + std::to_string(every_s) +
      " --checkpoint-dir " + ck + " > /dev/null & pid=$!; " + "while [ ! -f " + ck +
      "/checkpoint.sccmix ] && kill -0 $pid 2>/dev/null; do sleep 0.02; done; sleep " +
      std::to_string(delay_s) + "; kill -KILL $pid; wait $pid";
  return runShell(script, db);
}

int runRows(const std::string& db) {
  sccmix::app::Database d(db);
  return static_cast<int>(d.counts().runs);
}

}  // namespace

TEST(CheckpointCli, AKilledRunResumesToTheSameResultAsTheSameRun) {
  const std::string dir = fresh("killed");
  const std::string db = dir + "/k.db";
  const CliResult whole = runShell("$SCCMIX " + std::string(kRun), db);
  ASSERT_EQ(whole.exit_code, 0) << whole.err;

  std::mt19937 rng(20261218);  // the moment of the kill: drawn, but the same every time
  const double delay_s = std::uniform_real_distribution<double>(0.1, 0.8)(rng);
  const CliResult killed = runAndKill(dir, db, 0.3, delay_s);
  ASSERT_EQ(killed.exit_code, 137) << "the run ended before the kill: " << killed.err;
  ASSERT_EQ(runRows(db), 2);  // the whole run, and the killed one, stored when it started

  const CliResult resumed = runShell("$SCCMIX simulate resume " + shellQuote(dir + "/ck"), db);
  ASSERT_EQ(resumed.exit_code, 0) << resumed.err;
  json a = comparable(whole.out), b = comparable(resumed.out);
  EXPECT_EQ(b["run_id"], "run:2");
  a.erase("run_id");
  b.erase("run_id");
  EXPECT_EQ(a, b) << "resumed after a kill " << delay_s << " s after the first checkpoint";
  EXPECT_EQ(runRows(db), 2) << "the resumed run is stored as the same run";

  // resuming by the run's id gives the same again
  const CliResult byId = runShell("$SCCMIX simulate resume run:2", db);
  ASSERT_EQ(byId.exit_code, 0) << byId.err;
  json c = comparable(byId.out);
  c.erase("run_id");
  EXPECT_EQ(a, c);
}

TEST(CheckpointCli, AKillWhileACheckpointIsWrittenLeavesTheLastCompleteOne) {
  const std::string dir = fresh("midwrite");
  const std::string db = dir + "/m.db";
  const CliResult whole = runShell("$SCCMIX " + std::string(kRun), db);
  ASSERT_EQ(whole.exit_code, 0) << whole.err;
  // a checkpoint at every sample: most of the run's time goes into writing them
  const CliResult killed = runAndKill(dir, db, 0.01, 0.5);
  ASSERT_EQ(killed.exit_code, 137) << killed.err;
  const CliResult resumed = runShell("$SCCMIX simulate resume " + shellQuote(dir + "/ck"), db);
  ASSERT_EQ(resumed.exit_code, 0) << resumed.err;
  json a = comparable(whole.out), b = comparable(resumed.out);
  a.erase("run_id");
  b.erase("run_id");
  EXPECT_EQ(a, b);
}

TEST(CheckpointCli, DamagedTruncatedAndForeignCheckpointsAreRefusedAndNothingIsWritten) {
  const std::string dir = fresh("refused");
  const std::string db = dir + "/r.db";
  const CliResult first = runShell(
      "$SCCMIX simulate slump mix4 --particles 500 --until 0.3 -q --json --checkpoint-every 0.1 "
      "--checkpoint-dir " +
          shellQuote(dir + "/ck"),
      db);
  ASSERT_EQ(first.exit_code, 0) << first.err;
  const std::string path = dir + "/ck/checkpoint.sccmix";
  const std::string good = sccmix_test::readWholeFile(path);
  const auto header = good.find('\n');
  ASSERT_NE(header, std::string::npos);
  struct Case {
    std::string name, text, message;
  };
  std::string flipped = good;
  flipped[header + 100] = static_cast<char>(flipped[header + 100] ^ 0x01);
  std::string engine = good;
  engine.replace(engine.find("\"engine_version\":\""), 18, "\"engine_version\":\"9");
  std::string format = good;
  format.replace(format.find("sccmix.checkpoint/1"), 19, "sccmix.checkpoint/2");
  const std::vector<Case> cases = {
      {"flipped", flipped, "checksum mismatch"},
      {"truncated", good.substr(0, good.size() / 2), "truncated"},
      {"engine", engine, "engine version"},
      {"format", format, "not a checkpoint of format sccmix.checkpoint/1"},
      {"empty", "", "no header"},
  };
  const std::string runsBefore = json::parse(first.out)["run_id"];
  for (const auto& c : cases) {
    std::ofstream(path, std::ios::binary) << c.text;
    const CliResult r = runShell("$SCCMIX simulate resume " + shellQuote(dir + "/ck"), db);
    EXPECT_EQ(r.exit_code, 3) << c.name << ": " << r.err;
    EXPECT_NE(r.err.find(c.message), std::string::npos) << c.name << ": " << r.err;
    EXPECT_EQ(sccmix_test::readWholeFile(path), c.text) << c.name << ": the file was changed";
  }
  EXPECT_EQ(runRows(db), 1);
  const CliResult none = runShell("$SCCMIX simulate resume " + shellQuote(dir + "/nowhere"), db);
  EXPECT_EQ(none.exit_code, 3) << none.err;
}
