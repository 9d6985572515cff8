// The thesis's proportioning (Ch. 7) against its worked example:
// the reproducible numbers to 0.5 %, and the properties of the step-9 loop.
#include <gtest/gtest.h>

#include <cmath>

#include "TestMixes.h"
#include "core/Errors.h"
#include "core/Proportioning_DeebKarihaloo2013.h"

namespace {

constexpr double kRel = 0.005;  // 0.5 %, the thesis rounds phi to 4 digits

#define EXPECT_REL(actual, expected) \
  EXPECT_NEAR((actual), (expected), kRel* std::abs(expected)) << #actual

sccmix::core::ProportioningInput workedExample() {
  sccmix::core::ProportioningInput in;
  in.target_viscosity_pa_s = 10;
  in.paste_viscosity_pa_s = 0.40;
  in.cement_kg_m3 = 500;
  in.water_kg_m3 = 138;
  in.superplasticiser_kg_m3 = 19.32;
  in.t = {{"micro_silica", 1.5},
          {"limestone_powder", 1 / 1.5},
          {"sand", 0.87},
          {"coarse_aggregate", 1 / 0.87}};
  in.order = {"micro_silica", "limestone_powder", "coarse_aggregate", "sand"};
  in.water_to_binder = 0.24;
  in.superplasticiser_to_water = 0.14;
  return in;
}

double kg(const sccmix::core::ProportioningTrial& t, const std::string& name) {
  for (const auto& [n, m] : t.kg_per_m3)
    if (n == name) return m;
  ADD_FAILURE() << "no " << name;
  return 0;
}

double phiOf(const sccmix::core::ProportioningResult& r, const std::string& name) {
  for (const auto& p : r.phi)
    if (p.phase == name) return p.phi;
  ADD_FAILURE() << "no " << name;
  return 0;
}

TEST(Proportioning, WorkedExampleUXAndPhi) {
  const auto lib = testmix::thesisLibrary();
  const sccmix::core::Proportioning_DeebKarihaloo2013 p(workedExample(), lib);
  const auto r = p.run();
  EXPECT_REL(r.u, 0.02041);
  EXPECT_REL(r.x, 0.37795);
  EXPECT_REL(phiOf(r, "micro_silica"), 0.0631);
  EXPECT_REL(phiOf(r, "limestone_powder"), 0.3780);
  EXPECT_REL(phiOf(r, "sand"), 0.3013);
  EXPECT_REL(phiOf(r, "coarse_aggregate"), 0.1953);
  // [7.3]: the phi reproduce u.
  double prod = 1;
  for (const auto& ph : r.phi) prod *= 0.63 - ph.phi;
  EXPECT_NEAR(prod, r.u, 1e-12);
}

TEST(Proportioning, WorkedExampleFirstTrialAmounts) {
  const auto lib = testmix::thesisLibrary();
  const sccmix::core::Proportioning_DeebKarihaloo2013 p(workedExample(), lib);
  const auto t = p.trial(500, 1);
  EXPECT_REL(kg(t, "micro_silica"), 48.20);
  EXPECT_REL(kg(t, "limestone_powder"), 506.83);
  EXPECT_REL(kg(t, "coarse_aggregate"), 379.73);
  EXPECT_REL(kg(t, "sand"), 793.73);
  // Exact arithmetic (phi unrounded): CA 380.26, FA 793.12.
  EXPECT_NEAR(kg(t, "coarse_aggregate"), 380.26, 0.05);
  EXPECT_NEAR(kg(t, "sand"), 793.12, 0.05);
  EXPECT_REL(kg(t, "water"), 131.57);
  EXPECT_REL(kg(t, "superplasticiser"), 18.42);
  // Steps 5-6 hold by construction.
  EXPECT_NEAR(kg(t, "water") / (kg(t, "cement") + kg(t, "micro_silica")), 0.24, 1e-12);
  EXPECT_NEAR(kg(t, "superplasticiser") / kg(t, "water"), 0.14, 1e-12);
  // Without a paste model the paste viscosity is kept.
  EXPECT_DOUBLE_EQ(t.paste_viscosity_pa_s, 0.40);
  EXPECT_EQ(t.recipe.constituents.size(), 7u);
}

TEST(Proportioning, WorkedExampleSecondTrialAtCement495) {
  const auto lib = testmix::thesisLibrary();
  const sccmix::core::Proportioning_DeebKarihaloo2013 p(workedExample(), lib);
  const auto t = p.trial(495, 2);
  EXPECT_REL(kg(t, "micro_silica"), 47.96);
  EXPECT_REL(kg(t, "water"), 130.31);
  EXPECT_REL(kg(t, "superplasticiser"), 18.24);
}

TEST(Proportioning, FibresTenPointFourFourToFortyFive) {
  // The fibre step of the example, 10.44 -> 45.04 Pa s ([4.5], 0.5 %, 30/0.55 mm).
  auto in = workedExample();
  in.fibres_volume_fraction = 0.005;  // 30/0.55 mm by default
  const auto lib = testmix::thesisLibrary();
  const auto t = sccmix::core::Proportioning_DeebKarihaloo2013(in, lib).trial(495, 2);
  EXPECT_REL(10.44 * t.fibre_factor, 45.04);
  EXPECT_NEAR(t.plastic_viscosity_pa_s, t.plastic_viscosity_without_fibres_pa_s * t.fibre_factor,
              1e-9);
  EXPECT_GT(t.fibre_factor, 4.3);
}

TEST(Proportioning, SecondTrialViscosityTenPointFourFour) {
  // With eta_p kept at 0.40 and Einstein for micro-silica ([4.1]-[4.4]),
  // the printed 10.44 Pa s of the cement-495 trial reproduces, and with
  // 0.5 % fibres 45.04 Pa s.
  auto in = workedExample();
  in.fibres_volume_fraction = 0.005;  // 30/0.55 mm by default
  const auto lib = testmix::thesisLibrary();
  const auto t = sccmix::core::Proportioning_DeebKarihaloo2013(in, lib).trial(495, 2);
  EXPECT_REL(t.plastic_viscosity_without_fibres_pa_s, 10.44);
  EXPECT_REL(t.plastic_viscosity_pa_s, 45.04);
}

TEST(Proportioning, PrintedEtaNFIsNotReproducibleButClose) {
  // Documented defect: the thesis prints 11.16 (cement 500); the stepwise
  // model gives about 10.3-10.7 Pa s. We only bracket it.
  const auto lib = testmix::thesisLibrary();
  const auto t = sccmix::core::Proportioning_DeebKarihaloo2013(workedExample(), lib).trial(500, 1);
  EXPECT_GT(t.plastic_viscosity_without_fibres_pa_s, 10.0);
  EXPECT_LT(t.plastic_viscosity_without_fibres_pa_s, 11.0);
}

TEST(Proportioning, AtFivePercentTheFirstTrialIsAccepted) {
  const auto lib = testmix::thesisLibrary();
  const auto r = sccmix::core::proportionToViscosity(workedExample(), lib);
  ASSERT_FALSE(r.trials.empty());
  EXPECT_EQ(r.converged, r.trials.back().within_tolerance);
  EXPECT_TRUE(r.converged) << r.info;
  EXPECT_LE(std::abs(r.trials.back().error_pct), 5.0);
  // Step 10: flow times from the thesis's Mix 4 table, at about 10.3 Pa s.
  EXPECT_EQ(r.predicted.table, "thesis_mix4");
  ASSERT_TRUE(r.predicted.t500_s);
  EXPECT_GT(*r.predicted.t500_s, 2.2);
  EXPECT_LT(*r.predicted.t500_s, 2.3);
  EXPECT_FALSE(r.predicted.extrapolated);
}

TEST(Proportioning, StepNineConvergesAtTightToleranceWithPasteModel) {
  auto in = workedExample();
  const sccmix::core::PasteViscosity_KriegerDoughertySP model;
  in.paste_model = &model;
  in.tolerance = 0.005;
  const auto lib = testmix::thesisLibrary();
  const auto r = sccmix::core::proportionToViscosity(in, lib);
  ASSERT_TRUE(r.converged) << r.info;
  EXPECT_GE(r.trials.size(), 2u);
  // Trial 2 moves cement by the documented first step, against the error.
  const double dir = r.trials[0].error_pct > 0 ? -1 : 1;
  EXPECT_DOUBLE_EQ(r.trials[1].cement_kg_m3, 500 + dir * 5);
  EXPECT_LE(std::abs(r.trials.back().error_pct), 0.5);
  // Step 7 responds: a lower w/c than the reference raises eta_p (0.40 -> 0.41).
  EXPECT_NEAR(r.trials[0].paste_viscosity_pa_s, 0.41, 0.005);
  EXPECT_EQ(r.trials[0].paste_viscosity_source, "model:krieger_dougherty_sp");
}

TEST(Proportioning, NonConvergenceIsAResult) {
  auto in = workedExample();
  in.tolerance = 1e-9;
  in.max_trials = 3;
  const auto lib = testmix::thesisLibrary();
  const auto r = sccmix::core::proportionToViscosity(in, lib);
  EXPECT_FALSE(r.converged);
  EXPECT_LE(r.iterations, 3);
  EXPECT_FALSE(r.info.empty());
  EXPECT_FALSE(r.recipe.constituents.empty());
}

TEST(Proportioning, DefaultOrderIsTheOrderOfT) {
  auto in = workedExample();
  in.order.clear();  // MS, LS, FA, CA: sand before coarse aggregate
  const auto lib = testmix::thesisLibrary();
  const auto t = sccmix::core::Proportioning_DeebKarihaloo2013(in, lib).trial(500, 1);
  // A different order gives different amounts (the printed example's defect).
  EXPECT_GT(std::abs(kg(t, "sand") - 793.12), 5.0);
}

TEST(Proportioning, BadInputNamesTheField) {
  const auto lib = testmix::thesisLibrary();
  auto in = workedExample();
  in.t[0].t = 2.0;  // product no longer 1
  try {
    sccmix::core::Proportioning_DeebKarihaloo2013 p(in, lib);
    FAIL() << "expected InputError";
  } catch (const sccmix::core::InputError& e) {
    EXPECT_EQ(e.field(), "t");
  }
  in = workedExample();
  in.t = {{"micro_silica", 4.0}, {"limestone_powder", 0.25}, {"sand", 1}, {"coarse_aggregate", 1}};
  EXPECT_THROW(sccmix::core::Proportioning_DeebKarihaloo2013(in, lib),
               sccmix::core::InputError);  // phi < 0
  in = workedExample();
  in.order = {"micro_silica", "sand"};
  EXPECT_THROW(sccmix::core::Proportioning_DeebKarihaloo2013(in, lib), sccmix::core::InputError);
  in = workedExample();
  in.t[0].phase = "water";
  EXPECT_THROW(sccmix::core::Proportioning_DeebKarihaloo2013(in, lib), sccmix::core::InputError);
}

}  // namespace
