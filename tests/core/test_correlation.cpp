// Correlation tables: exact at the rows, monotone between them, flagged
// outside, named in every prediction; the data file equals the built-in table.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "core/Correlation.h"
#include "core/Errors.h"

namespace {

TEST(Correlation, ExactAtTheRows) {
  const auto t = sccmix::core::thesisMix4Table();
  for (auto method : {sccmix::core::Interpolation::Pchip, sccmix::core::Interpolation::Linear}) {
    for (size_t i = 0; i < t.plastic_viscosity_pa_s.size(); ++i) {
      const auto p = sccmix::core::predictFlowTimes(t, t.plastic_viscosity_pa_s[i], method);
      EXPECT_NEAR(*p.t500_s, t.t500_s[i], 1e-12);
      EXPECT_NEAR(*p.t200_s, t.t200_s[i], 1e-12);
      EXPECT_NEAR(*p.t400_s, t.t400_s[i], 1e-12);
      EXPECT_NEAR(*p.level_off_s, t.level_off_s[i], 1e-12);
      EXPECT_FALSE(p.extrapolated);
    }
  }
  // Mix 4's 10 Pa s: t500 2.2 s, as in its lab test.
  EXPECT_NEAR(*sccmix::core::predictFlowTimes(t, 10).t500_s, 2.2, 1e-12);
}

TEST(Correlation, MonotoneBetweenRowsAndWithinBrackets) {
  const auto t = sccmix::core::thesisMix4Table();
  for (auto method : {sccmix::core::Interpolation::Pchip, sccmix::core::Interpolation::Linear}) {
    double prev[4] = {0, 0, 0, 0};
    for (double eta = 6.0; eta <= 14.0 + 1e-9; eta += 0.01) {
      const auto p = sccmix::core::predictFlowTimes(t, eta, method);
      const double v[4] = {*p.t500_s, *p.t200_s, *p.t400_s, *p.level_off_s};
      for (int k = 0; k < 4; ++k) {
        EXPECT_GE(v[k], prev[k] - 1e-12) << "eta " << eta << " column " << k;
        prev[k] = v[k];
      }
      // No overshoot: within the bracketing rows.
      const size_t i = std::min<size_t>(3, static_cast<size_t>((eta - 6.0) / 2.0));
      EXPECT_GE(*p.t500_s, t.t500_s[i] - 1e-12);
      EXPECT_LE(*p.t500_s, t.t500_s[i + 1] + 1e-12);
    }
  }
}

TEST(Correlation, PchipKeepsFlatDataFlat) {
  const std::vector<double> x = {1, 2, 3, 4}, y = {1, 1, 2, 2};
  for (double q = 1; q <= 2; q += 0.1)
    EXPECT_NEAR(sccmix::core::interpolateMonotone(x, y, q), 1.0, 1e-12);
  for (double q = 3; q <= 4; q += 0.1)
    EXPECT_NEAR(sccmix::core::interpolateMonotone(x, y, q), 2.0, 1e-12);
}

TEST(Correlation, LinearBetweenRows) {
  const auto t = sccmix::core::thesisMix4Table();
  const auto p = sccmix::core::predictFlowTimes(t, 9, sccmix::core::Interpolation::Linear);
  EXPECT_NEAR(*p.t500_s, 2.05, 1e-12);
  EXPECT_NEAR(*p.level_off_s, 6.6, 1e-12);
}

TEST(Correlation, OutsideTheTableIsFlaggedAndDocumented) {
  const auto t = sccmix::core::thesisMix4Table();
  const auto hi = sccmix::core::predictFlowTimes(t, 16);
  EXPECT_TRUE(hi.extrapolated);
  EXPECT_NEAR(*hi.t500_s, 2.9 + 0.2 * 2, 1e-12);  // linear from the end interval
  EXPECT_DOUBLE_EQ(hi.table_max_viscosity_pa_s, 14);
  const auto lo = sccmix::core::predictFlowTimes(t, 4, sccmix::core::Interpolation::Pchip,
                                                 sccmix::core::Extrapolation::Clamp);
  EXPECT_TRUE(lo.extrapolated);
  EXPECT_DOUBLE_EQ(*lo.t500_s, 1.7);
  // Never a negative time.
  EXPECT_GE(*sccmix::core::predictFlowTimes(t, 0.01).t200_s, 0.0);
}

TEST(Correlation, EveryPredictionNamesItsTable) {
  auto t = sccmix::core::thesisMix4Table();
  EXPECT_EQ(sccmix::core::predictFlowTimes(t, 10).table, "thesis_mix4");
  t.name = "engine_mix3";
  t.t400_s.clear();  // a missing column gives no prediction
  const auto p = sccmix::core::predictFlowTimes(t, 10);
  EXPECT_EQ(p.table, "engine_mix3");
  EXPECT_FALSE(p.t400_s);
  EXPECT_TRUE(p.t500_s);
}

TEST(Correlation, BadTablesAreInputErrors) {
  auto t = sccmix::core::thesisMix4Table();
  t.plastic_viscosity_pa_s[2] = 7;  // not increasing
  EXPECT_THROW(sccmix::core::predictFlowTimes(t, 10), sccmix::core::InputError);
  t = sccmix::core::thesisMix4Table();
  t.t500_s.pop_back();
  EXPECT_THROW(sccmix::core::validateCorrelationTable(t), sccmix::core::InputError);
  EXPECT_THROW(sccmix::core::predictFlowTimes(sccmix::core::thesisMix4Table(), -1),
               sccmix::core::InputError);
}

TEST(Correlation, DataFileMatchesTheBuiltInTable) {
  std::ifstream in(std::string(SCCMIX_DATA_DIR) + "/tables/thesis_mix4.json");
  ASSERT_TRUE(in);
  const auto j = nlohmann::json::parse(in);
  const auto t = sccmix::core::thesisMix4Table();
  EXPECT_EQ(j.at("name"), t.name);
  EXPECT_EQ(j.at("plastic_viscosity_pa_s").get<std::vector<double>>(), t.plastic_viscosity_pa_s);
  EXPECT_EQ(j.at("t500_s").get<std::vector<double>>(), t.t500_s);
  EXPECT_EQ(j.at("lbox_t200_s").get<std::vector<double>>(), t.t200_s);
  EXPECT_EQ(j.at("lbox_t400_s").get<std::vector<double>>(), t.t400_s);
  EXPECT_EQ(j.at("lbox_level_off_s").get<std::vector<double>>(), t.level_off_s);
  EXPECT_DOUBLE_EQ(j.at("density_kg_m3").get<double>(), t.density_kg_m3);
}

}  // namespace
