#include "sim/PressureSolver_ShaoLo2003.h"

#include <algorithm>

namespace sccmix::sim {

namespace {
/// Particles per chunk of the dynamically scheduled pair loops (their work differs).
constexpr int kPairChunk = 512;

/// Subtracts the mean over the unknowns (dirichlet == 0) from them.
void removeMean(std::vector<double>& v, const std::vector<std::uint8_t>& dirichlet) {
  double sum = 0;
  long count = 0;
  for (std::size_t a = 0; a < v.size(); ++a) {
    if (dirichlet[a]) continue;
    sum += v[a];
    ++count;
  }
  if (count == 0) return;
  const double mean = sum / static_cast<double>(count);
  for (std::size_t a = 0; a < v.size(); ++a)
    if (!dirichlet[a]) v[a] -= mean;
}
}  // namespace

void PressureSolver_ShaoLo2003::solve(const StepData& d, const std::vector<Vec3>& vStar,
                                      std::vector<double>& p) {
  const int n = d.nF;
  const double dt = d.dt_s;
  diag_.resize(static_cast<std::size_t>(n));
  rhs_.resize(static_cast<std::size_t>(n));
  div_.resize(static_cast<std::size_t>(n));
  dirichlet_.assign(d.surface.begin(), d.surface.end());
  x_.resize(static_cast<std::size_t>(n));
  bool anyDirichlet = false;
  for (int a = 0; a < n; ++a)
    anyDirichlet = anyDirichlet || dirichlet_[static_cast<std::size_t>(a)];
  // A pure Neumann problem (no free surface, e.g. a periodic or closed box) is singular with
  // the constants as null space: the right-hand side is made compatible (zero mean) and the
  // solution's mean removed below. (Pinning one pressure instead turns that particle into a
  // sink that the fluid collapses into.)
  const bool pureNeumann = !anyDirichlet;
  const double alpha =
      settings.density_relaxation_rate_per_s > 0
          ? std::min(settings.density_relaxation_max, settings.density_relaxation_rate_per_s * dt)
          : settings.density_relaxation;
  assembleRows(d, vStar, p, alpha);
  auto apply = [&](const std::vector<double>& x, std::vector<double>& y, int r0, int r1) {
    applyRows(d, x, y, r0, r1);
  };
  auto precond = [&](const std::vector<double>& r, std::vector<double>& z, int r0, int r1) {
    for (int a = r0; a < r1; ++a) {
      const std::size_t ia = static_cast<std::size_t>(a);
      z[ia] = dirichlet_[ia] ? 0.0 : r[ia] / diag_[ia];
    }
  };
  if (pureNeumann) removeMean(rhs_, dirichlet_);  // compatible right-hand side
  cg_.setTolerance(settings.tolerance);
  cg_.setMaxIterations(settings.max_iterations);
  const double wScale = -2.0 * d.volume_m3;  // the off-diagonal entries' scale (applyRows)
  const bool twoLevel = settings.coarse_cell_spacings > 0 && !pureNeumann &&
                        coarse_.setup(d.xAll, n, dirichlet_, diag_, d.nl, wScale,
                                      settings.coarse_cell_spacings * d.spacing_m, d.rhoRel);
  if (twoLevel)
    cg_.solve(apply, precond, n, 1, rhs_, x_, coarse_);
  else
    cg_.solve(apply, precond, n, 1, rhs_, x_);
  if (pureNeumann) removeMean(x_, dirichlet_);  // the solution with zero mean
  p.assign(x_.begin(), x_.end());
}

void PressureSolver_ShaoLo2003::assembleRows(const StepData& d, const std::vector<Vec3>& vStar,
                                             const std::vector<double>& p, double alpha) {
  const int n = d.nF;
  const double V = d.volume_m3;
  const double rho = d.density_kg_m3;
  const double dt = d.dt_s;
#pragma omp parallel for schedule(dynamic, kPairChunk)
  for (int a = 0; a < n; ++a) {
    const std::size_t ia = static_cast<std::size_t>(a);
    const NeighbourRow row = d.nl.row(a);
    const int nf = row.fluid();
    const int nall = row.size();
    // divergence of v*: fluid neighbours, Bonet-Lok corrected (one-sided at walls)
    OuterSum B;
    Vec3 c0 = Vec3::Zero();
    const Vec3 va = vStar[ia];
    for (int k = 0; k < nf; ++k) {
      const Vec3 dv = vStar[static_cast<std::size_t>(row.j(k))] - va;
      const Vec3 g = row.grad(k);
      B.add(V * dv, g);
      c0 += V * row.W(k) * dv;
    }
    const Mat3 grad = Correction_BonetLok1999::gradient(d.corrFluid, a, B.matrix(), c0);
    div_[ia] = grad.trace();
    double sum = 0;
    for (int k = 0; k < nf; ++k) sum += -2.0 * V * row.F(k) * d.pairCoefficient(a, row.j(k));
    // wall dummies: P_w = P_a + dP_aw (Neumann condition of the projection), a known
    // term of the Laplacian: sum_w w_aw (P_w - P_a) = sum_w w_aw dP_aw; a dummy takes a's
    // density (coefficient rho_ref / rho_a)
    double wallTerm = 0;
    for (int k = nf; k < nall; ++k) {
      const double w = -2.0 * V * row.F(k);
      wallTerm += w * wallPressureJump(d, a, vStar[ia], row.j(k), row.r(k));
    }
    wallTerm *= d.density_kg_m3 / d.rho(a);
    diag_[ia] = sum;
    // density deviation (two-sided): keeps the particle volumes from drifting
    double compression = d.corrAll.S[ia] / d.kernelSumRef - 1.0;
    if (settings.one_sided_near_surface && d.nearSurface[ia])
      compression = std::max(compression, 0.0);
    rhs_[ia] = -rho / dt * div_[ia] + wallTerm + alpha * rho * compression / (dt * dt);
    if (dirichlet_[ia] || sum <= 0) {
      dirichlet_[ia] = 1;
      rhs_[ia] = 0;
      x_[ia] = 0;
    } else {
      x_[ia] = p[ia];
    }
  }
}

void PressureSolver_ShaoLo2003::applyRows(const StepData& d, const std::vector<double>& x,
                                          std::vector<double>& y, int r0, int r1) const {
  // The off-diagonal entries of row a: -w_ab with w_ab = -2 V F_ab, in the columns of a's
  // fluid neighbours (NeighbourLists::F). A Dirichlet column's unknown is 0 in every vector
  // the operator is applied to (the start and the search directions), so its entry adds
  // nothing; Dirichlet rows are not read.
  const NeighbourLists& nl = d.nl;
  const double wScale = -2.0 * d.volume_m3;
  const bool variable = !d.rhoRel.empty();
  for (int a = r0; a < r1; ++a) {
    const std::size_t ia = static_cast<std::size_t>(a);
    double s = 0;
    if (!dirichlet_[ia]) {
      const float* F = nl.F.data() + nl.start[ia];
      const int* col = nl.index(a);
      const int nf = nl.countFluid[ia];
      if (variable) {
        for (int k = 0; k < nf; ++k)
          s += static_cast<double>(F[k]) * d.pairCoefficient(a, col[k]) *
               x[static_cast<std::size_t>(col[k])];
      } else {
        for (int k = 0; k < nf; ++k)
          s += static_cast<double>(F[k]) * x[static_cast<std::size_t>(col[k])];
      }
    }
    y[ia] = diag_[ia] * x[ia] - wScale * s;
  }
}

void PressureSolver_ShaoLo2003::applyOperator(const StepData& d, const std::vector<double>& x,
                                              std::vector<double>& y) const {
  y.resize(diag_.size());
  ConjugateGradient::applyInBlocks([&](int r0, int r1) { applyRows(d, x, y, r0, r1); },
                                   static_cast<int>(diag_.size()));
}

}  // namespace sccmix::sim
