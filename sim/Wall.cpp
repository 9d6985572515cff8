#include "sim/Wall.h"

namespace sccmix::sim {

namespace {
/// Start of the bounding box's running minimum and maximum, m (beyond any coordinate).
constexpr double kUnbounded_m = 1e300;
}  // namespace

void fluidBounds(const std::vector<Vec3>& fluidX, double margin_m, Vec3& lo, Vec3& hi) {
  lo = Vec3::Constant(kUnbounded_m);
  hi = Vec3::Constant(-kUnbounded_m);
  for (const Vec3& p : fluidX) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  lo.array() -= margin_m;
  hi.array() += margin_m;
}

}  // namespace sccmix::sim
