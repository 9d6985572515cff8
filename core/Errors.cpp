#include "Errors.h"

#include <cstdio>

namespace sccmix::core {

std::string formatNumber(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

}  // namespace sccmix::core
