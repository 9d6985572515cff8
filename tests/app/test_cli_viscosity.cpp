// End-to-end tests of `sccmix recipe show` and `sccmix viscosity`,
// including every bad input of the recipe format, and unit tests of the recipe
// reader at the app edge.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "AppContext.h"
#include "CliRunner.h"
#include "RecipeFile.h"
#include "core/Errors.h"
#include "core/Viscosity.h"

namespace {

using nlohmann::json;

std::string writeTemp(const std::string& name, const std::string& text) {
  const std::string path = sccmix_test::tempDir() + "/" + name;
  std::ofstream(path) << text;
  return path;
}

json parseOut(const CliResult& r) {
  EXPECT_EQ(r.exit_code, 0) << r.err;
  return json::parse(r.out);
}

const char* kMix4Body = R"("kg_per_m3": {"cement": 500, "micro_silica": 75, "limestone_powder": 200,
  "sand": 700, "coarse_aggregate": 833, "water": 138}, "superplasticiser_to_water": 0.14)";

TEST(CliViscosity, Mix6GivesFullPrecisionFigures) {
  const json j = parseOut(runSccmix({"viscosity", "mix6", "--json"}));
  EXPECT_NEAR(j["plastic_viscosity_without_fibres_pa_s"].get<double>(), 9.69, 0.001 * 9.69);
  EXPECT_NEAR(j["plastic_viscosity_pa_s"].get<double>(), 41.80, 0.001 * 41.80);
  EXPECT_DOUBLE_EQ(j["paste_viscosity_pa_s"].get<double>(), 0.40);
  ASSERT_EQ(j["steps"].size(), 5u);
  EXPECT_EQ(j["steps"][0]["phase"], "micro_silica");
  EXPECT_EQ(j["steps"][0]["model"], "einstein");
  EXPECT_EQ(j["steps"][1]["model"], "krieger_dougherty");
  EXPECT_EQ(j["steps"][4]["phase"], "fibres");
  for (const char* key : {"phase", "phi", "factor", "model", "viscosity_pa_s"})
    EXPECT_TRUE(j["steps"][2].contains(key)) << key;
}

TEST(CliViscosity, AllReferenceMixesRunByIdAndMix8FibreStep) {
  for (const char* id : {"mix1", "mix2", "mix3", "mix4", "mix5", "mix6", "mix7", "mix8"}) {
    const CliResult r = runSccmix({"viscosity", id, "--json"});
    EXPECT_EQ(r.exit_code, 0) << id << ": " << r.err;
  }
  // Mix 8 with the thesis's 3.1 Pa s without fibres: 2.5 % fibres give 54.48 Pa s.
  const json j = parseOut(runSccmix({"viscosity", "mix8", "--json"}));
  const double factor = j["steps"].back()["factor"].get<double>();
  EXPECT_NEAR(3.1 * factor, 54.48, 0.001 * 54.48);
}

TEST(CliViscosity, PasteModelFillsInAndSaysSo) {
  const CliResult text = runSccmix({"viscosity", "mix1"});
  EXPECT_EQ(text.exit_code, 0) << text.err;
  EXPECT_NE(text.out.find("estimated by the paste model"), std::string::npos) << text.out;
  const json j = parseOut(runSccmix({"viscosity", "mix1", "--json"}));
  EXPECT_EQ(j["paste_viscosity_source"], "model:krieger_dougherty_sp");
}

TEST(CliViscosity, PasteViscosityOrderAndPhiMaxFlags) {
  const json a = parseOut(runSccmix({"viscosity", "mix4", "--json", "--paste-viscosity", "0.8"}));
  EXPECT_NEAR(a["plastic_viscosity_pa_s"].get<double>(), 2 * 9.6865, 0.002 * 2 * 9.6865);
  const json b = parseOut(runSccmix({"viscosity", "mix4", "--json", "--order",
                                     "micro_silica,limestone_powder,coarse_aggregate,sand"}));
  EXPECT_EQ(b["steps"][2]["phase"], "coarse_aggregate");
  const json c = parseOut(runSccmix({"viscosity", "mix4", "--json", "--phi-max", "0.74"}));
  EXPECT_LT(c["plastic_viscosity_pa_s"].get<double>(), 9.6865);
}

TEST(CliRecipeShow, Mix4Figures) {
  const json j = parseOut(runSccmix({"recipe", "show", "mix4", "--json"}));
  EXPECT_NEAR(j["total_volume_m3"].get<double>(), 1.0046, 1e-4);
  EXPECT_NEAR(j["water_to_binder"].get<double>(), 0.24, 1e-3);
  EXPECT_NEAR(j["water_to_cement"].get<double>(), 0.276, 1e-3);
  EXPECT_NEAR(j["superplasticiser_to_water"].get<double>(), 0.14, 1e-9);
  EXPECT_NEAR(j["binder_kg_m3"].get<double>(), 575, 1e-9);
  EXPECT_GT(j["paste_to_solids"].get<double>(), 0.7);
  EXPECT_NEAR(j["fresh_density_kg_m3"].get<double>(), 2454, 0.005 * 2454);
}

