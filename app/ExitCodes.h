#pragma once
#include <stdexcept>
#include <string>

namespace app {

constexpr int kExitOk = 0;
constexpr int kExitInput = 1;       ///< a field breaks a limit (core::InputError)
constexpr int kExitUsage = 2;       ///< bad arguments or JSON syntax
constexpr int kExitFile = 3;        ///< a file cannot be read or written
constexpr int kExitInfeasible = 4;  ///< a design is infeasible / a solve did not converge
constexpr int kExitInternal = 70;
constexpr int kExitInterrupted = 130;

/// A command that ran but could not deliver (infeasible, interrupted): the
/// message is printed and the code returned by main.
class CommandFailed : public std::runtime_error {
 public:
  CommandFailed(const std::string& what, int code) : std::runtime_error(what), code_(code) {}
  int code() const { return code_; }

 private:
  int code_;
};

}  // namespace app
