#include <gtest/gtest.h>

#include "TestMixes.h"
#include "core/Errors.h"
#include "core/Recipe.h"

namespace {

TEST(RecipeSummary, Mix4Figures) {
  const sccmix::core::RecipeSummary s = sccmix::core::computeRecipeSummary(testmix::mix4());
  EXPECT_NEAR(s.binder_kg_m3, 575, 1e-9);
  EXPECT_NEAR(s.water_to_binder, 0.24, 0.001);
  EXPECT_NEAR(s.water_to_cement, 0.276, 0.001);
  EXPECT_NEAR(s.superplasticiser_to_water, 0.14, 1e-12);
  // paste = cement, MS, LS, water, SP; solids = sand + CA (Table 4.4).
  const double paste = 500 / 2950.0 + 75 / 2200.0 + 200 / 2400.0 + 0.138 + 19.32 / 1070;
  const double solids = 700 / 2650.0 + 833 / 2800.0;
  EXPECT_NEAR(s.paste_volume_m3, paste, 1e-12);
  EXPECT_NEAR(s.solids_volume_m3, solids, 1e-12);
  EXPECT_NEAR(s.paste_to_solids, paste / solids, 1e-12);
  EXPECT_NEAR(s.total_volume_m3, paste + solids, 1e-12);
  EXPECT_NEAR(s.total_volume_m3, 1.0046, 1e-4);
  // Mix 4's fresh density: 2465.3 kg / 1.0046 m3; the thesis states 2454 kg/m3.
  EXPECT_NEAR(s.fresh_density_kg_m3, 2454, 0.005 * 2454);
  EXPECT_TRUE(s.warnings.empty());
}

TEST(RecipeSummary, VolumesAddUp) {
  const auto s = sccmix::core::computeRecipeSummary(testmix::mix6());
  double v = 0;
  for (const auto& c : s.volumes) v += c.volume_m3;
  EXPECT_NEAR(v, s.total_volume_m3, 1e-12);
  EXPECT_EQ(s.volumes.back().name, "steel_fibre");
  EXPECT_NEAR(s.volumes.back().mass_kg_m3, 39.0, 1e-9);
}

TEST(RecipeValidation, VolumeFarFromOneCubicMetreWarnsThenFails) {
  sccmix::core::Recipe r = testmix::mix4();
  r.constituents[r.indexOf("sand")].mass_kg_m3 = 700 + 2650 * 0.02;  // +2 %
  auto w = sccmix::core::validateRecipe(r);
  ASSERT_EQ(w.size(), 1u);
  EXPECT_NE(w[0].find("1.02"), std::string::npos) << w[0];
  r.constituents[r.indexOf("sand")].mass_kg_m3 = 700 + 2650 * 0.10;  // +10 %
  try {
    sccmix::core::validateRecipe(r);
    FAIL();
  } catch (const sccmix::core::InputError& e) {
    EXPECT_EQ(e.field(), "total volume");
    EXPECT_NE(std::string(e.what()).find("5 %"), std::string::npos) << e.what();
  }
}

TEST(RecipeValidation, NegativeAmountNamesTheField) {
  sccmix::core::Recipe r = testmix::mix4();
  r.constituents[r.indexOf("sand")].mass_kg_m3 = -5;
  try {
    sccmix::core::validateRecipe(r);
    FAIL();
  } catch (const sccmix::core::InputError& e) {
    EXPECT_EQ(e.field(), "kg_per_m3.sand");
    EXPECT_EQ(e.value(), "-5");
  }
}

TEST(RecipeValidation, FibresWithZeroLengthOrDiameter) {
  sccmix::core::Recipe r = testmix::mix6();
  r.fibres->length_m = 0;
  try {
    sccmix::core::validateRecipe(r);
    FAIL();
  } catch (const sccmix::core::InputError& e) {
    EXPECT_EQ(e.field(), "fibres.length_mm");
  }
  r = testmix::mix6();
  r.fibres->diameter_m = 0;
  try {
    sccmix::core::validateRecipe(r);
    FAIL();
  } catch (const sccmix::core::InputError& e) {
    EXPECT_EQ(e.field(), "fibres.diameter_mm");
  }
}

TEST(MaterialLibrary, SizeFractionsResolveAndUnknownNamesFail) {
  const auto lib = testmix::thesisLibrary();
  ASSERT_NE(lib.find("quartz_sand_9_300um"), nullptr);
  EXPECT_EQ(lib.find("quartz_sand_9_300um")->name, "quartz_sand");
  EXPECT_EQ(lib.find("coarse_aggregate_8mm")->name, "coarse_aggregate");
  EXPECT_EQ(lib.find("cement_extra"), nullptr);  // cement has no fractions
  try {
    lib.get("gravel", "kg_per_m3.gravel");
    FAIL();
  } catch (const sccmix::core::InputError& e) {
    EXPECT_EQ(e.field(), "kg_per_m3.gravel");
    EXPECT_NE(std::string(e.what()).find("unknown constituent"), std::string::npos);
  }
}

}  // namespace
