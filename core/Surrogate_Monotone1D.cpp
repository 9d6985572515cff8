#include "Surrogate_Monotone1D.h"

#include <algorithm>

#include "Errors.h"

namespace sccmix::core {

Surrogate_Monotone1D::Surrogate_Monotone1D(CorrelationTable table) : table_(std::move(table)) {
  validateCorrelationTable(table_);
  if (!isOneFamily(table_))
    throw InputError("table " + table_.name, "rows of several densities or yield stresses",
                     "the monotone model takes a table of one family; use gp or quadratic");
  const FlowTimeSamples s = samplesFromTables({table_});
  source_ = s.source;
  description_ = s.description;
  ranges_ = inputRanges(s.x);
  const auto& x = table_.plastic_viscosity_pa_s;
  const std::array<const std::vector<double>*, kFlowOutputs> cols = {
      &table_.t500_s, &table_.t200_s, &table_.t400_s, &table_.level_off_s};
  for (int k = 0; k < kFlowOutputs; ++k) {
    const std::vector<double>& y = *cols[static_cast<std::size_t>(k)];
    OutputFit& f = fits_[static_cast<std::size_t>(k)];
    if (y.empty()) continue;
    f.fitted = true;
    f.rows = static_cast<int>(y.size());
    f.parameters.push_back({"interpolation_pchip", 1});
    if (y.size() < 3) continue;  // two rows left out of three or fewer say nothing
    std::vector<double> pred;
    for (std::size_t i = 0; i < y.size(); ++i) {
      std::vector<double> xi, yi;
      for (std::size_t j = 0; j < y.size(); ++j)
        if (j != i) {
          xi.push_back(x[j]);
          yi.push_back(y[j]);
        }
      pred.push_back(std::max(0.0, interpolateMonotone(xi, yi, x[i])));
    }
    f.loo = summariseErrors(pred, y, false);
  }
}

FlowTimePrediction Surrogate_Monotone1D::predict(double eta, double rho, double tau) const {
  const FlowInputs q = checkedQuery(eta, rho, tau);
  FlowTimePrediction p = predictFlowTimes(table_, eta);
  p.model = model();
  p.density_kg_m3 = q[1];
  p.yield_stress_pa = q[2];
  p.uncertainty_known = false;
  if (p.extrapolated) {
    p.extrapolated_inputs = {flowInputNames()[0]};
    p.extrapolated_outputs.assign(flowOutputNames().begin(), flowOutputNames().end());
  }
  p.inputs_not_modelled = {flowInputNames()[1], flowInputNames()[2]};
  return p;
}

}  // namespace sccmix::core
