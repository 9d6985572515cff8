#pragma once
#include <string>
#include <vector>

namespace app {
/// Prints warnings to stderr ("sccmix: warning: ...") unless --quiet.
void printWarnings(const std::vector<std::string>& warnings);
void printWarning(const std::string& warning);
}  // namespace app
