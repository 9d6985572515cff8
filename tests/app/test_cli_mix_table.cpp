// `sccmix mix-table`: the README's main job, every format, predictions named.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "CliRunner.h"

using nlohmann::json;

TEST(CliMixTable, FiveGradesJson) {
  const CliResult r = runSccmix({"mix-table", "--grades", "35,45,60,80,100", "--format", "json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json j = json::parse(r.out);
  EXPECT_EQ(j["correlation_table"]["name"], sccmix_test::defaultFlowTables());
  ASSERT_EQ(j["grades"].size(), 5u);
  const std::vector<std::string> ids = {"35", "45", "60", "80", "100"};
  for (size_t g = 0; g < 5; ++g) {
    const json& grade = j["grades"][g];
    EXPECT_EQ(grade["grade"], ids[g]);
    ASSERT_EQ(grade["mixes"].size(), 4u) << ids[g];
    for (const auto& m : grade["mixes"]) {
      EXPECT_EQ(m["predicted"]["table"], sccmix_test::defaultFlowTables());
      EXPECT_NEAR(m["volume_m3"].get<double>(), 1.0, 1e-4);
      EXPECT_LE(std::abs(m["error_pct"].get<double>()), 5.0);
    }
  }
}

TEST(CliMixTable, TextHasEveryRowOfTheThesisTables) {
  const CliResult r = runSccmix({"mix-table", "--grades", "60", "--count", "2"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* row : {"cement (kg/m3)", "SP/w", "w/b", "w/c", "eta without fibres",
                          "eta with fibres", "error (%)", "t500 (s)", "L-box t200 (s)",
                          "L-box t400 (s)", "L-box level-off (s)", "EN 206 classes"})
    EXPECT_NE(r.out.find(row), std::string::npos) << row;
  EXPECT_NE(r.out.find(sccmix_test::defaultFlowTables()), std::string::npos) << r.out;
}

TEST(CliMixTable, CsvOneRowPerMix) {
  const CliResult r =
      runSccmix({"mix-table", "--grades", "60,80", "--count", "3", "--format", "csv"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::istringstream in(r.out);
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line.rfind("grade,mix,cement_kg_m3", 0), 0u) << line;
  EXPECT_NE(line.find("t500_s"), std::string::npos);
  EXPECT_NE(line.find(",table,"), std::string::npos);
  int rows = 0;
  while (std::getline(in, line))
    if (!line.empty()) {
      ++rows;
      EXPECT_NE(line.find(sccmix_test::defaultFlowTables()), std::string::npos) << line;
    }
  EXPECT_EQ(rows, 6);
}

TEST(CliMixTable, Markdown) {
  const CliResult r =
      runSccmix({"mix-table", "--grades", "80", "--count", "2", "--format", "markdown"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("### Grade 80"), std::string::npos);
  EXPECT_NE(r.out.find("| quantity | mix 1 | mix 2 |"), std::string::npos) << r.out;
}

TEST(CliMixTable, PredictionsComeFromTheDatabaseDefaultTable) {
  const std::string db = sccmix_test::tempDir() + "/mixtable_table.db";
  for (const char* s : {"", "-wal", "-shm"}) std::filesystem::remove(db + s);
  const std::string f = sccmix_test::tempDir() + "/slow_table.json";
  {
    std::ofstream o(f);  // twice the thesis's t500 at every viscosity
    o << R"({"name":"slow","source":"test","plastic_viscosity_pa_s":[6,8,10,12,14],)"
      << R"("t500_s":[3.4,3.8,4.4,5.0,5.8]})";
  }
  CliResult r = runSccmixWith({"db", "import", f, "--kind", "table", "--default"}, db);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  r = runSccmixWith({"mix-table", "--grades", "60", "--count", "1", "--format", "json"}, db);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json m = json::parse(r.out)["grades"][0]["mixes"][0];
  EXPECT_EQ(m["predicted"]["table"], "slow");
  EXPECT_NEAR(m["predicted"]["t500_s"].get<double>(), 4.4, 0.01);  // 10 Pa s
  EXPECT_TRUE(m["predicted"]["t200_s"].is_null());                 // the table has no L-box column
}

TEST(CliMixTable, UnknownGradeFailsBeforeAnyWork) {
  const CliResult r = runSccmix({"mix-table", "--grades", "60,77"});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("77"), std::string::npos) << r.err;
  EXPECT_TRUE(r.out.empty()) << r.out;
}

TEST(CliMixTable, AnInfeasibleGradeIsReportedAndExitsFour) {
  // A copy of data/ whose grade 60 asks for 40 Pa s: out of reach.
  namespace fs = std::filesystem;
  const std::string dir = sccmix_test::tempDir() + "/data_infeasible";
  fs::remove_all(dir);
  fs::copy(SCCMIX_DATA_DIR, dir, fs::copy_options::recursive);
  json grades;
  {
    std::ifstream in(dir + "/grades.json");
    grades = json::parse(in);
  }
  for (auto& g : grades["grades"])
    if (g["id"] == "60") g["target_viscosity_pa_s"] = 40;
  {
    std::ofstream out(dir + "/grades.json");
    out << grades.dump(1);
  }
  const CliResult r =
      runSccmix({"--data-dir", dir, "mix-table", "--grades", "45,60", "--count", "2"});
  EXPECT_EQ(r.exit_code, 4) << r.err;
  EXPECT_NE(r.out.find("Grade 45"), std::string::npos);  // the feasible grade is still shown
  EXPECT_NE(r.out.find("infeasible"), std::string::npos) << r.out;  // and the other one says so
  EXPECT_NE(r.err.find("grade 60"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("binding constraint plastic_viscosity"), std::string::npos) << r.err;
}
