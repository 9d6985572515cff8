// Implicit viscous predictor with a per-particle (effective) viscosity, solved by
// block-Jacobi preconditioned CG on the velocity, in the spirit of Weiler et al. (2018)
// but with the Morris et al. (1997) Laplacian.
//
// References:
//   Morris J.P., Fox P.J., Zhu Y. (1997) Modeling low Reynolds number incompressible flows
//   using SPH. J. Comput. Phys. 136, 214-226.
//   Weiler M., Koschier D., Brand M., Bender J. (2018) A physically consistent implicit
//   viscosity solver for SPH fluids. Computer Graphics Forum 37(2), 145-155.
//   Shao S., Lo E.Y.M. (2003) Adv. Water Resour. 26, 787-800 (Bingham ISPH).
#pragma once

#include <cstdint>
#include <vector>

#include "sim/CoarseCorrection_Aggregation.h"
#include "sim/ConjugateGradient.h"
#include "sim/ViscositySolver.h"

namespace sccmix::sim {

/// Backward-Euler predictor [5.23] with the viscous term of the Bingham fluid [5.3]:
///
///   rho/dt (v*_a - v_a) = sum_b k_ab (v*_b - v*_a) + walls + friction + rho g,
///   k_ab = V_b 2 sqrt(eta_a eta_b) (-(r_ab . grad_a W_ab) / (r_ab^2 + 0.01 h^2))  (Morris 1997)
///
/// Morris uses the arithmetic mean (eta_a + eta_b); at a plug boundary, where eta_eff
/// jumps by orders of magnitude, the arithmetic mean widens the plug and the harmonic mean
/// softens it; the geometric mean reproduces the analytic Bingham Poiseuille profile
/// (PoiseuilleTest, within 5 %), so it is used here.
/// eta = eta_eff of [5.12] from v_n (lagged, i.e. semi-implicit in the rheology).
/// Wall dummies carry the wall velocity; their coupling is k_aw [beta I + (1 - beta) n n^T]
/// (beta = no-slip fraction: 1 no slip, 0 free slip, the normal part always). Slip with
/// friction adds, for fluid particles within r0 of a wall, the force
/// F = -c (r0 / r0_ref)^2 (I - n n^T)(v - v_wall) implicitly (c in N s/m, the thesis's
/// dynamic friction coefficient defined at the thesis's particle size r0_ref).
/// The 3n x 3n system is symmetric positive definite; unconditionally stable for any
/// eta_eff, so the Papanastasiou limit eta + m tau_y is admissible.
class Viscosity_ImplicitMorris1997 : public ViscositySolver {
 public:
  std::string name() const override { return "implicit"; }
  void predict(const StepData& d, const std::vector<double>& eta, const std::vector<Vec3>& vIn,
               std::vector<Vec3>& vOut) override;
  bool applyOperator(const std::vector<double>& x, std::vector<double>& y) const override;

 private:
  /// The system: off-diagonal k_ab = -2 V F_ab sqrt(eta_a) sqrt(eta_b) (from the neighbour
  /// lists' weights and columns, and sqrtEta_), diagonal blocks D_ and their inverses, the
  /// right-hand side, the start x_ and the naive start v_n + (g + accel) dt.
  void assemble(const StepData& d, const std::vector<double>& eta, const std::vector<Vec3>& vIn);
  /// y = A x for the rows [r0, r1).
  void applyRows(const std::vector<double>& x, std::vector<double>& y, int r0, int r1) const;
  /// z = D^-1 r (block Jacobi) for the rows [r0, r1).
  void precondRows(const std::vector<double>& r, std::vector<double>& z, int r0, int r1) const;
  /// |b - A x_naive|, summed in fixed blocks (deterministic).
  double naiveResidualNorm(int n);

  /// The coarse correction's setup on the scalar part of the operator (the mean of each
  /// diagonal block's diagonal, the off-diagonal k_ab); false if it cannot be built.
  bool setupCoarse(const StepData& d);

  ConjugateGradient cg_;
  CoarseCorrection_Aggregation coarse_;
  std::vector<double> coarseDiag_;
  std::vector<std::uint8_t> noDirichlet_;
  const NeighbourLists* nl_ = nullptr;  ///< the lists of the last assemble
  double kScale_ = 0;                   ///< -2 V, m^3
  std::vector<double> sqrtEta_;         ///< sqrt(eta) of each particle, sqrt(Pa s)
  std::vector<Mat3> D_, Dinv_;
  std::vector<double> rhs_, x_;
  std::vector<double> xNaive_, yNaive_, blockSums_;  // the naive start and its residual
};

}  // namespace sccmix::sim
