// The kernels of GaussianProcessKernels.h in AVX2 with FMA (4 doubles): this file alone is
// compiled with -mavx2 -mfma (core/CMakeLists.txt), and runs only where widestGpSimd() finds
// them.
#include "GaussianProcessKernelsBody.h"

namespace sccmix::core::detail {

void gpMatern52Avx2(const double* Zw, std::ptrdiff_t n, int dims, const double* zw, double* k) {
  gpMatern52<4>(Zw, n, dims, zw, k);
}

double gpPanelSquaredNormAvx2(const double* panels, std::ptrdiff_t n, const double* x) {
  return gpPanelSquaredNorm<4, 8>(panels, n, x);
}

}  // namespace sccmix::core::detail
