#include "FlowTimeSurrogate.h"

#include <algorithm>
#include <cmath>

#include "Errors.h"
#include "Surrogate_GaussianProcess.h"
#include "Surrogate_Monotone1D.h"
#include "Surrogate_Quadratic.h"

namespace sccmix::core {

const std::array<const char*, kFlowInputs>& flowInputNames() {
  static const std::array<const char*, kFlowInputs> names = {"plastic_viscosity_pa_s",
                                                             "density_kg_m3", "yield_stress_pa"};
  return names;
}

const std::array<const char*, kFlowOutputs>& flowOutputNames() {
  static const std::array<const char*, kFlowOutputs> names = {"t500_s", "t200_s", "t400_s",
                                                              "level_off_s"};
  return names;
}

std::vector<std::size_t> FlowTimeSamples::rowsOf(int output) const {
  std::vector<std::size_t> out;
  for (std::size_t i = 0; i < y.size(); ++i)
    if (y[i][static_cast<std::size_t>(output)]) out.push_back(i);
  return out;
}

FlowTimeSamples samplesFromTables(const std::vector<CorrelationTable>& tables) {
  if (tables.empty()) throw InputError("tables", "none", "a surrogate needs one table or more");
  FlowTimeSamples s;
  for (const CorrelationTable& t : tables) {
    validateCorrelationTable(t);
    s.source += (s.source.empty() ? "" : "+") + t.name;
    if (!t.source.empty()) s.description += (s.description.empty() ? "" : "; ") + t.source;
    const std::array<const std::vector<double>*, kFlowOutputs> cols = {&t.t500_s, &t.t200_s,
                                                                       &t.t400_s, &t.level_off_s};
    for (std::size_t i = 0; i < t.plastic_viscosity_pa_s.size(); ++i) {
      const double rho = t.density_rows_kg_m3.empty() ? t.density_kg_m3 : t.density_rows_kg_m3[i];
      const double tau =
          t.yield_stress_rows_pa.empty() ? t.yield_stress_pa : t.yield_stress_rows_pa[i];
      s.x.push_back({t.plastic_viscosity_pa_s[i], rho, tau});
      std::array<std::optional<double>, kFlowOutputs> y;
      for (int k = 0; k < kFlowOutputs; ++k)
        if (!cols[static_cast<std::size_t>(k)]->empty()) y[k] = (*cols[k])[i];
      s.y.push_back(y);
    }
  }
  return s;
}

FlowInputRanges inputRanges(const std::vector<FlowInputs>& x) {
  FlowInputRanges r;
  if (x.empty()) return r;
  r.min = r.max = x.front();
  for (const auto& row : x)
    for (int d = 0; d < kFlowInputs; ++d) {
      r.min[d] = std::min(r.min[d], row[d]);
      r.max[d] = std::max(r.max[d], row[d]);
    }
  for (int d = 0; d < kFlowInputs; ++d)
    r.varies[d] = r.max[d] - r.min[d] > kFixedInputRelTol * std::max(std::abs(r.max[d]), 1.0);
  return r;
}

FlowInputRanges regressionInputRanges(const FlowTimeSamples& samples) {
  const FlowInputRanges ranges = inputRanges(samples.x);
  if (ranges.varying().empty())
    throw InputError("tables " + samples.source, "every row at the same inputs",
                     "a surrogate needs rows that differ in viscosity, density or yield stress");
  if (!(ranges.min[1] > 0))
    throw InputError("tables " + samples.source + ": density_kg_m3", formatNumber(ranges.min[1]),
                     "a surrogate needs each table's density (> 0)");
  return ranges;
}

bool FlowInputRanges::isOutside(const FlowInputs& q, int d) const {
  const double tol = kFixedInputRelTol * std::max(std::abs(max[d]), 1.0);
  return q[d] < min[d] - tol || q[d] > max[d] + tol;
}

std::vector<std::string> FlowInputRanges::outside(const FlowInputs& q) const {
  std::vector<std::string> out;
  for (int d = 0; d < kFlowInputs; ++d)
    if (isOutside(q, d)) out.push_back(flowInputNames()[d]);
  return out;
}

std::vector<int> FlowInputRanges::varying() const {
  std::vector<int> out;
  for (int d = 0; d < kFlowInputs; ++d)
    if (varies[d]) out.push_back(d);
  return out;
}

LeaveOneOutErrors summariseErrors(const std::vector<double>& predicted,
                                  const std::vector<double>& observed, bool closed_form) {
  LeaveOneOutErrors e;
  e.rows = static_cast<int>(observed.size());
  e.closed_form = closed_form;
  e.predicted_s = predicted;
  if (observed.empty()) return e;
  double ss = 0, sp = 0;
  for (std::size_t i = 0; i < observed.size(); ++i) {
    const double err = predicted[i] - observed[i];
    const double pct = observed[i] > 0 ? 100 * err / observed[i] : 0.0;
    ss += err * err;
    sp += pct * pct;
    e.max_abs_s = std::max(e.max_abs_s, std::abs(err));
    e.max_abs_pct = std::max(e.max_abs_pct, std::abs(pct));
  }
  e.rms_s = std::sqrt(ss / static_cast<double>(observed.size()));
  e.rms_pct = std::sqrt(sp / static_cast<double>(observed.size()));
  return e;
}

FlowInputs FlowTimeSurrogate::checkedQuery(double eta, double rho, double tau) {
  if (!std::isfinite(eta) || !(eta > 0))
    throw InputError("plastic_viscosity_pa_s", formatNumber(eta), "must be > 0");
  if (!std::isfinite(rho) || !(rho > 0))
    throw InputError("density_kg_m3", formatNumber(rho), "must be > 0");
  if (!std::isfinite(tau) || !(tau >= 0))
    throw InputError("yield_stress_pa", formatNumber(tau), "must be >= 0");
  return {eta, rho, tau};
}

FlowTimePrediction FlowTimeSurrogate::blankPrediction(const FlowInputs& q) const {
  FlowTimePrediction p;
  p.table = source_;
  p.model = model();
  p.plastic_viscosity_pa_s = q[0];
  p.density_kg_m3 = q[1];
  p.yield_stress_pa = q[2];
  p.table_min_viscosity_pa_s = ranges_.min[0];
  p.table_max_viscosity_pa_s = ranges_.max[0];
  // each output by its own rows where a subclass set them, else every output by all rows
  const bool perOutput = std::any_of(output_ranges_.begin(), output_ranges_.end(),
                                     [](const auto& r) { return r.has_value(); });
  std::array<bool, kFlowInputs> off{};  // the inputs outside for some output
  for (int k = 0; k < kFlowOutputs; ++k) {
    const auto& own = output_ranges_[static_cast<std::size_t>(k)];
    if (perOutput && !own) continue;
    const FlowInputRanges& r = perOutput ? *own : ranges_;
    bool outside = false;
    for (int d = 0; d < kFlowInputs; ++d)
      if (r.isOutside(q, d)) outside = off[static_cast<std::size_t>(d)] = true;
    if (outside) p.extrapolated_outputs.push_back(flowOutputNames()[k]);
  }
  for (int d = 0; d < kFlowInputs; ++d)
    if (off[static_cast<std::size_t>(d)]) p.extrapolated_inputs.push_back(flowInputNames()[d]);
  p.extrapolated = !p.extrapolated_inputs.empty();
  return p;
}

bool FlowTimePrediction::outputExtrapolated(int k) const {
  const char* name = flowOutputNames()[static_cast<std::size_t>(k)];
  return std::find(extrapolated_outputs.begin(), extrapolated_outputs.end(), name) !=
         extrapolated_outputs.end();
}

OutputScaling OutputScaling::of(const FlowTimeSamples& samples,
                                const std::vector<std::size_t>& rows) {
  OutputScaling s;
  std::vector<FlowInputs> x;
  for (std::size_t i : rows) x.push_back(samples.x[i]);
  s.ranges = inputRanges(x);
  s.dims = s.ranges.varying();
  for (int d = 0; d < kFlowInputs; ++d) {
    const bool logScale = d < 2;
    const double a = logScale ? std::log(s.ranges.min[d]) : s.ranges.min[d];
    const double b = logScale ? std::log(s.ranges.max[d]) : s.ranges.max[d];
    s.lo[d] = a;
    s.span[d] = b > a ? b - a : 1.0;
  }
  return s;
}

FlowInputs OutputScaling::scaled(const FlowInputs& x) const {
  FlowInputs z{};
  for (std::size_t i = 0; i < dims.size(); ++i) {
    const int d = dims[i];
    z[i] = ((d < 2 ? std::log(x[d]) : x[d]) - lo[d]) / span[d];
  }
  return z;
}

namespace {
std::optional<double> FlowTimePrediction::*meanMember(int k) {
  static constexpr std::optional<double> FlowTimePrediction::*m[] = {
      &FlowTimePrediction::t500_s, &FlowTimePrediction::t200_s, &FlowTimePrediction::t400_s,
      &FlowTimePrediction::level_off_s};
  return m[k];
}
std::optional<double> FlowTimePrediction::*sdMember(int k) {
  static constexpr std::optional<double> FlowTimePrediction::*m[] = {
      &FlowTimePrediction::t500_sd_s, &FlowTimePrediction::t200_sd_s,
      &FlowTimePrediction::t400_sd_s, &FlowTimePrediction::level_off_sd_s};
  return m[k];
}
}  // namespace

std::optional<double> predictionMean(const FlowTimePrediction& p, int k) {
  return p.*meanMember(k);
}
std::optional<double> predictionSd(const FlowTimePrediction& p, int k) {
  return p.*sdMember(k);
}
void setPrediction(FlowTimePrediction& p, int k, std::optional<double> mean,
                   std::optional<double> sd) {
  p.*meanMember(k) = mean;
  p.*sdMember(k) = sd;
}

const std::vector<std::string>& flowTimeSurrogateModels() {
  static const std::vector<std::string> names = {"gp", "quadratic", "monotone"};
  return names;
}

std::string resolveSurrogateModel(const std::string& model,
                                  const std::vector<CorrelationTable>& tables) {
  if (model == "pchip") return "monotone";
  if (model != "auto") return model;
  return tables.size() == 1 && isOneFamily(tables.front()) ? "monotone" : "gp";
}

std::unique_ptr<FlowTimeSurrogate> makeFlowTimeSurrogate(
    const std::string& name, const std::vector<CorrelationTable>& tables,
    const SurrogateOptions& options) {
  const std::string model = resolveSurrogateModel(name, tables);
  if (model == "monotone") {
    if (tables.size() != 1)
      throw InputError("model", "monotone",
                       "interpolates one table; " + std::to_string(tables.size()) +
                           " given (fit gp or quadratic to several)");
    return std::make_unique<Surrogate_Monotone1D>(tables.front());
  }
  if (model == "gp")
    return std::make_unique<Surrogate_GaussianProcess>(samplesFromTables(tables), options);
  if (model == "quadratic") return std::make_unique<Surrogate_Quadratic>(samplesFromTables(tables));
  throw InputError("model", name, "must be gp, quadratic, monotone (pchip) or auto");
}

}  // namespace sccmix::core
