// Strength models: the analytic gradients, the least-squares fit recovering
// the constants of synthetic data (exactly without noise, within its standard
// errors with noise), EN 206's cube/cylinder pairs and classes, the w/b search
// and the neighbours of an interpolated grade.
#include <gtest/gtest.h>

#include <cmath>

#include "TestMixes.h"
#include "core/CompressiveClasses_EN206.h"
#include "core/Errors.h"
#include "core/GradeInterpolation.h"
#include "core/Strength.h"
#include "core/StrengthFit_NLopt.h"
#include "core/Strength_Bolomey1935.h"
#include "core/Strength_Feret1892.h"

namespace {

using namespace sccmix::core;

/// 12 compositions spanning w/b 0.2-0.6 and both additions (kg/m3).
std::vector<StrengthComposition> syntheticCompositions() {
  const double c[] = {250, 300, 350, 400, 450, 500, 550, 320, 480, 380, 420, 520};
  const double ms[] = {0, 20, 40, 0, 60, 75, 100, 30, 0, 50, 10, 80};
  const double gg[] = {150, 100, 0, 80, 0, 40, 120, 200, 60, 0, 160, 250};
  const double w[] = {220, 200, 185, 170, 150, 140, 150, 210, 160, 165, 175, 190};
  std::vector<StrengthComposition> out;
  for (int i = 0; i < 12; ++i) {
    StrengthComposition x;
    x.cement_kg_m3 = c[i];
    x.cement_volume_m3 = c[i] / 2950;
    x.water_kg_m3 = w[i];
    x.water_volume_m3 = w[i] / 1000;
    x.air_volume_m3 = 0.01 * (i % 3);
    if (ms[i] > 0) x.additions.push_back({"micro_silica", ms[i], ms[i] / 2200});
    if (gg[i] > 0) x.additions.push_back({"ggbs", gg[i], gg[i] / 2900});
    out.push_back(x);
  }
  return out;
}

/// Samples of `model` at `truth`, plus noise[i % 4] MPa.
std::vector<StrengthSample> synthetic(const StrengthModel& model, const std::vector<double>& truth,
                                      double noise_mpa = 0) {
  const double pattern[] = {1, -1, -0.5, 0.5};
  std::vector<StrengthSample> s;
  int i = 0;
  for (const auto& c : syntheticCompositions()) {
    s.push_back(
        {"s" + std::to_string(i), c, model.cubeStrengthMpa(c, truth) + noise_mpa * pattern[i % 4]});
    ++i;
  }
  return s;
}

void expectGradientMatchesDifferences(const StrengthModel& m, const std::vector<double>& p) {
  for (const auto& c : syntheticCompositions()) {
    std::vector<double> g;
    const double f = m.cubeStrengthMpa(c, p, &g);
    for (size_t i = 0; i < p.size(); ++i) {
      std::vector<double> q = p;
      const double h = 1e-6 * std::max(1.0, std::abs(p[i]));
      q[i] += h;
      EXPECT_NEAR(g[i], (m.cubeStrengthMpa(c, q) - f) / h, 1e-4 * std::max(1.0, std::abs(g[i])))
          << m.id() << " parameter " << i;
    }
  }
}

TEST(Strength, GradientsMatchFiniteDifferences) {
  expectGradientMatchesDifferences(Strength_Feret1892(), {230, 1.7, 0.8, 0.3});
  expectGradientMatchesDifferences(Strength_Bolomey1935(), {25, 0.45, 1.3, 0.6, 0.4});
}

TEST(Strength, FeretLawAtOneComposition) {
  // v_ce = 500/2950 + 2 x 75/2200; f = K (v_ce / (v_ce + 0.138))^2
  const StrengthComposition c = strengthCompositionOf(testmix::mix4());
  const double vce = 500.0 / 2950 + 2 * 75.0 / 2200;
  EXPECT_NEAR(Strength_Feret1892().cubeStrengthMpa(c, {250, 2, 1, 0.3}),
              250 * std::pow(vce / (vce + 0.138), 2), 1e-9);
  // Bolomey: A ((500 + 0.5 x 75) / 138 - 0.5)
  EXPECT_NEAR(Strength_Bolomey1935().cubeStrengthMpa(c, {25, 0.5, 0.5, 1, 0.4}),
              25 * ((500 + 0.5 * 75) / 138 - 0.5), 1e-9);
}

TEST(StrengthFit, FeretRecoversTheConstantsOfSyntheticData) {
  Strength_Feret1892 m;
  const std::vector<double> truth = {230, 1.7, 0.8, 0.31};
  const StrengthFitResult r = StrengthFit_NLopt(m, m.defaultParameters()).fit(synthetic(m, truth));
  for (size_t i = 0; i < truth.size(); ++i)
    EXPECT_NEAR(r.parameters[i].value, truth[i], 1e-5 * std::max(1.0, truth[i])) << i;
  EXPECT_LT(r.summary.rms_mpa, 1e-6);
  EXPECT_LT(r.summary.loo_rms_mpa, 1e-5);
  EXPECT_EQ(r.summary.mixes, 12);
  EXPECT_TRUE(std::isnan(r.standard_errors[3]));  // k_fly_ash is held
}

TEST(StrengthFit, BolomeyRecoversTheConstantsOfSyntheticData) {
  Strength_Bolomey1935 m;
  const std::vector<double> truth = {24, 0.5, 1.2, 0.6, 0.4};
  const StrengthFitResult r = StrengthFit_NLopt(m, m.defaultParameters()).fit(synthetic(m, truth));
  for (size_t i = 0; i < truth.size(); ++i)
    EXPECT_NEAR(r.parameters[i].value, truth[i], 1e-5 * std::max(1.0, truth[i])) << i;
  EXPECT_LT(r.summary.loo_rms_mpa, 1e-5);
  // B freed: recovered too, from another truth.
  auto params = m.defaultParameters();
  params[1].fit = true;
  const std::vector<double> truth2 = {20, 0.3, 1.5, 0.5, 0.4};
  const StrengthFitResult r2 = StrengthFit_NLopt(m, params).fit(synthetic(m, truth2));
  for (size_t i = 0; i < truth2.size(); ++i)
    EXPECT_NEAR(r2.parameters[i].value, truth2[i], 1e-4 * std::max(1.0, truth2[i])) << i;
}

TEST(StrengthFit, WithNoiseTheTruthLiesWithinThreeStandardErrors) {
  for (int which = 0; which < 2; ++which) {
    std::unique_ptr<StrengthModel> m = makeStrengthModel(which ? "bolomey1935" : "feret1892");
    const std::vector<double> truth = which ? std::vector<double>{24, 0.5, 1.2, 0.6, 0.4}
                                            : std::vector<double>{230, 1.7, 0.8, 0.31};
    const StrengthFitResult r =
        StrengthFit_NLopt(*m, m->defaultParameters()).fit(synthetic(*m, truth, 2.0));
    // rms of the +-1, +-0.5 pattern x 2 MPa is 1.58 MPa; the fit absorbs part of it.
    EXPECT_GT(r.summary.rms_mpa, 0.5);
    EXPECT_LT(r.summary.rms_mpa, 1.6);
    EXPECT_GT(r.summary.loo_rms_mpa, r.summary.rms_mpa);  // out of sample is worse
    for (size_t i = 0; i < truth.size(); ++i) {
      if (!r.parameters[i].fit) continue;
      ASSERT_FALSE(std::isnan(r.standard_errors[i])) << m->id() << " " << i;
      EXPECT_LE(std::abs(r.parameters[i].value - truth[i]), 3 * r.standard_errors[i])
          << m->id() << " " << r.parameters[i].name;
    }
  }
}

TEST(StrengthFit, TooFewMixesOrABadStrengthIsAnInputError) {
  Strength_Feret1892 m;
  auto s = synthetic(m, {230, 1.7, 0.8, 0.31});
  s.resize(3);  // 3 fitted parameters need 4 mixes
  EXPECT_THROW(StrengthFit_NLopt(m, m.defaultParameters()).fit(s), InputError);
  s = synthetic(m, {230, 1.7, 0.8, 0.31});
  s[2].cube_strength_mpa = 0;
  EXPECT_THROW(StrengthFit_NLopt(m, m.defaultParameters()).fit(s), InputError);
  auto p = m.defaultParameters();
  p[1].value = 9;  // outside [0, 5]
  EXPECT_THROW(StrengthFit_NLopt(m, p), InputError);
}

TEST(CompressiveClassesEN206, CylinderFromCubeThroughTheClassPairs) {
  const auto cs = en206CompressiveClasses();
  validateCompressiveClasses(cs);
  for (const auto& c : cs) EXPECT_NEAR(cylinderFromCubeMpa(cs, c.cube_mpa), c.cylinder_mpa, 1e-12);
  EXPECT_NEAR(cylinderFromCubeMpa(cs, 71), 57.5, 1e-12);  // halfway C55/67 - C60/75
  EXPECT_NEAR(cylinderFromCubeMpa(cs, 230), 200, 1e-12);  // beyond C100/115: 100/115
  EXPECT_NEAR(cylinderFromCubeMpa(cs, 5), 4, 1e-12);      // below C8/10: 0.8
}

TEST(CompressiveClassesEN206, ClassMetAndLookup) {
  const auto cs = en206CompressiveClasses();
  EXPECT_EQ(compressiveClassMet(cs, 67, 55), "C55/67");
  EXPECT_EQ(compressiveClassMet(cs, 74.9, 59.9), "C55/67");
  EXPECT_EQ(compressiveClassMet(cs, 75, 59), "C55/67");  // both strengths must hold
  EXPECT_EQ(compressiveClassMet(cs, 200, 170), "C100/115");
  EXPECT_FALSE(compressiveClassMet(cs, 9, 7));
  EXPECT_EQ(findCompressiveClass(cs, "c 55/67").cube_mpa, 67);
  try {
    findCompressiveClass(cs, "C55/65");
    FAIL() << "no such class";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "strength_class");
    EXPECT_NE(std::string(e.what()).find("C55/67"), std::string::npos);  // lists the classes
  }
}

