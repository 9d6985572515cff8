// The plate's wall laws against each other on a coarse Mix 4 slump flow: free slip lets the
// sample slide, no slip resists as much as a wall can, and a slip law with friction lies between
// them (Navier's law at the wall surface); the thesis's friction layer brakes the fluid above the
// wall and so resists more than no slip.
#include <gtest/gtest.h>

#include <cstdio>

#include "sim/scenes/SlumpFlowScene.h"

using namespace sccmix::sim;

namespace {
/// t500 of Mix 4 (sccMix4) at a coarse resolution on a plate with the given law.
double coarseT500(WallLaw law, double plateFriction_n_s_m, double layer_m) {
  SlumpFlowParams p;
  p.particles = 3000;
  p.generation = "lattice";
  p.run.until_s = 2.5;
  p.wall_law = law;
  p.plate_friction_n_s_m = plateFriction_n_s_m;
  p.wall_friction_layer_m = layer_m;
  // the run ends at 500 mm: t500 is all this test reads
  const SlumpFlowResult r =
      runSlumpFlow(p, [](const RunProgress& g) { return g.length_m < 0.52 && g.steps < 2000; });
  std::printf("law %s, plate friction %.3g N s/m, layer %.0f mm: t500 %.3f s\n", wallLawName(law),
              plateFriction_n_s_m, 1e3 * layer_m, r.t500_s.value_or(-1));
  return r.t500_s.value_or(1e9);
}
}  // namespace

TEST(WallLaw, NoSlipBoundsTheResistanceOfASlipLaw) {
  const double freeSlip = coarseT500(WallLaw::FreeSlip, -1, 0);
  // Navier's slip law, slip length eta / k = 9.69 Pa s / 1.3 kPa s/m = 7 mm
  const double slip = coarseT500(WallLaw::NavierSlip, 0.05, 0);
  const double noSlip = coarseT500(WallLaw::NoSlip, -1, 0);
  const double layer = coarseT500(WallLaw::Friction, -1, 0.030);  // the default friction layer
  EXPECT_LT(freeSlip, slip);
  EXPECT_LT(slip, noSlip);
  // the friction layer holds the lowest 30 mm nearly at rest: far slower than any wall law
  EXPECT_GT(layer, 1.5 * noSlip);
}
