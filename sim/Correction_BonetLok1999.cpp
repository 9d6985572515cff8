#include "sim/Correction_BonetLok1999.h"

#include <Eigen/LU>
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>

namespace sccmix::sim {

namespace {
/// Fewest neighbours for a moment matrix: fewer, and L is the identity (no correction).
constexpr int kMinNeighbours = 4;
/// |det M| above which the plain inverse is tried first (a well-conditioned M).
constexpr double kMinDeterminant = 1e-6;
/// Particles per chunk of the dynamically scheduled pair loop (their work differs).
constexpr int kPairChunk = 512;

struct Sums {
  double S;
  Vec3 gS, w1;
  OuterSum G;
};
/// L = M^-1 [B.29] with the singular values of M floored at Correction_BonetLok1999::
/// kMinSingularValue: a deficient neighbourhood (a thin sheet, a strand) makes M nearly
/// singular in one direction, and the plain inverse would multiply gradients along that
/// direction by up to 1/s_min (a vertical kick to the particles of a thin layer). Full
/// neighbourhoods (s ~ 1), half spaces (s ~ 0.5) and corners are inverted exactly.
Mat3 regularisedInverse(const Mat3& M, int m) {
  if (m < kMinNeighbours || !M.allFinite()) return Mat3::Identity();
  const double smin = Correction_BonetLok1999::kMinSingularValue;
  if (std::abs(M.determinant()) > kMinDeterminant) {
    const Mat3 L = M.inverse();
    // fast path: well conditioned (|L|_2 <= |L|_F <= 1 / smin)
    if (L.allFinite() && L.norm() <= 1.0 / smin) return L;
  }
  Eigen::JacobiSVD<Mat3> svd(M, Eigen::ComputeFullU | Eigen::ComputeFullV);
  const Vec3 sv = svd.singularValues();
  if (!(sv[0] > 0)) return Mat3::Identity();
  Vec3 inv;
  for (int i = 0; i < 3; ++i) inv[i] = 1.0 / std::max(sv[i], smin);
  return svd.matrixV() * inv.asDiagonal() * svd.matrixU().transpose();
}

void finish(const Sums& u, int m, std::size_t a, CorrectionSet& out) {
  const Vec3 gamma = u.gS / u.S;
  const Mat3 M = (u.G.matrix() - gamma * u.w1.transpose()) / u.S;
  out.S[a] = u.S;
  out.gamma[a] = gamma;
  if (!out.gradSum.empty()) out.gradSum[a] = u.gS;  // kept only where it is read
  out.L[a] = regularisedInverse(M, m);
}
}  // namespace

void Correction_BonetLok1999::computeBoth(const NeighbourLists& nl, int n, double volume_m3,
                                          double w0, CorrectionSet& all, CorrectionSet& fluid) {
  for (CorrectionSet* c : {&all, &fluid}) {
    c->S.resize(static_cast<std::size_t>(n));
    c->gamma.resize(static_cast<std::size_t>(n));
    c->L.resize(static_cast<std::size_t>(n));
  }
  all.gradSum.resize(
      static_cast<std::size_t>(n));  // shifting's grad C; no reader of the fluid set's
  fluid.gradSum.clear();
  const double V = volume_m3;
#pragma omp parallel for schedule(dynamic, kPairChunk)
  for (int a = 0; a < n; ++a) {
    const std::size_t ia = static_cast<std::size_t>(a);
    const NeighbourRow row = nl.row(a);
    const int nf = row.fluid(), m = row.size();
    Sums u{V * w0, Vec3::Zero(), Vec3::Zero(), OuterSum{}};
    auto add = [&](int k) {
      const Vec3 r = row.r(k);
      const Vec3 g = row.grad(r, k);
      const double W = row.W(k);
      u.S += V * W;
      u.gS += V * g;
      u.G.add(V * g, r);
      u.w1 += (V * W) * r;
    };
    for (int k = 0; k < nf; ++k) add(k);
    const Sums f = u;  // the fluid neighbours' sums, then the walls' are added
    for (int k = nf; k < m; ++k) add(k);
    finish(u, m, ia, all);
    finish(f, nf, ia, fluid);
  }
}

void Correction_BonetLok1999::compute(const NeighbourLists& nl, int n, double volume_m3, double w0,
                                      bool fluidOnly, CorrectionSet& out) {
  out.S.resize(static_cast<std::size_t>(n));
  out.gamma.resize(static_cast<std::size_t>(n));
  out.gradSum.resize(static_cast<std::size_t>(n));
  out.L.resize(static_cast<std::size_t>(n));
  const double V = volume_m3;
#pragma omp parallel for schedule(static)
  for (int a = 0; a < n; ++a) {
    const NeighbourRow row = nl.row(a);
    const int m = fluidOnly ? row.fluid() : row.size();
    double S = V * w0;
    Vec3 gS = Vec3::Zero();
    OuterSum G;
    Vec3 w1 = Vec3::Zero();
    for (int k = 0; k < m; ++k) {
      const Vec3 r = row.r(k);
      const Vec3 g = row.grad(r, k);
      S += V * row.W(k);
      gS += V * g;
      G.add(V * g, r);
      w1 += V * row.W(k) * r;
    }
    const Vec3 gamma = gS / S;
    const Mat3 M = (G.matrix() - gamma * w1.transpose()) / S;
    const Mat3 L = regularisedInverse(M, m);
    out.S[static_cast<std::size_t>(a)] = S;
    out.gamma[static_cast<std::size_t>(a)] = gamma;
    out.gradSum[static_cast<std::size_t>(a)] = gS;
    out.L[static_cast<std::size_t>(a)] = L;
  }
}

}  // namespace sccmix::sim
