// `sccmix proportion`: the thesis's Ch. 7 worked example end to end (the
// documented JSON keys, the reproducible numbers to 0.5 %), flag parsing, errors.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>

#include "AppContext.h"
#include "CliRunner.h"
#include "ProportionCommand.h"

using nlohmann::json;

namespace {

constexpr double kRel = 0.005;
#define EXPECT_REL(actual, expected) \
  EXPECT_NEAR((actual), (expected), kRel* std::abs(expected)) << #actual

json workedExample(std::vector<std::string> extra = {}) {
  std::vector<std::string> args = {
      "proportion",
      "--target-viscosity",
      "10",
      "--paste-viscosity",
      "0.40",
      "--cement",
      "500",
      "--water",
      "138",
      "--superplasticiser",
      "19.32",
      "--t",
      "micro_silica=1.5,limestone_powder=1/1.5,sand=0.87,coarse_aggregate=1/0.87",
      "--order",
      "micro_silica,limestone_powder,coarse_aggregate,sand",
      "--water-binder",
      "0.24",
      "--sp-water",
      "0.14",
      "--json"};
  args.insert(args.end(), extra.begin(), extra.end());
  const CliResult r = runSccmix(args);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  return json::parse(r.out);
}

}  // namespace

TEST(CliProportion, WorkedExampleUXPhiAndFirstTrial) {
  const json j = workedExample();
  for (const char* key : {"u", "x", "phi", "trials", "recipe"}) EXPECT_TRUE(j.contains(key)) << key;
  EXPECT_REL(j["u"].get<double>(), 0.02041);
  EXPECT_REL(j["x"].get<double>(), 0.37795);
  EXPECT_REL(j["phi"]["micro_silica"].get<double>(), 0.0631);
  EXPECT_REL(j["phi"]["limestone_powder"].get<double>(), 0.3780);
  EXPECT_REL(j["phi"]["sand"].get<double>(), 0.3013);
  EXPECT_REL(j["phi"]["coarse_aggregate"].get<double>(), 0.1953);
  const json& t1 = j["trials"][0];
  for (const char* key :
       {"kg_per_m3", "paste_viscosity_pa_s", "plastic_viscosity_without_fibres_pa_s",
        "plastic_viscosity_pa_s", "error_pct"})
    EXPECT_TRUE(t1.contains(key)) << key;
  const json& kg = t1["kg_per_m3"];
  EXPECT_REL(kg["micro_silica"].get<double>(), 48.20);
  EXPECT_REL(kg["limestone_powder"].get<double>(), 506.83);
  EXPECT_REL(kg["coarse_aggregate"].get<double>(), 379.73);
  EXPECT_REL(kg["sand"].get<double>(), 793.73);
  EXPECT_REL(kg["water"].get<double>(), 131.57);
  EXPECT_REL(kg["superplasticiser"].get<double>(), 18.42);
  // the second trial, cement 495
  ASSERT_GE(j["trials"].size(), 2u);
  const json& kg2 = j["trials"][1]["kg_per_m3"];
  EXPECT_DOUBLE_EQ(kg2["cement"].get<double>(), 495);
  EXPECT_REL(kg2["micro_silica"].get<double>(), 47.96);
  EXPECT_REL(kg2["water"].get<double>(), 130.31);
  EXPECT_REL(kg2["superplasticiser"].get<double>(), 18.24);
  // the final trial is within tolerance and the recipe is a recipe v1
  EXPECT_TRUE(j["converged"].get<bool>());
  EXPECT_LE(std::abs(j["trials"].back()["error_pct"].get<double>()), 5.0);
  EXPECT_EQ(j["recipe"]["schema"], "sccmix.recipe/1");
  EXPECT_EQ(j["recipe"]["provenance"]["method"], "deeb-karihaloo-2013");
  EXPECT_EQ(j["predicted"]["table"], sccmix_test::defaultFlowTables());
}

TEST(CliProportion, PlainTValuesFollowTheOrder) {
  // The same t as above, written as plain values in the order of --order.
  const CliResult r =
      runSccmix({"proportion", "--paste-viscosity", "0.40", "--t", "1.5,1/1.5,1/0.87,0.87",
                 "--order", "micro_silica,limestone_powder,coarse_aggregate,sand", "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json j = json::parse(r.out);
  EXPECT_REL(j["phi"]["sand"].get<double>(), 0.3013);
  EXPECT_REL(j["trials"][0]["kg_per_m3"]["micro_silica"].get<double>(), 48.20);
}

TEST(CliProportion, FibresGoThroughTheFibreStep) {
  const json j = workedExample({"--fibres", "0.005"});
  const json& t = j["trials"][0];
  const double ratio = t["plastic_viscosity_pa_s"].get<double>() /
                       t["plastic_viscosity_without_fibres_pa_s"].get<double>();
  EXPECT_NEAR(ratio, 4.3150, 0.002);  // [4.5] for l/d = 30/0.55 at 0.5 %
  EXPECT_EQ(j["recipe"]["fibres"]["length_mm"], 30.0);
  EXPECT_EQ(j["recipe"]["fibres"]["diameter_mm"], 0.55);
}

TEST(CliProportion, RecipeRunsThroughViscosityWithTheSameResult) {
  const json j = workedExample();
  const std::string file = sccmix_test::tempDir() + "/proportioned.json";
  {
    std::ofstream o(file);
    o << j["recipe"].dump(2);
  }
  // The stepwise model depends on the order of the phases: give the same one
  // (recipe v1 has no order key; the default order adds sand before CA).
  const CliResult v = runSccmix({"viscosity", file, "--order",
                                 "micro_silica,limestone_powder,coarse_aggregate,sand", "--json"});
  ASSERT_EQ(v.exit_code, 0) << v.err;
  EXPECT_NEAR(json::parse(v.out)["plastic_viscosity_without_fibres_pa_s"].get<double>(),
              j["trials"].back()["plastic_viscosity_without_fibres_pa_s"].get<double>(), 1e-6);
}

TEST(CliProportion, TList) {
  const auto t = sccmix::app::parseTList({"sand=0.87", "coarse_aggregate=1/0.87"}, {});
  ASSERT_EQ(t.size(), 2u);
  EXPECT_DOUBLE_EQ(t[1].t, 1 / 0.87);
  EXPECT_THROW(sccmix::app::parseTList({"1.5"}, {}), sccmix::core::UsageError);
  EXPECT_THROW(sccmix::app::parseTList({"sand=abc"}, {}), sccmix::core::UsageError);
  EXPECT_THROW(sccmix::app::parseTList({"sand=1/0"}, {}), sccmix::core::UsageError);
  EXPECT_THROW(sccmix::app::parseTList({"sand=1", "sand=1"}, {}), sccmix::core::UsageError);
}

TEST(CliProportion, BadInputs) {
  // product of t away from 1: an input error naming t
  CliResult r = runSccmix(
      {"proportion", "--t", "micro_silica=1,limestone_powder=1,sand=1,coarse_aggregate=2"});
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.err.find("t"), std::string::npos) << r.err;
  r = runSccmix({"proportion", "--target-viscosity", "-3"});
  EXPECT_EQ(r.exit_code, 2) << r.err;
  r = runSccmix({"proportion", "--t", "1,2"});
  EXPECT_EQ(r.exit_code, 2) << r.err;
  r = runSccmix({"proportion", "--t", "unobtainium=1"});
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.err.find("unobtainium"), std::string::npos) << r.err;
}
