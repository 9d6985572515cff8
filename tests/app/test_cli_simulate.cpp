// End-to-end: `sccmix simulate slump` on a tiny resolution writes its JSON
// keys and stores the run in the project database.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "CliRunner.h"

namespace {

TEST(CliSimulate, TinySlumpRunHasTheIssueKeysAndIsStored) {
  const std::string db = sccmix_test::tempDir() + "/simulate.db";
  const CliResult r = runSccmixWith({"simulate", "slump", "mix4", "--particles", "800", "--until", "0.02",
                                     "--json", "-q"},
                                    db);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  for (const char* key : {"t500_s", "spread_mm", "final_spread_mm", "stopped", "simulated_time_s", "wall_time_s",
                          "particles", "steps", "volume_error_pct", "run_id"})
    EXPECT_TRUE(j.contains(key)) << key;
  EXPECT_GE(j["simulated_time_s"].get<double>(), 0.02 - 1e-9);
  EXPECT_GT(j["steps"].get<long>(), 0);
  const CliResult list = runSccmixWith({"db", "show", j["run_id"].get<std::string>()}, db);
  ASSERT_EQ(list.exit_code, 0) << list.err;
  EXPECT_NE(list.out.find("slump"), std::string::npos) << list.out;
}

TEST(CliSimulate, BadFlagsAreUsageErrors) {
  EXPECT_EQ(runSccmix({"simulate", "slump", "mix4", "--particles", "10"}).exit_code, 2);
  EXPECT_EQ(runSccmix({"simulate", "slump", "mix4", "--tau-y", "10", "--spread-mm", "700"}).exit_code, 2);
}

}  // namespace

namespace {

TEST(CliSimulate, TinyJRingRunHasTheIssueKeysAndRatesAgainstTheSlumpRun) {
  const std::string db = sccmix_test::tempDir() + "/jring.db";
  // a slump run of the same recipe first: its spread is the SF of the SF - SF_J rating
  const CliResult s = runSccmixWith({"simulate", "slump", "mix4", "--particles", "800", "--until", "0.02", "--json", "-q"}, db);
  ASSERT_EQ(s.exit_code, 0) << s.err;
  const auto js = nlohmann::json::parse(s.out);
  const CliResult r = runSccmixWith({"simulate", "jring", "mix4", "--particles", "800", "--until", "0.02",
                                     "--bar-diameter-mm", "16", "--json", "-q"},
                                    db);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  for (const char* key : {"spread_mm", "t500j_s", "blocking_step_mm", "blocking_rating", "pj_class", "bars",
                          "bar_diameter_mm", "outside_heights_mm", "centre_height_mm", "sf_minus_sfj_mm", "run_id"})
    EXPECT_TRUE(j.contains(key)) << key;
  EXPECT_EQ(j["bar_diameter_mm"].get<double>(), 16.0);
  EXPECT_EQ(j["slump_spread_source"].get<std::string>(), js["run_id"].get<std::string>());
  EXPECT_NEAR(j["sf_minus_sfj_mm"].get<double>(), js["spread_mm"].get<double>() - j["spread_mm"].get<double>(), 1e-9);
  EXPECT_TRUE(j["blocking_rating"].is_string());
  // P_J = centre height - mean of the four outside heights [2.3]
  double mean = 0;
  for (const auto& h : j["outside_heights_mm"]) mean += 0.25 * h.get<double>();
  EXPECT_NEAR(j["blocking_step_mm"].get<double>(), j["centre_height_mm"].get<double>() - mean, 1e-9);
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
  const CliResult r = runSccmixWith({"simulate", "lbox", "mix4", "--spacing-mm", "25", "--until", "0.03", "--bars", "2",
                                     "--gate-speed", "0.5", "--json", "-q"},
                                    db);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  for (const char* key : {"t200_s", "t400_s", "level_off_s", "passing_ratio", "h1_mm", "h2_mm", "pl_class",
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
