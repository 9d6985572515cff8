// EN 206 classes: boundaries of EN 206, bars, unknowns; the data file
// says the same as the built-in rules.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "core/Classes_EN206.h"
#include "core/Errors.h"

namespace {

using sccmix::core::classify;

TEST(ClassesEN206, SlumpFlowBoundaries) {
  const auto r = sccmix::core::en206Classes();
  EXPECT_FALSE(classify(r, "SF", 540));
  EXPECT_EQ(classify(r, "SF", 550), "SF1");
  EXPECT_EQ(classify(r, "SF", 650), "SF1");
  EXPECT_EQ(classify(r, "SF", 660), "SF2");
  EXPECT_EQ(classify(r, "SF", 750), "SF2");
  EXPECT_EQ(classify(r, "SF", 760), "SF3");
  EXPECT_EQ(classify(r, "SF", 805), "SF3");  // Mix 4's lab spread
  EXPECT_EQ(classify(r, "SF", 850), "SF3");
  EXPECT_FALSE(classify(r, "SF", 870));
  // Rounded to the nearest 10 mm first: no gap between SF1 and SF2.
  EXPECT_EQ(classify(r, "SF", 654), "SF1");
  EXPECT_EQ(classify(r, "SF", 656), "SF2");
}

TEST(ClassesEN206, ViscosityClassBoundaryAtTwoSeconds) {
  const auto r = sccmix::core::en206Classes();
  EXPECT_EQ(classify(r, "VS", 1.99), "VS1");
  EXPECT_EQ(classify(r, "VS", 2.0), "VS2");  // EN: VS2 is >= 2.0 s
  EXPECT_EQ(classify(r, "VS", 2.2), "VS2");
  EXPECT_EQ(classify(r, "VF", 8.9), "VF1");
  EXPECT_EQ(classify(r, "VF", 9.0), "VF2");
  EXPECT_EQ(classify(r, "VF", 25.0), "VF2");
  EXPECT_FALSE(classify(r, "VF", 25.1));
}

TEST(ClassesEN206, PassingAbilityNeedsTheNumberOfBars) {
  const auto r = sccmix::core::en206Classes();
  EXPECT_EQ(classify(r, "PL", 0.85, 2), "PL1");
  EXPECT_EQ(classify(r, "PL", 0.85, 3), "PL2");
  EXPECT_EQ(classify(r, "PL", 0.80, 3), "PL2");
  EXPECT_FALSE(classify(r, "PL", 0.79, 3));
  EXPECT_FALSE(classify(r, "PL", 0.85));     // bars unknown: no class
  EXPECT_FALSE(classify(r, "PL", 0.85, 4));  // no class for 4 bars
  EXPECT_EQ(classify(r, "PJ", 8, 16), "PJ2");
  EXPECT_EQ(classify(r, "PJ", 10, 12), "PJ1");
  EXPECT_FALSE(classify(r, "PJ", 10.5, 16));
}

TEST(ClassesEN206, SegregationStricterClassWins) {
  const auto r = sccmix::core::en206Classes();
  EXPECT_EQ(classify(r, "SR", 12), "SR2");
  EXPECT_EQ(classify(r, "SR", 15), "SR2");
  EXPECT_EQ(classify(r, "SR", 18), "SR1");
  EXPECT_FALSE(classify(r, "SR", 21));
}

TEST(ClassesEN206, OnlyKnownQuantitiesAreClassified) {
  const auto r = sccmix::core::en206Classes();
  sccmix::core::FreshProperties p;
  p.t500_s = 2.2;
  p.lbox_passing_ratio = 0.9;  // bars unknown
  const auto c = sccmix::core::classifyFresh(r, p);
  EXPECT_EQ(c.vs, "VS2");
  EXPECT_FALSE(c.sf);
  EXPECT_FALSE(c.pl);
  EXPECT_EQ(c.asMap().size(), 1u);
  EXPECT_FALSE(classify(r, "XX", 1.0));
}

TEST(ClassesEN206, BadRulesAreInputErrors) {
  auto r = sccmix::core::en206Classes();
  r.classes[0].min = 700;  // above its max 650
  EXPECT_THROW(sccmix::core::validateClassRules(r), sccmix::core::InputError);
  EXPECT_NO_THROW(sccmix::core::validateClassRules(sccmix::core::en206Classes()));
}

TEST(ClassesEN206, DataFileMatchesTheBuiltInRules) {
  std::ifstream in(std::string(SCCMIX_DATA_DIR) + "/classes.json");
  ASSERT_TRUE(in) << "data/classes.json";
  const auto j = nlohmann::json::parse(in);
  const auto r = sccmix::core::en206Classes();
  ASSERT_EQ(j.at("classes").size(), r.classes.size());
  for (size_t i = 0; i < r.classes.size(); ++i) {
    const auto& jc = j["classes"][i];
    const auto& c = r.classes[i];
    EXPECT_EQ(jc.at("name"), c.name);
    EXPECT_EQ(jc.at("family"), c.family);
    EXPECT_EQ(jc.at("quantity"), c.quantity);
    EXPECT_EQ(jc.contains("min"), c.min.has_value()) << c.name;
    if (c.min) {
      EXPECT_DOUBLE_EQ(jc["min"].get<double>(), *c.min) << c.name;
    }
    EXPECT_EQ(jc.contains("max"), c.max.has_value()) << c.name;
    if (c.max) {
      EXPECT_DOUBLE_EQ(jc["max"].get<double>(), *c.max) << c.name;
    }
    EXPECT_EQ(jc.value("max_inclusive", true), c.max_inclusive) << c.name;
    EXPECT_EQ(jc.value("min_inclusive", true), c.min_inclusive) << c.name;
    EXPECT_EQ(jc.contains("bars"), c.bars.has_value()) << c.name;
    if (c.bars) {
      EXPECT_EQ(jc["bars"].get<int>(), *c.bars) << c.name;
    }
  }
  EXPECT_DOUBLE_EQ(j.at("rounding").at("SF").get<double>(), r.rounding.at("SF"));
}

}  // namespace

TEST(Classes, JRingBlockingRatingFollowsAstmC1621) {
  EXPECT_EQ(sccmix::core::jringBlockingRating(10), "no visible blocking");
  EXPECT_EQ(sccmix::core::jringBlockingRating(25), "minimal to noticeable blocking");
  EXPECT_EQ(sccmix::core::jringBlockingRating(50), "minimal to noticeable blocking");
  EXPECT_EQ(sccmix::core::jringBlockingRating(51), "noticeable to extreme blocking");
}
