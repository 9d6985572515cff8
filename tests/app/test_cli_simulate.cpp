// End-to-end: `sccmix simulate slump|jring|lbox` on a tiny resolution writes its JSON keys and
// stores the run in the project database; data/sim/defaults.json gives the defaults and its
// errors name the key and the file.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "CliRunner.h"

namespace {

TEST(CliSimulate, TinySlumpRunHasTheIssueKeysAndIsStored) {
  const std::string db = sccmix_test::tempDir() + "/simulate.db";
  const CliResult r = runSccmixWith(
      {"simulate", "slump", "mix4", "--particles", "800", "--until", "0.02", "--json", "-q"}, db);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  for (const char* key : {"t500_s", "spread_mm", "final_spread_mm", "stopped", "simulated_time_s",
                          "wall_time_s", "particles", "steps", "volume_error_pct", "run_id"})
    EXPECT_TRUE(j.contains(key)) << key;
  EXPECT_GE(j["simulated_time_s"].get<double>(), 0.02 - 1e-9);
  EXPECT_GT(j["steps"].get<long>(), 0);
  const CliResult list = runSccmixWith({"db", "show", j["run_id"].get<std::string>()}, db);
  ASSERT_EQ(list.exit_code, 0) << list.err;
  EXPECT_NE(list.out.find("slump"), std::string::npos) << list.out;
}

TEST(CliSimulate, TheWallLawIsChosenAndReported) {
  const std::string db = sccmix_test::tempDir() + "/wall-law.db";
  for (const char* law : {"no-slip", "navier-slip", "free-slip", "friction"}) {
    const CliResult r = runSccmixWith({"simulate", "lbox", "mix4", "--particles", "800", "--until",
                                       "0.02", "--wall-law", law, "--json", "-q"},
                                      db);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_EQ(nlohmann::json::parse(r.out)["wall_law"], law);
  }
  const CliResult bad = runSccmix({"simulate", "slump", "mix4", "--wall-law", "sticky"});
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("--wall-law"), std::string::npos) << bad.err;
}

TEST(CliSimulate, BadFlagsAreUsageErrors) {
  EXPECT_EQ(runSccmix({"simulate", "slump", "mix4", "--particles", "10"}).exit_code, 2);
  EXPECT_EQ(
      runSccmix({"simulate", "slump", "mix4", "--tau-y", "10", "--spread-mm", "700"}).exit_code, 2);
}

}  // namespace

