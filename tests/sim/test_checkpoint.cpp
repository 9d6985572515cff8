// Checkpoint and resume (Scene.h, RunCheckpoints): a run resumed from any of its checkpoints
// ends exactly as the run that never stopped, to the bit: every particle's position, velocity
// and pressure, every sample of the history and every measured figure, on one and on two
// threads. Coarse runs of the slump flow (checkpoints before and after the cone is taken
// away), the J-ring and the L-box (while the gate is lifted and after it is open).
#include <gtest/gtest.h>
#include <omp.h>

#include <cstring>
#include <string>
#include <vector>

#include "sim/scenes/LBoxScene.h"
#include "sim/scenes/SlumpFlowScene.h"

using namespace sccmix::sim;

namespace {

struct Checkpoint {
  std::string state;
  double time_s;
};

/// What must come out the same: the last step's particles.
struct Final {
  std::vector<Vec3> x, v;
  std::vector<double> p;
};

template <class T>
bool sameBits(const std::vector<T>& a, const std::vector<T>& b) {
  return a.size() == b.size() &&
         (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0);
}

bool sameBits(const std::optional<double>& a, const std::optional<double>& b) {
  return a.has_value() == b.has_value() && (!a || std::memcmp(&*a, &*b, sizeof(double)) == 0);
}

/// Runs `run` (a scene's run function) with checkpoints every `every_s`, or resumed from
/// `resume`; returns its result, and its checkpoints and final particles through the pointers.
template <class Result, class Run>
Result runWith(Run run, double every_s, const std::string& resume,
               std::vector<Checkpoint>* checkpoints, Final* last, int threads) {
  const int before = omp_get_max_threads();
  omp_set_num_threads(threads);
  RunCheckpoints cp;
  cp.every_s = every_s;
  cp.resume_state = resume;
  if (checkpoints)
    cp.write = [checkpoints](const std::string& s, double t, long) {
      checkpoints->push_back({s, t});
    };
  const Result r = run(
      {},
      [last](const Solver& s, long) {
        last->x = s.particles().x;
        last->v = s.particles().v;
        last->p = s.particles().p;
      },
      cp);
  omp_set_num_threads(before);
  return r;
}

void expectSameParticles(const Final& a, const Final& b, double from_s) {
  EXPECT_TRUE(sameBits(a.x, b.x)) << "positions differ, resumed at " << from_s << " s";
  EXPECT_TRUE(sameBits(a.v, b.v)) << "velocities differ, resumed at " << from_s << " s";
  EXPECT_TRUE(sameBits(a.p, b.p)) << "pressures differ, resumed at " << from_s << " s";
}

void expectSameSlump(const SlumpFlowResult& a, const SlumpFlowResult& b, double from_s) {
  EXPECT_EQ(a.steps, b.steps) << from_s;
  EXPECT_TRUE(sameBits(a.t500_s, b.t500_s)) << from_s;
  EXPECT_TRUE(sameBits(a.cone_removed_s, b.cone_removed_s)) << from_s;
  EXPECT_EQ(a.cone_residue_particles, b.cone_residue_particles) << from_s;
  EXPECT_TRUE(sameBits(std::vector<double>{a.spread_m, a.simulated_time_s, a.max_volume_error_pct},
                       std::vector<double>{b.spread_m, b.simulated_time_s, b.max_volume_error_pct}))
      << from_s;
  EXPECT_TRUE(sameBits(a.history, b.history)) << "history differs, resumed at " << from_s;
  EXPECT_TRUE(sameBits(a.height_profile, b.height_profile)) << from_s;
  EXPECT_EQ(a.stats.pressure_iterations, b.stats.pressure_iterations) << from_s;
  EXPECT_EQ(a.stats.viscosity_iterations, b.stats.viscosity_iterations) << from_s;
  EXPECT_EQ(a.jring.has_value(), b.jring.has_value());
  if (a.jring && b.jring) {
    EXPECT_EQ(a.jring->blocking_step_m, b.jring->blocking_step_m);
  }
}

SlumpFlowParams coarseSlump() {
  SlumpFlowParams p;
  p.particles = 1000;
  p.run.until_s = 2.6;  // the cone is lifted 0.3 m at 0.15 m/s: taken away at 2 s
  return p;
}

/// Every checkpoint of a slump-flow run resumed: the same end as the run without a stop.
void checkSlumpResumes(const SlumpFlowParams& p, double every_s, int threads,
                       const std::vector<double>& resumeAfter_s) {
  auto run = [&p](const ProgressCallback& g, const SnapshotCallback& s, const RunCheckpoints& c) {
    return runSlumpFlow(p, g, s, c);
  };
  std::vector<Checkpoint> cps;
  Final whole;
  const SlumpFlowResult full = runWith<SlumpFlowResult>(run, every_s, "", &cps, &whole, threads);
  ASSERT_TRUE(full.cone_removed_s.has_value());
  for (double after : resumeAfter_s) {
    const Checkpoint* c = nullptr;
    for (const auto& k : cps)
      if (k.time_s >= after) {
        c = &k;
        break;
      }
    ASSERT_NE(c, nullptr) << "no checkpoint after " << after << " s";
    Final resumed;
    const SlumpFlowResult r =
        runWith<SlumpFlowResult>(run, every_s, c->state, nullptr, &resumed, threads);
    expectSameParticles(whole, resumed, c->time_s);
    expectSameSlump(full, r, c->time_s);
  }
}

}  // namespace

