// Projection step of incompressible SPH: pressure Poisson equation [5.29] solved by
// preconditioned conjugate gradients (Jacobi plus a coarse correction on aggregates of
// particles), warm-started from the last pressure.
//
// References:
//   Cummins S.J., Rudman M. (1999) An SPH projection method. J. Comput. Phys. 152, 584-607.
//   Shao S., Lo E.Y.M. (2003) Incompressible SPH method for simulating Newtonian and
//   non-Newtonian flows with a free surface. Adv. Water Resour. 26, 787-800.
//   Asai M., Aly A.M., Sonoda Y., Sakai Y. (2012) A stabilized incompressible SPH method by
//   relaxing the density invariance condition. J. Appl. Math. 2012, 139583.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <vector>

#include "sim/ConjugateGradient.h"
#include "sim/StepData.h"

namespace sccmix::sim {

struct PressureSettings {
  double tolerance = 1e-4;
  int max_iterations = 500;
  /// Relaxed density-invariance term (Asai et al. 2012), alpha (dimensionless): the share of
  /// the density error corrected per step. 0.1 with the surface threshold 0.9; smaller
  /// values let the dam break expand, 0.3 and more are unstable (docs/validation.md).
  double density_relaxation = 0.1;
  /// Rate form of alpha, 1/s: > 0 gives alpha = min(density_relaxation_max, rate * dt), so
  /// that the share of the density error corrected per second, not per step, is fixed and a
  /// result does not depend on the time step through alpha (docs/validation.md). 0: the
  /// fixed alpha.
  double density_relaxation_rate_per_s = 0.0;
  /// The largest alpha the rate form may give. Long late steps would otherwise give alpha
  /// near 1, whose pull on the deficient kernel sums of a thin spreading sheet holds the
  /// sheet back (docs/validation.md).
  double density_relaxation_max = 1.0;
  /// true: next to the free surface only compression is corrected (S is deficient there)
  bool one_sided_near_surface = false;
  /// > 0: two-level preconditioner, Jacobi plus a coarse correction on cells of this many
  /// spacings (CoarseCorrection_Aggregation); 0: Jacobi alone.
  double coarse_cell_spacings = 4.0;
};

/// Solves
///   lap P_a = rho/dt div v*_a - alpha rho (S_a/S_ref - 1) / dt^2                    [5.29]
/// With particles of different densities (aggregates, StepData::rhoRel) the left side is
/// rho_ref div(grad P / rho), each pair's term taking 2 rho_ref / (rho_a + rho_b), so that the
/// corrector's v = v* - dt grad P / rho_a is divergence-free (Hu & Adams 2006, J. Comput. Phys.
/// 213, 844-861), and rho is rho_ref on the right.
/// (the density term of Asai et al. 2012 for all unknowns, optionally one-sided next to the
/// surface) with the Laplacian of Cummins & Rudman / Shao & Lo over fluid neighbours,
///   lap P_a = sum_b 2 V_b (P_a - P_b) (r_ab . grad_a W_ab) / (r_ab^2 + 0.01 h^2),
/// (symmetric, so CG applies), div v* from the Bonet-Lok corrected gradient over fluid
/// neighbours, P = 0 on the free surface (Dirichlet), and at walls the Neumann condition
/// dP/dn = (rho/dt)(v* - v_wall) . n through the wall dummies' pressures
/// P_w = P_a + dP_aw (wallPressureJump), which enter the right-hand side only. The
/// corrector [5.26] is done by the Solver with the same wall pressures and the
/// Bonet-Lok gradient over fluid and wall neighbours.
/// Pressure jump to a wall dummy w seen from fluid particle a (dynamic Neumann condition
/// of the projection, cf. Adami, Hu & Adams 2012 for the hydrostatic part):
///   P_w = P_a + dP_aw,  dP_aw = -(rho/dt) ((v*_a - v_w) . n_w) ((x_a - x_w) . n_w),
/// so that dP/dn = (rho/dt)(v* - v_w) . n and the corrected velocity has no normal
/// component relative to the wall. For a resting column dP_aw = rho g depth_w.
inline double wallPressureJump(const StepData& d, int a, const Vec3& vStarA, int j,
                               const Vec3& r_ab) {
  const std::size_t w = static_cast<std::size_t>(j - d.nF);
  const Vec3& n = d.dummies.n[w];
  const double dn = -r_ab.dot(n);
  // Next to the free surface the condition is unilateral: the wall pushes (no penetration)
  // but does not pull a particle that moves away from it, so fluid may separate from a
  // wall where there is a free surface to separate into (a two-sided condition there
  // produces runaway suction where a thin layer leaves a wall, e.g. behind a collapsing
  // column). Inside the fluid the condition stays two-sided.
  double vn = (vStarA - d.dummies.v[w]).dot(n);
  if (!d.nearSurface.empty() && d.nearSurface[static_cast<std::size_t>(a)]) vn = std::min(0.0, vn);
  return -(d.rho(a) / d.dt_s) * vn * dn;
}

class PressureSolver_ShaoLo2003 {
 public:
  /// p: in = warm start, out = solution.
  void solve(const StepData& d, const std::vector<Vec3>& vStar, std::vector<double>& p);
  Eigen::ComputationInfo info() const { return cg_.info(); }
  int iterations() const { return cg_.iterations(); }
  double error() const { return cg_.error(); }
  /// y = A x with the last solve's operator (its rows, diagonal and Dirichlet rows), the
  /// rows in the blocks the CG applies them in; for measuring the operator (bench/).
  void applyOperator(const StepData& d, const std::vector<double>& x, std::vector<double>& y) const;
  /// The last solve's Dirichlet rows (free surface, or no fluid neighbour): 1, else 0.
  const std::vector<std::uint8_t>& dirichlet() const { return dirichlet_; }
  /// Velocity divergence of the last solve, 1/s.
  const std::vector<double>& divergence() const { return div_; }
  PressureSettings settings;

 private:
  /// Per row a: div v*, the diagonal, the right-hand side, the Dirichlet flag and the warm
  /// start x_ (from p).
  void assembleRows(const StepData& d, const std::vector<Vec3>& vStar, const std::vector<double>& p,
                    double alpha);
  /// y = A x on the rows [r0, r1): the diagonal, and -w_ab in the fluid neighbours' columns.
  void applyRows(const StepData& d, const std::vector<double>& x, std::vector<double>& y, int r0,
                 int r1) const;

  ConjugateGradient cg_;
  CoarseCorrection_Aggregation coarse_;
  std::vector<double> diag_, rhs_, div_, x_;
  std::vector<std::uint8_t> dirichlet_;
};

}  // namespace sccmix::sim
