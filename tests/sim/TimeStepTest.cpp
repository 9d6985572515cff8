// The time step's two length bounds (SolverParams, [5.31]): a particle moves at most a1 r0
// per step (bound by the spacing) and at most max_step_length_m (bound by the flow's length
// scales, the same at every spacing). A block translating at a set speed, without gravity or
// walls, so that only these bounds act.
#include <gtest/gtest.h>

#include <memory>
#include <vector>

#include "SceneHelpers.h"

using namespace sccmix::sim;

namespace {

constexpr double kSpeed_m_s = 2.0;

/// The step the solver would take for a lattice block of spacing s moving at kSpeed_m_s.
double stepFor(double s, double a1, double maxStepLength_m) {
  SolverParams p;
  p.spacing_m = s;
  p.gravity_m_s2 = Vec3::Zero();
  p.dt_max_s = 1.0;
  p.a1 = a1;
  p.max_step_length_m = maxStepLength_m;
  Particles P = scenes::latticeBlock(Vec3(0, 0, 0), Vec3(8 * s, 8 * s, 8 * s), s);
  for (Vec3& v : P.v) v = Vec3(0, kSpeed_m_s, 0);
  const Solver solver(p, std::move(P), {});
  return solver.dt_s();
}

}  // namespace

TEST(TimeStep, SpacingBoundIsA1SpacingsPerStepWithoutALengthBound) {
  EXPECT_DOUBLE_EQ(stepFor(0.01, 0.75, 0.0), 0.75 * 0.01 / kSpeed_m_s);
  EXPECT_DOUBLE_EQ(stepFor(0.02, 0.75, 0.0), 0.75 * 0.02 / kSpeed_m_s);
}

TEST(TimeStep, LengthBoundSetsTheSameStepAtEverySpacingWhereItIsTheSmaller) {
  const double L = 0.00375;
  // fine: a1 r0 = 3 mm < L, the spacing bound acts
  EXPECT_DOUBLE_EQ(stepFor(0.004, 0.75, L), 0.75 * 0.004 / kSpeed_m_s);
  // coarse: a1 r0 = 9 and 12 mm > L, the length bound acts and the step no longer grows
  EXPECT_DOUBLE_EQ(stepFor(0.012, 0.75, L), L / kSpeed_m_s);
  EXPECT_DOUBLE_EQ(stepFor(0.016, 0.75, L), stepFor(0.012, 0.75, L));
  EXPECT_LT(stepFor(0.016, 0.75, L), stepFor(0.016, 0.75, 0.0));
}
