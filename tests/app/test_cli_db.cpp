// `sccmix db`: list, import, show, export; ids; errors.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "CliRunner.h"
#include "DbCommand.h"

using nlohmann::json;

namespace {
std::string freshDb(const std::string& name) {
  const std::string p = sccmix_test::tempDir() + "/" + name + ".db";
  for (const char* s : {"", "-wal", "-shm"}) std::filesystem::remove(p + s);
  return p;
}
}  // namespace

TEST(DbRef, Parses) {
  auto r = sccmix::app::parseDbRef("recipe:3");
  ASSERT_TRUE(r);
  EXPECT_EQ(r->kind, "recipe");
  EXPECT_EQ(r->id, 3);
  r = sccmix::app::parseDbRef("design:2:4");
  ASSERT_TRUE(r);
  EXPECT_EQ(r->kind, "design");
  EXPECT_EQ(*r->mix, 4);
  r = sccmix::app::parseDbRef("7", "run");
  ASSERT_TRUE(r);
  EXPECT_EQ(r->kind, "run");
  r = sccmix::app::parseDbRef("table:thesis_mix4");
  ASSERT_TRUE(r);
  EXPECT_EQ(r->name, "thesis_mix4");
  EXPECT_FALSE(sccmix::app::parseDbRef("mix4"));
  EXPECT_FALSE(sccmix::app::parseDbRef("data/mixes/mix4.json"));
  EXPECT_THROW(sccmix::app::parseDbRef("recipe:1:2"), sccmix::core::UsageError);
  EXPECT_THROW(sccmix::app::parseDbRef("recipe:x"), sccmix::core::UsageError);
}

TEST(CliDb, FreshDatabaseHasTheDefaultTable) {
  const std::string db = freshDb("cli_db_fresh");
  const auto r = runSccmixWith({"db", "list", "--json"}, db);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = json::parse(r.out);
  EXPECT_EQ(j["counts"]["recipes"], 0);
  EXPECT_EQ(j["counts"]["tables"], 1);
  const auto t = runSccmixWith({"db", "list", "tables", "--json"}, db);
  ASSERT_EQ(t.exit_code, 0) << t.err;
  const auto jt = json::parse(t.out);
  ASSERT_EQ(jt["tables"].size(), 1u);
  EXPECT_EQ(jt["tables"][0]["name"], "thesis_mix4");
  EXPECT_TRUE(jt["tables"][0]["default"].get<bool>());
}

TEST(CliDb, ImportShowExport) {
  const std::string db = freshDb("cli_db_ise");
  auto r = runSccmixWith({"db", "import", "mix4", "--json"}, db);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(json::parse(r.out)["id"], "recipe:1");
  r = runSccmixWith(
      {"db", "import", std::string(SCCMIX_DATA_DIR) + "/mixes/mix8.json", "--name", "fibre mix"},
      db);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("recipe:2"), std::string::npos) << r.out;

  r = runSccmixWith({"db", "list", "recipes", "--json"}, db);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto list = json::parse(r.out)["recipes"];
  ASSERT_EQ(list.size(), 2u);
  EXPECT_EQ(list[1]["name"], "fibre mix");

  r = runSccmixWith({"db", "show", "recipe:1"}, db);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(json::parse(r.out)["kg_per_m3"]["cement"], 500);
  r = runSccmixWith({"db", "show", "1"}, db);  // plain integer: a recipe
  ASSERT_EQ(r.exit_code, 0) << r.err;

  const std::string out = sccmix_test::tempDir() + "/db_export_mix4.json";
  r = runSccmixWith({"db", "export", "recipe:1", "--out", out}, db);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::ifstream in(out);
  const auto j = json::parse(in);
  EXPECT_EQ(j["id"], "mix4");
  // The exported file is a recipe: viscosity runs on it.
  r = runSccmixWith({"viscosity", out, "--json"}, db);
  ASSERT_EQ(r.exit_code, 0) << r.err;

  r = runSccmixWith({"db", "show", "table:thesis_mix4"}, db);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(json::parse(r.out)["t500_s"].size(), 5u);
}

TEST(CliDb, ImportOfABadRecipeWritesNothing) {
  const std::string db = freshDb("cli_db_bad");
  const std::string bad = sccmix_test::tempDir() + "/bad_recipe.json";
  {
    std::ofstream o(bad);
    o << R"({"kg_per_m3": {"cement": -5, "water": 180}})";
  }
  auto r = runSccmixWith({"db", "import", bad}, db);
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.err.find("kg_per_m3.cement"), std::string::npos) << r.err;
  r = runSccmixWith({"db", "list", "--json"}, db);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(json::parse(r.out)["counts"]["recipes"], 0);
}

