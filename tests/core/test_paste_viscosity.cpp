// The paste model against the six paste viscosities back-derived from the
// thesis's mixes and the proportioning example (0.40 -> 0.41 Pa s).
#include <gtest/gtest.h>

#include <cmath>

#include "core/PasteViscosity.h"

namespace {

sccmix::core::PasteComposition paste(double cement, double water, double spw) {
  sccmix::core::PasteComposition p;
  p.cement_kg_m3 = cement;
  p.water_kg_m3 = water;
  p.superplasticiser_kg_m3 = spw * water;
  return p;
}

TEST(PasteModel, AnchoredOnMix4) {
  sccmix::core::PasteViscosity_KriegerDoughertySP m;
  const auto e = m.estimate(paste(500, 138, 0.14));
  ASSERT_TRUE(e.applies);
  EXPECT_NEAR(e.viscosity_pa_s, 0.40, 0.001);
}

TEST(PasteModel, ThesisExampleLowerWaterCementGivesPointFourOne) {
  sccmix::core::PasteViscosity_KriegerDoughertySP m;
  const auto e = m.estimate(paste(500, 131.57, 0.14));
  ASSERT_TRUE(e.applies);
  EXPECT_NEAR(std::round(e.viscosity_pa_s * 100) / 100, 0.41, 1e-9) << e.viscosity_pa_s;
}

TEST(PasteModel, FitsTheBackDerivedPastesWithinTenPercentRms) {
  struct Point {
    double cement, water, spw, eta;
  };
  const Point pts[] = {{210, 203.3, 0.009, 0.26}, {230, 210.3, 0.013, 0.32},
                       {294, 196, 0.025, 0.29},   {500, 138, 0.14, 0.40},
                       {500, 133.5, 0.12, 0.45},  {543.5, 188, 0.28, 0.28}};
  sccmix::core::PasteViscosity_KriegerDoughertySP m;
  double sum = 0;
  for (const auto& p : pts) {
    const auto e = m.estimate(paste(p.cement, p.water, p.spw));
    ASSERT_TRUE(e.applies) << e.reason;
    const double lr = std::log(e.viscosity_pa_s / p.eta);
    sum += lr * lr;
  }
  EXPECT_LT(std::sqrt(sum / 6), 0.10);
}

TEST(PasteModel, MoreWaterOrMoreSPLowersViscosity) {
  sccmix::core::PasteViscosity_KriegerDoughertySP m;
  const double base = m.estimate(paste(500, 138, 0.14)).viscosity_pa_s;
  EXPECT_LT(m.estimate(paste(500, 150, 0.14)).viscosity_pa_s, base);
  EXPECT_LT(m.estimate(paste(500, 138, 0.20)).viscosity_pa_s, base);
}

TEST(PasteModel, OutsideItsRangeItSaysWhy) {
  sccmix::core::PasteViscosity_KriegerDoughertySP m;
  const auto e = m.estimate(paste(100, 300, 0.0));
  EXPECT_FALSE(e.applies);
  EXPECT_NE(e.reason.find("outside the model's fitted range"), std::string::npos);
}

}  // namespace
