#pragma once
// The checks of the command line's numbers. CLI11's own range validators let
// "nan" through (every comparison with NaN is false) and print DBL_MAX as 309
// digits; these reject any non-finite value and state the limit in the
// flag's unit ("--tolerance: 70 must be in [0.1, 50] %").
#include <CLI/CLI.hpp>
#include <limits>
#include <string>

namespace sccmix::app {

namespace checks {

/// > 0 (and <= max when max is finite), in `unit`.
CLI::Validator positive(const std::string& unit = "",
                        double max = std::numeric_limits<double>::infinity());
/// >= 0, in `unit`.
CLI::Validator nonNegative(const std::string& unit = "");
/// In [lo, hi], in `unit`.
CLI::Validator range(double lo, double hi, const std::string& unit = "");

/// An integer in [lo, hi].
CLI::Validator integerRange(long lo, long hi, const std::string& unit = "");

}  // namespace checks

/// Adds to every option of app and its subcommands, by the type it is read
/// into, the check that its text is such a value: a finite number for a
/// floating-point option ("nan", "inf" and 1e400 refused), an integer for an
/// integer option ("2.5", "abc" refused), an integer >= 0 for an unsigned one
/// ("-1" refused, which CLI11 would wrap to 2^64 - 1). Called once, after all
/// subcommands are set up, so that no option is missed.
void addNumberChecks(CLI::App& app);

}  // namespace sccmix::app
