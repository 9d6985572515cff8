// The time step's length bounds (SolverParams, [5.31]): a particle moves at most a1 r0
// per step (bound by the spacing) and at most max_step_length_m (bound by the flow's length
// scales, the same at every spacing); a thin part (fewer than isolated_neighbours fluid
// neighbours) moves at most a1_isolated r0. A block or sheet translating at a set speed,
// without gravity or walls, so that only these bounds act. Also the solver's phase timers
// and its choice of the shifting method by name.
#include <gtest/gtest.h>

#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "SceneHelpers.h"
#include "sim/Methods.h"

using namespace sccmix::sim;

namespace {

constexpr double kSpeed_m_s = 2.0;
/// Tolerance of a step that a few corner particles' speed-up in the first step sets.
constexpr double kStepTolerance = 0.01;

/// The step the solver would take for a lattice block of spacing s moving at kSpeed_m_s
/// (layers: its thickness in spacings); afterSteps: steps taken first (the first step's
/// bound knows no neighbour counts yet).
double stepFor(double s, double a1, double maxStepLength_m, int layers = 8, int afterSteps = 0,
               int thinNeighbours = 8, double a1Thin = 1.0) {
  SolverParams p;
  p.isolated_neighbours = thinNeighbours;
  p.a1_isolated = a1Thin;
  p.spacing_m = s;
  p.gravity_m_s2 = Vec3::Zero();
  p.dt_max_s = 1.0;
  p.a1 = a1;
  p.max_step_length_m = maxStepLength_m;
  Particles P = scenes::latticeBlock(Vec3(0, 0, 0), Vec3(8 * s, 8 * s, layers * s), s);
  for (Vec3& v : P.v) v = Vec3(0, kSpeed_m_s, 0);
  Solver solver(p, std::move(P), {});
  for (int i = 0; i < afterSteps; ++i) solver.step();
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
  // coarse: a1 r0 = 9 and 12 mm > L, the length bound acts and the step does not grow
  EXPECT_DOUBLE_EQ(stepFor(0.012, 0.75, L), L / kSpeed_m_s);
  EXPECT_DOUBLE_EQ(stepFor(0.016, 0.75, L), stepFor(0.012, 0.75, L));
  EXPECT_LT(stepFor(0.016, 0.75, L), stepFor(0.016, 0.75, 0.0));
}

TEST(TimeStep, ThinPartsMoveA1IsolatedSpacingsThickOnesTheLengthBound) {
  const double s = 0.006, L = 0.00375;
  // a sheet one spacing thick: at most 20 fluid neighbours (support 2.6 r0), a thin part
  // under the scenes' rule (36 neighbours, 1.5 r0): 9 mm per step instead of 3.75 mm
  const double sheet = stepFor(s, 0.75, L, 1, 1, 36, 1.5);
  EXPECT_NEAR(sheet, 1.5 * s / kSpeed_m_s, kStepTolerance * sheet);
  // the same sheet under the solver's default rule (8 neighbours): the length bound
  const double sheetDefault = stepFor(s, 0.75, L, 1, 1);
  EXPECT_NEAR(sheetDefault, L / kSpeed_m_s, kStepTolerance * sheetDefault);
  // a block 8 spacings thick: its interior has full supports, so the length bound sets the
  // step (within kStepTolerance: its corners speed up slightly in the step, the pressure at
  // the free surface)
  const double block = stepFor(s, 0.75, L, 8, 1, 36, 1.5);
  EXPECT_NEAR(block, L / kSpeed_m_s, kStepTolerance * block);
}

// The per-phase timers (SolverStats::phase_s) cover the step: their sum is the total, and
// each phase has a name.
TEST(SolverStats, PhaseTimesAddUpToTheTotal) {
  SolverParams p;
  p.spacing_m = 0.01;
  Particles P = scenes::latticeBlock(Vec3(0, 0, 0), Vec3(0.06, 0.06, 0.06), p.spacing_m);
  Solver solver(p, std::move(P), scenes::openTopBox(0.06, p.spacing_m, p));
  for (int i = 0; i < 3; ++i) solver.step();
  const SolverStats& st = solver.stats();
  double sum = 0;
  for (int i = 0; i < SolverStats::kPhaseCount; ++i) {
    sum += st.phase_s[static_cast<std::size_t>(i)];
    EXPECT_STRNE(SolverStats::phaseName(i), "unknown");
  }
  EXPECT_GT(st.total_s, 0.0);
  EXPECT_NEAR(sum, st.total_s, 1e-6 * st.total_s + 1e-9);
  EXPECT_NEAR(st.neighbour_s + st.correction_s + st.viscosity_s + st.pressure_s + st.rest_s,
              st.total_s, 1e-6 * st.total_s + 1e-9);
  EXPECT_STREQ(SolverStats::phaseName(SolverStats::kPressure), "pressure");
}

// Shifting is chosen by name once, when the solver is built: an unknown name throws.
TEST(SolverParams, UnknownShiftingMethodThrows) {
  SolverParams p;
  p.spacing_m = 0.01;
  p.shifting = "no-such-method";
  Particles P = scenes::latticeBlock(Vec3(0, 0, 0), Vec3(0.04, 0.04, 0.04), p.spacing_m);
  EXPECT_THROW(Solver(p, std::move(P), {}), std::invalid_argument);
  for (const std::string& name : shiftingMethods())
    EXPECT_EQ(makeShifting(name, 1.0, 0.1)->name(), name);
}
