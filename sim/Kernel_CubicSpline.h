// Cubic spline smoothing kernel [3.31].
//
// References:
//   Monaghan J.J., Lattanzio J.C. (1985) A refined particle method for astrophysical
//   problems. Astron. Astrophys. 149, 135-143.
#pragma once

#include <cmath>

namespace sccmix::sim {

/// 3D cubic spline kernel [3.31] with support 2h, q = r/h, sigma = 1/(pi h^3):
///
///   W(q) = sigma * ( 1 - 3/2 q^2 + 3/4 q^3 )   for 0 <= q < 1
///   W(q) = sigma * 1/4 (2 - q)^3               for 1 <= q < 2
///   W(q) = 0                                   for q >= 2
///
///   dW/dr = sigma/h * ( -3 q + 9/4 q^2 )       for 0 <= q < 1
///   dW/dr = -sigma/h * 3/4 (2 - q)^2           for 1 <= q < 2
class Kernel_CubicSpline {
 public:
  explicit Kernel_CubicSpline(double h_m)
      : h_(h_m), invH_(1.0 / h_m), sigma_(1.0 / (M_PI * h_m * h_m * h_m)) {}

  double h() const { return h_; }
  double support() const { return 2.0 * h_; }

  double W(double r) const {
    const double q = r * invH_;
    if (q < 1.0) return sigma_ * (1.0 - 1.5 * q * q + 0.75 * q * q * q);
    if (q < 2.0) {
      const double t = 2.0 - q;
      return sigma_ * 0.25 * t * t * t;
    }
    return 0.0;
  }

  /// Radial derivative dW/dr (<= 0).
  double dWdr(double r) const {
    const double q = r * invH_;
    if (q < 1.0) return sigma_ * invH_ * (-3.0 * q + 2.25 * q * q);
    if (q < 2.0) {
      const double t = 2.0 - q;
      return -sigma_ * invH_ * 0.75 * t * t;
    }
    return 0.0;
  }

 private:
  double h_, invH_, sigma_;
};

}  // namespace sccmix::sim
