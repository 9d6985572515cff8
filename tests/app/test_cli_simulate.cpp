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
