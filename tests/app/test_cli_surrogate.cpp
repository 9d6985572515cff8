// The flow-time surrogates end to end: `tables fit` reports each model's leave-one-out errors
// for file and database tables, reproducibly; mix-table, design, recipe show and proportion
// predict from the source --table/--model or data/tables/defaults.json names, with sds; design
// by flow target (--t500, also --target-t500; --t400, --level-off) carries the implied
// viscosity and its range.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "Checkpoint.h"
#include "CliRunner.h"
#include "Database.h"
#include "FlowSource.h"
#include "core/Correlation.h"

namespace fs = std::filesystem;
using nlohmann::json;
using sccmix_test::tempDir;

namespace {

/// A smooth made-up law of the flow times (s) in viscosity, density and yield stress.
double law(double eta, double rho, double tau, double scale) {
  return scale * std::pow(eta, 0.8) * (1 + 0.01 * (eta - 10) * (eta - 10)) *
         std::pow(rho / 2400, 1.5) * (1 + 0.01 * tau);
}

/// A table of several families in the data/tables format (per-row density and yield stress).
std::string gridFile(const std::string& name) {
  json j;
  j["name"] = name;
  j["source"] = "test: a smooth law on a 5 x 3 x 3 grid";
  for (const char* k :
       {"plastic_viscosity_pa_s", "density_kg_m3", "yield_stress_pa", "t500_s", "lbox_level_off_s"})
    j[k] = json::array();
  for (double rho : {2300.0, 2425.0, 2550.0})
    for (double tau : {5.0, 25.0, 50.0})
      for (double eta : {6.0, 8.0, 10.0, 12.0, 14.0}) {
        j["plastic_viscosity_pa_s"].push_back(eta);
        j["density_kg_m3"].push_back(rho);
        j["yield_stress_pa"].push_back(tau);
        j["t500_s"].push_back(law(eta, rho, tau, 0.35));
        j["lbox_level_off_s"].push_back(law(eta, rho, tau, 1.1));
      }
  const std::string path = tempDir() + "/" + name + ".json";
  std::ofstream(path) << j.dump(1);
  return path;
}

std::string freshDb(const std::string& name) {
  const std::string db = tempDir() + "/" + name + ".db";
  for (const char* s : {"", "-wal", "-shm"}) fs::remove(db + s);
  return db;
}

json runJson(const std::vector<std::string>& args, const std::string& db) {
  const CliResult r = runSccmixWith(args, db);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  return r.exit_code == 0 ? json::parse(r.out) : json();
}

}  // namespace

TEST(TablesFit, ReportsTheLeaveOneOutErrorsOfEachModelReproducibly) {
  const std::string db = freshDb("fit_thesis");
  const CliResult a = runSccmixWith({"tables", "fit", "thesis_mix4", "--json"}, db);
  ASSERT_EQ(a.exit_code, 0) << a.err;
  EXPECT_EQ(runSccmixWith({"tables", "fit", "thesis_mix4", "--json"}, db).out, a.out);
  const json j = json::parse(a.out);
  EXPECT_EQ(j["rows"], 5);
  ASSERT_EQ(j["models"].size(), 2u);
  EXPECT_EQ(j["models"][0]["model"], "gp");
  EXPECT_EQ(j["models"][1]["model"], "quadratic");
  EXPECT_FALSE(j["inputs"]["density_kg_m3"]["varies"].get<bool>());  // one density: dropped
  for (const auto& m : j["models"])
    for (const char* k : {"t500_s", "t200_s", "t400_s", "level_off_s"}) {
      const json& o = m["outputs"][k];
      EXPECT_EQ(o["rows"], 5) << m["model"] << " " << k;
      EXPECT_GT(o["loo"]["rms_pct"].get<double>(), 0.0);
      EXPECT_LT(o["loo"]["rms_pct"].get<double>(), 15.0) << m["model"] << " " << k;
      EXPECT_GE(o["loo"]["max_abs_s"].get<double>(), o["loo"]["rms_s"].get<double>());
      EXPECT_TRUE(o["loo"]["closed_form"].get<bool>());
    }
  EXPECT_TRUE(j["models"][0]["outputs"]["t500_s"]["parameters"].contains(
      "length_scale_plastic_viscosity_pa_s_scaled"));
  const CliResult text = runSccmixWith({"tables", "fit", "thesis_mix4", "--model", "all"}, db);
  ASSERT_EQ(text.exit_code, 0) << text.err;
  EXPECT_NE(text.out.find("monotone:"), std::string::npos) << text.out;
  EXPECT_NE(text.out.find("LOO RMS (%)"), std::string::npos);
}

