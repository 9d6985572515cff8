// Strength grades: data/grades.json against the thesis (the thesis's values
// copied here as oracles), and findGrade's names.
#include <gtest/gtest.h>

#include "GradeJson.h"
#include "TestMixes.h"
#include "core/Errors.h"
#include "core/Grades.h"

namespace {

TEST(Grades, DataFileHasTheThesisGradesAndValidates) {
  const auto grades = testmix::dataGrades();
  const auto lib = testmix::thesisLibrary();
  ASSERT_EQ(grades.size(), 8u);
  // id, w/b, SP/w, reference, target, paste/solids (grade_targets, Table 4.4)
  struct Oracle {
    const char* id;
    double wb, spw;
    const char* ref;
    double target, ps;
  };
  const Oracle o[] = {
      {"35", 0.56, 0.009, "mix1", 10, 0.74},  {"45", 0.55, 0.02, "mix2", 11, 0.717},
      {"60", 0.50, 0.02, "mix3", 10, 0.675},  {"80", 0.24, 0.14, "mix4", 10, 0.767},
      {"100", 0.23, 0.12, "mix5", 12, 0.646}, {"100f", 0.24, 0.14, "mix6", 10, 0.767},
      {"140", 0.18, 0.28, "mix7", 3, 1.828},  {"160", 0.18, 0.28, "mix8", 3, 1.708}};
  for (size_t i = 0; i < 8; ++i) {
    const auto& g = grades[i];
    SCOPED_TRACE(g.id);
    EXPECT_EQ(g.id, o[i].id);
    EXPECT_DOUBLE_EQ(g.water_to_binder, o[i].wb);
    EXPECT_DOUBLE_EQ(g.superplasticiser_to_water, o[i].spw);
    EXPECT_EQ(g.reference_mix, o[i].ref);
    EXPECT_DOUBLE_EQ(g.target_viscosity_pa_s, o[i].target);
    EXPECT_DOUBLE_EQ(g.paste_to_solids, o[i].ps);
    EXPECT_FALSE(g.target_reason.empty());
    EXPECT_NO_THROW(sccmix::core::validateGrade(g, lib));
  }
  EXPECT_DOUBLE_EQ(grades[5].fibres_volume_fraction, 0.005);
  EXPECT_DOUBLE_EQ(*grades[5].target_viscosity_with_fibres_pa_s, 43.15);
  EXPECT_DOUBLE_EQ(grades[7].fibres_volume_fraction, 0.025);
  EXPECT_NEAR(grades[5].fibres()->aspectRatio(), 30 / 0.55, 1e-9);
  EXPECT_FALSE(grades[0].fibres());
}

TEST(Grades, ReferenceMixLiesWithinItsBounds) {
  // Mix 3 (grade 60) amounts must be inside the grade's bounds.
  const auto grades = testmix::dataGrades();
  const auto& g = sccmix::core::findGrade(grades, "60");
  const std::pair<const char*, double> mix3[] = {{"cement", 294},
                                                 {"ggbs", 98},
                                                 {"limestone_powder", 176},
                                                 {"sand", 732.6},
                                                 {"coarse_aggregate", 896.3}};
  for (const auto& [name, kg] : mix3) {
    const auto& b = g.bounds.at(name);
    EXPECT_LE(b.min_kg_m3, kg) << name;
    EXPECT_GE(b.max_kg_m3, kg) << name;
  }
}

TEST(Grades, FindByIdClassCubeStrengthAndFibres) {
  const auto grades = testmix::dataGrades();
  EXPECT_EQ(sccmix::core::findGrade(grades, "60").id, "60");
  EXPECT_EQ(sccmix::core::findGrade(grades, "C50/60").id, "60");
  EXPECT_EQ(sccmix::core::findGrade(grades, "c28/35").id, "35");
  EXPECT_EQ(sccmix::core::findGrade(grades, "C35/45").id, "45");
  EXPECT_EQ(sccmix::core::findGrade(grades, " 80 MPa ").id, "80");
  EXPECT_EQ(sccmix::core::findGrade(grades, "100").id, "100");
  EXPECT_EQ(sccmix::core::findGrade(grades, "100f").id, "100f");
  EXPECT_EQ(sccmix::core::findGrade(grades, "100 f").id, "100f");
  EXPECT_EQ(sccmix::core::findGrade(grades, "160").id, "160");  // the only 160, with fibres
  EXPECT_EQ(sccmix::core::findGrade(grades, "160f").id, "160");
}

TEST(Grades, UnknownGradeListsTheKnownOnes) {
  const auto grades = testmix::dataGrades();
  try {
    sccmix::core::findGrade(grades, "C60/75");  // cube 75: no such grade
    FAIL();
  } catch (const sccmix::core::InputError& e) {
    EXPECT_EQ(e.field(), "grade");
    EXPECT_NE(e.limit().find("60 (C50/60)"), std::string::npos) << e.what();
    EXPECT_NE(e.limit().find("75"), std::string::npos) << e.what();
  }
  EXPECT_THROW(sccmix::core::findGrade(grades, "60f"), sccmix::core::InputError);
  EXPECT_THROW(sccmix::core::findGrade(grades, "abc"), sccmix::core::InputError);
}

TEST(Grades, ClassNames) {
  EXPECT_EQ(sccmix::core::cubeStrengthOfClass("C50/60"), 60);
  EXPECT_EQ(sccmix::core::cubeStrengthOfClass("C 28/35"), 35);
  EXPECT_FALSE(sccmix::core::cubeStrengthOfClass("60"));
  EXPECT_FALSE(sccmix::core::cubeStrengthOfClass("C60/50"));
  EXPECT_FALSE(sccmix::core::cubeStrengthOfClass("C50/6x"));
}

TEST(Grades, ValidationNamesTheField) {
  auto g = sccmix::core::findGrade(testmix::dataGrades(), "60");
  const auto lib = testmix::thesisLibrary();
  g.bounds.erase("sand");
  try {
    sccmix::core::validateGrade(g, lib);
    FAIL();
  } catch (const sccmix::core::InputError& e) {
    EXPECT_EQ(e.field(), "grades[60].bounds_kg_m3.sand");
  }
  g = sccmix::core::findGrade(testmix::dataGrades(), "60");
  g.bounds["cement"] = {400, 300};
  EXPECT_THROW(sccmix::core::validateGrade(g, lib), sccmix::core::InputError);
  g = sccmix::core::findGrade(testmix::dataGrades(), "60");
  g.binder = {"ggbs"};
  EXPECT_THROW(sccmix::core::validateGrade(g, lib), sccmix::core::InputError);
}

}  // namespace
