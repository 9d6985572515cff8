#pragma once
// The loops of GaussianProcessKernels.h for vectors of W doubles (the compiler's generic
// vectors), included by one source file per vector width, each compiled for its instruction
// set (core/CMakeLists.txt). Everything here is internal to the file that includes it (an
// unnamed namespace, no library templates): a copy built for AVX-512 is never merged with,
// nor called in place of, the baseline's.
#include <cstddef>
#include <cstring>
#if defined(__SSE2__)
#include <immintrin.h>
#endif

namespace sccmix::core {
namespace {  // NOLINT: one copy per instruction set

template <int W>
struct GpLanes {
  typedef double Values __attribute__((vector_size(W * sizeof(double))));
  typedef long long Bits __attribute__((vector_size(W * sizeof(double))));
};

template <class To, class From>
inline To gpBitCast(const From& f) {
  static_assert(sizeof(To) == sizeof(From), "a bit cast keeps the size");
  To t;
  std::memcpy(&t, &f, sizeof t);
  return t;
}

/// The first `count` values at p, zeros after them.
template <class V>
inline V gpLoad(const double* p, std::ptrdiff_t count) {
  V v{};
  std::memcpy(&v, p, static_cast<std::size_t>(count) * sizeof(double));
  return v;
}

template <int W>
inline typename GpLanes<W>::Values gpSqrt(typename GpLanes<W>::Values x) {
#if defined(__AVX512F__)
  if constexpr (W == 8) return _mm512_mask_sqrt_pd(x, 0xFF, x);  // no undefined source lanes
#endif
#if defined(__AVX__)
  if constexpr (W == 4) return _mm256_sqrt_pd(x);
#endif
#if defined(__SSE2__)
  if constexpr (W == 2) return _mm_sqrt_pd(x);
#endif
  for (int r = 0; r < W; ++r) x[r] = __builtin_sqrt(x[r]);
  return x;
}

/// exp(x) for x <= 0 (below -708, exp(-708)), as Eigen's pexp computes it (Cephes, Moshier
/// 1989): x = n ln2 + g, |g| <= ln2 / 2, exp(g) = 1 + 2 g P(g^2) / (Q(g^2) - g P(g^2)),
/// times 2^n built in the exponent bits.
template <int W>
inline typename GpLanes<W>::Values gpExpNonPositive(typename GpLanes<W>::Values x) {
  using V = typename GpLanes<W>::Values;
  using B = typename GpLanes<W>::Bits;
  const V lo = V{} - 708.0;
  const B below = x < lo;
  x = gpBitCast<V>((gpBitCast<B>(lo) & below) | (gpBitCast<B>(x) & ~below));
  const V y = x * 1.4426950408889634073599 + 0.5;
  constexpr double kRound = 6755399441055744.0;  // 1.5 * 2^52: y + it - it rounds y
  V fx = (y + kRound) - kRound;
  fx -= gpBitCast<V>(gpBitCast<B>(V{} + 1.0) & (fx > y));  // floor(y)
  x -= fx * 0.693145751953125;
  x -= fx * 1.42860682030941723212e-6;
  const V x2 = x * x;
  const V px = ((1.26177193074810590878e-4 * x2 + 3.02994407707441961300e-2) * x2 +
                9.99999999999999999910e-1) *
               x;
  const V qx = ((3.00198505138664455042e-6 * x2 + 2.52448340349684104192e-3) * x2 +
                2.27265548208155028766e-1) *
                   x2 +
               2.00000000000000000009e0;
  const V e = 2.0 * (px / (qx - px)) + 1.0;
  // 2^n: n + 1023 in the low bits of 2^52 + n + 1023, shifted into the exponent field
  const B twoToN = gpBitCast<B>(fx + (1023.0 + 4503599627370496.0)) << 52;
  return e * gpBitCast<V>(twoToN);
}

/// The kernel of W rows from i (count of them there: the rest of the lanes is not stored).
template <int W>
inline void gpMatern52Block(const double* Zw, std::ptrdiff_t n, int dims, const double* zw,
                            double* k, std::ptrdiff_t i, std::ptrdiff_t count) {
  using V = typename GpLanes<W>::Values;
  constexpr double kSqrt5 = 2.23606797749978969641;
  V r2{};
  for (int d = 0; d < dims; ++d) {
    const double* column = Zw + static_cast<std::ptrdiff_t>(d) * n + i;
    const V diff = (count == W ? gpLoad<V>(column, W) : gpLoad<V>(column, count)) - zw[d];
    r2 += diff * diff;
  }
  const V r = gpSqrt<W>(r2);
  const V v = (1.0 + kSqrt5 * r + (5.0 / 3.0) * (r * r)) * gpExpNonPositive<W>(-kSqrt5 * r);
  if (count == W)
    std::memcpy(k + i, &v, sizeof v);
  else
    std::memcpy(k + i, &v, static_cast<std::size_t>(count) * sizeof(double));
}

template <int W>
inline void gpMatern52(const double* Zw, std::ptrdiff_t n, int dims, const double* zw, double* k) {
  std::ptrdiff_t i = 0;
  for (; i + W <= n; i += W) gpMatern52Block<W>(Zw, n, dims, zw, k, i, W);
  if (i < n) gpMatern52Block<W>(Zw, n, dims, zw, k, i, n - i);
}

/// |L x|^2 from the panels of kRows rows: per panel, its rows' sums over the columns (each
/// column's values times x_j, two columns per step into their own accumulators), then their
/// squares in row order.
template <int W, int kRows>
inline double gpPanelSquaredNorm(const double* p, std::ptrdiff_t n, const double* x) {
  using V = typename GpLanes<W>::Values;
  constexpr int kVectors = kRows / W, U = 2;
  double s = 0;
  for (std::ptrdiff_t i0 = 0; i0 < n; i0 += kRows) {
    const std::ptrdiff_t m = n < i0 + kRows ? n : i0 + kRows;  // the panel's columns
    V acc[U][kVectors] = {};
    std::ptrdiff_t j = 0;
    for (; j + U <= m; j += U)
      for (int u = 0; u < U; ++u)
        for (int q = 0; q < kVectors; ++q)
          acc[u][q] += gpLoad<V>(p + (j + u) * kRows + q * W, W) * x[j + u];
    for (; j < m; ++j)
      for (int q = 0; q < kVectors; ++q) acc[0][q] += gpLoad<V>(p + j * kRows + q * W, W) * x[j];
    for (int q = 0; q < kVectors; ++q) {
      const V a = acc[0][q] + acc[1][q];
      for (int r = 0; r < W; ++r) s += a[r] * a[r];
    }
    p += m * kRows;
  }
  return s;
}

}  // namespace
}  // namespace sccmix::core