CalibratedStrengthModel bolomey(std::vector<double> p) {
  CalibratedStrengthModel m;
  m.model = std::make_shared<Strength_Bolomey1935>();
  m.parameters = m.model->defaultParameters();
  for (size_t i = 0; i < p.size(); ++i) m.parameters[i].value = p[i];
  m.fit.residual_sd_mpa = 10;
  m.fit.min_cube_strength_mpa = 35;
  m.fit.max_cube_strength_mpa = 160;
  return m;
}

TEST(StrengthPrediction, UncertaintyClassAndRange) {
  const CalibratedStrengthModel m = bolomey({25, 0.5, 0.5, 1.0, 0.4});
  const auto cs = en206CompressiveClasses();
  const StrengthPrediction p = predictStrength(m, strengthCompositionOf(testmix::mix4()), cs, 8);
  EXPECT_NEAR(p.cube_strength_mpa, 25 * ((500 + 0.5 * 75) / 138 - 0.5), 1e-9);
  EXPECT_NEAR(p.cube_strength_uncertainty_mpa, 10, 1e-12);  // no covariance: s alone
  EXPECT_NEAR(p.characteristic_cube_strength_mpa, p.cube_strength_mpa - 8, 1e-12);
  EXPECT_NEAR(p.cylinder_strength_mpa,
              cylinderFromCubeMpa(cs, p.characteristic_cube_strength_mpa) + 8, 1e-12);
  EXPECT_EQ(p.strength_class, compressiveClassMet(cs, p.characteristic_cube_strength_mpa,
                                                  p.characteristic_cylinder_strength_mpa));
  EXPECT_FALSE(p.extrapolated);
  const StrengthPrediction weak = predictStrength(bolomey({5, 0.5, 0.5, 1.0, 0.4}),
                                                  strengthCompositionOf(testmix::mix4()), cs, 8);
  EXPECT_TRUE(weak.extrapolated);  // 17.5 MPa, below the calibration
}

