#pragma once
// The two loops that take a Gaussian-process prediction's time (Surrogate_GaussianProcess),
// in the widest vectors the processor has:
//   matern52Vector   the kernel vector from a query to the n rows, Matern 5/2,
//                    k_i = (1 + sqrt5 r_i + 5 r_i^2 / 3) exp(-sqrt5 r_i);
//   LowerTriangularPanels::squaredNormOfProduct
//                    |L x|^2 for a lower-triangular L: the variance's k^T A^-1 k = |L^-1 k|^2
//                    (A = L L^T), n^2/2 multiply-adds, stored in panels of kPanelRows rows,
//                    each panel column by column (its values of one column side by side,
//                    zeros above the diagonal), so that the product runs as vector
//                    multiply-adds down the columns.
// The vectors are chosen once at run time: AVX-512 (8 doubles), AVX2 with FMA (4), else SSE2
// (2) on x86-64; 2-wide generic vectors elsewhere. The build's baseline (x86-64-v2) has only
// SSE2's two doubles, at which the four outputs of a 200-row fit cannot be predicted in
// 10 us. The widths differ by round-off only (fused multiply-adds, the order of the sums in a
// panel); exp is Cephes's rational approximation (Moshier 1989), as Eigen computes it.
#include <Eigen/Core>
#include <vector>

namespace sccmix::core {

/// The vector widths of the kernels.
enum class GpSimd { Width2, Avx2, Avx512 };
/// The widest this processor runs (chosen once).
GpSimd widestGpSimd();
/// Whether this processor runs s (the kernels take one it does not run as Width2).
bool runsGpSimd(GpSimd s);
/// "sse2" (or "generic" off x86-64), "avx2", "avx512".
const char* gpSimdName(GpSimd s);

/// k_i = (1 + sqrt5 r_i + 5 r_i^2 / 3) exp(-sqrt5 r_i), r_i^2 = sum_d (Zw(i, d) - zw_d)^2 for
/// the n x dims column-major Zw (the rows' scaled inputs over their length scales) and the
/// query zw (likewise); k has n values.
void matern52Vector(const double* Zw, Eigen::Index n, int dims, const double* zw, double* k,
                    GpSimd s = widestGpSimd());

class LowerTriangularPanels {
 public:
  static constexpr int kPanelRows = 8;

  LowerTriangularPanels() = default;
  /// The lower triangle of the square matrix L (the rest is not read).
  explicit LowerTriangularPanels(const Eigen::MatrixXd& L);

  Eigen::Index size() const { return n_; }
  /// |L x|^2 for the size() values x.
  double squaredNormOfProduct(const double* x, GpSimd s = widestGpSimd()) const;

 private:
  Eigen::Index n_ = 0;
  std::vector<double> panels_;
};

}  // namespace sccmix::core
