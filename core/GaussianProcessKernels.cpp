#include "GaussianProcessKernels.h"

#include <algorithm>

#include "GaussianProcessKernelsBody.h"

namespace sccmix::core {

#if defined(SCCMIX_GP_WIDE_KERNELS)
namespace detail {  // GaussianProcessKernels_Avx2.cpp, GaussianProcessKernels_Avx512.cpp
void gpMatern52Avx2(const double* Zw, std::ptrdiff_t n, int dims, const double* zw, double* k);
double gpPanelSquaredNormAvx2(const double* panels, std::ptrdiff_t n, const double* x);
void gpMatern52Avx512(const double* Zw, std::ptrdiff_t n, int dims, const double* zw, double* k);
double gpPanelSquaredNormAvx512(const double* panels, std::ptrdiff_t n, const double* x);
}  // namespace detail
#endif

namespace {

constexpr int kRows = LowerTriangularPanels::kPanelRows;

GpSimd chooseGpSimd() {
#if defined(SCCMIX_GP_WIDE_KERNELS)
  __builtin_cpu_init();
  if (__builtin_cpu_supports("avx512f")) return GpSimd::Avx512;
  if (__builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma")) return GpSimd::Avx2;
#endif
  return GpSimd::Width2;
}

}  // namespace

GpSimd widestGpSimd() {
  static const GpSimd s = chooseGpSimd();
  return s;
}

bool runsGpSimd(GpSimd s) {
  return static_cast<int>(s) <= static_cast<int>(widestGpSimd());
}

const char* gpSimdName(GpSimd s) {
  switch (s) {
    case GpSimd::Avx512:
      return "avx512";
    case GpSimd::Avx2:
      return "avx2";
    case GpSimd::Width2:
      break;
  }
#if defined(__SSE2__)
  return "sse2";
#else
  return "generic";
#endif
}

void matern52Vector(const double* Zw, Eigen::Index n, int dims, const double* zw, double* k,
                    GpSimd s) {
  static_cast<void>(s);  // one width only without the wide kernels
#if defined(SCCMIX_GP_WIDE_KERNELS)
  if (s == GpSimd::Avx512 && runsGpSimd(s)) return detail::gpMatern52Avx512(Zw, n, dims, zw, k);
  if (s == GpSimd::Avx2 && runsGpSimd(s)) return detail::gpMatern52Avx2(Zw, n, dims, zw, k);
#endif
  gpMatern52<2>(Zw, n, dims, zw, k);
}

LowerTriangularPanels::LowerTriangularPanels(const Eigen::MatrixXd& L) : n_(L.rows()) {
  for (Eigen::Index i0 = 0; i0 < n_; i0 += kRows) {
    const Eigen::Index m = std::min(n_, i0 + kRows);
    for (Eigen::Index j = 0; j < m; ++j)
      for (Eigen::Index i = i0; i < i0 + kRows; ++i)
        panels_.push_back(i < n_ && j <= i ? L(i, j) : 0.0);
  }
}

double LowerTriangularPanels::squaredNormOfProduct(const double* x, GpSimd s) const {
  static_cast<void>(s);
  if (n_ == 0) return 0.0;
#if defined(SCCMIX_GP_WIDE_KERNELS)
  if (s == GpSimd::Avx512 && runsGpSimd(s))
    return detail::gpPanelSquaredNormAvx512(panels_.data(), n_, x);
  if (s == GpSimd::Avx2 && runsGpSimd(s))
    return detail::gpPanelSquaredNormAvx2(panels_.data(), n_, x);
#endif
  return gpPanelSquaredNorm<2, kRows>(panels_.data(), n_, x);
}

}  // namespace sccmix::core
