// The two-level preconditioner of the PPE (CoarseCorrection_Aggregation) against Jacobi alone:
// same solution, fewer iterations on a tall column; no coarse level across a periodic wrap.
#include <gtest/gtest.h>

#include <cmath>

#include "sim/CoarseCorrection_Aggregation.h"
#include "sim/ConjugateGradient.h"

using namespace sccmix::sim;

namespace {
/// CG tolerance and iteration cap of the comparison (tight: the solutions must agree).
constexpr double kTolerance = 1e-10;
constexpr int kMaxIterations = 5000;
/// Bound of the difference of the two solutions, relative to the largest value.
constexpr double kMaxRelativeDifference = 1e-6;
/// The two-level preconditioner takes fewer than 1 / kMinSpeedup of Jacobi's iterations.
constexpr int kMinSpeedup = 3;
/// Cell size of the aggregates, in spacings.
constexpr double kCell = 4.0;

/// 7-point graph Laplacian of an nx x ny x nz lattice (spacing 1) with a Dirichlet top layer
/// (as a free surface above a column); unit weights, CSR of the off-diagonal entries.
struct Lattice {
  int nx, ny, nz, n;
  std::vector<Vec3> x;
  std::vector<std::uint8_t> dirichlet;
  std::vector<double> diag, b;
  std::vector<int> rowStart, col;
  std::vector<float> w;
  Lattice(int nx_, int ny_, int nz_, bool periodicX)
      : nx(nx_), ny(ny_), nz(nz_), n(nx_ * ny_ * nz_) {
    auto id = [&](int i, int j, int k) { return (k * ny + j) * nx + i; };
    x.resize(static_cast<std::size_t>(n));
    dirichlet.assign(static_cast<std::size_t>(n), 0);
    diag.assign(static_cast<std::size_t>(n), 0.0);
    b.assign(static_cast<std::size_t>(n), 0.0);
    rowStart.push_back(0);
    for (int k = 0; k < nz; ++k)
      for (int j = 0; j < ny; ++j)
        for (int i = 0; i < nx; ++i) {
          const std::size_t a = static_cast<std::size_t>(id(i, j, k));
          x[a] = Vec3(i, j, k);
          dirichlet[a] = k == nz - 1;
          b[a] = dirichlet[a] ? 0.0 : std::sin(0.3 * i) + 0.01 * k;  // a smooth and a rough part
          const int nb[6][3] = {{i - 1, j, k}, {i + 1, j, k}, {i, j - 1, k},
                                {i, j + 1, k}, {i, j, k - 1}, {i, j, k + 1}};
          for (const auto& q : nb) {
            int qi = q[0];
            if (periodicX) qi = (qi + nx) % nx;
            if (qi < 0 || qi >= nx || q[1] < 0 || q[1] >= ny || q[2] < 0 || q[2] >= nz) continue;
            diag[a] += 1.0;  // Neumann where there is no neighbour (a wall)
            const std::size_t c = static_cast<std::size_t>(id(qi, q[1], q[2]));
            if (!dirichlet[a] && !(q[2] == nz - 1)) {
              col.push_back(static_cast<int>(c));
              w.push_back(1.0f);
            }
          }
          rowStart.push_back(static_cast<int>(col.size()));
        }
  }
  /// The rows as neighbour lists (every entry a fluid entry), the coarse level's input.
  NeighbourLists lists() const {
    NeighbourLists nl;
    for (int a = 0; a < n; ++a) {
      nl.start.push_back(static_cast<std::size_t>(rowStart[static_cast<std::size_t>(a)]));
      const int m =
          rowStart[static_cast<std::size_t>(a) + 1] - rowStart[static_cast<std::size_t>(a)];
      nl.count.push_back(m);
      nl.countFluid.push_back(m);
    }
    nl.start.push_back(col.size());
    nl.j = col;
    nl.F = w;  // with a weight scale of 1
    return nl;
  }
  template <class Coarse>
  int solve(std::vector<double>& sol, Coarse& coarse) const {
    auto apply = [&](const std::vector<double>& v, std::vector<double>& y, int r0, int r1) {
      for (int a = r0; a < r1; ++a) {
        const std::size_t ia = static_cast<std::size_t>(a);
        double s = dirichlet[ia] ? v[ia] : diag[ia] * v[ia];
        for (int e = rowStart[ia]; e < rowStart[ia + 1]; ++e)
          s -= w[static_cast<std::size_t>(e)] *
               v[static_cast<std::size_t>(col[static_cast<std::size_t>(e)])];
        y[ia] = s;
      }
    };
    auto precond = [&](const std::vector<double>& r, std::vector<double>& z, int r0, int r1) {
      for (int a = r0; a < r1; ++a)
        z[static_cast<std::size_t>(a)] =
            dirichlet[static_cast<std::size_t>(a)]
                ? 0.0
                : r[static_cast<std::size_t>(a)] / diag[static_cast<std::size_t>(a)];
    };
    ConjugateGradient cg;
    cg.setTolerance(kTolerance);
    cg.setMaxIterations(kMaxIterations);
    sol.assign(static_cast<std::size_t>(n), 0.0);
    cg.solve(apply, precond, n, 1, b, sol, coarse);
    EXPECT_EQ(cg.info(), Eigen::Success);
    return cg.iterations();
  }
};
}  // namespace

TEST(CoarseCorrection, SameSolutionAsJacobiInFewerIterationsOnATallColumn) {
  const Lattice L(8, 8, 80, false);  // 80 layers under the free surface
  CoarseCorrection_Aggregation coarse;
  ASSERT_TRUE(coarse.setup(L.x, L.n, L.dirichlet, L.diag, L.lists(), 1.0, kCell));
  EXPECT_EQ(coarse.coarseSize(), 2 * 2 * 20);  // cells of 4 spacings holding unknowns
  std::vector<double> xJ, x2;
  NoCoarseCorrection none;
  const int itJacobi = L.solve(xJ, none);
  const int itTwoLevel = L.solve(x2, coarse);
  double maxDiff = 0, maxAbs = 0;
  for (std::size_t a = 0; a < xJ.size(); ++a) {
    maxDiff = std::max(maxDiff, std::abs(xJ[a] - x2[a]));
    maxAbs = std::max(maxAbs, std::abs(xJ[a]));
  }
  std::printf("tall column: Jacobi %d iterations, two-level %d; max difference %.2e of %.3g\n",
              itJacobi, itTwoLevel, maxDiff, maxAbs);
  EXPECT_LT(maxDiff, kMaxRelativeDifference * maxAbs);
  EXPECT_LT(itTwoLevel, itJacobi / kMinSpeedup);
}

TEST(CoarseCorrection, NoCoarseLevelAcrossAPeriodicWrap) {
  const Lattice L(16, 4, 8, true);
  CoarseCorrection_Aggregation coarse;
  EXPECT_FALSE(coarse.setup(L.x, L.n, L.dirichlet, L.diag, L.lists(), 1.0, kCell));
  EXPECT_FALSE(coarse.active());
}