TEST(CliRecipeShow, RecipeByPath) {
  const std::string p = writeTemp("by_path.json", std::string("{") + kMix4Body + "}");
  const json j = parseOut(runSccmix({"recipe", "show", p, "--json"}));
  EXPECT_NEAR(j["total_volume_m3"].get<double>(), 1.0046, 1e-4);
}

// ---- bad input: a clear message naming field, value and limit; non-zero exit.

TEST(CliBadInput, MalformedJsonGivesLineAndColumn) {
  const std::string p =
      writeTemp("malformed.json", "{\n  \"kg_per_m3\": {\n    \"cement\": 500,,\n  }\n}\n");
  const CliResult r = runSccmix({"viscosity", p});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("cannot parse recipe"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("line 3, column 19"), std::string::npos) << r.err;
}

TEST(CliBadInput, MissingFile) {
  const CliResult r = runSccmix({"viscosity", "/nonexistent/mix9.json"});
  EXPECT_EQ(r.exit_code, 3);
  EXPECT_NE(r.err.find("cannot open recipe /nonexistent/mix9.json"), std::string::npos) << r.err;
  const CliResult id = runSccmix({"viscosity", "mix9"});
  EXPECT_EQ(id.exit_code, 3);
  EXPECT_NE(id.err.find("not a reference mix id (mix1, mix2"), std::string::npos) << id.err;
}

TEST(CliBadInput, UnknownConstituent) {
  const std::string p =
      writeTemp("unknown.json", R"({"kg_per_m3": {"cement": 500, "water": 150, "gravel": 900}})");
  const CliResult r = runSccmix({"viscosity", p});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("kg_per_m3.gravel = \"gravel\": unknown constituent"), std::string::npos)
      << r.err;
}

TEST(CliBadInput, NegativeAndNonNumericAmounts) {
  std::string body = kMix4Body;
  const std::string neg = writeTemp(
      "negative.json", "{" + std::string(body).replace(body.find("700"), 3, "-700") + "}");
  CliResult r = runSccmix({"recipe", "show", neg});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("kg_per_m3.sand = -700: must be >= 0 kg/m3"), std::string::npos) << r.err;
  const std::string nan = writeTemp(
      "nonnumeric.json", "{" + std::string(body).replace(body.find("700"), 3, "\"lots\"") + "}");
  r = runSccmix({"recipe", "show", nan});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("kg_per_m3.sand = \"lots\": must be a number (kg/m3)"), std::string::npos)
      << r.err;
}

TEST(CliBadInput, SolidFractionAtPhiMax) {
  const std::string p =
      writeTemp("dense.json", R"({"kg_per_m3": {"cement": 560, "water": 180, "sand": 1700},
    "paste_viscosity_pa_s": 0.4})");
  const CliResult r = runSccmix({"viscosity", p});
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.err.find("phi of sand"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("phi_max = 0.63"), std::string::npos) << r.err;
}

TEST(CliBadInput, FibresWithZeroLengthOrDiameter) {
  for (const std::string& f : {std::string(R"("length_mm": 0, "diameter_mm": 0.55)"),
                               std::string(R"("length_mm": 30, "diameter_mm": 0)")}) {
    const std::string p =
        writeTemp("fibres.json", "{" + std::string(kMix4Body) +
                                     R"(, "fibres": {"volume_fraction": 0.005, )" + f + "}}");
    const CliResult r = runSccmix({"viscosity", p});
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_NE(r.err.find(f.find("length_mm\": 0") != std::string::npos
                             ? "fibres.length_mm = 0: must be > 0 mm"
                             : "fibres.diameter_mm = 0: must be > 0 mm"),
              std::string::npos)
        << r.err;
  }
}

TEST(CliBadInput, VolumeFarFromOneCubicMetre) {
  // +3 % of sand volume: a warning with the figure, still runs.
  const std::string warn =
      writeTemp("warn.json", R"({"kg_per_m3": {"cement": 500, "micro_silica": 75,
    "limestone_powder": 200, "sand": 780, "coarse_aggregate": 833, "water": 138},
    "superplasticiser_to_water": 0.14, "paste_viscosity_pa_s": 0.4})");
  CliResult r = runSccmix({"viscosity", warn, "--json"});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("warning: total volume is 1.03"), std::string::npos) << r.err;
  // Far beyond the 5 % tolerance: an error.
  const std::string bad =
      writeTemp("toolarge.json", R"({"kg_per_m3": {"cement": 500, "micro_silica": 75,
    "limestone_powder": 200, "sand": 1000, "coarse_aggregate": 833, "water": 138},
    "superplasticiser_to_water": 0.14, "paste_viscosity_pa_s": 0.4})");
  r = runSccmix({"viscosity", bad});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("total volume = 1.11"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("must be within 5 % of 1 m3"), std::string::npos) << r.err;
}

