#pragma once
// The monotone interpolation of one correlation table of one family (Correlation.h: pchip,
// linear extrapolation beyond the end rows), as the thesis reads its Tables 7.1/7.2: the times
// depend on the plastic viscosity alone. The table's density and yield stress are its family,
// not inputs: every prediction lists them in `inputs_not_modelled`, flags `extrapolated` for a
// viscosity outside the table, and states no uncertainty (`uncertainty_known` false, no sd).
// Leave-one-out by interpolating the other rows (an end row is then extrapolated).
#include <array>

#include "Correlation.h"
#include "FlowTimeSurrogate.h"

namespace sccmix::core {

class Surrogate_Monotone1D : public FlowTimeSurrogate {
 public:
  /// Throws InputError for a table of several families.
  explicit Surrogate_Monotone1D(CorrelationTable table);

  std::string model() const override { return "monotone"; }
  FlowTimePrediction predict(double plastic_viscosity_pa_s, double density_kg_m3,
                             double yield_stress_pa) const override;
  const std::array<OutputFit, kFlowOutputs>& fits() const override { return fits_; }
  const CorrelationTable& table() const { return table_; }

 private:
  CorrelationTable table_;
  std::array<OutputFit, kFlowOutputs> fits_;
};

}  // namespace sccmix::core