TEST(Checkpoint, SlumpResumedBeforeAndAfterTheConeIsTakenAwayEndsAsTheWholeRunOnTwoThreads) {
  checkSlumpResumes(coarseSlump(), 0.4, 2, {1.2, 2.01});
}

TEST(Checkpoint, SlumpResumedEndsAsTheWholeRunOnOneThread) {
  checkSlumpResumes(coarseSlump(), 0.4, 1, {0.8, 2.01});
}

TEST(Checkpoint, JRingResumedEndsAsTheWholeRun) {
  SlumpFlowParams p = coarseSlump();
  p.ring = JRing{};
  checkSlumpResumes(p, 0.5, 2, {2.01});
}

TEST(Checkpoint, LBoxResumedWhileTheGateRisesAndAfterItIsOpenEndsAsTheWholeRun) {
  LBoxParams p;
  p.spacing_m = 0.02;
  p.run.until_s = 0.6;
  p.gate_speed_m_s = 0.5;  // the 150 mm opening in 0.3 s
  auto run = [&p](const ProgressCallback& g, const SnapshotCallback& s, const RunCheckpoints& c) {
    return runLBox(p, g, s, c);
  };
  for (int threads : {1, 2}) {
    std::vector<Checkpoint> cps;
    Final whole;
    const LBoxResult full = runWith<LBoxResult>(run, 0.1, "", &cps, &whole, threads);
    ASSERT_GE(cps.size(), 5u);
    for (double after : {0.15, 0.45}) {
      const Checkpoint* c = nullptr;
      for (const auto& k : cps)
        if (k.time_s >= after) {
          c = &k;
          break;
        }
      ASSERT_NE(c, nullptr);
      Final resumed;
      const LBoxResult r = runWith<LBoxResult>(run, 0.1, c->state, nullptr, &resumed, threads);
      expectSameParticles(whole, resumed, c->time_s);
      EXPECT_EQ(full.steps, r.steps);
      EXPECT_TRUE(sameBits(full.t200_s, r.t200_s));
      EXPECT_TRUE(sameBits(full.history, r.history)) << c->time_s;
      EXPECT_TRUE(sameBits(std::vector<double>{full.front_m, full.h1_m, full.h2_m},
                           std::vector<double>{r.front_m, r.h1_m, r.h2_m}));
    }
  }
}

TEST(Checkpoint, ADamagedStateIsRefused) {
  SlumpFlowParams p = coarseSlump();
  p.run.until_s = 0.3;
  std::vector<std::string> states;
  RunCheckpoints cp;
  cp.every_s = 0.1;
  cp.write = [&states](const std::string& s, double, long) { states.push_back(s); };
  runSlumpFlow(p, {}, {}, cp);
  ASSERT_FALSE(states.empty());
  RunCheckpoints bad;
  bad.resume_state = states.front().substr(0, states.front().size() / 2);
  EXPECT_THROW(runSlumpFlow(p, {}, {}, bad), std::runtime_error);
  bad.resume_state = states.front() + "x";
  EXPECT_THROW(runSlumpFlow(p, {}, {}, bad), std::runtime_error);
  bad.resume_state = "y" + states.front().substr(1);
  EXPECT_THROW(runSlumpFlow(p, {}, {}, bad), std::runtime_error);
}
