#include "sim/Shifting_Lind2012.h"

#include <algorithm>

namespace sccmix::sim {

void Shifting_Lind2012::compute(const StepData& d, double h_m, const std::vector<Vec3>& v,
                                std::vector<Vec3>& dr) const {
  const int n = d.nF;
  dr.resize(static_cast<std::size_t>(n));
  const double maxShift = maxFrac_ * d.spacing_m;
#pragma omp parallel for schedule(static)
  for (int a = 0; a < n; ++a) {
    const std::size_t ia = static_cast<std::size_t>(a);
    // grad C_a = sum_b V_b grad_a W_ab over fluid and wall neighbours: the Bonet-Lok pass
    // sums it over the same list in the same order (one pass over the pairs fewer)
    const Vec3& gC = d.corrAll.gradSum[ia];
    const double D = A_ * h_m * v[ia].norm() * d.dt_s;
    Vec3 s = -D * gC;
    if (d.surface[ia]) {
      const double gn = gC.norm();
      if (gn > 0) {
        const Vec3 nrm = -gC / gn;
        s -= s.dot(nrm) * nrm;
      }
    }
    const double sn = s.norm();
    if (sn > maxShift) s *= maxShift / sn;
    dr[ia] = s;
  }
}

}  // namespace sccmix::sim
