// sccmix::core::makeBatchTicket: scaling to a batch volume, yield correction, limits.
#include <gtest/gtest.h>

#include <cmath>

#include "core/BatchTicket.h"
#include "core/Errors.h"

namespace {

sccmix::core::Recipe twoThingRecipe(double cement_kg, double water_kg) {
  sccmix::core::Recipe r;
  r.id = "t";
  r.constituents.push_back(
      {"cement", "cement", sccmix::core::MaterialKind::Binder, "", 0, cement_kg, 3000});
  r.constituents.push_back(
      {"water", "water", sccmix::core::MaterialKind::Water, "", 0, water_kg, 1000});
  return r;
}

}  // namespace

TEST(BatchTicket, NominalScalingIsMassTimesVolume) {
  const sccmix::core::Recipe r = twoThingRecipe(1500, 500);  // 0.5 + 0.5 = 1.0 m3
  sccmix::core::BatchOptions o;
  o.batch_volume_m3 = 0.014;
  o.yield_correction = false;
  const auto t = sccmix::core::makeBatchTicket(r, o);
  ASSERT_EQ(t.lines.size(), 2u);
  EXPECT_EQ(t.lines[0].ingredient, "cement");
  EXPECT_EQ(t.lines[0].unit, "kg");
  EXPECT_NEAR(t.lines[0].amount, 21.0, 1e-12);
  EXPECT_NEAR(t.lines[1].amount, 7.0, 1e-12);
  EXPECT_NEAR(t.total_mass_kg, 28.0, 1e-12);
  EXPECT_NEAR(t.yield_m3, 0.014, 1e-15);
}

TEST(BatchTicket, YieldCorrectionFillsTheBatchVolume) {
  // 0.6 + 0.5 = 1.1 m3 per nominal m3: 6 m3 needs 6/1.1 of every amount.
  const sccmix::core::Recipe r = twoThingRecipe(1800, 500);
  sccmix::core::BatchOptions o;
  o.batch_volume_m3 = 6;
  const auto t = sccmix::core::makeBatchTicket(r, o);
  EXPECT_NEAR(t.recipe_volume_m3, 1.1, 1e-12);
  EXPECT_NEAR(t.scale, 6 / 1.1, 1e-12);
  EXPECT_NEAR(t.yield_m3, 6.0, 1e-12);
  EXPECT_NEAR(t.lines[0].amount, 1800 * 6 / 1.1, 1e-9);
  o.yield_correction = false;
  const auto n = sccmix::core::makeBatchTicket(r, o);
  EXPECT_NEAR(n.lines[0].amount, 1800 * 6.0, 1e-9);
  EXPECT_NEAR(n.yield_m3, 6.6, 1e-12);
}

TEST(BatchTicket, FibresAndAirCount) {
  sccmix::core::Recipe r = twoThingRecipe(1500, 490);  // 0.99 m3
  r.air_content = 0.005;
  sccmix::core::Fibres f;
  f.volume_fraction = 0.005;
  f.length_m = 0.03;
  f.diameter_m = 0.00055;
  f.density_kg_m3 = 7800;
  r.fibres = f;
  sccmix::core::BatchOptions o;
  o.batch_volume_m3 = 2;
  const auto t = sccmix::core::makeBatchTicket(r, o);
  EXPECT_NEAR(t.recipe_volume_m3, 1.0, 1e-12);
  ASSERT_EQ(t.lines.size(), 3u);
  EXPECT_EQ(t.lines[2].ingredient, "steel_fibre");
  EXPECT_NEAR(t.lines[2].amount, 39.0 * 2, 1e-9);
}

TEST(BatchTicket, BadVolumesAreInputErrors) {
  const sccmix::core::Recipe r = twoThingRecipe(1500, 500);
  for (double v : {0.0, -1.0, 1e9, std::nan("")}) {
    sccmix::core::BatchOptions o;
    o.batch_volume_m3 = v;
    try {
      sccmix::core::makeBatchTicket(r, o);
      FAIL() << v;
    } catch (const sccmix::core::InputError& e) {
      EXPECT_EQ(e.field(), "batch_volume_m3");
    }
  }
}

TEST(BatchTicket, LinesAreInBatchingOrder) {
  sccmix::core::Recipe r;
  r.id = "o";
  r.constituents.push_back({"water", "water", sccmix::core::MaterialKind::Water, "", 0, 150, 1000});
  r.constituents.push_back(
      {"sand", "sand", sccmix::core::MaterialKind::FineAggregate, "sand", 3, 800, 2650});
  r.constituents.push_back({"superplasticiser", "superplasticiser",
                            sccmix::core::MaterialKind::Admixture, "", 0, 3, 1070});
  r.constituents.push_back(
      {"cement", "cement", sccmix::core::MaterialKind::Binder, "", 0, 400, 3150});
  sccmix::core::BatchOptions o;
  const auto t = sccmix::core::makeBatchTicket(r, o);
  ASSERT_EQ(t.lines.size(), 4u);
  EXPECT_EQ(t.lines[0].ingredient, "cement");
  EXPECT_EQ(t.lines[1].ingredient, "sand");
  EXPECT_EQ(t.lines[2].ingredient, "water");
  EXPECT_EQ(t.lines[3].ingredient, "superplasticiser");
}
