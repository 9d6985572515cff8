// The kernels of GaussianProcessKernels.h in AVX-512 (8 doubles): this file alone is
// compiled with -mavx512f -mfma (core/CMakeLists.txt), and runs only where widestGpSimd() finds
// them.
#include "GaussianProcessKernelsBody.h"

namespace sccmix::core::detail {

void gpMatern52Avx512(const double* Zw, std::ptrdiff_t n, int dims, const double* zw, double* k) {
  gpMatern52<8>(Zw, n, dims, zw, k);
}

double gpPanelSquaredNormAvx512(const double* panels, std::ptrdiff_t n, const double* x) {
  return gpPanelSquaredNorm<8, 8>(panels, n, x);
}

}  // namespace sccmix::core::detail
