#include "Warnings.h"

#include <iostream>

#include "AppContext.h"

namespace app {

void printWarning(const std::string& w) {
  if (!context().options().quiet) std::cerr << "sccmix: warning: " << w << "\n";
}

void printWarnings(const std::vector<std::string>& warnings) {
  for (const auto& w : warnings) printWarning(w);
}

}  // namespace app
