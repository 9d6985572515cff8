#include "Correlation.h"

#include <algorithm>
#include <cmath>

#include "Errors.h"

namespace sccmix::core {

bool isOneFamily(const CorrelationTable& t) {
  auto constant = [](const std::vector<double>& v) {
    return std::all_of(v.begin(), v.end(), [&](double d) { return d == v.front(); });
  };
  return constant(t.density_rows_kg_m3) && constant(t.yield_stress_rows_pa);
}

namespace {
/// The per-row density and yield stress: one value per viscosity, finite, in range.
void validateRowInputs(const CorrelationTable& t) {
  auto rows = [&](const char* name, const std::vector<double>& v, bool positive) {
    if (v.empty()) return;
    if (v.size() != t.plastic_viscosity_pa_s.size())
      throw InputError(name, std::to_string(v.size()) + " values",
                       "must have one value per viscosity (" +
                           std::to_string(t.plastic_viscosity_pa_s.size()) + ")");
    for (size_t i = 0; i < v.size(); ++i)
      if (!std::isfinite(v[i]) || (positive ? !(v[i] > 0) : !(v[i] >= 0)))
        throw InputError(std::string(name) + "[" + std::to_string(i) + "]", formatNumber(v[i]),
                         positive ? "must be > 0" : "must be >= 0");
  };
  rows("density_kg_m3", t.density_rows_kg_m3, true);
  rows("yield_stress_pa", t.yield_stress_rows_pa, false);
}
}  // namespace

void validateCorrelationTable(const CorrelationTable& t) {
  const auto& x = t.plastic_viscosity_pa_s;
  if (x.size() < 2)
    throw InputError("plastic_viscosity_pa_s", std::to_string(x.size()) + " rows",
                     "a correlation table needs at least 2 rows");
  validateRowInputs(t);
  const bool oneFamily = isOneFamily(t);
  for (size_t i = 0; i < x.size(); ++i) {
    if (!std::isfinite(x[i]) || !(x[i] > 0))
      throw InputError("plastic_viscosity_pa_s[" + std::to_string(i) + "]", formatNumber(x[i]),
                       "must be > 0");
    if (oneFamily && i > 0 && !(x[i] > x[i - 1]))
      throw InputError(
          "plastic_viscosity_pa_s[" + std::to_string(i) + "]", formatNumber(x[i]),
          "viscosities must increase strictly (previous " + formatNumber(x[i - 1]) + ")");
  }
  auto column = [&](const char* name, const std::vector<double>& y) {
    if (y.empty()) return;
    if (y.size() != x.size())
      throw InputError(name, std::to_string(y.size()) + " values",
                       "must have one value per viscosity (" + std::to_string(x.size()) + ")");
    for (size_t i = 0; i < y.size(); ++i)
      if (!std::isfinite(y[i]) || y[i] < 0)
        throw InputError(std::string(name) + "[" + std::to_string(i) + "]", formatNumber(y[i]),
                         "must be a time >= 0 s");
  };
  column("t500_s", t.t500_s);
  column("lbox_t200_s", t.t200_s);
  column("lbox_t400_s", t.t400_s);
  column("lbox_level_off_s", t.level_off_s);
}

namespace {
// Fritsch-Carlson slopes (as in SciPy's PchipInterpolator): interior slopes
// are the weighted harmonic mean of the neighbouring secants, zero where the
// secants change sign; end slopes by the three-point formula, limited.
std::vector<double> pchipSlopes(const std::vector<double>& x, const std::vector<double>& y) {
  const size_t n = x.size();
  std::vector<double> h(n - 1), d(n - 1), m(n, 0.0);
  for (size_t i = 0; i + 1 < n; ++i) {
    h[i] = x[i + 1] - x[i];
    d[i] = (y[i + 1] - y[i]) / h[i];
  }
  if (n == 2) {
    m[0] = m[1] = d[0];
    return m;
  }
  for (size_t i = 1; i + 1 < n; ++i) {
    if (d[i - 1] * d[i] <= 0) continue;
    const double w1 = 2 * h[i] + h[i - 1], w2 = h[i] + 2 * h[i - 1];
    m[i] = (w1 + w2) / (w1 / d[i - 1] + w2 / d[i]);
  }
  auto endSlope = [](double h0, double h1, double d0, double d1) {
    double s = ((2 * h0 + h1) * d0 - h0 * d1) / (h0 + h1);
    if (s * d0 <= 0) return 0.0;
    if (d0 * d1 <= 0 && std::abs(s) > std::abs(3 * d0)) return 3 * d0;
    return s;
  };
  m[0] = endSlope(h[0], h[1], d[0], d[1]);
  m[n - 1] = endSlope(h[n - 2], h[n - 3], d[n - 2], d[n - 3]);
  return m;
}
}  // namespace

double interpolateMonotone(const std::vector<double>& x, const std::vector<double>& y, double xq,
                           Interpolation method, Extrapolation extrapolation) {
  const size_t n = x.size();
  if (n < 2 || y.size() != n)
    throw InputError("correlation column", std::to_string(y.size()) + " values",
                     "needs >= 2 values, one per viscosity");
  if (xq <= x.front() || xq >= x.back()) {
    const bool low = xq <= x.front();
    const size_t i = low ? 0 : n - 2;
    if (extrapolation == Extrapolation::Clamp) return low ? y.front() : y.back();
    const double slope = (y[i + 1] - y[i]) / (x[i + 1] - x[i]);
    return low ? y.front() + slope * (xq - x.front()) : y.back() + slope * (xq - x.back());
  }
  const size_t i = static_cast<size_t>(std::upper_bound(x.begin(), x.end(), xq) - x.begin()) - 1;
  const double h = x[i + 1] - x[i];
  const double s = (xq - x[i]) / h;
  if (method == Interpolation::Linear) return y[i] + s * (y[i + 1] - y[i]);
  const std::vector<double> m = pchipSlopes(x, y);
  const double h00 = (1 + 2 * s) * (1 - s) * (1 - s), h10 = s * (1 - s) * (1 - s);
  const double h01 = s * s * (3 - 2 * s), h11 = s * s * (s - 1);
  return h00 * y[i] + h10 * h * m[i] + h01 * y[i + 1] + h11 * h * m[i + 1];
}

FlowTimePrediction predictFlowTimes(const CorrelationTable& t, double eta, Interpolation method,
                                    Extrapolation extrapolation) {
  validateCorrelationTable(t);
  if (!isOneFamily(t))
    throw InputError("table " + t.name, "rows of several densities or yield stresses",
                     "monotone interpolation takes a table of one family; fit a surrogate "
                     "(gp or quadratic) to it");
  if (!(eta > 0) || !std::isfinite(eta))
    throw InputError("plastic_viscosity_pa_s", formatNumber(eta), "must be > 0");
  FlowTimePrediction p;
  p.table = t.name;
  p.plastic_viscosity_pa_s = eta;
  const auto& x = t.plastic_viscosity_pa_s;
  p.table_min_viscosity_pa_s = x.front();
  p.table_max_viscosity_pa_s = x.back();
  p.extrapolated = eta < x.front() || eta > x.back();
  auto col = [&](const std::vector<double>& y) -> std::optional<double> {
    if (y.empty()) return std::nullopt;
    return std::max(0.0, interpolateMonotone(x, y, eta, method, extrapolation));
  };
  p.t500_s = col(t.t500_s);
  p.t200_s = col(t.t200_s);
  p.t400_s = col(t.t400_s);
  p.level_off_s = col(t.level_off_s);
  return p;
}

double viscosityForT500(const CorrelationTable& t, double t500, Interpolation method) {
  validateCorrelationTable(t);
  if (!isOneFamily(t))
    throw InputError("table " + t.name, "rows of several densities or yield stresses",
                     "needs a table of one family");
  if (t.t500_s.empty())
    throw InputError("table " + t.name + ".t500_s", "missing", "needs a t500 column");
  const auto& x = t.plastic_viscosity_pa_s;
  double lo = x.front(), hi = x.back();
  auto at = [&](double eta) { return interpolateMonotone(x, t.t500_s, eta, method); };
  const double a = at(lo), b = at(hi);
  if (!(a < b) || !(t500 >= a && t500 <= b))
    throw InputError("target_t500_s", formatNumber(t500),
                     "outside the t500 range " + formatNumber(a) + "-" + formatNumber(b) +
                         " s of table " + t.name + " (" + formatNumber(lo) + "-" +
                         formatNumber(hi) + " Pa s)");
  constexpr int kSteps = 60;  // bisection: far below any printed digit
  for (int i = 0; i < kSteps; ++i) {
    const double mid = 0.5 * (lo + hi);
    (at(mid) < t500 ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

CorrelationTable thesisMix4Table() {
  CorrelationTable t;
  t.name = "thesis_mix4";
  t.source =
      "Deeb (2013) PhD thesis, Tables 7.1/7.2, Mix 4 rows: SPH slump (3D) and L-box (2D) "
      "flow times at Mix 4's density";
  t.density_kg_m3 = 2454;
  t.yield_stress_pa = 200;
  t.plastic_viscosity_pa_s = {6, 8, 10, 12, 14};
  t.t500_s = {1.7, 1.9, 2.2, 2.5, 2.9};
  t.t200_s = {0.18, 0.21, 0.25, 0.29, 0.35};
  t.t400_s = {0.53, 0.58, 0.65, 0.74, 0.87};
  t.level_off_s = {5.7, 6.3, 6.9, 7.9, 9.2};
  return t;
}

}  // namespace sccmix::core