TEST(TablesFit, FitsAFileTableOfSeveralFamiliesAndADatabaseTable) {
  const std::string db = freshDb("fit_grid");
  const std::string file = gridFile("grid_fit");
  const json j = runJson({"tables", "fit", file, "--model", "gp", "--json"}, db);
  EXPECT_EQ(j["rows"], 45);
  for (const char* in : {"plastic_viscosity_pa_s", "density_kg_m3", "yield_stress_pa"})
    EXPECT_TRUE(j["inputs"][in]["varies"].get<bool>()) << in;
  const json& t500 = j["models"][0]["outputs"]["t500_s"];
  EXPECT_EQ(t500["rows"], 45);
  EXPECT_LT(t500["loo"]["rms_pct"].get<double>(), 1.0);
  EXPECT_FALSE(j["models"][0]["outputs"]["t200_s"]["fitted"].get<bool>());  // no such column
  // the same rows from the database, by name
  ASSERT_EQ(runSccmixWith({"db", "import", file, "--kind", "table"}, db).exit_code, 0);
  const json d = runJson({"tables", "fit", "grid_fit", "--model", "gp", "--json"}, db);
  EXPECT_EQ(d["models"], j["models"]);
  EXPECT_EQ(runSccmixWith({"tables", "fit", "no_such_table"}, db).exit_code, 3);
}

TEST(SurrogatePredictions, MixTableNamesItsSourceAndCarriesSds) {
  const std::string db = freshDb("mixtable_gp");
  const std::string file = gridFile("grid_mt");
  const json j = runJson({"mix-table", "--grades", "60", "--count", "1", "--format", "json",
                          "--table", file, "--model", "gp"},
                         db);
  EXPECT_EQ(j["flow_source"]["model"], "gp");
  const json& p = j["grades"][0]["mixes"][0]["predicted"];
  EXPECT_EQ(p["table"], "grid_mt");
  EXPECT_EQ(p["model"], "gp");
  EXPECT_TRUE(p["uncertainty_known"].get<bool>());
  EXPECT_GT(p["t500_sd_s"].get<double>(), 0.0);
  EXPECT_TRUE(p["t200_s"].is_null());  // the table has no t200
  const double eta = p["plastic_viscosity_pa_s"], rho = p["density_kg_m3"];
  const double tau = p["yield_stress_pa"];
  EXPECT_NEAR(p["t500_s"].get<double>(), law(eta, rho, tau, 0.35),
              3 * p["t500_sd_s"].get<double>());
  const CliResult text = runSccmixWith(
      {"mix-table", "--grades", "60", "--count", "1", "--table", file, "--model", "quadratic"}, db);
  ASSERT_EQ(text.exit_code, 0) << text.err;
  EXPECT_NE(text.out.find(" ± "), std::string::npos) << text.out;
  EXPECT_NE(text.out.find("by quadratic fitted to grid_mt"), std::string::npos) << text.out;
}

