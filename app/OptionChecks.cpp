#include "OptionChecks.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <optional>

#include "core/Errors.h"

namespace sccmix::app {

namespace {

std::string withUnit(const std::string& limit, const std::string& unit) {
  return unit.empty() ? limit : limit + " " + unit;
}

/// The value of text as a finite double, or nullopt.
std::optional<double> finiteValue(const std::string& text) {
  if (text.empty()) return std::nullopt;
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(text.c_str(), &end);
  if (*end != '\0' || !std::isfinite(v) || (errno == ERANGE && std::abs(v) > 1))
    return std::nullopt;
  return v;
}

bool integerText(const std::string& text, bool allowSign) {
  size_t i = 0;
  if (allowSign && !text.empty() && (text[0] == '-' || text[0] == '+')) i = 1;
  if (i == text.size()) return false;
  for (; i < text.size(); ++i)
    if (text[i] < '0' || text[i] > '9') return false;
  return true;
}

/// A validator of a finite number that passes `test`; `limit` (e.g. "in [0.1, 50] %") is
/// quoted when the text is no finite number at all.
CLI::Validator numberCheck(const std::string& description, const std::string& limit,
                           std::function<std::string(double, const std::string&)> test) {
  return CLI::Validator(
      [test, limit](std::string& text) -> std::string {
        const auto v = finiteValue(text);
        if (!v) return text + " is not a finite number (it must be " + limit + ")";
        return test(*v, text);
      },
      description);
}

void addChecks(CLI::App& app) {
  for (CLI::Option* opt : app.get_options()) {
    const std::string type = opt->get_type_name();
    if (type.rfind("FLOAT", 0) == 0) {
      opt->check(CLI::Validator(
          [](std::string& t) {
            return finiteValue(t) ? std::string() : t + " is not a finite number";
          },
          ""));
    } else if (type.rfind("UINT", 0) == 0) {
      opt->check(CLI::Validator(
          [](std::string& t) {
            return integerText(t, false) ? std::string() : t + " is not an integer >= 0";
          },
          ""));
    } else if (type.rfind("INT", 0) == 0) {
      opt->check(CLI::Validator(
          [](std::string& t) {
            return integerText(t, true) ? std::string() : t + " is not an integer";
          },
          ""));
    }
  }
  for (CLI::App* sub : app.get_subcommands({})) addChecks(*sub);
}

}  // namespace

namespace checks {

CLI::Validator positive(const std::string& unit, double max) {
  const bool bounded = std::isfinite(max);
  const std::string limit = bounded ? "> 0 and at most " + withUnit(core::formatNumber(max), unit)
                                    : withUnit("> 0", unit);
  return numberCheck(bounded ? "(0, " + core::formatNumber(max) + "]" : "> 0", limit,
                     [unit, max, bounded](double v, const std::string& t) -> std::string {
                       if (!(v > 0)) return t + " must be > 0" + (unit.empty() ? "" : " " + unit);
                       if (bounded && v > max)
                         return t + " must be at most " + withUnit(core::formatNumber(max), unit);
                       return "";
                     });
}

CLI::Validator nonNegative(const std::string& unit) {
  return numberCheck(">= 0", withUnit(">= 0", unit),
                     [unit](double v, const std::string& t) -> std::string {
                       return v >= 0 ? "" : t + " must be >= 0" + (unit.empty() ? "" : " " + unit);
                     });
}

CLI::Validator range(double lo, double hi, const std::string& unit) {
  const std::string interval = "[" + core::formatNumber(lo) + ", " + core::formatNumber(hi) + "]";
  return numberCheck(interval, "in " + withUnit(interval, unit),
                     [=](double v, const std::string& t) -> std::string {
                       return v >= lo && v <= hi ? ""
                                                 : t + " must be in " + withUnit(interval, unit);
                     });
}

CLI::Validator integerRange(long lo, long hi, const std::string& unit) {
  const std::string interval = "[" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
  return CLI::Validator(
      [=](std::string& t) -> std::string {
        if (!integerText(t, true)) return t + " is not an integer";
        errno = 0;
        const long long v = std::strtoll(t.c_str(), nullptr, 10);
        return errno == 0 && v >= lo && v <= hi ? ""
                                                : t + " must be in " + withUnit(interval, unit);
      },
      interval);
}

}  // namespace checks

void addNumberChecks(CLI::App& app) {
  addChecks(app);
}

}  // namespace sccmix::app
