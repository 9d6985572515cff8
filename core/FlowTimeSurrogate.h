#pragma once
// Flow-time surrogates: the slump-flow t500 and the L-box t200, t400 and level-off time as
// functions of a mix's plastic viscosity, density and yield stress, fitted to the rows of one
// or more correlation tables (Correlation.h). One class per method:
//   Surrogate_GaussianProcess  Gaussian-process regression (Matern 5/2, one length scale per
//                              input, hyperparameters by maximum marginal likelihood);
//   Surrogate_Quadratic        quadratic response surface by least squares (the baseline);
//   Surrogate_Monotone1D       the monotone (pchip) interpolation of one one-family table, as
//                              the thesis reads its Tables 7.1/7.2.
// makeFlowTimeSurrogate picks one by name. docs/tables.md gives the equations and defaults.
//
// Inputs: x = (plastic viscosity in Pa s, density in kg/m3, yield stress in Pa). An input that
// does not vary over the rows (a table at one density) is dropped from the fit; a query that
// differs from its one value is flagged as extrapolated in that input, as is a query outside
// the sampled range of a varying input. A prediction always names its source (the tables) and
// model, and carries a standard deviation per output where the model knows one.
#include <array>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "Correlation.h"

namespace sccmix::core {

inline constexpr int kFlowInputs = 3;   ///< viscosity, density, yield stress
inline constexpr int kFlowOutputs = 4;  ///< t500, t200, t400, level-off
/// "plastic_viscosity_pa_s", "density_kg_m3", "yield_stress_pa".
const std::array<const char*, kFlowInputs>& flowInputNames();
/// "t500_s", "t200_s", "t400_s", "level_off_s".
const std::array<const char*, kFlowOutputs>& flowOutputNames();

using FlowInputs = std::array<double, kFlowInputs>;

/// The rows a surrogate is fitted to: inputs and, per output, the time if the row has it.
struct FlowTimeSamples {
  std::string source;       ///< the tables' names joined by "+", e.g. "thesis_mix4"
  std::string description;  ///< the tables' sources
  std::vector<FlowInputs> x;
  std::vector<std::array<std::optional<double>, kFlowOutputs>> y;
  /// The rows of one output: indices into x and the times.
  std::vector<std::size_t> rowsOf(int output) const;
};

/// All rows of the tables (validated), in order; per-row density and yield stress where the
/// table has them, else the table's one value.
FlowTimeSamples samplesFromTables(const std::vector<CorrelationTable>& tables);

/// The sampled range of each input and which inputs vary.
struct FlowInputRanges {
  FlowInputs min{}, max{};
  std::array<bool, kFlowInputs> varies{};
  /// Inputs of the query outside the range (names); a fixed input counts when it differs from
  /// its one value by more than kFixedInputRelTol of that value.
  std::vector<std::string> outside(const FlowInputs& q) const;
  /// Whether input d of the query lies outside (as outside() counts it).
  bool isOutside(const FlowInputs& q, int d) const;
  std::vector<int> varying() const;
};
/// An input varies when its range exceeds this share of its magnitude.
inline constexpr double kFixedInputRelTol = 1e-6;
FlowInputRanges inputRanges(const std::vector<FlowInputs>& x);
/// The samples' input ranges, checked for a regression surrogate: some input varies, every
/// density is > 0 (it is read on a log scale). Throws InputError naming the tables.
FlowInputRanges regressionInputRanges(const FlowTimeSamples& samples);

/// One output's inputs as a regression surrogate reads them: those that vary over the output's
/// own rows, each mapped to the rows' [0, 1], viscosity and density on a log scale (times follow
/// powers of them), yield stress linearly (it may be 0). An output whose rows lie at one density
/// (the L-box of a one-family table beside a grid of slump runs) thus takes no density, and a
/// query at another is flagged as extrapolated for that output.
struct OutputScaling {
  FlowInputRanges ranges;  ///< over the output's rows
  std::vector<int> dims;   ///< the inputs that vary over them
  FlowInputs lo{}, span{};
  static OutputScaling of(const FlowTimeSamples& samples, const std::vector<std::size_t>& rows);
  /// The varying inputs of x scaled (the first dims.size() values).
  FlowInputs scaled(const FlowInputs& x) const;
};

/// Leave-one-out errors of one output over its rows: predicted (without the row) minus the
/// row's time.
struct LeaveOneOutErrors {
  int rows = 0;
  double rms_s = 0, max_abs_s = 0;      ///< seconds
  double rms_pct = 0, max_abs_pct = 0;  ///< of the row's time
  bool closed_form = false;             ///< true: from the fit's algebra, not by refitting
  std::vector<double> predicted_s;      ///< per row of the output, in its order
};
/// The figures of prediction errors e_i = predicted_i - observed_i.
LeaveOneOutErrors summariseErrors(const std::vector<double>& predicted,
                                  const std::vector<double>& observed, bool closed_form);

/// A named hyperparameter or coefficient of a fitted output, for reports.
using NamedValue = std::pair<std::string, double>;

/// The fit of one output.
struct OutputFit {
  bool fitted = false;  ///< false: the tables have no (or too few) rows of this output
  int rows = 0;
  std::vector<NamedValue> parameters;  ///< length scales, variances, coefficients ...
  std::optional<double> log_marginal_likelihood;
  LeaveOneOutErrors loo;
};

class FlowTimeSurrogate {
 public:
  virtual ~FlowTimeSurrogate() = default;
  /// "gp", "quadratic" or "monotone".
  virtual std::string model() const = 0;
  /// The times at one mix. Throws InputError for a non-positive or non-finite input.
  virtual FlowTimePrediction predict(double plastic_viscosity_pa_s, double density_kg_m3,
                                     double yield_stress_pa) const = 0;
  /// The fit of each output (t500, t200, t400, level-off).
  virtual const std::array<OutputFit, kFlowOutputs>& fits() const = 0;
  /// The tables it was fitted to.
  const std::string& source() const { return source_; }
  const std::string& description() const { return description_; }
  const FlowInputRanges& ranges() const { return ranges_; }
  /// Per output, the ranges of its own rows (regression surrogates); nullopt: not fitted, or a
  /// surrogate that reads every output over the same rows (monotone).
  const std::array<std::optional<FlowInputRanges>, kFlowOutputs>& outputRanges() const {
    return output_ranges_;
  }

