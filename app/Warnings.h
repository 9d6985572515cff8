#pragma once
#include <string>
#include <vector>

#include "AppContext.h"

namespace sccmix::app {
/// Prints warnings to stderr ("sccmix: warning: ...") unless --quiet.
void printWarnings(const AppContext& ctx, const std::vector<std::string>& warnings);
void printWarning(const AppContext& ctx, const std::string& warning);
}  // namespace sccmix::app
