#include "sim/Viscosity_ImplicitMorris1997.h"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>

#include "sim/ViscosityCommon.h"

namespace sccmix::sim {

namespace {
/// Particles per chunk of the dynamically scheduled setup loop (their work differs).
constexpr int kPairChunk = 512;
/// Rows per block of the naive start's residual.
constexpr int kBlock = 512;
}  // namespace

void Viscosity_ImplicitMorris1997::predict(const StepData& d, const std::vector<double>& eta,
                                           const std::vector<Vec3>& vIn, std::vector<Vec3>& vOut) {
  const int n = d.nF;
  assemble(d, eta, vIn);
  auto apply = [this](const std::vector<double>& x, std::vector<double>& y, int r0, int r1) {
    applyRows(x, y, r0, r1);
  };
  auto precond = [this](const std::vector<double>& r, std::vector<double>& z, int r0, int r1) {
    precondRows(r, z, r0, r1);
  };
  // Optionally the tolerance is relative to the residual of the naive start v_n + (g + accel)
  // dt, i.e. to the viscous and wall forces themselves: relative to |b| (dominated by
  // rho v / dt) it would let a warm start that carries the last step's viscous force over
  // unchanged pass for a solution (a dam break then blows up, taking no iterations).
  const double refNorm = settings.tolerance_relative_to_viscous_force ? naiveResidualNorm(n) : 0.0;
  cg_.setReferenceNorm(refNorm);
  cg_.setTolerance(settings.tolerance);
  cg_.setMaxIterations(settings.max_iterations);
  if (settings.coarse_cell_spacings > 0 && setupCoarse(d))
    cg_.solve(apply, precond, n, 3, rhs_, x_, coarse_);
  else
    cg_.solve(apply, precond, n, 3, rhs_, x_);
  info_ = cg_.info();
  iterations_ = cg_.iterations();
  error_ = cg_.error();
  vOut.resize(static_cast<std::size_t>(n));
  for (int a = 0; a < n; ++a) {
    const std::size_t ia = static_cast<std::size_t>(a);
    vOut[ia] = Vec3(x_[3 * ia], x_[3 * ia + 1], x_[3 * ia + 2]);
  }
}

void Viscosity_ImplicitMorris1997::assemble(const StepData& d, const std::vector<double>& eta,
                                            const std::vector<Vec3>& vIn) {
  const int n = d.nF;
  const double V = d.volume_m3;
  const double refSpacing = settings.friction_reference_spacing_m;
  const std::vector<Vec3>* guess =
      d.viscousAccelGuess && d.viscousAccelGuess->size() == static_cast<std::size_t>(n)
          ? d.viscousAccelGuess
          : nullptr;
  nl_ = &d.nl;
  kScale_ = -2.0 * V;
  sqrtEta_.resize(static_cast<std::size_t>(n));
#pragma omp parallel for schedule(static)
  for (int a = 0; a < n; ++a)
    sqrtEta_[static_cast<std::size_t>(a)] = std::sqrt(eta[static_cast<std::size_t>(a)]);
  D_.resize(static_cast<std::size_t>(n));
  Dinv_.resize(static_cast<std::size_t>(n));
  rhs_.resize(3 * static_cast<std::size_t>(n));
  x_.resize(3 * static_cast<std::size_t>(n));
  xNaive_.resize(3 * static_cast<std::size_t>(n));
  yNaive_.resize(3 * static_cast<std::size_t>(n));
#pragma omp parallel for schedule(dynamic, kPairChunk)
  for (int a = 0; a < n; ++a) {
    const std::size_t ia = static_cast<std::size_t>(a);
    const NeighbourRow row = d.nl.row(a);
    const int nf = d.nl.countFluid[ia];
    const double rhoA = d.rho(a);
    const double rhoDt = rhoA / d.dt_s;
    Mat3 D = rhoDt * Mat3::Identity();
    const Vec3 acc = d.accel.empty() ? d.gravity : Vec3(d.gravity + d.accel[ia]);
    Vec3 rhs = rhoDt * vIn[ia] + rhoA * acc;
    // the diagonal: sum_b k_ab, summed as the operator sums its rows
    double sum = 0;
    for (int k = 0; k < nf; ++k) sum += row.F(k) * sqrtEta_[static_cast<std::size_t>(row.j(k))];
    sum *= kScale_ * sqrtEta_[ia];
    D.diagonal().array() += sum;
    detail::wallTerms(d, a, eta[ia], refSpacing, D, rhs);
    D_[ia] = D;
    Dinv_[ia] = D.inverse();
    // warm start: v_n + (g + accel + the last step's viscous acceleration) dt. Without the
    // last term a plug at rest starts g dt away from its solution, an error as smooth as the
    // plug is large, which Jacobi-preconditioned CG removes slowly.
    const Vec3 x0 = vIn[ia] + d.dt_s * (guess ? Vec3(acc + (*guess)[ia]) : acc);
    for (int c = 0; c < 3; ++c) {
      rhs_[3 * ia + static_cast<std::size_t>(c)] = rhs[c];
      x_[3 * ia + static_cast<std::size_t>(c)] = x0[c];
      xNaive_[3 * ia + static_cast<std::size_t>(c)] = vIn[ia][c] + acc[c] * d.dt_s;
    }
  }
}

bool Viscosity_ImplicitMorris1997::setupCoarse(const StepData& d) {
  const std::size_t n = static_cast<std::size_t>(d.nF);
  coarseDiag_.resize(n);
  for (std::size_t a = 0; a < n; ++a) coarseDiag_[a] = D_[a].trace() / 3.0;
  noDirichlet_.assign(n, 0);
  return coarse_.setup(d.xAll, d.nF, noDirichlet_, coarseDiag_, d.nl, kScale_,
                       settings.coarse_cell_spacings * d.spacing_m, {}, sqrtEta_, 3);
}

void Viscosity_ImplicitMorris1997::applyRows(const std::vector<double>& x, std::vector<double>& y,
                                             int r0, int r1) const {
  for (int a = r0; a < r1; ++a) {
    const std::size_t ia = static_cast<std::size_t>(a);
    const float* F = nl_->F.data() + nl_->start[ia];
    const int* ca = nl_->index(a);
    const int nf = nl_->countFluid[ia];
    const Vec3 xa(x[3 * ia], x[3 * ia + 1], x[3 * ia + 2]);
    Vec3 s = D_[ia] * xa;
    // sum_b k_ab x_b = kScale sqrt(eta_a) sum_b F_ab sqrt(eta_b) x_b
    double s0 = 0, s1 = 0, s2 = 0;
    for (int k = 0; k < nf; ++k) {
      const std::size_t b = static_cast<std::size_t>(ca[k]);
      const double f = static_cast<double>(F[k]) * sqrtEta_[b];
      s0 += f * x[3 * b];
      s1 += f * x[3 * b + 1];
      s2 += f * x[3 * b + 2];
    }
    const double c = kScale_ * sqrtEta_[ia];
    y[3 * ia] = s[0] - c * s0;
    y[3 * ia + 1] = s[1] - c * s1;
    y[3 * ia + 2] = s[2] - c * s2;
  }
}

bool Viscosity_ImplicitMorris1997::applyOperator(const std::vector<double>& x,
                                                 std::vector<double>& y) const {
  if (!nl_) return false;
  y.resize(3 * D_.size());
  ConjugateGradient::applyInBlocks([&](int r0, int r1) { applyRows(x, y, r0, r1); },
                                   static_cast<int>(D_.size()));
  return true;
}

void Viscosity_ImplicitMorris1997::precondRows(const std::vector<double>& r, std::vector<double>& z,
                                               int r0, int r1) const {
  for (int a = r0; a < r1; ++a) {
    const std::size_t ia = static_cast<std::size_t>(a);
    const Vec3 ra(r[3 * ia], r[3 * ia + 1], r[3 * ia + 2]);
    const Vec3 za = Dinv_[ia] * ra;
    z[3 * ia] = za[0];
    z[3 * ia + 1] = za[1];
    z[3 * ia + 2] = za[2];
  }
}

double Viscosity_ImplicitMorris1997::naiveResidualNorm(int n) {
  const int nb = (n + kBlock - 1) / kBlock;
#pragma omp parallel for schedule(static)
  for (int blk = 0; blk < nb; ++blk) {
    const int r0 = blk * kBlock, r1 = std::min(n, r0 + kBlock);
    applyRows(xNaive_, yNaive_, r0, r1);
    for (std::size_t i = 3 * static_cast<std::size_t>(r0); i < 3 * static_cast<std::size_t>(r1);
         ++i)
      yNaive_[i] = rhs_[i] - yNaive_[i];
  }
  return std::sqrt(deterministicDot(yNaive_, yNaive_, blockSums_));
}

}  // namespace sccmix::sim