namespace {

TEST(CliSimulate, TinyJRingRunHasTheIssueKeysAndRatesAgainstTheSlumpRun) {
  const std::string db = sccmix_test::tempDir() + "/jring.db";
  // a slump run of the same recipe first: its spread is the SF of the SF - SF_J rating
  const CliResult s = runSccmixWith(
      {"simulate", "slump", "mix4", "--particles", "800", "--until", "0.02", "--json", "-q"}, db);
  ASSERT_EQ(s.exit_code, 0) << s.err;
  const auto js = nlohmann::json::parse(s.out);
  const CliResult r = runSccmixWith({"simulate", "jring", "mix4", "--particles", "800", "--until",
                                     "0.02", "--bar-diameter-mm", "16", "--json", "-q"},
                                    db);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  for (const char* key :
       {"spread_mm", "t500j_s", "blocking_step_mm", "blocking_rating", "pj_class", "bars",
        "bar_diameter_mm", "outside_heights_mm", "centre_height_mm", "sf_minus_sfj_mm", "run_id"})
    EXPECT_TRUE(j.contains(key)) << key;
  EXPECT_EQ(j["bar_diameter_mm"].get<double>(), 16.0);
  EXPECT_EQ(j["slump_spread_source"].get<std::string>(), js["run_id"].get<std::string>());
  EXPECT_NEAR(j["sf_minus_sfj_mm"].get<double>(),
              js["spread_mm"].get<double>() - j["spread_mm"].get<double>(), 1e-9);
  EXPECT_TRUE(j["blocking_rating"].is_string());
  // P_J = centre height - mean of the four outside heights [2.3]
  double mean = 0;
  for (const auto& h : j["outside_heights_mm"]) mean += 0.25 * h.get<double>();
  EXPECT_NEAR(j["blocking_step_mm"].get<double>(), j["centre_height_mm"].get<double>() - mean,
              1e-9);
  const CliResult show = runSccmixWith({"db", "show", j["run_id"].get<std::string>()}, db);
  ASSERT_EQ(show.exit_code, 0) << show.err;
  EXPECT_NE(show.out.find("jring"), std::string::npos) << show.out;
}

TEST(CliSimulate, JRingBarDiameterOutOfRangeNamesTheFlag) {
  const CliResult r = runSccmix({"simulate", "jring", "mix4", "--bar-diameter-mm", "0"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--bar-diameter-mm"), std::string::npos) << r.err;
}

}  // namespace

namespace {

TEST(CliSimulate, TinyLBoxRunHasTheIssueKeysAndIsStored) {
  const std::string db = sccmix_test::tempDir() + "/lbox.db";
  const CliResult r = runSccmixWith({"simulate", "lbox", "mix4", "--spacing-mm", "25", "--until",
                                     "0.03", "--bars", "2", "--gate-speed", "0.5", "--json", "-q"},
                                    db);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  for (const char* key :
       {"t200_s", "t400_s", "level_off_s", "passing_ratio", "h1_mm", "h2_mm", "pl_class",
        "behind_bars_pct", "simulated_time_s", "wall_time_s", "particles", "steps", "run_id"})
    EXPECT_TRUE(j.contains(key)) << key;
  EXPECT_EQ(j["bars"].get<int>(), 2);
  EXPECT_EQ(j["gate_speed_m_s"].get<double>(), 0.5);
  EXPECT_TRUE(j["level_off_s"].is_null());  // 0.03 s: nowhere near levelled
  const CliResult show = runSccmixWith({"db", "show", j["run_id"].get<std::string>()}, db);
  ASSERT_EQ(show.exit_code, 0) << show.err;
  EXPECT_NE(show.out.find("lbox"), std::string::npos) << show.out;
}

TEST(CliSimulate, LBoxTakesTwoOrThreeBars) {
  const CliResult r = runSccmix({"simulate", "lbox", "mix4", "--bars", "4"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--bars"), std::string::npos) << r.err;
}

}  // namespace

namespace {

/// A copy of the source data whose sim/defaults.json has `edit` applied.
std::string dataWithDefaults(const std::string& name, void (*edit)(nlohmann::json&)) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::path(sccmix_test::tempDir()) / name;
  fs::remove_all(dir);
  fs::copy(SCCMIX_DATA_DIR, dir, fs::copy_options::recursive);
  const fs::path file = dir / "sim" / "defaults.json";
  nlohmann::json j = nlohmann::json::parse(sccmix_test::readWholeFile(file.string()));
  edit(j);
  std::ofstream(file) << j.dump(2);
  return dir.string();
}

TEST(CliSimulate, AnUnknownDefaultsKeyIsAnInputErrorNamingTheKeyAndTheFile) {
  const std::string dir =
      dataWithDefaults("unknown_key", [](nlohmann::json& j) { j["lbox"]["gate_height_mm"] = 1; });
  const CliResult r = runSccmix({"--data-dir", dir, "simulate", "lbox", "mix4", "--until", "0.01"});
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.err.find("lbox.gate_height_mm"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("defaults.json"), std::string::npos) << r.err;
}

TEST(CliSimulate, ADefaultsValueOfTheWrongTypeIsAnInputError) {
  const std::string dir =
      dataWithDefaults("wrong_type", [](nlohmann::json& j) { j["particles"] = "many"; });
  const CliResult r =
      runSccmix({"--data-dir", dir, "simulate", "slump", "mix4", "--until", "0.01"});
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.err.find("particles = \"many\": must be an integer"), std::string::npos) << r.err;
}

TEST(CliSimulate, HelpGivesTheDefaultsOfTheData) {
  const auto j = nlohmann::json::parse(
      sccmix_test::readWholeFile(std::string(SCCMIX_DATA_DIR) + "/sim/defaults.json"));
  const CliResult slump = runSccmix({"simulate", "slump", "--help"});
  ASSERT_EQ(slump.exit_code, 0) << slump.err;
  const std::string particles = std::to_string(j["particles"].get<int>());
  EXPECT_NE(slump.out.find("(default " + particles + ")"), std::string::npos) << slump.out;
  const CliResult lbox = runSccmix({"simulate", "lbox", "--help"});
  ASSERT_EQ(lbox.exit_code, 0) << lbox.err;
  const std::string lboxParticles = std::to_string(j["lbox"]["particles"].get<int>());
  EXPECT_NE(lbox.out.find("(default " + lboxParticles + ")"), std::string::npos) << lbox.out;
}

}  // namespace
