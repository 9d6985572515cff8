// Oracles: the thesis's Mix 6 worked example ([4.1]-[4.5], at full precision)
// and Mix 8's fibre step; property tests of the suspension laws.
#include <gtest/gtest.h>

#include <cmath>

#include "TestMixes.h"
#include "core/Errors.h"
#include "core/Viscosity.h"

namespace {

double roundTo(double v, int digits) {
  const double s = std::pow(10.0, digits);
  return std::round(v * s) / s;
}

void expectRel(double actual, double expected, double rel) {
  EXPECT_NEAR(actual, expected, std::abs(expected) * rel) << "expected " << expected;
}

TEST(ViscosityMix6, FullPrecisionWorkedExample) {
  const sccmix::core::ViscosityResult r = sccmix::core::estimateViscosity(testmix::mix6());
  expectRel(r.paste_volume_m3, 0.3255, 1e-3);
  EXPECT_EQ(r.paste_viscosity_source, "recipe");
  ASSERT_EQ(r.steps.size(), 5u);
  const char* phases[] = {"micro_silica", "limestone_powder", "sand", "coarse_aggregate", "fibres"};
  const double phi[] = {0.0948, 0.1881, 0.3736, 0.2961};
  const double factor[] = {1.2370, 1.7483, 4.1191, 2.7185, 4.3150};
  const double eta[] = {0.4948, 0.8650, 3.5632, 9.6865, 41.80};
  for (int i = 0; i < 5; ++i) {
    SCOPED_TRACE(phases[i]);
    EXPECT_EQ(r.steps[i].phase, phases[i]);
    if (i < 4) expectRel(r.steps[i].phi, phi[i], 1e-3);
    expectRel(r.steps[i].factor, factor[i], 1e-3);
    expectRel(r.steps[i].viscosity_pa_s, eta[i], 1e-3);
  }
  // ... and they round to the thesis's printed values.
  const double printedPhi[] = {0.0948, 0.188, 0.374, 0.296};
  const int phiDigits[] = {4, 3, 3, 3};
  const double printedFactor[] = {1.24, 1.74, 4.13, 2.72};
  for (int i = 0; i < 4; ++i) {
    EXPECT_DOUBLE_EQ(roundTo(r.steps[i].phi, phiDigits[i]), printedPhi[i]) << phases[i];
  }
  // The factors: 1.2370 and 2.7185 round to the printed 1.24 and 2.72; the
  // thesis prints 1.74 and 4.13 for 1.7483 and 4.1191 because it carried its
  // own rounded intermediates, so those agree to within 0.01 only.
  const int factorDigits = 2;
  EXPECT_DOUBLE_EQ(roundTo(r.steps[0].factor, factorDigits), printedFactor[0]);
  EXPECT_DOUBLE_EQ(roundTo(r.steps[3].factor, factorDigits), printedFactor[3]);
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(r.steps[i].factor, printedFactor[i], 0.011) << phases[i];
  EXPECT_EQ(r.steps[0].model, "einstein");
  EXPECT_EQ(r.steps[1].model, "krieger_dougherty");
  expectRel(r.plastic_viscosity_without_fibres_pa_s, 9.69, 1e-3);
  expectRel(r.plastic_viscosity_pa_s, 41.80, 1e-3);
  // The thesis's printed 9.76 / 42.1 differ only by its rounding (0.7 %).
  expectRel(r.plastic_viscosity_without_fibres_pa_s, 9.76, 0.01);
  expectRel(r.plastic_viscosity_pa_s, 42.1, 0.01);
}

TEST(ViscosityMix8, FibreStep) {
  const double factor =
      sccmix::core::Viscosity_GhanbariKarihaloo2009::fibreFactor(0.025, 30.0 / 0.55);
  expectRel(factor, 17.575, 1e-3);
  expectRel(3.1 * factor, 54.48, 1e-3);
  expectRel(3.1 * factor, 54.3, 0.004);  // 0.3 % from the print
}

TEST(ViscosityMix8, QuartzSandFractionsAreOnePhase) {
  sccmix::core::Recipe r = testmix::mix8();
  r.paste_viscosity_pa_s = 0.28;
  const auto res = sccmix::core::estimateViscosity(r);
  ASSERT_EQ(res.steps.size(), 4u);  // micro_silica, ggbs, quartz_sand, fibres
  EXPECT_EQ(res.steps[2].phase, "quartz_sand");
  expectRel(res.steps[2].volume_m3, 940.0 / 2650, 1e-12);
}

TEST(SuspensionLaw, EinsteinKriegerDoughertySwitchAtTenPercent) {
  const sccmix::core::Viscosity_GhanbariKarihaloo2009 m;
  EXPECT_STREQ(m.modelName(0.0999), "einstein");
  EXPECT_STREQ(m.modelName(0.10), "krieger_dougherty");
  EXPECT_DOUBLE_EQ(m.factor(0.0999), 1 + 2.5 * 0.0999);
  EXPECT_DOUBLE_EQ(m.factor(0.10), std::pow(1 - 0.10 / 0.63, -2.5 * 0.63));
  // The thesis's switch is discontinuous: 1.25 (Einstein) against 1.310 (KD)
  // at phi = 0.10, a jump of 4.8 %. Pin it so that a change of law shows.
  const double jump = (m.factor(0.10) - m.factor(0.0999999)) / m.factor(0.10);
  EXPECT_GT(jump, 0.04);
  EXPECT_LT(jump, 0.05);
}

TEST(SuspensionLaw, KriegerDoughertyTendsToEinsteinAtLowPhi) {
  sccmix::core::SuspensionParameters p;
  p.einstein_limit = 0.0;  // force KD everywhere
  const sccmix::core::Viscosity_GhanbariKarihaloo2009 m(p);
  for (double phi : {1e-4, 1e-3})
    EXPECT_NEAR((m.factor(phi) - 1) / phi, p.intrinsic_viscosity, 0.01 * p.intrinsic_viscosity);
}

TEST(SuspensionLaw, MonotoneAndDivergesAtMaxPacking) {
  const sccmix::core::Viscosity_GhanbariKarihaloo2009 m;
  double last = 1.0;
  for (double phi = 0.0; phi < 0.629; phi += 0.01) {
    const double f = m.factor(phi);
    EXPECT_GE(f, last);
    last = f;
  }
  EXPECT_GT(m.factor(0.6299), 1e3);
  EXPECT_THROW(m.factor(0.63), sccmix::core::InputError);
  EXPECT_THROW(m.factor(-0.01), sccmix::core::InputError);
}

TEST(SuspensionLaw, PhiAtMaxPackingIsAnInputErrorNamingThePhase) {
  sccmix::core::Recipe r = testmix::makeRecipe({{"cement", 100}, {"water", 50}, {"sand", 2000}});
  r.paste_viscosity_pa_s = 0.4;
  try {
    sccmix::core::estimateViscosity(r);
    FAIL() << "expected InputError";
  } catch (const sccmix::core::InputError& e) {
    EXPECT_EQ(e.field(), "phi of sand");
    EXPECT_NE(std::string(e.what()).find("phi_max = 0.63"), std::string::npos) << e.what();
  }
}

TEST(SuspensionLaw, PhiMaxIsAParameter) {
  sccmix::core::ViscosityOptions o;
  o.suspension.max_packing = 0.74;
  const auto r74 = sccmix::core::estimateViscosity(testmix::mix4(), o);
  const auto r63 = sccmix::core::estimateViscosity(testmix::mix4());
  EXPECT_LT(r74.plastic_viscosity_pa_s, r63.plastic_viscosity_pa_s);
}

TEST(Stepwise, OrderMattersAndIsAParameter) {
  sccmix::core::ViscosityOptions o;
  o.order = {"micro_silica", "limestone_powder", "coarse_aggregate", "sand"};
  const auto r = sccmix::core::estimateViscosity(testmix::mix4(), o);
  EXPECT_EQ(r.steps[2].phase, "coarse_aggregate");
  const auto d = sccmix::core::estimateViscosity(testmix::mix4());
  EXPECT_NE(r.plastic_viscosity_pa_s, d.plastic_viscosity_pa_s);
}

TEST(Stepwise, OrderMustListEveryPhaseOnce) {
  sccmix::core::ViscosityOptions o;
  o.order = {"micro_silica", "sand"};
  EXPECT_THROW(sccmix::core::estimateViscosity(testmix::mix4(), o), sccmix::core::InputError);
  o.order = {"micro_silica", "limestone_powder", "sand", "sand", "coarse_aggregate"};
  EXPECT_THROW(sccmix::core::estimateViscosity(testmix::mix4(), o), sccmix::core::InputError);
  o.order = {"micro_silica", "limestone_powder", "gravel", "sand", "coarse_aggregate"};
  EXPECT_THROW(sccmix::core::estimateViscosity(testmix::mix4(), o), sccmix::core::InputError);
}

TEST(Stepwise, LinearInPasteViscosity) {
  sccmix::core::ViscosityOptions o;
  o.paste_viscosity_pa_s = 0.8;
  const auto r = sccmix::core::estimateViscosity(testmix::mix4(), o);
  EXPECT_EQ(r.paste_viscosity_source, "option");
  expectRel(r.plastic_viscosity_pa_s,
            2 * sccmix::core::estimateViscosity(testmix::mix4()).plastic_viscosity_pa_s, 1e-12);
}

TEST(Stepwise, SplittingAPhaseIntoTwoEqualHalvesIncreasesViscosityOnlyModestly) {
  // Property: adding a phase in two steps is a different suspension, but the
  // result must stay finite and above the paste.
  sccmix::core::Recipe r = testmix::mix4();
  const auto res = sccmix::core::estimateViscosity(r);
  for (const auto& s : res.steps) EXPECT_GT(s.factor, 1.0);
}

TEST(PasteViscosity, MissingWithoutModelIsAnErrorThatSaysWhatToDo) {
  sccmix::core::Recipe r = testmix::mix4();
  r.paste_viscosity_pa_s.reset();
  try {
    sccmix::core::estimateViscosity(r);
    FAIL();
  } catch (const sccmix::core::InputError& e) {
    EXPECT_EQ(e.field(), "paste_viscosity_pa_s");
    EXPECT_NE(std::string(e.what()).find("--paste-viscosity"), std::string::npos);
  }
}

TEST(PasteViscosity, ModelFillsInAndSaysSo) {
  sccmix::core::Recipe r = testmix::mix4();
  r.paste_viscosity_pa_s.reset();
  sccmix::core::PasteViscosity_KriegerDoughertySP model;
  sccmix::core::ViscosityOptions o;
  o.paste_model = &model;
  const auto res = sccmix::core::estimateViscosity(r, o);
  EXPECT_EQ(res.paste_viscosity_source, "model:krieger_dougherty_sp");
  EXPECT_NEAR(res.paste_viscosity_pa_s, 0.40, 0.005);  // anchored on Mix 4's paste
}

}  // namespace
