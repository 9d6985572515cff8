// What is connected to the ground (used when the slump cone is taken away), and the cone's
// removal in the slump scene.
#include <gtest/gtest.h>

#include <algorithm>

#include "sim/measure/Connectivity.h"
#include "sim/scenes/SlumpFlowScene.h"

using namespace sccmix::sim;

TEST(Connectivity, FloatingBlobAndHangingStrand) {
  const double s = 0.01;
  std::vector<Vec3> x;
  // a layer on the ground, 10 x 10 x 2
  for (int i = 0; i < 10; ++i)
    for (int j = 0; j < 10; ++j)
      for (int k = 0; k < 2; ++k) x.emplace_back((i + 0.5) * s, (j + 0.5) * s, (k + 0.5) * s);
  const std::size_t layer = x.size();
  // a vertical strand rising from the layer (connected), spacing s
  for (int k = 2; k < 12; ++k) x.emplace_back(5.5 * s, 5.5 * s, (k + 0.5) * s);
  const std::size_t strand = x.size();
  // a blob 3 spacings above the strand's top (not connected), 2 x 2 x 2
  for (int i = 0; i < 2; ++i)
    for (int j = 0; j < 2; ++j)
      for (int k = 0; k < 2; ++k) x.emplace_back((5 + i) * s, (5 + j) * s, (15 + k) * s);
  const auto loose = notConnectedToGround(x, 1.5 * s, s);
  ASSERT_EQ(loose.size(), x.size());
  for (std::size_t i = 0; i < strand; ++i)
    EXPECT_EQ(loose[i], 0) << "particle " << i << " (layer " << layer << ")";
  for (std::size_t i = strand; i < x.size(); ++i) EXPECT_EQ(loose[i], 1) << "particle " << i;
  // a link length shorter than the spacing connects nothing above the ground row
  const auto none = notConnectedToGround(x, 0.9 * s, s);
  EXPECT_EQ(std::count(none.begin(), none.end(), 1), static_cast<long>(x.size() - 100));
}

TEST(Connectivity, ConeTakenAwayAtItsRemovalHeight) {
  SlumpFlowParams p;  // Mix 4's material, coarse
  p.particles = 1500;
  p.generation = "lattice";
  p.run.settle_s = 0.01;
  p.run.until_s = 2.3;
  const SlumpFlowResult r = runSlumpFlow(p);
  ASSERT_TRUE(r.cone_removed_s.has_value());
  // rim at 0.3 m after 2 s at 0.15 m/s (within one time step)
  EXPECT_NEAR(*r.cone_removed_s, p.cone_removal_height_m / p.lift_speed_m_s, 0.02);
  // what left with the cone is a small part of the sample, and nothing stays in the air
  EXPECT_LT(r.cone_residue_pct, 2.0);
  double top = 0;
  for (const auto& h : r.height_profile) top = std::max(top, h.height_m);
  EXPECT_GT(top, 0.0);
  EXPECT_LT(top, 0.1);              // the spread only: no strand or drop above it
  EXPECT_LT(r.max_speed_m_s, 0.5);  // no drop falling from the cone
}
