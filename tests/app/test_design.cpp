// The NLopt design search: grade 60 gives four distinct mixes of 1 m3 at the
// grade's ratios within the viscosity tolerance; 1 % is reachable; the
// objectives do what they say; impossible requests name what binds. Its
// parts: the problem's constraint check, ln f of the viscosity model on a
// fixed law, and one NLopt solve.
#include <gtest/gtest.h>

#include <cmath>

#include "GradeJson.h"
#include "TestMixes.h"
#include "core/DesignProblem.h"
#include "core/DesignSearch.h"
#include "core/DesignSolver_NLopt.h"
#include "core/Errors.h"
#include "core/Viscosity.h"

namespace {

sccmix::core::Recipe mix3() {
  return testmix::makeRecipe({{"cement", 294},
                              {"ggbs", 98},
                              {"limestone_powder", 176},
                              {"sand", 732.6},
                              {"coarse_aggregate", 896.3},
                              {"water", 196},
                              {"superplasticiser", 0.02 * 196}});
}

sccmix::core::DesignRequest grade60() {
  static const auto grades = testmix::dataGrades();
  sccmix::core::DesignRequest rq;
  rq.grade = sccmix::core::findGrade(grades, "60");
  rq.materials = testmix::thesisLibrary();
  rq.reference_mix = mix3();
  rq.count = 4;
  return rq;
}

const std::vector<std::string> kVars = {"cement", "ggbs", "limestone_powder", "sand",
                                        "coarse_aggregate"};

/// Every constraint, checked independently of the search's own figures.
void expectValidMix(const sccmix::core::DesignRequest& rq, const sccmix::core::DesignedMix& m,
                    double tol_pct) {
  const sccmix::core::RecipeSummary s = sccmix::core::computeRecipeSummary(m.recipe);
  EXPECT_NEAR(s.total_volume_m3, 1.0, 1e-4);
  EXPECT_NEAR(m.volume_m3, s.total_volume_m3, 1e-12);
  EXPECT_NEAR(s.water_to_binder, rq.grade.water_to_binder, 1e-9);
  EXPECT_NEAR(s.superplasticiser_to_water, rq.grade.superplasticiser_to_water, 1e-9);
  EXPECT_GE(s.paste_to_solids, rq.grade.paste_to_solids * (1 - rq.paste_to_solids_band) - 1e-9);
  EXPECT_LE(s.paste_to_solids, rq.grade.paste_to_solids * (1 + rq.paste_to_solids_band) + 1e-9);
  for (const auto& c : m.recipe.constituents) {
    auto b = rq.grade.bounds.find(c.name);
    if (b == rq.grade.bounds.end()) continue;
    EXPECT_GE(c.mass_kg_m3, b->second.min_kg_m3 * (1 - 1e-9)) << c.name;
    EXPECT_LE(c.mass_kg_m3, b->second.max_kg_m3 * (1 + 1e-9)) << c.name;
  }
  // The recipe alone (its paste_viscosity_pa_s) gives the same viscosity.
  ASSERT_TRUE(m.recipe.paste_viscosity_pa_s);
  const auto v = sccmix::core::estimateViscosity(m.recipe);
  EXPECT_NEAR(v.plastic_viscosity_without_fibres_pa_s, m.plastic_viscosity_without_fibres_pa_s,
              1e-9);
  const double target = m.target_viscosity_pa_s;
  EXPECT_LE(std::abs(v.plastic_viscosity_without_fibres_pa_s - target) / target * 100,
            tol_pct + 1e-9);
  EXPECT_NEAR(m.error_pct, (v.plastic_viscosity_without_fibres_pa_s - target) / target * 100, 1e-9);
  EXPECT_EQ(m.predicted.table, "thesis_mix4");
  ASSERT_TRUE(m.predicted.t500_s);
  EXPECT_TRUE(m.classes.vs);
}

void expectPairwiseDistinct(const sccmix::core::DesignResult& r, double d) {
  for (size_t a = 0; a < r.mixes.size(); ++a)
    for (size_t b = a + 1; b < r.mixes.size(); ++b)
      EXPECT_GE(sccmix::core::mixDistance(r.mixes[a].recipe, r.mixes[b].recipe, kVars),
                d * (1 - 1e-6))
          << a << " vs " << b;
}

TEST(Design, Grade60GivesFourDistinctMixesOfOneCubicMetre) {
  const auto rq = grade60();
  const auto r = sccmix::core::designMixes(rq);
  ASSERT_TRUE(r.feasible) << r.info;
  ASSERT_EQ(r.mixes.size(), 4u) << r.info;
  for (const auto& m : r.mixes) {
    expectValidMix(rq, m, 5.0);
    EXPECT_NEAR(m.water_to_binder, 0.50, 1e-9);
    EXPECT_NEAR(m.target_viscosity_pa_s, 10.0, 1e-12);
  }
  expectPairwiseDistinct(r, 0.05);
  EXPECT_GE(r.min_pairwise_distance, 0.05 * (1 - 1e-6));
  // hit_target (default): the mixes sit on the target, not at the band edge.
  for (const auto& m : r.mixes) EXPECT_LT(std::abs(m.error_pct), 0.01);
}

TEST(Design, OnePercentToleranceIsReachableAnywhereInTheBand) {
  auto rq = grade60();
  rq.tolerance = 0.01;
  rq.hit_target = false;
  const auto r = sccmix::core::designMixes(rq);
  ASSERT_TRUE(r.feasible) << r.info;
  ASSERT_EQ(r.mixes.size(), 4u);
  for (const auto& m : r.mixes) expectValidMix(rq, m, 1.0);
  expectPairwiseDistinct(r, 0.05);
}

TEST(Design, ImpossibleTargetNamesTheBindingConstraint) {
  auto rq = grade60();
  rq.target_viscosity_pa_s = 1000;
  const auto r = sccmix::core::designMixes(rq);
  EXPECT_FALSE(r.feasible);
  EXPECT_TRUE(r.mixes.empty());
  ASSERT_FALSE(r.binding.empty());
  const auto& b = r.binding.front();
  EXPECT_EQ(b.name, "plastic_viscosity");
  EXPECT_LT(b.value, 1000 * 0.95);  // the closest reachable viscosity
  EXPECT_GT(b.value, 10.0);         // ... which is above the grade's own target
  EXPECT_NEAR(b.limit, 950, 1e-9);
  EXPECT_NEAR(b.violation, 950 - b.value, 1e-6);
  EXPECT_NE(r.info.find("plastic viscosity"), std::string::npos) << r.info;
  // What holds it back is named as well.
  EXPECT_GE(r.binding.size(), 2u);
}

TEST(Design, TooLowTargetIsAlsoAResult) {
  auto rq = grade60();
  rq.target_viscosity_pa_s = 1.0;
  const auto r = sccmix::core::designMixes(rq);
  EXPECT_FALSE(r.feasible);
  ASSERT_FALSE(r.binding.empty());
  EXPECT_EQ(r.binding.front().name, "plastic_viscosity");
  EXPECT_GT(r.binding.front().value, 1.05);
}

TEST(Design, BoundsThatCannotFillOneCubicMetreNameTheVolume) {
  auto rq = grade60();
  for (auto& [name, b] : rq.grade.bounds) b.max_kg_m3 = b.min_kg_m3 = 100;
  rq.objective = sccmix::core::DesignObjective::MinCement;
  const auto r = sccmix::core::designMixes(rq);
  EXPECT_FALSE(r.feasible);
  ASSERT_FALSE(r.binding.empty());
  EXPECT_EQ(r.binding.front().name, "volume");
  EXPECT_LT(r.binding.front().value, 1.0);
}

TEST(Design, ObjectivesImproveWhatTheyName) {
  auto rq = grade60();
  rq.count = 1;
  const auto closest = sccmix::core::designMixes(rq);
  ASSERT_TRUE(closest.feasible);
  const auto& c = closest.mixes.front();
  for (auto o : {sccmix::core::DesignObjective::MinCement, sccmix::core::DesignObjective::MinCost,
                 sccmix::core::DesignObjective::MinCo2}) {
    rq.objective = o;
    const auto r = sccmix::core::designMixes(rq);
    ASSERT_TRUE(r.feasible) << sccmix::core::toString(o) << ": " << r.info;
    const auto& m = r.mixes.front();
    expectValidMix(rq, m, 5.0);
    EXPECT_EQ(m.objective, sccmix::core::toString(o));
    if (o == sccmix::core::DesignObjective::MinCement) {
      EXPECT_LT(m.recipe.massOfMaterial("cement"), c.recipe.massOfMaterial("cement") - 1);
    } else if (o == sccmix::core::DesignObjective::MinCost) {
      EXPECT_LT(m.cost_eur_m3, c.cost_eur_m3);
    } else {
      EXPECT_LT(m.co2_kg_m3, c.co2_kg_m3);
    }
  }
  // Closest: the reference's own viscosity is 10.8 Pa s, so the closest mix
  // moves a little, but stays within a few per cent of Mix 3.
  EXPECT_LT(c.objective_value, 0.05);
}

TEST(Design, LaterMixesAreNoBetterThanTheFirst) {
  const auto r = sccmix::core::designMixes(grade60());
  ASSERT_EQ(r.mixes.size(), 4u);
  for (size_t k = 1; k < r.mixes.size(); ++k)
    EXPECT_GE(r.mixes[k].objective_value, r.mixes[0].objective_value - 1e-9);
}

TEST(Design, FibresAndAirTakeTheirVolume) {
  static const auto grades = testmix::dataGrades();
  sccmix::core::DesignRequest rq;
  rq.grade = sccmix::core::findGrade(grades, "100f");
  rq.materials = testmix::thesisLibrary();
  rq.reference_mix = testmix::mix6();
  rq.count = 2;
  rq.air_content = 0.02;
  const auto r = sccmix::core::designMixes(rq);
  ASSERT_TRUE(r.feasible) << r.info;
  for (const auto& m : r.mixes) {
    ASSERT_TRUE(m.recipe.fibres);
    EXPECT_DOUBLE_EQ(m.recipe.fibres->volume_fraction, 0.005);
    EXPECT_DOUBLE_EQ(m.recipe.air_content, 0.02);
    double v = 0;
    for (const auto& c : m.recipe.constituents) v += c.volumeM3();
    EXPECT_NEAR(v, 1.0 - 0.02 - 0.005, 1e-4);
    EXPECT_NEAR(m.volume_m3, 1.0, 1e-4);
    EXPECT_NEAR(m.plastic_viscosity_pa_s / m.plastic_viscosity_without_fibres_pa_s, 4.3150, 1e-3);
    EXPECT_NEAR(m.plastic_viscosity_pa_s, 43.15, 43.15 * 0.05);
    EXPECT_TRUE(m.predicted.extrapolated);  // 43 Pa s is outside the Mix 4 table
  }
}

TEST(Design, FixedPasteViscosityIsUsedAndReported) {
  auto rq = grade60();
  rq.count = 1;
  rq.paste_viscosity_pa_s = 0.29;  // back-derived for Mix 3 by [4.1]-[4.4]
  const auto r = sccmix::core::designMixes(rq);
  ASSERT_TRUE(r.feasible) << r.info;
  EXPECT_EQ(r.mixes[0].paste_viscosity_source, "fixed");
  EXPECT_DOUBLE_EQ(*r.mixes[0].recipe.paste_viscosity_pa_s, 0.29);
  expectValidMix(rq, r.mixes[0], 5.0);
}

TEST(Design, DeterministicForTheSameRequest) {
  const auto a = sccmix::core::designMixes(grade60());
  const auto b = sccmix::core::designMixes(grade60());
  ASSERT_EQ(a.mixes.size(), b.mixes.size());
  for (size_t k = 0; k < a.mixes.size(); ++k)
    for (size_t i = 0; i < a.mixes[k].kg_per_m3.size(); ++i)
      EXPECT_EQ(a.mixes[k].kg_per_m3[i].second, b.mixes[k].kg_per_m3[i].second);
}

TEST(Design, EveryGradeOfTheDataDesigns) {
  static const auto grades = testmix::dataGrades();
  for (const auto& g : grades) {
    SCOPED_TRACE(g.id);
    sccmix::core::DesignRequest rq;
    rq.grade = g;
    rq.materials = testmix::thesisLibrary();
    rq.objective = sccmix::core::DesignObjective::MinCost;  // needs no reference mix
    rq.count = 2;
    const auto r = sccmix::core::designMixes(rq);
    ASSERT_TRUE(r.feasible) << r.info;
    EXPECT_EQ(r.mixes.size(), 2u);
    for (const auto& m : r.mixes) expectValidMix(rq, m, 5.0);
  }
}

TEST(Design, PasteModelOutOfItsRangeIsNamed) {
  auto rq = grade60();
  sccmix::core::PasteModelParameters pm;
  pm.min_cement_fraction = 0.60;  // grade 60 pastes are near 0.33: never in range
  const sccmix::core::PasteViscosity_KriegerDoughertySP model(pm);
  rq.paste_model = &model;
  const auto r = sccmix::core::designMixes(rq);
  EXPECT_FALSE(r.feasible);
  ASSERT_FALSE(r.binding.empty());
  EXPECT_EQ(r.binding.front().name, "paste_model");
}

TEST(Design, FewerDistinctMixesThanAskedIsAResult) {
  auto rq = grade60();
  rq.count = 6;
  rq.min_distance = 0.45;  // the bounds leave room for few mixes this far apart
  const auto r = sccmix::core::designMixes(rq);
  ASSERT_TRUE(r.feasible) << r.info;
  EXPECT_GE(r.mixes.size(), 1u);
  EXPECT_LT(r.mixes.size(), 6u);
  EXPECT_NE(r.info.find("no further mix"), std::string::npos) << r.info;
  expectPairwiseDistinct(r, 0.45);
}

TEST(Design, BadRequestsAreInputErrors) {
  auto rq = grade60();
  rq.count = 0;
  EXPECT_THROW(sccmix::core::designMixes(rq), sccmix::core::InputError);
  rq = grade60();
  rq.reference_mix.reset();  // "closest" needs it
  EXPECT_THROW(sccmix::core::designMixes(rq), sccmix::core::InputError);
  rq = grade60();
  rq.tolerance = 0;
  EXPECT_THROW(sccmix::core::designMixes(rq), sccmix::core::InputError);
  EXPECT_THROW(sccmix::core::designObjectiveFromString("cheapest"), sccmix::core::InputError);
  EXPECT_EQ(sccmix::core::designObjectiveFromString("min-co2"),
            sccmix::core::DesignObjective::MinCo2);
}

TEST(DesignProblem, CheckNamesEachBrokenConstraint) {
  const auto rq = grade60();
  const sccmix::core::DesignProblem p(rq);
  std::vector<double> lb, ub;
  for (const auto& v : p.vars()) {
    lb.push_back(v.lb);
    ub.push_back(v.ub);
  }
  const std::vector<double> x0 = p.startPoint();
  const auto laws = p.branchesAt(x0.data());
  // The start point fills 1 m3 within the bounds (the band is the solver's job).
  auto c = p.check(x0, lb, ub, laws, sccmix::core::kPasteToSolidsRelTol);
  EXPECT_TRUE(c.finite && c.bounds && c.volume && c.branches && c.packing);
  // Twice the masses: twice the volume of the variables.
  std::vector<double> x = x0;
  for (double& m : x) m *= 2;
  c = p.check(x, lb, ub, laws, sccmix::core::kPasteToSolidsRelTol);
  EXPECT_FALSE(c.volume);
  EXPECT_FALSE(c.linearHold());
  // A mass beyond its bound, by more than the slack.
  x = x0;
  x[0] = ub[0] * (1 + 10 * sccmix::core::kBoundRelTol);
  c = p.check(x, lb, ub, laws, sccmix::core::kPasteToSolidsRelTol);
  EXPECT_FALSE(c.bounds);
  EXPECT_FALSE(c.allHold());
  // A NaN fails only `finite`'s check among the bounds' and finiteness.
  x = x0;
  x[1] = std::nan("");
  c = p.check(x, lb, ub, {}, sccmix::core::kPasteToSolidsRelTol);
  EXPECT_FALSE(c.finite);
  EXPECT_FALSE(c.allHold());
}

TEST(DesignProblem, LnFactorIsTheLogOfEachLaw) {
  const sccmix::core::Viscosity_GhanbariKarihaloo2009 m;
  for (double phi : {0.01, 0.05, 0.0999}) {
    EXPECT_NEAR(m.lnFactor(phi, sccmix::core::SuspensionLaw::Einstein), std::log(m.factor(phi)),
                1e-14);
  }
  for (double phi : {0.10, 0.3, 0.6}) {
    EXPECT_NEAR(m.lnFactor(phi, sccmix::core::SuspensionLaw::KriegerDougherty),
                std::log(m.factor(phi)), 1e-12);
  }
  // Beyond kLnFactorLinearFrom phi_m: finite, continuous and increasing.
  const double pc = sccmix::core::Viscosity_GhanbariKarihaloo2009::kLnFactorLinearFrom * 0.63;
  const auto kd = sccmix::core::SuspensionLaw::KriegerDougherty;
  EXPECT_NEAR(m.lnFactor(pc, kd), m.lnFactor(pc * (1 - 1e-12), kd), 1e-8);
  EXPECT_TRUE(std::isfinite(m.lnFactor(0.9, kd)));
  EXPECT_GT(m.lnFactor(0.9, kd), m.lnFactor(pc, kd));
}

TEST(DesignSolver, ReportsHowTheSolveEnded) {
  const auto rq = grade60();
  const sccmix::core::DesignProblem p(rq);
  std::vector<double> lb, ub;
  for (const auto& v : p.vars()) {
    lb.push_back(v.lb);
    ub.push_back(v.ub);
  }
  const std::vector<double> x0 = p.startPoint();
  sccmix::core::DesignSolver_NLopt s(p, sccmix::core::DesignAim::HitVolume, p.branchesAt(x0.data()),
                                     lb, ub);
  const auto x = s.solve(x0, rq.max_evaluations, sccmix::core::DesignAlgorithm::SLSQP);
  EXPECT_GT(s.iterations(), 0);
  EXPECT_LE(s.iterations(), rq.max_evaluations);
  EXPECT_NE(s.info(), sccmix::core::DesignSolverInfo::InvalidInput);
  // The volume residual's weighted square, and the volume it leaves.
  EXPECT_LT(s.error(), 1e-8);
  EXPECT_NEAR(p.volume(x.data()), 1.0, rq.volume_tolerance_m3);
  for (size_t j = 0; j < x.size(); ++j) {
    EXPECT_GE(x[j], lb[j]);
    EXPECT_LE(x[j], ub[j]);
  }
}

}  // namespace