TEST(SurrogatePredictions, TheDefaultSourceIsNamedByDataTablesDefaults) {
  const std::string dir = tempDir() + "/data_defaults";
  fs::remove_all(dir);
  fs::copy(SCCMIX_DATA_DIR, dir, fs::copy_options::recursive);
  fs::copy_file(gridFile("grid_default"), dir + "/tables/grid_default.json");
  std::ofstream(dir + "/tables/defaults.json")
      << R"({"tables": ["grid_default"], "model": "quadratic"})";
  const json j = runJson(
      {"--data-dir", dir, "mix-table", "--grades", "80", "--count", "1", "--format", "json"},
      freshDb("defaults_file"));
  const json& p = j["grades"][0]["mixes"][0]["predicted"];
  EXPECT_EQ(p["table"], "grid_default");
  EXPECT_EQ(p["model"], "quadratic");
  // shipped: the engine's tables with the Gaussian process, an sd for every time; the grade's
  // mix lies inside the slump grid, so its t500 is not extrapolated
  const json d = runJson({"mix-table", "--grades", "80", "--count", "1", "--format", "json"},
                         freshDb("defaults_shipped"));
  const json& q = d["grades"][0]["mixes"][0]["predicted"];
  EXPECT_EQ(q["table"], sccmix_test::defaultFlowTables());
  EXPECT_EQ(q["model"], "gp");
  EXPECT_TRUE(q["uncertainty_known"].get<bool>());
  for (const char* sd : {"t500_sd_s", "t200_sd_s", "t400_sd_s", "level_off_sd_s"})
    EXPECT_GT(q[sd].get<double>(), 0.0) << sd;
  for (const auto& out : q["extrapolated_outputs"]) EXPECT_NE(out, "t500_s");
  EXPECT_TRUE(d["flow_source"]["stale_tables"].empty()) << "shipped tables of another engine";
  // the thesis's table by name: monotone, no sd, the family's inputs named
  const json th = runJson(
      {"mix-table", "--grades", "80", "--count", "1", "--format", "json", "--table", "thesis_mix4"},
      freshDb("defaults_thesis"));
  const json& r = th["grades"][0]["mixes"][0]["predicted"];
  EXPECT_EQ(r["table"], "thesis_mix4");
  EXPECT_EQ(r["model"], "monotone");
  EXPECT_TRUE(r["t500_sd_s"].is_null());
  EXPECT_FALSE(r["uncertainty_known"].get<bool>());
  EXPECT_EQ(r["inputs_not_modelled"], json({"density_kg_m3", "yield_stress_pa"}));
}

TEST(DesignByFlowTarget, T500IsTheOldTargetT500) {
  const std::string db = freshDb("flow_target");
  json a = runJson({"design", "--grade", "80", "--count", "1", "--t500", "2.5", "--table",
                    "thesis_mix4", "--json"},
                   db);
  json b = runJson({"design", "--grade", "80", "--count", "1", "--target-t500", "2.5", "--table",
                    "thesis_mix4", "--json"},
                   db);
  const double eta = sccmix::core::viscosityForT500(sccmix::core::thesisMix4Table(), 2.5);
  EXPECT_DOUBLE_EQ(a["flow_target"]["plastic_viscosity_pa_s"].get<double>(), eta);
  EXPECT_DOUBLE_EQ(a["target_viscosity_pa_s"].get<double>(), eta);
  EXPECT_TRUE(a["flow_target"]["plastic_viscosity_low_pa_s"].is_null());  // monotone: unknown
  a.erase("design_id");
  b.erase("design_id");
  EXPECT_EQ(a, b);
  // t500 and level-off of one thesis row: its viscosity
  const json two = runJson({"design", "--grade", "80", "--count", "1", "--t500", "2.2",
                            "--level-off", "6.9", "--table", "thesis_mix4", "--json"},
                           db);
  EXPECT_NEAR(two["flow_target"]["plastic_viscosity_pa_s"].get<double>(), 10.0, 0.05);
  const CliResult out =
      runSccmixWith({"design", "--grade", "80", "--t500", "9", "--table", "thesis_mix4"}, db);
  EXPECT_EQ(out.exit_code, 1);
  EXPECT_NE(out.err.find("--target-t500"), std::string::npos) << out.err;
  EXPECT_EQ(
      runSccmixWith({"design", "--grade", "80", "--t400", "0.6", "--target-viscosity", "9"}, db)
          .exit_code,
      2);
}

