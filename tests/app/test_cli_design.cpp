// `sccmix design`: grade 60 gives four distinct mixes of 1.000 m3 at w/b 0.50
// within 5 % of the target, the documented JSON keys,
// each mix a recipe v1 that `sccmix viscosity` reads with the same result,
// the db record, --out, and infeasible requests (exit 4, binding constraint).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "CliRunner.h"

using nlohmann::json;
namespace fs = std::filesystem;

namespace {
std::string freshDb(const std::string& name) {
  const std::string p = sccmix_test::tempDir() + "/" + name + ".db";
  for (const char* s : {"", "-wal", "-shm"}) fs::remove(p + s);
  return p;
}

double distance(const json& a, const json& b) {
  double d = 0;
  for (const auto& [k, v] : a["kg_per_m3"].items()) {
    const double x = v.get<double>(), y = b["kg_per_m3"].value(k, 0.0);
    if (std::max(x, y) > 0) d = std::max(d, std::abs(x - y) / std::max(x, y));
  }
  return d;
}
}  // namespace

TEST(CliDesign, Grade60FourDistinctMixesOfOneCubicMetre) {
  const std::string db = freshDb("design60");
  const CliResult r = runSccmixWith({"design", "--grade", "60", "--count", "4", "--json"}, db);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json j = json::parse(r.out);
  ASSERT_EQ(j["mixes"].size(), 4u);
  const double target = j["target_viscosity_pa_s"].get<double>();
  for (const auto& m : j["mixes"]) {
    for (const char* key :
         {"kg_per_m3", "volume_m3", "water_to_binder", "water_to_cement",
          "superplasticiser_to_water", "paste_to_solids", "plastic_viscosity_without_fibres_pa_s",
          "plastic_viscosity_pa_s", "target_viscosity_pa_s", "error_pct", "predicted", "classes",
          "schema", "paste_viscosity_pa_s"})
      EXPECT_TRUE(m.contains(key)) << key;
    for (const char* key : {"t500_s", "t200_s", "t400_s", "level_off_s", "table"})
      EXPECT_TRUE(m["predicted"].contains(key)) << key;
    EXPECT_EQ(m["predicted"]["table"], sccmix_test::defaultFlowTables());
    EXPECT_NEAR(m["volume_m3"].get<double>(), 1.000, 1e-4);
    EXPECT_NEAR(m["water_to_binder"].get<double>(), 0.50, 1e-6);
    EXPECT_LE(std::abs(m["plastic_viscosity_without_fibres_pa_s"].get<double>() - target),
              0.05 * target);
    EXPECT_LE(std::abs(m["error_pct"].get<double>()), 5.0);
    EXPECT_TRUE(m["classes"].contains("VS"));
  }
  for (size_t a = 0; a < 4; ++a)
    for (size_t b = a + 1; b < 4; ++b)
      EXPECT_GE(distance(j["mixes"][a], j["mixes"][b]), 0.05 - 1e-9) << a << b;
  // stored in the database
  EXPECT_EQ(j["design_id"], "design:1");
  const CliResult l = runSccmixWith({"db", "list", "designs", "--json"}, db);
  ASSERT_EQ(l.exit_code, 0) << l.err;
  const json designs = json::parse(l.out)["designs"];
  ASSERT_EQ(designs.size(), 1u);
  EXPECT_EQ(designs[0]["grade"], "60");
  EXPECT_EQ(designs[0]["mixes"], 4);
  const CliResult s = runSccmixWith({"db", "show", "design:1"}, db);
  ASSERT_EQ(s.exit_code, 0) << s.err;
  EXPECT_EQ(json::parse(s.out)["inputs"]["count"], 4);
}

TEST(CliDesign, EveryMixIsARecipeWithTheSameViscosity) {
  const std::string db = freshDb("design_visc");
  const std::string dir = sccmix_test::tempDir() + "/design_out";
  fs::remove_all(dir);
  const CliResult r =
      runSccmixWith({"design", "--grade", "100f", "--count", "2", "--json", "--out", dir}, db);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json j = json::parse(r.out);
  ASSERT_EQ(j["mixes"].size(), 2u);
  EXPECT_TRUE(fs::exists(dir + "/design.json"));
  for (int k = 1; k <= 2; ++k) {
    const std::string file = dir + "/100f_mix" + std::to_string(k) + ".json";
    ASSERT_TRUE(fs::exists(file)) << file;
    const json& m = j["mixes"][k - 1];
    const CliResult v = runSccmixWith({"viscosity", file, "--json"}, db);
    ASSERT_EQ(v.exit_code, 0) << v.err;
    const json vj = json::parse(v.out);
    EXPECT_NEAR(vj["plastic_viscosity_without_fibres_pa_s"].get<double>(),
                m["plastic_viscosity_without_fibres_pa_s"].get<double>(), 1e-9);
    EXPECT_NEAR(vj["plastic_viscosity_pa_s"].get<double>(),
                m["plastic_viscosity_pa_s"].get<double>(), 1e-9);
    EXPECT_GT(vj["plastic_viscosity_pa_s"].get<double>(),
              2 * vj["plastic_viscosity_without_fibres_pa_s"].get<double>());
    // and the stored copy exports to the same
    const CliResult e = runSccmixWith({"export", "design:1:" + std::to_string(k)}, db);
    ASSERT_EQ(e.exit_code, 0) << e.err;
    EXPECT_NEAR(json::parse(e.out)["viscosity"]["plastic_viscosity_pa_s"].get<double>(),
                m["plastic_viscosity_pa_s"].get<double>(), 1e-9);
  }
}

TEST(CliDesign, ObjectivesAndAir) {
  const CliResult a =
      runSccmix({"design", "--grade", "80", "--count", "1", "--objective", "min-cement", "--json"});
  const CliResult b =
      runSccmix({"design", "--grade", "80", "--count", "1", "--objective", "closest", "--json"});
  ASSERT_EQ(a.exit_code, 0) << a.err;
  ASSERT_EQ(b.exit_code, 0) << b.err;
  const double ca = json::parse(a.out)["mixes"][0]["kg_per_m3"]["cement"].get<double>();
  const double cb = json::parse(b.out)["mixes"][0]["kg_per_m3"]["cement"].get<double>();
  EXPECT_LE(ca, cb + 1e-6);
  const CliResult c =
      runSccmix({"design", "--grade", "60", "--count", "1", "--air", "2", "--json"});
  ASSERT_EQ(c.exit_code, 0) << c.err;
  const json m = json::parse(c.out)["mixes"][0];
  EXPECT_NEAR(m["air_content"].get<double>(), 0.02, 1e-12);
  EXPECT_NEAR(m["volume_m3"].get<double>(), 1.0, 1e-4);  // including the air
}

TEST(CliDesign, InfeasibleExitsFourNamingTheBindingConstraint) {
  const CliResult r = runSccmix({"design", "--grade", "60", "--target-viscosity", "40"});
  EXPECT_EQ(r.exit_code, 4) << r.err;
  EXPECT_NE(r.err.find("binding constraint plastic_viscosity"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("%"), std::string::npos) << r.err;
}

TEST(CliDesign, BadInputs) {
  CliResult r = runSccmix({"design", "--grade", "99"});
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.err.find("99"), std::string::npos) << r.err;
  r = runSccmix({"design"});
  EXPECT_EQ(r.exit_code, 2);
  r = runSccmix({"design", "--grade", "60", "--objective", "cheapest"});
  EXPECT_EQ(r.exit_code, 2);
  r = runSccmix({"design", "--grade", "C50/60", "--count", "1", "--json"});  // EN 206 name
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(json::parse(r.out)["grade"], "60");
}