 protected:
  /// A prediction with the source, model, query and extrapolation flags filled in: by
  /// output_ranges_ where a subclass set them (each output by its own rows; the inputs the
  /// union over the outputs), else by ranges_.
  FlowTimePrediction blankPrediction(const FlowInputs& q) const;
  static FlowInputs checkedQuery(double eta, double rho, double tau);
  std::string source_, description_;
  FlowInputRanges ranges_;
  /// Per output, the ranges of its own rows; nullopt: the output has no fit.
  std::array<std::optional<FlowInputRanges>, kFlowOutputs> output_ranges_;
};

/// Settings of the fits that a caller may change (docs/tables.md gives each default's reason).
struct SurrogateOptions {
  unsigned seed = 20130101;     ///< the GP's random starts
  int gp_starts = 4;            ///< GP: hyperparameter starts (the first a fixed default)
  bool gp_linear_mean = false;  ///< GP: linear mean in the inputs (default: constant)
  double gp_min_noise = 1e-6;   ///< GP: the noise variance's lower bound, share of the signal's
};

/// The registry: "gp", "quadratic" or "monotone" (alias "pchip"); "auto" is "monotone" for
/// one table of one family (only the viscosity varies) and "gp" otherwise. Throws InputError
/// for another name, or for tables the model cannot take (monotone: not one family).
std::unique_ptr<FlowTimeSurrogate> makeFlowTimeSurrogate(const std::string& model,
                                                         const std::vector<CorrelationTable>& t,
                                                         const SurrogateOptions& options = {});
/// The names makeFlowTimeSurrogate knows.
const std::vector<std::string>& flowTimeSurrogateModels();
/// What "auto" resolves to for these tables.
std::string resolveSurrogateModel(const std::string& model,
                                  const std::vector<CorrelationTable>& tables);

/// The mean and sd of output k of a prediction (k as flowOutputNames()).
std::optional<double> predictionMean(const FlowTimePrediction& p, int k);
std::optional<double> predictionSd(const FlowTimePrediction& p, int k);
void setPrediction(FlowTimePrediction& p, int k, std::optional<double> mean,
                   std::optional<double> sd);

}  // namespace sccmix::core
