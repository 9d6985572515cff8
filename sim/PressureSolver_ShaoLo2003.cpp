#include "sim/PressureSolver_ShaoLo2003.h"

#include <algorithm>

namespace sccmix::sim {

namespace {
/// Particles per chunk of the dynamically scheduled pair loops (their work differs).
constexpr int kPairChunk = 512;

/// An off-diagonal entry: a fluid neighbour off the free surface with a nonzero weight.
bool couples(const StepData& d, const Pair& q) {
  return !d.surface[static_cast<std::size_t>(q.j)] && q.F != 0.0f;
}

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
  fillCouplings(d);
  auto apply = [&](const std::vector<double>& x, std::vector<double>& y, int r0, int r1) {
    for (int a = r0; a < r1; ++a) {
      const std::size_t ia = static_cast<std::size_t>(a);
      double s = diag_[ia] * x[ia];
      const int e1 = rowStart_[ia + 1];
      for (int e = rowStart_[ia]; e < e1; ++e)
        s -= static_cast<double>(w_[static_cast<std::size_t>(e)]) *
             x[static_cast<std::size_t>(col_[static_cast<std::size_t>(e)])];
      y[ia] = s;
    }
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
  const bool twoLevel = settings.coarse_cell_spacings > 0 && !pureNeumann &&
                        coarse_.setup(d.xAll, n, dirichlet_, diag_, rowStart_, col_, w_,
                                      settings.coarse_cell_spacings * d.spacing_m);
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
  rowStart_.resize(static_cast<std::size_t>(n) + 1);
  rowStart_[0] = 0;
#pragma omp parallel for schedule(dynamic, kPairChunk)
  for (int a = 0; a < n; ++a) {
    const std::size_t ia = static_cast<std::size_t>(a);
    const Pair* pr = d.nl.begin(a);
    const int nf = d.nl.countFluid[ia];
    const int nall = d.nl.count[ia];
    // divergence of v*: fluid neighbours, Bonet-Lok corrected (one-sided at walls)
    Mat3 B = Mat3::Zero();
    Vec3 c0 = Vec3::Zero();
    const Vec3 va = vStar[ia];
    for (int k = 0; k < nf; ++k) {
      const Vec3 dv = vStar[static_cast<std::size_t>(pr[k].j)] - va;
      const Vec3 g = pr[k].grad();
      B += V * dv * g.transpose();
      c0 += V * static_cast<double>(pr[k].W) * dv;
    }
    const Mat3 grad = Correction_BonetLok1999::gradient(d.corrFluid, a, B, c0);
    div_[ia] = grad.trace();
    double sum = 0;
    int couplings = 0;
    for (int k = 0; k < nf; ++k) {
      sum += -2.0 * V * static_cast<double>(pr[k].F);
      couplings += couples(d, pr[k]) ? 1 : 0;
    }
    // wall dummies: P_w = P_a + dP_aw (Neumann condition of the projection), a known
    // term of the Laplacian: sum_w w_aw (P_w - P_a) = sum_w w_aw dP_aw
    double wallTerm = 0;
    for (int k = nf; k < nall; ++k) {
      const double w = -2.0 * V * static_cast<double>(pr[k].F);
      wallTerm += w * wallPressureJump(d, a, vStar[ia], pr[k]);
    }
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
      couplings = 0;
    } else {
      x_[ia] = p[ia];
    }
    rowStart_[ia + 1] = couplings;
  }
}

void PressureSolver_ShaoLo2003::fillCouplings(const StepData& d) {
  const int n = d.nF;
  const double V = d.volume_m3;
  // Compact CSR of the off-diagonal entries between unknowns (Dirichlet columns dropped):
  // assembleRows counts the row lengths, so only the fill streams the pairs again. A column
  // is a neighbour off the free surface with F != 0: the other Dirichlet particles, those
  // without any F != 0 (sum <= 0), have no such neighbour and are in no row.
  for (int a = 0; a < n; ++a)
    rowStart_[static_cast<std::size_t>(a) + 1] += rowStart_[static_cast<std::size_t>(a)];
  col_.resize(static_cast<std::size_t>(rowStart_[static_cast<std::size_t>(n)]));
  w_.resize(col_.size());
#pragma omp parallel for schedule(dynamic, kPairChunk)
  for (int a = 0; a < n; ++a) {
    const std::size_t ia = static_cast<std::size_t>(a);
    if (dirichlet_[ia]) continue;
    const Pair* pr = d.nl.begin(a);
    std::size_t e = static_cast<std::size_t>(rowStart_[ia]);
    for (int k = 0; k < d.nl.countFluid[ia]; ++k) {
      if (!couples(d, pr[k])) continue;
      col_[e] = pr[k].j;
      w_[e] = static_cast<float>(-2.0 * V * static_cast<double>(pr[k].F));
      ++e;
    }
  }
}

}  // namespace sccmix::sim
