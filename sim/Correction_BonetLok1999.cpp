#include "sim/Correction_BonetLok1999.h"

#include <Eigen/LU>
#include <cmath>

namespace sccmix::sim {

void Correction_BonetLok1999::compute(const NeighbourLists& nl, int n, double volume_m3, double w0,
                                      bool fluidOnly, CorrectionSet& out) {
  out.S.resize(static_cast<std::size_t>(n));
  out.gamma.resize(static_cast<std::size_t>(n));
  out.L.resize(static_cast<std::size_t>(n));
  const double V = volume_m3;
#pragma omp parallel for schedule(static)
  for (int a = 0; a < n; ++a) {
    const Pair* p = nl.begin(a);
    const int m = fluidOnly ? nl.countFluid[static_cast<std::size_t>(a)] : nl.count[static_cast<std::size_t>(a)];
    double S = V * w0;
    Vec3 gS = Vec3::Zero();
    Mat3 G = Mat3::Zero();
    Vec3 w1 = Vec3::Zero();
    for (int k = 0; k < m; ++k) {
      const Vec3 g(p[k].gx, p[k].gy, p[k].gz);
      const Vec3 r(p[k].rx, p[k].ry, p[k].rz);
      S += V * p[k].W;
      gS += V * g;
      G += V * g * r.transpose();
      w1 += V * static_cast<double>(p[k].W) * r;
    }
    const Vec3 gamma = gS / S;
    const Mat3 M = (G - gamma * w1.transpose()) / S;
    Mat3 L = Mat3::Identity();
    // A deficient neighbourhood (isolated particle, a thin sheet) makes M singular;
    // the correction is then dropped (L = I), as is usual for [B.29].
    const double det = M.determinant();
    if (m >= 4 && std::abs(det) > 1e-3) {
      L = M.inverse();
      // Guard against near-singular inverses that would blow up gradients.
      if (!L.allFinite() || L.norm() > 1e2) L = Mat3::Identity();
    }
    out.S[static_cast<std::size_t>(a)] = S;
    out.gamma[static_cast<std::size_t>(a)] = gamma;
    out.L[static_cast<std::size_t>(a)] = L;
  }
}

}  // namespace sccmix::sim
