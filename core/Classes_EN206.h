#pragma once
// Fresh-SCC consistence classes of EN 206 (which absorbed EN 206-9:2010),
// limits of EN 206 (tests of EN 12350-8 to -12), kept as data
// (data/classes.json) so a user can correct a limit without a rebuild.
//
//   SF1/SF2/SF3  slump-flow spread   550-650 / 660-750 / 760-850 mm
//   VS1/VS2      t500                < 2.0 s / >= 2.0 s
//   VF1/VF2      V-funnel time       < 9.0 s / 9.0-25.0 s            (check)
//   PL1/PL2      L-box H2/H1         >= 0.80 with 2 bars / 3 bars     (check)
//   PJ1/PJ2      J-ring blocking     <= 10 mm with 12 bars / 16 bars  (check)
//   SR1/SR2      sieve segregation   <= 20 % / <= 15 %                (check)
//
// Rules: a value gets the class whose [min, max] holds it (inclusive unless
// the data say otherwise); classes with a number of bars only apply to a
// test with that number of bars; where several classes of a family hold
// (SR1 and SR2 for 12 %), the one listed last, the stricter, wins. A family
// may round the value first (`rounding`: SF to the nearest 10 mm, as
// EN 12350-8 reports the spread), so that 655 mm is SF2 rather than falling
// into the gap between SF1 and SF2. An unknown quantity, a value outside
// every class, or a bar count no class names: no class (std::nullopt).
//
// JSON (data/classes.json, read by the app):
//   { "rounding": {"SF": 10},
//     "classes": [ {"name": "SF1", "family": "SF", "quantity": "slump_flow_spread_mm",
//                   "min": 550, "max": 650, "min_inclusive": true,
//                   "max_inclusive": true, "bars": 2, "note": "..."}, ... ] }
//   min/max/bars optional; *_inclusive default true.
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace sccmix::core {

struct ClassLimit {
  std::string name;      ///< "SF1"
  std::string family;    ///< "SF", "VS", "VF", "PL", "PJ", "SR"
  std::string quantity;  ///< "slump_flow_spread_mm", "t500_s", "v_funnel_s",
                         ///< "lbox_passing_ratio", "jring_blocking_step_mm",
                         ///< "sieve_segregation_pct"
  std::optional<double> min, max;
  bool min_inclusive = true, max_inclusive = true;
  std::optional<int> bars;  ///< L-box bars (PL) or J-ring bars (PJ)
  std::string note;
};

struct ClassRules {
  std::vector<ClassLimit> classes;
  std::map<std::string, double> rounding;  ///< family -> resolution of the value
};

/// The limits of EN 206, the same as data/classes.json.
ClassRules en206Classes();

/// Checks the rules (names, families, min <= max); throws InputError.
void validateClassRules(const ClassRules& rules);

/// The class of `family` for `value`; std::nullopt when none holds.
std::optional<std::string> classify(const ClassRules& rules, const std::string& family,
                                    double value, std::optional<int> bars = std::nullopt);

/// What is known of a fresh concrete (measured or predicted).
struct FreshProperties {
  std::optional<double> slump_flow_spread_mm;
  std::optional<double> t500_s;
  std::optional<double> v_funnel_s;
  std::optional<double> lbox_passing_ratio;      ///< H2/H1
  std::optional<int> lbox_bars;                  ///< 2 or 3
  std::optional<double> jring_blocking_step_mm;  ///< P_J [2.3]
  std::optional<int> jring_bars;                 ///< 12 or 16
  std::optional<double> sieve_segregation_pct;
};

/// Classes per family; only families whose quantity is known appear.
struct FreshClasses {
  std::optional<std::string> sf, vs, vf, pl, pj, sr;
  /// family -> class, for output.
  std::map<std::string, std::string> asMap() const;
};

FreshClasses classifyFresh(const ClassRules& rules, const FreshProperties& properties);

/// J-ring blocking rating from the difference of slump-flow and J-ring spreads, SF - SF_J
/// (ASTM C1621): below `minimal_mm` (25) "no visible blocking", up to
/// `noticeable_mm` (50) "minimal to noticeable blocking", above "noticeable to extreme blocking".
std::string jringBlockingRating(double sf_minus_sfj_mm, double minimal_mm = 25.0,
                                double noticeable_mm = 50.0);

}  // namespace sccmix::core
