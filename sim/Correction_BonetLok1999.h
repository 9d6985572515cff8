// Mixed kernel and gradient correction of Bonet & Lok (1999) [B.28-B.32].
//
// References:
//   Bonet J., Lok T.-S.L. (1999) Variational and momentum preservation aspects of smooth
//   particle hydrodynamic formulations. Comput. Methods Appl. Mech. Engrg. 180, 97-115.
#pragma once

#include <vector>

#include "sim/NeighbourGrid.h"
#include "sim/Types.h"

namespace sccmix::sim {

/// Per-particle correction data for one neighbour set.
///
///   S      = sum_b V_b W_ab (self included)                               (denominator of [B.28])
///   gamma  = sum_b V_b grad W_ab / S                                       [B.31]
///   grad W~_ab = (grad W_ab - W_ab gamma) / S                              [B.30]
///   L      = ( sum_b V_b grad W~_ab (x) (x_b - x_a) )^-1                   [B.29]
///   grad~ W~_ab = L grad W~_ab                                             [B.32]
///
/// [B.30] is used here as the exact derivative of the corrected kernel W~ = W/S
/// [B.28], i.e. the gamma term carries the factor W_ab; then sum_b V_b grad W~_ab = 0
/// exactly, so difference and plain forms of the operators coincide. With the
/// corrected gradient a linear field is differentiated exactly.
struct CorrectionSet {
  std::vector<double> S;
  std::vector<Vec3> gamma;
  /// sum_b V_b grad_a W_ab over the same neighbours (shifting's grad C); computeBoth fills it
  /// for the set over all neighbours only
  std::vector<Vec3> gradSum;
  std::vector<Mat3> L;
};

class Correction_BonetLok1999 {
 public:
  /// Floor of the singular values of the moment matrix M before it is inverted into L
  /// (so |L| <= 1 / kMinSingularValue in every direction; see regularisedInverse).
  static constexpr double kMinSingularValue = 0.3;
  /// Computes the correction over the neighbours [0, countFluid) (fluidOnly) or all.
  /// volume_m3: volume of every particle (uniform); w0: W(0) (self contribution).
  static void compute(const NeighbourLists& nl, int n, double volume_m3, double w0, bool fluidOnly,
                      CorrectionSet& out);
  /// Both sets in one pass over the neighbour lists.
  static void computeBoth(const NeighbourLists& nl, int n, double volume_m3, double w0,
                          CorrectionSet& all, CorrectionSet& fluid);

  /// Corrected gradient of a scalar from the raw sums A1 = sum V (f_b - f_a) grad W and
  /// A0 = sum V (f_b - f_a) W:  grad f = L (A1 - gamma A0) / S.
  static Vec3 gradient(const CorrectionSet& c, int a, const Vec3& A1, double A0) {
    const std::size_t i = static_cast<std::size_t>(a);
    return c.L[i] * ((A1 - c.gamma[i] * A0) / c.S[i]);
  }

  /// Corrected gradient of a vector field from B = sum V (v_b - v_a) (x) grad W and
  /// c0 = sum V (v_b - v_a) W: (grad v)_ij = d v_i / d x_j.
  static Mat3 gradient(const CorrectionSet& c, int a, const Mat3& B, const Vec3& c0) {
    const std::size_t i = static_cast<std::size_t>(a);
    return (B - c0 * c.gamma[i].transpose()) * c.L[i].transpose() / c.S[i];
  }
};

}  // namespace sccmix::sim