TEST(CliBadInput, NoPasteViscosityAndNoModelThatApplies) {
  // w/c 2.5: the paste model's fitted range ends at a cement fraction of 0.20.
  const std::string p = writeTemp("thin.json", R"({"kg_per_m3": {"cement": 200, "water": 500,
    "sand": 600, "coarse_aggregate": 580}})");
  const CliResult r = runSccmix({"viscosity", p});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("paste_viscosity_pa_s = missing"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("outside the model's fitted range"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("give --paste-viscosity"), std::string::npos) << r.err;
}

TEST(CliBadInput, BadFlagValues) {
  CliResult r = runSccmix({"viscosity", "mix4", "--paste-viscosity", "-1"});
  EXPECT_EQ(r.exit_code, 2);
  r = runSccmix({"viscosity", "mix4", "--phi-max", "2"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("phi-max"), std::string::npos) << r.err;
  r = runSccmix({"viscosity", "mix4", "--order", "sand,micro_silica"});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("order = missing"), std::string::npos) << r.err;
}

// ---- the reader at the app edge

TEST(RecipeReader, EveryReferenceMixReadsAsARecipe) {
  sccmix::app::GlobalOptions g;
  g.data_dir = SCCMIX_DATA_DIR;
  const sccmix::app::AppContext ctx(g);
  for (const auto& id : sccmix::app::referenceMixIds(ctx)) {
    SCOPED_TRACE(id);
    const sccmix::app::LoadedRecipe r = sccmix::app::loadRecipeFile(id, ctx);
    EXPECT_GT(r.recipe.massOfMaterial("superplasticiser"), 0);
    EXPECT_NO_THROW(sccmix::core::computeRecipeSummary(r.recipe));
  }
  EXPECT_EQ(sccmix::app::referenceMixIds(ctx).size(), 8u);
}

TEST(RecipeReader, RoundTripKeepsViscosity) {
  sccmix::app::GlobalOptions g;
  g.data_dir = SCCMIX_DATA_DIR;
  const sccmix::app::AppContext ctx(g);
  const sccmix::core::Recipe r = sccmix::app::loadRecipe("mix6", ctx);
  const sccmix::core::Recipe back =
      sccmix::app::parseRecipe(sccmix::app::recipeToJson(r), ctx.materials(), "round trip").recipe;
  EXPECT_DOUBLE_EQ(sccmix::core::estimateViscosity(back).plastic_viscosity_pa_s,
                   sccmix::core::estimateViscosity(r).plastic_viscosity_pa_s);
}

TEST(RecipeReader, PerRecipeDensityOverride) {
  sccmix::app::GlobalOptions g;
  g.data_dir = SCCMIX_DATA_DIR;
  const sccmix::app::AppContext ctx(g);
  json j = json::parse(std::string("{") + kMix4Body +
                       R"(, "densities_kg_m3": {"coarse_aggregate": 2700}})");
  const sccmix::core::Recipe r = sccmix::app::parseRecipe(j, ctx.materials(), "override").recipe;
  EXPECT_DOUBLE_EQ(r.constituents[r.indexOf("coarse_aggregate")].density_kg_m3, 2700);
  j["densities_kg_m3"] = {{"unobtainium", 1}};
  EXPECT_THROW(sccmix::app::parseRecipe(j, ctx.materials(), "override"), sccmix::core::InputError);
}

}  // namespace

namespace {

TEST(CliGlobalOptions, DbAfterTheSubcommand) {
  const std::string db = sccmix_test::tempDir() + "/after.db";
  const CliResult r = runSccmixWith({"db", "list", "--db", db}, sccmix_test::defaultTestDb());
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find(db), std::string::npos) << r.out;
}

TEST(CliProportion, ProportionedRecipeCarriesItsOrderAndReproducesItsViscosity) {
  const CliResult p = runSccmix({"proportion", "--paste-viscosity", "0.40", "--json"});
  ASSERT_EQ(p.exit_code, 0) << p.err;
  const json j = json::parse(p.out);
  ASSERT_TRUE(j["recipe"].contains("viscosity_order"));
  const std::string path = writeTemp("proportioned.json", j["recipe"].dump());
  const json v = parseOut(runSccmix({"viscosity", path, "--json", "-q"}));
  EXPECT_NEAR(v["plastic_viscosity_without_fibres_pa_s"].get<double>(),
              j["trials"].back()["plastic_viscosity_without_fibres_pa_s"].get<double>(), 1e-9);
}

}  // namespace