TEST(DesignByFlowTarget, TheGpGivesTheViscosityAndItsRange) {
  const std::string db = freshDb("flow_target_gp");
  const std::string file = gridFile("grid_target");
  const json j = runJson({"design", "--grade", "60", "--count", "2", "--t500", "3.0", "--table",
                          file, "--model", "gp", "--json"},
                         db);
  const json& ft = j["flow_target"];
  const double eta = ft["plastic_viscosity_pa_s"];
  EXPECT_LT(ft["plastic_viscosity_low_pa_s"].get<double>(), eta);
  EXPECT_GT(ft["plastic_viscosity_high_pa_s"].get<double>(), eta);
  EXPECT_NEAR(ft["predicted"]["t500_s"].get<double>(), 3.0, 1e-6);
  EXPECT_EQ(ft["model"], "gp");
  for (const auto& m : j["mixes"]) {
    const json& p = m["predicted"];
    // the mixes have the grade's viscosity target, their own density: near the target
    EXPECT_NEAR(p["t500_s"].get<double>(), 3.0, 0.05 * 3.0) << p.dump();
  }
}

TEST(SurrogatePredictions, RecipeShowAndProportionPredictFromTheSource) {
  const std::string db = freshDb("recipe_show");
  const json r = runJson({"recipe", "show", "mix4", "--table", "thesis_mix4", "--json"}, db);
  const json& p = r["predicted"];
  EXPECT_EQ(p["table"], "thesis_mix4");
  EXPECT_DOUBLE_EQ(p["t500_s"].get<double>(),
                   *sccmix::core::predictFlowTimes(sccmix::core::thesisMix4Table(),
                                                   p["plastic_viscosity_pa_s"].get<double>())
                        .t500_s);
  EXPECT_NEAR(p["density_kg_m3"].get<double>(), r["fresh_density_kg_m3"].get<double>(), 1e-9);
  const json g =
      runJson({"recipe", "show", "mix4", "--table", "thesis_mix4", "--json", "--model", "gp"}, db);
  EXPECT_EQ(g["predicted"]["model"], "gp");
  EXPECT_TRUE(g["predicted"]["extrapolated"].get<bool>());  // mix4's density is not the table's
  EXPECT_GT(g["predicted"]["t500_sd_s"].get<double>(), 0.0);
  const json q =
      runJson({"proportion", "--table", "thesis_mix4", "--json", "--model", "quadratic"}, db);
  EXPECT_EQ(q["predicted"]["model"], "quadratic");
  EXPECT_TRUE(q["predicted"]["t500_sd_s"].is_number());
}

TEST(DesignByFlowTarget, VerifyRunsTheEngineOnEachMix) {
  const std::string db = freshDb("verify");
  fs::remove_all(db + ".verify");
  const json j = runJson({"design", "--grade", "80", "--count", "1", "--t500", "2.2", "--verify",
                          "--verify-particles", "2000", "--verify-until", "4", "-q", "--json"},
                         db);
  ASSERT_EQ(j["verification"].size(), 1u);
  const json& v = j["verification"][0];
  EXPECT_EQ(v["recipe"], j["design_id"].get<std::string>() + ":1");
  EXPECT_TRUE(fs::exists(v["recipe_file"].get<std::string>()));
  const json& t = v["t500_s"];
  EXPECT_DOUBLE_EQ(t["predicted_s"].get<double>(),
                   j["mixes"][0]["predicted"]["t500_s"].get<double>());
  ASSERT_TRUE(t["simulated_s"].is_number()) << v.dump();
  EXPECT_DOUBLE_EQ(t["difference_s"].get<double>(),
                   t["simulated_s"].get<double>() - t["predicted_s"].get<double>());
  // the default source (the engine's tables, gp) states an sd
  ASSERT_TRUE(t["predicted_sd_s"].is_number()) << v.dump();
  EXPECT_EQ(t["within_one_sd"].get<bool>(),
            std::abs(t["difference_s"].get<double>()) <= t["predicted_sd_s"].get<double>());
  // the difference in sd, and the two-sd test of it
  ASSERT_TRUE(t["difference_in_sd"].is_number()) << v.dump();
  EXPECT_DOUBLE_EQ(t["difference_in_sd"].get<double>(),
                   t["difference_s"].get<double>() / t["predicted_sd_s"].get<double>());
  EXPECT_EQ(t["within_two_sd"].get<bool>(), std::abs(t["difference_in_sd"].get<double>()) <= 2.0);
  // the run is stored
  const CliResult show = runSccmixWith({"db", "show", v["slump_run_id"].get<std::string>()}, db);
  EXPECT_EQ(show.exit_code, 0) << show.err;
}

