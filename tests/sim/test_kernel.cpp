// Kernel normalisation and gradient [3.31]; Bonet-Lok correction [B.28-B.32].
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "SceneHelpers.h"
#include "sim/Correction_BonetLok1999.h"
#include "sim/Kernel_CubicSpline.h"
#include "sim/NeighbourGrid.h"

using namespace sccmix::sim;

namespace {
/// Bound of the midpoint rule's error of the kernel's integral.
constexpr double kIntegralTolerance = 1e-3;
/// Step and tolerance of the finite-difference check of dW/dr.
constexpr double kFdStep_m = 1e-7;
constexpr double kFdRelative = 1e-5;
constexpr double kFdAbsolute = 1e-3;  // of dW/dr, 1/m^4
/// Continuity at q = 1: W on either side of q = 1 +- kSide agrees to kContinuity W(h).
constexpr double kSide = 1e-9;
constexpr double kContinuity = 1e-6;
/// Bound of |M - I| of the uncorrected lattice moment.
constexpr double kLatticeMomentTolerance = 0.03;
/// Bound of the corrected gradient's error on a linear field (float pair data).
constexpr double kLinearFieldTolerance = 1e-5;
/// The uncorrected gradient is off by more than this (the test can fail).
constexpr double kRawErrorAtLeast = 0.1;
/// Particles with fewer neighbours are left out of the linear-field check.
constexpr int kMinNeighbours = 8;
}  // namespace

TEST(Kernel, NormalisedToOne) {
  const double h = 0.01;
  Kernel_CubicSpline k(h);
  // integral of W over its support by a fine lattice (midpoint rule)
  const double dx = h / 40;
  const int n = static_cast<int>(std::ceil(2 * h / dx));
  double sum = 0;
  for (int i = -n; i < n; ++i)
    for (int j = -n; j < n; ++j)
      for (int l = -n; l < n; ++l) {
        const double r =
            dx * std::sqrt((i + 0.5) * (i + 0.5) + (j + 0.5) * (j + 0.5) + (l + 0.5) * (l + 0.5));
        sum += k.W(r) * dx * dx * dx;
      }
  EXPECT_NEAR(sum, 1.0, kIntegralTolerance);
  EXPECT_EQ(k.W(2 * h), 0.0);
  EXPECT_EQ(k.dWdr(2.0001 * h), 0.0);
}

TEST(Kernel, DerivativeMatchesFiniteDifference) {
  const double h = 0.02;
  Kernel_CubicSpline k(h);
  for (double q : {0.1, 0.5, 0.9, 1.1, 1.5, 1.9}) {
    const double r = q * h, e = kFdStep_m;
    const double fd = (k.W(r + e) - k.W(r - e)) / (2 * e);
    EXPECT_NEAR(k.dWdr(r), fd, kFdRelative * std::abs(fd) + kFdAbsolute) << "q = " << q;
  }
  // continuity at q = 1
  EXPECT_NEAR(k.W(h * (1 - kSide)), k.W(h * (1 + kSide)), kContinuity * k.W(h));
}

TEST(Kernel, LatticeMomentIsIdentity) {
  // sum_b V (x_b - x_a) (x) grad_a W_ab = I on a full lattice (no correction)
  const double s = 0.01;
  Kernel_CubicSpline k(1.3 * s);
  Mat3 M = Mat3::Zero();
  for (int i = -4; i <= 4; ++i)
    for (int j = -4; j <= 4; ++j)
      for (int l = -4; l <= 4; ++l) {
        const Vec3 r = s * Vec3(i, j, l);
        const double rn = r.norm();
        if (rn == 0) continue;
        const Vec3 g = -r / rn * k.dWdr(rn);  // grad_a W(x_a - x_b), x_b - x_a = r
        M += s * s * s * r * g.transpose();
      }
  EXPECT_LT((M - Mat3::Identity()).norm(), kLatticeMomentTolerance);
}

namespace {
/// Neighbour lists and the Bonet-Lok correction (fluid and wall sets coincide: no walls).
void correctionsOf(const std::vector<Vec3>& x, double V, const Kernel_CubicSpline& k,
                   NeighbourLists& nl, CorrectionSet& all) {
  NeighbourGrid grid;
  Domain dom;
  grid.build(x, k.support(), dom);
  const int n = static_cast<int>(x.size());
  grid.findNeighbours(x, n, n, k, nl);
  CorrectionSet fluid;
  Correction_BonetLok1999::computeBoth(nl, n, V, k.W(0), all, fluid);
}
}  // namespace

