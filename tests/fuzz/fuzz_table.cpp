// libFuzzer target for the correlation-table reader: bytes -> parseJsonText
// -> correlationTableFromJson, then predictFlowTimes at viscosities inside,
// at the ends of and outside the table, with both interpolations and both
// extrapolations. A core::Error is the reader's answer to bad input; anything
// else (another exception, a prediction outside the bracketing rows, a
// sanitizer report) is a finding.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <optional>
#include <string>
#include <vector>

#include "app/DataFiles.h"
#include "app/JsonFile.h"
#include "core/Correlation.h"
#include "core/Errors.h"

namespace sccmix::fuzz {
namespace {

[[noreturn]] void finding(const std::string& what) {
  std::fprintf(stderr, "fuzz_table finding: %s\n", what.c_str());
  std::abort();
}

/// A double in full (round-trip) precision, for the finding's message.
std::string full(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

/// The viscosities to predict at: every row, the midpoints between rows, and
/// points below and above the table (extrapolation), plus a few fixed ones.
std::vector<double> probes(const std::vector<double>& x) {
  std::vector<double> q = {0.5, 10.0, 1e3};
  for (size_t i = 0; i < x.size() && i < 16; ++i) {
    q.push_back(x[i]);
    if (i + 1 < x.size()) q.push_back(x[i] + 0.5 * (x[i + 1] - x[i]));
  }
  q.push_back(0.5 * x.front());
  q.push_back(2.0 * x.back());
  return q;
}

/// Within the table, monotone interpolation stays between the two rows that
/// bracket the viscosity (no overshoot); checked where the figures are in a
/// range whose arithmetic cannot overflow.
void checkBracketed(const std::vector<double>& x, const std::vector<double>& y, double eta,
                    const std::optional<double>& value, const char* column) {
  if (y.empty() || !value) return;
  if (!(eta > x.front() && eta < x.back())) return;
  const auto sane = [](double v) {
    return std::abs(v) < 1e100 && (v == 0 || std::abs(v) > 1e-100);
  };
  if (!std::all_of(x.begin(), x.end(), sane) || !std::all_of(y.begin(), y.end(), sane)) return;
  const size_t i = static_cast<size_t>(std::upper_bound(x.begin(), x.end(), eta) - x.begin()) - 1;
  const double lo = std::min(y[i], y[i + 1]), hi = std::max(y[i], y[i + 1]);
  const double tol = 1e-9 * (std::abs(lo) + std::abs(hi)) + 1e-300;
  if (!(*value >= lo - tol && *value <= hi + tol))
    finding(std::string(column) + " at " + full(eta) + " is " + full(*value) +
            ", outside the bracketing rows [" + full(lo) + ", " + full(hi) + "]");
}

}  // namespace
}  // namespace sccmix::fuzz

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace sccmix;
  const std::string text(reinterpret_cast<const char*>(data), size);
  core::CorrelationTable table;
  try {
    table = app::correlationTableFromJson(app::parseJsonText(text, "fuzz"), "fuzz");
  } catch (const core::Error&) {
    return 0;  // bad input, reported as such
  }
  const auto& x = table.plastic_viscosity_pa_s;
  for (const double eta : fuzz::probes(x)) {
    for (const auto method : {core::Interpolation::Pchip, core::Interpolation::Linear}) {
      for (const auto extrapolation : {core::Extrapolation::Linear, core::Extrapolation::Clamp}) {
        core::FlowTimePrediction p;
        try {
          p = core::predictFlowTimes(table, eta, method, extrapolation);
        } catch (const core::Error&) {
          continue;  // e.g. a probe that is not a viscosity (<= 0, infinite)
        }
        fuzz::checkBracketed(x, table.t500_s, eta, p.t500_s, "t500_s");
        fuzz::checkBracketed(x, table.t200_s, eta, p.t200_s, "t200_s");
        fuzz::checkBracketed(x, table.t400_s, eta, p.t400_s, "t400_s");
        fuzz::checkBracketed(x, table.level_off_s, eta, p.level_off_s, "level_off_s");
      }
    }
  }
  return 0;
}