TEST(SurrogatePredictions, ARebuiltTableIsReadAgainInTheSameProcess) {
  // as under `sccmix serve`: the fit is cached, but never for tables that changed
  sccmix::app::GlobalOptions g;
  g.data_dir = SCCMIX_DATA_DIR;
  g.db_path = freshDb("rebuilt");
  const sccmix::app::AppContext ctx(g);
  auto db = sccmix::app::openProjectDatabase(ctx);
  auto store = [&](double scale) {
    json t = {{"name", "t"},
              {"density_kg_m3", 2400},
              {"plastic_viscosity_pa_s", {6, 10, 14}},
              {"t500_s", {1.5 * scale, 2.0 * scale, 2.8 * scale}}};
    sccmix::app::CorrelationTableRecord rec;
    rec.name = "t";
    rec.source = "test";
    rec.json = t.dump();
    db->upsertCorrelationTable(rec);
  };
  sccmix::app::FlowSourceOptions o;
  o.tables = {"t"};
  o.model = "gp";
  store(1.0);
  const double a =
      *sccmix::app::loadFlowSource(o, ctx, *db).surrogate->predict(10, 2400, 12).t500_s;
  const double again =
      *sccmix::app::loadFlowSource(o, ctx, *db).surrogate->predict(10, 2400, 12).t500_s;
  EXPECT_EQ(a, again);
  store(2.0);
  const double b =
      *sccmix::app::loadFlowSource(o, ctx, *db).surrogate->predict(10, 2400, 12).t500_s;
  EXPECT_NEAR(b / a, 2.0, 0.02);
}

TEST(SurrogatePredictions, ATableOfAnotherEngineVersionIsNamedStale) {
  const std::string db = freshDb("stale");
  json t = json::parse(std::ifstream(gridFile("grid_stale")));
  t["provenance"] = {{"engine_version", "0.0.1+engine.0"}, {"runs", json::array()}};
  const std::string old = tempDir() + "/grid_stale_old.json";
  std::ofstream(old) << t.dump();
  const CliResult r = runSccmixWith({"mix-table", "--grades", "80", "--count", "1", "--format",
                                     "json", "--table", old, "--model", "gp"},
                                    db);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("correlation table grid_stale was built by engine 0.0.1+engine.0"),
            std::string::npos)
      << r.err;
  EXPECT_EQ(json::parse(r.out)["flow_source"]["stale_tables"], json({"grid_stale"}));
  // the same table built by this engine: no warning
  t["provenance"]["engine_version"] = sccmix::app::checkpointEngineVersion();
  std::ofstream(old) << t.dump();
  const CliResult now = runSccmixWith({"mix-table", "--grades", "80", "--count", "1", "--format",
                                       "json", "--table", old, "--model", "gp"},
                                      db);
  ASSERT_EQ(now.exit_code, 0) << now.err;
  EXPECT_EQ(now.err.find("was built by engine"), std::string::npos) << now.err;
  EXPECT_TRUE(json::parse(now.out)["flow_source"]["stale_tables"].empty());
}