TEST(BonetLok, CorrectedGradientExactForLinearFieldOnRandomParticles) {
  // random particles: the corrected gradient of a linear field is exact
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> U(0, 1);
  std::vector<Vec3> x;
  for (int i = 0; i < 3000; ++i) x.emplace_back(0.15 * U(rng), 0.15 * U(rng), 0.15 * U(rng));
  const double V = 0.15 * 0.15 * 0.15 / 3000;
  Kernel_CubicSpline k(1.3 * std::cbrt(V));
  NeighbourLists nl;
  CorrectionSet all;
  correctionsOf(x, V, k, nl, all);
  const int n = static_cast<int>(x.size());
  const Vec3 c(1.5, -2.0, 0.7);
  double maxErr = 0, maxRaw = 0, maxEdge = 0;
  for (int a = 0; a < n; ++a) {
    const NeighbourRow row = nl.row(a);
    Vec3 A1 = Vec3::Zero();
    double A0 = 0;
    for (int q = 0; q < row.size(); ++q) {
      const double df =
          c.dot(x[static_cast<std::size_t>(row.j(q))] - x[static_cast<std::size_t>(a)]);
      A1 += V * df * row.grad(q);
      A0 += V * df * row.W(q);
    }
    if (nl.count[static_cast<std::size_t>(a)] < kMinNeighbours) continue;
    const double err = (Correction_BonetLok1999::gradient(all, a, A1, A0) - c).norm() / c.norm();
    // particles with a full neighbourhood (one support inside the cube): exact; next to
    // the faces the moment matrix may be regularised (Correction_BonetLok1999::
    // kMinSingularValue), which bounds, but does not zero, the error
    const Vec3& xa = x[static_cast<std::size_t>(a)];
    const bool inside = xa.minCoeff() > k.support() && xa.maxCoeff() < 0.15 - k.support();
    if (inside) {
      maxErr = std::max(maxErr, err);
      maxRaw = std::max(maxRaw, (A1 - c).norm() / c.norm());
    } else {
      maxEdge = std::max(maxEdge, err);
    }
  }
  EXPECT_LT(maxErr, kLinearFieldTolerance);
  EXPECT_GT(maxRaw, kRawErrorAtLeast);
  EXPECT_LT(maxEdge, 1.0 / Correction_BonetLok1999::kMinSingularValue);
}

TEST(BonetLok, ThinSheetGradientStaysBounded) {
  // a rough single layer of particles (a sheet): the moment matrix is nearly singular across it;
  // the regularised correction must not amplify a small out-of-plane difference into a kick
  const double s = 0.01;
  std::vector<Vec3> x;
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> U(-0.05, 0.05);
  for (int i = 0; i < 20; ++i)
    for (int j = 0; j < 20; ++j)
      x.emplace_back(i * s, j * s, 0.2 * s * U(rng));  // a rough single layer
  const double V = s * s * s;
  Kernel_CubicSpline k(1.3 * s);
  NeighbourLists nl;
  CorrectionSet all;
  correctionsOf(x, V, k, nl, all);
  const int n = static_cast<int>(x.size());
  const Vec3 c(1.0, 0.0, 0.0);  // in-plane linear field, no z variation, plus noise of 5 % of s
  std::vector<double> f(x.size());
  for (std::size_t i = 0; i < x.size(); ++i) f[i] = c.dot(x[i]) + 0.05 * s * U(rng) / 0.05;
  double maxZ = 0, maxInPlane = 0;
  for (int a = 0; a < n; ++a) {
    const NeighbourRow row = nl.row(a);
    Vec3 A1 = Vec3::Zero();
    double A0 = 0;
    for (int q = 0; q < row.size(); ++q) {
      const double df = f[static_cast<std::size_t>(row.j(q))] - f[static_cast<std::size_t>(a)];
      A1 += V * df * row.grad(q);
      A0 += V * df * row.W(q);
    }
    const Vec3 g = Correction_BonetLok1999::gradient(all, a, A1, A0);
    maxZ = std::max(maxZ, std::abs(g.z()));
    maxInPlane = std::max(maxInPlane, g.head<2>().norm());
  }
  EXPECT_LT(maxZ, 1.0);  // noise of 5 % of s is not amplified into an out-of-plane kick
  EXPECT_LT(maxInPlane, 1.0 / Correction_BonetLok1999::kMinSingularValue);
}

// OuterSum holds sum u g^T as Mat3's `B += u * g.transpose()` does, entry by entry the same
// products added in the same order: the same matrix to the bit, in Mat3's layout.
TEST(OuterSum, EqualsEigensOuterProductSumToTheBit) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  constexpr int kTerms = 80;  // about one neighbour row
  OuterSum s;
  Mat3 B = Mat3::Zero();
  for (int t = 0; t < kTerms; ++t) {
    const Vec3 u(U(rng), U(rng), U(rng)), g(U(rng), U(rng), U(rng));
    s.add(u, g);
    B += u * g.transpose();
  }
  const Mat3 M = s.matrix();
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) EXPECT_EQ(M(i, j), B(i, j)) << "entry (" << i << ", " << j << ")";
  // the layout: one term e_0 e_2^T lands in row 0, column 2
  OuterSum one;
  one.add(Vec3::UnitX(), Vec3::UnitZ());
  EXPECT_EQ(one.matrix()(0, 2), 1.0);
  EXPECT_EQ(one.matrix().sum(), 1.0);
}
