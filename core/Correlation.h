#pragma once
// Correlation tables: flow-test times against plastic viscosity for one family
// of mixes (one density and yield stress), as the thesis built them with its
// SPH model (Tables 7.1/7.2). Step 10 of the proportioning (the thesis's
// Ch. 7) and the design search read predicted t500, t200,
// t400 and level-off times from such a table.
//
// Interpolation is monotone: "pchip" (Fritsch-Carlson piecewise cubic
// Hermite, the default: monotone data give monotone curves, no overshoot) or
// "linear". Outside the table's viscosity range the value is extrapolated
// linearly from the end interval (Extrapolation::Linear, the default) or held
// at the end value (Extrapolation::Clamp); either way the prediction is
// flagged `extrapolated` with the range, so the caller can warn. A
// prediction always names the table it came from.
//
// JSON (data/tables/*.json, read by the app):
//   { "name": "thesis_mix4", "source": "...", "density_kg_m3": 2454,
//     "yield_stress_pa": 200,
//     "plastic_viscosity_pa_s": [6, 8, ...], "t500_s": [...],
//     "lbox_t200_s": [...], "lbox_t400_s": [...], "lbox_level_off_s": [...] }
// A column may be missing (then its prediction is absent). A table of several families
// gives "density_kg_m3" and "yield_stress_pa" as arrays, one value per row (then the
// viscosities need not increase); the surrogates (FlowTimeSurrogate.h) fit such tables, the
// monotone interpolation here takes one family only.
#include <optional>
#include <string>
#include <vector>

namespace sccmix::core {

struct CorrelationTable {
  std::string name;    ///< e.g. "thesis_mix4"
  std::string source;  ///< provenance, e.g. "thesis Tables 7.1/7.2, Mix 4 rows"
  double density_kg_m3 = 0;
  double yield_stress_pa = 0;
  std::vector<double> plastic_viscosity_pa_s;  ///< strictly increasing
  std::vector<double> t500_s;                  ///< slump flow
  std::vector<double> t200_s;                  ///< L-box
  std::vector<double> t400_s;                  ///< L-box
  std::vector<double> level_off_s;             ///< L-box
  /// Per row (tables of several families); empty: every row at density_kg_m3.
  std::vector<double> density_rows_kg_m3;
  /// Per row; empty: every row at yield_stress_pa.
  std::vector<double> yield_stress_rows_pa;
  /// The engine version of a table the engine built (its provenance); empty otherwise.
  std::string engine_version;
};

enum class Interpolation { Pchip, Linear };
enum class Extrapolation { Linear, Clamp };

struct FlowTimePrediction {
  std::string table;  ///< name of the table used (a surrogate's: its tables joined by "+")
  double plastic_viscosity_pa_s = 0;
  std::optional<double> t500_s, t200_s, t400_s, level_off_s;
  bool extrapolated = false;  ///< an input outside the sampled range (the viscosity, here)
  double table_min_viscosity_pa_s = 0;
  double table_max_viscosity_pa_s = 0;
  // What the surrogates (FlowTimeSurrogate.h) add:
  std::string model = "monotone";  ///< "monotone", "gp" or "quadratic"
  double density_kg_m3 = 0;        ///< of the query (0: not given)
  double yield_stress_pa = 0;      ///< of the query
  /// One standard deviation of each time, s, where the model states one.
  std::optional<double> t500_sd_s, t200_sd_s, t400_sd_s, level_off_sd_s;
  bool uncertainty_known = false;  ///< false: the model states no uncertainty (monotone)
  std::vector<std::string> extrapolated_inputs;  ///< e.g. {"density_kg_m3"}
  /// The outputs extrapolated, e.g. {"t200_s", "t400_s", "level_off_s"} when only the L-box's
  /// rows lie at one density (regression surrogates; the monotone table: all or none).
  std::vector<std::string> extrapolated_outputs;
  /// Whether output k (0 t500, 1 t200, 2 t400, 3 level-off) is extrapolated.
  bool outputExtrapolated(int k) const;
  /// Inputs the model does not take (monotone: density and yield stress, the table's family).
  std::vector<std::string> inputs_not_modelled;
};

/// Checks a table: >= 2 rows, increasing viscosities (within one family), columns of
/// matching length (or empty), finite values. Throws InputError naming the column.
void validateCorrelationTable(const CorrelationTable& table);

/// True when every row has the same density and yield stress (a table of one family).
bool isOneFamily(const CorrelationTable& table);

/// Interpolates one column y(x) at xq; monotone for monotone data.
double interpolateMonotone(const std::vector<double>& x, const std::vector<double>& y, double xq,
                           Interpolation method = Interpolation::Pchip,
                           Extrapolation extrapolation = Extrapolation::Linear);

/// Flow times at one plastic viscosity (with fibres if the mix has any: the
/// table is indexed by the concrete's plastic viscosity). The table must be of one family.
FlowTimePrediction predictFlowTimes(const CorrelationTable& table, double plastic_viscosity_pa_s,
                                    Interpolation method = Interpolation::Pchip,
                                    Extrapolation extrapolation = Extrapolation::Linear);

/// The plastic viscosity (Pa s) at which the table's t500 is `t500_s`: the
/// inverse of its monotone interpolation, within the table's viscosity range.
/// Throws InputError when t500_s lies outside the table's t500 range or the
/// table has no t500 column.
double viscosityForT500(const CorrelationTable& table, double t500_s,
                        Interpolation method = Interpolation::Pchip);

/// The thesis's Mix 4 table (Tables 7.1/7.2, Mix 4 rows), built in,
/// for tests and as the default where no other table is given;
/// the same numbers are in data/tables/thesis_mix4.json.
CorrelationTable thesisMix4Table();

}  // namespace sccmix::core
