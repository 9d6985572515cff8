#include "Warnings.h"

#include <iostream>

namespace sccmix::app {

void printWarning(const AppContext& ctx, const std::string& w) {
  if (!ctx.options().quiet) std::cerr << "sccmix: warning: " << w << "\n";
}

void printWarnings(const AppContext& ctx, const std::vector<std::string>& warnings) {
  for (const auto& w : warnings) printWarning(ctx, w);
}

}  // namespace sccmix::app
