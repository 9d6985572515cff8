// Geometric fluid volume (iso-surface of the colour function): close to N V for a lattice
// block and a lattice ball, independent of the voxel size and of the particle arrangement at
// a fixed number density.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

#include "SceneHelpers.h"
#include "sim/measure/FluidVolume.h"

using namespace sccmix::sim;

namespace {
constexpr double kSpacing = 0.01;
constexpr double kPercent = 100.0;
/// A cube's twelve sharp edges are rounded off by the colour function: a block's volume
/// within this share of the exact one.
constexpr double kBlockTolerance = 0.02;
/// The same volume at half the voxel size, and of a ball (few sharp edges).
constexpr double kVoxelTolerance = 0.005;
constexpr double kBallTolerance = 0.01;
/// The same volume for a jittered arrangement of the same particles.
constexpr double kArrangementTolerance = 0.005;
/// The ramp's variation under sub-voxel shifts: at most this share of the step count's, and
/// at most kMaxRampVariation.
constexpr double kRampToStepRatio = 0.25;
constexpr double kMaxRampVariation = 0.006;

double volumeOf(const Particles& P, double voxelFraction = 0.5) {
  FluidVolumeSettings s;
  s.voxel_fraction = voxelFraction;
  return fluidVolume_m3(P.x, P.volume_m3, kSpacing, Domain{}, s);
}
}  // namespace

TEST(FluidVolume, LatticeBlockAndVoxelRefinement) {
  const Particles P = scenes::latticeBlock(Vec3(0, 0, 0), Vec3(0.2, 0.15, 0.1), kSpacing);
  const double exact = 0.2 * 0.15 * 0.1;
  const double coarse = volumeOf(P, 0.5), fine = volumeOf(P, 0.25);
  std::printf("fluid volume of a block: %.4f %% (voxel r0/2), %.4f %% (r0/4) off\n",
              kPercent * (coarse / exact - 1), kPercent * (fine / exact - 1));
  EXPECT_NEAR(coarse / exact, 1.0, kBlockTolerance);
  EXPECT_NEAR(fine / exact, 1.0, kBlockTolerance);
  EXPECT_NEAR(fine / coarse, 1.0, kVoxelTolerance);
}

TEST(FluidVolume, SphereOfLatticeParticles) {
  Particles block =
      scenes::latticeBlock(Vec3(-0.15, -0.15, -0.15), Vec3(0.15, 0.15, 0.15), kSpacing);
  Particles ball;
  ball.volume_m3 = block.volume_m3;
  for (const Vec3& x : block.x)
    if (x.norm() < 0.12) ball.x.push_back(x);
  ball.resize(ball.x.size());
  const double particles = static_cast<double>(ball.size()) * ball.volume_m3;
  EXPECT_NEAR(volumeOf(ball) / particles, 1.0, kBallTolerance);
}

// A jittered lattice has the same number of particles in the same region: the same volume.
// Its mean kernel sum is not the lattice's, which is why the kernel sum is no volume measure.
TEST(FluidVolume, IndependentOfTheArrangement) {
  const Particles lattice = scenes::latticeBlock(Vec3(0, 0, 0), Vec3(0.2, 0.2, 0.2), kSpacing);
  Particles jittered = lattice;
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-0.25 * kSpacing, 0.25 * kSpacing);
  for (Vec3& x : jittered.x) x += Vec3(u(rng), u(rng), u(rng));
  const double a = volumeOf(lattice), b = volumeOf(jittered);
  // mean kernel sum of the particles within 30 mm of the block's centre (full supports)
  const Kernel_CubicSpline kernel(1.3 * kSpacing);  // the solver's h
  auto centreSum = [&](const Particles& P) {
    const Vec3 c(0.105, 0.105, 0.105);
    double s = 0;
    int count = 0;
    for (const Vec3& x : P.x) {
      if ((x - c).norm() > 0.03) continue;
      for (const Vec3& y : P.x) s += P.volume_m3 * kernel.W((x - y).norm());
      ++count;
    }
    return s / count;
  };
  const double sa = centreSum(lattice), sb = centreSum(jittered);
  std::printf("jittered lattice: volume %+.3f %%, mean kernel sum in the centre %+.3f %%\n",
              kPercent * (b / a - 1), kPercent * (sb / sa - 1));
  EXPECT_NEAR(b / a, 1.0, kArrangementTolerance);
}

// Moving a block by fractions of a voxel should not change its volume. The step count
// C >= 0.5 flips whole planes of voxels when a flat face sits at a voxel centre; the ramp
// changes continuously.
TEST(FluidVolume, RampIsInvariantUnderSubVoxelShifts) {
  const Particles block = scenes::latticeBlock(Vec3(0, 0, 0), Vec3(0.1, 0.08, 0.06), kSpacing);
  // a particle far off fixes the voxel grid (it starts one support below the lowest particle)
  const Vec3 anchor(-0.1, -0.1, -0.1);
  FluidVolumeSettings step, ramp;
  ramp.ramp = 0.25;
  double stepLo = 1e9, stepHi = 0, rampLo = 1e9, rampHi = 0;
  for (int k = 0; k <= 10; ++k) {
    Particles P = block;
    for (Vec3& x : P.x) x += Vec3(0.013, 0.021, 0.05) * (k * kSpacing);  // 0 to 0.5 r0 along z
    P.x.push_back(anchor);
    const double vs = fluidVolume_m3(P.x, P.volume_m3, kSpacing, Domain{}, step);
    const double vr = fluidVolume_m3(P.x, P.volume_m3, kSpacing, Domain{}, ramp);
    stepLo = std::min(stepLo, vs);
    stepHi = std::max(stepHi, vs);
    rampLo = std::min(rampLo, vr);
    rampHi = std::max(rampHi, vr);
  }
  std::printf("sub-voxel shifts: step measure varies by %.2f %%, ramp by %.3f %%\n",
              kPercent * (stepHi / stepLo - 1), kPercent * (rampHi / rampLo - 1));
  EXPECT_LT(rampHi / rampLo - 1, kRampToStepRatio * (stepHi / stepLo - 1));
  EXPECT_LT(rampHi / rampLo - 1, kMaxRampVariation);
}

// A block standing on a wall: clipped at the wall nothing below it counts, and mirrored
// behind it the block's bottom face and edges are not rounded off (only the free ones are).
TEST(FluidVolume, ClippedAndMirroredAtAWall) {
  const Particles P = scenes::latticeBlock(Vec3(0, 0, 0), Vec3(0.1, 0.1, 0.05), kSpacing);
  const double exact = 0.1 * 0.1 * 0.05;
  FluidVolumeSettings free, clipped, mirrored;
  free.ramp = clipped.ramp = mirrored.ramp = 0.25;
  clipped.walls = mirrored.walls = {{Vec3(0, 0, 0), Vec3(0, 0, 1)}};
  mirrored.mirror_at_walls = true;
  const double vFree = fluidVolume_m3(P.x, P.volume_m3, kSpacing, Domain{}, free);
  const double vClip = fluidVolume_m3(P.x, P.volume_m3, kSpacing, Domain{}, clipped);
  const double vMirror = fluidVolume_m3(P.x, P.volume_m3, kSpacing, Domain{}, mirrored);
  std::printf("block on a wall: free %+.2f %%, clipped %+.2f %%, mirrored %+.2f %%\n",
              kPercent * (vFree / exact - 1), kPercent * (vClip / exact - 1),
              kPercent * (vMirror / exact - 1));
  EXPECT_LT(vClip, vFree);
  EXPECT_LT(std::abs(vMirror / exact - 1), std::abs(vClip / exact - 1));
}