TEST(CliDb, ImportATableAndUseIt) {
  const std::string db = freshDb("cli_db_table");
  const std::string f = sccmix_test::tempDir() + "/my_table.json";
  {
    std::ofstream o(f);
    o << R"({"name":"mine","source":"test","plastic_viscosity_pa_s":[5,10,20],"t500_s":[1,2,4]})";
  }
  auto r = runSccmixWith({"db", "import", f, "--kind", "table", "--json"}, db);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(json::parse(r.out)["name"], "mine");
  r = runSccmixWith({"db", "list", "tables", "--json"}, db);
  EXPECT_EQ(json::parse(r.out)["tables"].size(), 2u);
  // a table whose viscosities decrease is refused
  {
    std::ofstream o(f);
    o << R"({"name":"bad","plastic_viscosity_pa_s":[10,5],"t500_s":[1,2]})";
  }
  r = runSccmixWith({"db", "import", f, "--kind", "table"}, db);
  EXPECT_EQ(r.exit_code, 1) << r.err;
}

TEST(CliDb, ErrorsAndExitCodes) {
  const std::string db = freshDb("cli_db_err");
  auto r = runSccmixWith({"db", "show", "recipe:42"}, db);
  EXPECT_EQ(r.exit_code, 3);
  EXPECT_NE(r.err.find("no recipe:42"), std::string::npos) << r.err;
  r = runSccmixWith({"db", "show", "widget:1"}, db);
  EXPECT_EQ(r.exit_code, 2);
  r = runSccmixWith({"db", "list", "widgets"}, db);
  EXPECT_EQ(r.exit_code, 2);
  r = runSccmixWith({"db", "list"}, "/nonexistent-dir/x.db");
  EXPECT_EQ(r.exit_code, 3);
  EXPECT_NE(r.err.find("cannot open database /nonexistent-dir/x.db"), std::string::npos) << r.err;
}

TEST(CliDb, SimulationRunsStoredByTheEngineAreListedAndShown) {
  const std::string db = freshDb("cli_db_runs");
  {
    sccmix::app::Database d(db);
    sccmix::app::SimulationRunRecord run;
    run.scene = "slump";
    run.recipe_json = R"({"id":"mix4"})";
    run.parameters_json = R"({"particles":23581,"tau_y_pa":200})";
    run.results_json = R"({"t500_s":2.25,"stopped":false})";
    run.wall_time_s = 55.5;
    d.storeSimulationRun(run);
  }
  auto r = runSccmixWith({"db", "list", "runs", "--json"}, db);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto runs = json::parse(r.out)["runs"];
  ASSERT_EQ(runs.size(), 1u);
  EXPECT_EQ(runs[0]["id"], "run:1");
  EXPECT_EQ(runs[0]["scene"], "slump");
  r = runSccmixWith({"db", "show", "run:1"}, db);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = json::parse(r.out);
  EXPECT_DOUBLE_EQ(j["results"]["t500_s"].get<double>(), 2.25);
  EXPECT_EQ(j["parameters"]["particles"], 23581);
  EXPECT_DOUBLE_EQ(j["wall_time_s"].get<double>(), 55.5);
  // a run is not a recipe
  r = runSccmixWith({"export", "run:1"}, db);
  EXPECT_EQ(r.exit_code, 2) << r.err;
}

TEST(CliDb, DesignMixExportCarriesItsProvenance) {
  const std::string db = freshDb("cli_db_prov");
  auto r = runSccmixWith({"design", "--grade", "80", "--count", "2", "--json"}, db);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  r = runSccmixWith({"export", "design:1:2"}, db);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = json::parse(r.out);
  EXPECT_EQ(j["provenance"]["method"], "design-search:closest");
  EXPECT_EQ(j["provenance"]["inputs"]["grade"], "80");
  EXPECT_DOUBLE_EQ(j["provenance"]["target"]["plastic_viscosity_without_fibres_pa_s"].get<double>(),
                   10.0);
  EXPECT_EQ(j["provenance"]["source"], db + ": recipe:2");
  r = runSccmixWith({"export", "design:1:3"}, db);  // only two mixes
  EXPECT_EQ(r.exit_code, 3) << r.err;
  EXPECT_NE(r.err.find("has 2 mixes"), std::string::npos) << r.err;
}