TEST(GradeInterpolation, WaterToBinderInvertsTheModel) {
  const CalibratedStrengthModel m = bolomey({25, 0.5, 0.5, 1.0, 0.4});
  StrengthComposition c = strengthCompositionOf(testmix::mix4());
  const double wb = waterToBinderFor(m, c, 78, 1000);
  c.water_kg_m3 = wb * 575;
  c.water_volume_m3 = c.water_kg_m3 / 1000;
  EXPECT_NEAR(m.model->cubeStrengthMpa(c, m.values()), 78, 1e-9);
  EXPECT_THROW(waterToBinderFor(m, c, 400, 1000), InputError);  // no w/b >= 0.10 reaches it
}

TEST(GradeInterpolation, NeighboursBracketTheTargetMean) {
  auto grade = [](std::string id, double f, double vf = 0) {
    Grade g;
    g.id = id;
    g.cube_strength_mpa = f;
    g.fibres_volume_fraction = vf;
    return g;
  };
  const std::vector<Grade> gs = {
      grade("35", 35),          grade("60", 60),   grade("80", 80),        grade("100", 100),
      grade("100f", 100, .005), grade("140", 140), grade("160", 160, .025)};
  GradeNeighbours n = neighbourGrades(gs, 78);
  EXPECT_EQ(n.lower->id, "60");
  EXPECT_EQ(n.upper->id, "80");
  EXPECT_NEAR(n.weight, 0.9, 1e-12);
  EXPECT_EQ(neighbourGrades(gs, 100).upper->id, "100");  // the grade without fibres first
  n = neighbourGrades(gs, 150);  // above 140 only the fibre grade brackets it
  EXPECT_EQ(n.lower->id, "140");
  EXPECT_EQ(n.upper->id, "160");
  n = neighbourGrades(gs, 35);
  EXPECT_EQ(n.lower->id, "35");
  EXPECT_EQ(n.upper->id, "35");
  EXPECT_THROW(neighbourGrades(gs, 30), InputError);
  EXPECT_THROW(neighbourGrades(gs, 170), InputError);
}

}  // namespace
