// Export: the exported recipe JSON re-imports (parseRecipe, and through the
// database) with the same viscosity; provenance is present.
#include <gtest/gtest.h>

#include <filesystem>

#include "CliRunner.h"
#include "DbCommand.h"
#include "ExportCommand.h"
#include "RecipeFile.h"
#include "core/Viscosity.h"

namespace {

sccmix::app::AppContext makeContext(const std::string& db) {
  sccmix::app::GlobalOptions g;
  g.data_dir = SCCMIX_DATA_DIR;
  g.db_path = db;
  return sccmix::app::AppContext(g);
}

double viscosity(const sccmix::core::Recipe& r, const sccmix::app::AppContext& ctx,
                 bool with_fibres) {
  sccmix::core::ViscosityOptions vo;
  vo.paste_model = ctx.pasteModel();
  const auto v = sccmix::core::estimateViscosity(r, vo);
  return with_fibres ? v.plastic_viscosity_pa_s : v.plastic_viscosity_without_fibres_pa_s;
}

}  // namespace

TEST(Export, RoundTripKeepsViscosityForEveryReferenceMix) {
  const std::string db = sccmix_test::tempDir() + "/export_rt.db";
  std::filesystem::remove(db);
  const sccmix::app::AppContext ctx = makeContext(db);
  for (const std::string& id : sccmix::app::referenceMixIds(ctx)) {
    const sccmix::app::SourcedRecipe src = sccmix::app::loadRecipeOrDbRef(id, ctx);
    const nlohmann::ordered_json exported = sccmix::app::exportRecipeJson(src, ctx);
    EXPECT_EQ(exported["schema"], "sccmix.recipe/1") << id;
    EXPECT_EQ(exported["provenance"]["method"], "given") << id;
    EXPECT_NE(exported["provenance"]["tool"].get<std::string>().find("sccmix"), std::string::npos);
    // re-import from the exported text
    const nlohmann::json back = nlohmann::json::parse(exported.dump());
    const sccmix::app::LoadedRecipe re =
        sccmix::app::parseRecipe(back, ctx.materials(), "exported " + id);
    for (bool fib : {false, true})
      EXPECT_NEAR(viscosity(re.recipe, ctx, fib), viscosity(src.loaded.recipe, ctx, fib),
                  1e-9 * viscosity(src.loaded.recipe, ctx, fib))
          << id;
    EXPECT_NEAR(exported["viscosity"]["plastic_viscosity_pa_s"].get<double>(),
                viscosity(re.recipe, ctx, true), 1e-9);
  }
}

TEST(Export, CliExportThenImportThenViscosityAgree) {
  const std::string dir = sccmix_test::tempDir();
  const std::string db = dir + "/export_cli.db";
  std::filesystem::remove(db);
  const std::string file = dir + "/mix6_exported.json";
  auto r = runSccmixWith({"export", "mix6", "--out", file}, db);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  r = runSccmixWith({"db", "import", file, "--json"}, db);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string id = nlohmann::json::parse(r.out)["id"];
  EXPECT_EQ(id.rfind("recipe:", 0), 0u);
  // export the stored recipe again, run viscosity on it
  const std::string file2 = dir + "/mix6_from_db.json";
  r = runSccmixWith({"export", id, "--out", file2}, db);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto a = runSccmixWith({"viscosity", "mix6", "--json"}, db);
  const auto b = runSccmixWith({"viscosity", file2, "--json"}, db);
  ASSERT_EQ(a.exit_code, 0) << a.err;
  ASSERT_EQ(b.exit_code, 0) << b.err;
  const auto ja = nlohmann::json::parse(a.out), jb = nlohmann::json::parse(b.out);
  EXPECT_NEAR(ja["plastic_viscosity_pa_s"].get<double>(), 41.80, 0.05);
  EXPECT_DOUBLE_EQ(ja["plastic_viscosity_pa_s"].get<double>(),
                   jb["plastic_viscosity_pa_s"].get<double>());
  EXPECT_DOUBLE_EQ(ja["plastic_viscosity_without_fibres_pa_s"].get<double>(),
                   jb["plastic_viscosity_without_fibres_pa_s"].get<double>());
}

TEST(Export, CsvBatchTicketForAnLBoxTrial) {
  const auto r =
      runSccmix({"export", "mix4", "--format", "csv", "--batch-volume", "0.014", "--nominal"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out.rfind("ingredient,unit,amount\n", 0), 0u) << r.out;
  EXPECT_NE(r.out.find("cement,kg,7.000\n"), std::string::npos) << r.out;  // 500 x 0.014
  EXPECT_NE(r.out.find("superplasticiser,kg,0.270\n"), std::string::npos)
      << r.out;  // 19.32 x 0.014
}

TEST(Export, JsonBatchIsYieldCorrected) {
  const auto r = runSccmix({"export", "mix4", "--batch-volume", "6"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_NEAR(j["batch"]["yield_m3"].get<double>(), 6.0, 1e-9);
  EXPECT_TRUE(j["batch"]["yield_corrected"].get<bool>());
  double total = 0;
  for (const auto& l : j["batch"]["lines"]) total += l["amount"].get<double>();
  EXPECT_NEAR(total, j["batch"]["total_mass_kg"].get<double>(), 1e-6);
}

TEST(Export, BadInputsExitNonZeroAndWriteNothing) {
  const std::string out = sccmix_test::tempDir() + "/never_written.csv";
  std::filesystem::remove(out);
  auto r = runSccmix({"export", "mix4", "--format", "csv", "--batch-volume", "0", "--out", out});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("batch_volume_m3"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(out));
  r = runSccmix({"export", "recipe:999"});
  EXPECT_EQ(r.exit_code, 3);
  EXPECT_NE(r.err.find("no recipe:999"), std::string::npos) << r.err;
  r = runSccmix({"export", "mix4", "--format", "xml"});
  EXPECT_EQ(r.exit_code, 2);
}
