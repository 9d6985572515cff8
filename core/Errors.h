#pragma once
// Errors raised by the sccmix libraries for bad input. Every message names
// the field, the offending value and the limit it broke, so that a user can
// fix the recipe without reading code.
#include <stdexcept>
#include <string>

namespace core {

/// Bad input: a field whose value breaks a stated limit.
class InputError : public std::runtime_error {
 public:
  InputError(std::string field, std::string value, std::string limit)
      : std::runtime_error(field + " = " + value + ": " + limit),
        field_(std::move(field)),
        value_(std::move(value)),
        limit_(std::move(limit)) {}
  const std::string& field() const { return field_; }
  const std::string& value() const { return value_; }
  const std::string& limit() const { return limit_; }

 private:
  std::string field_, value_, limit_;
};

/// Formats a double compactly for messages (up to 6 significant digits).
std::string formatNumber(double v);

}  // namespace core
