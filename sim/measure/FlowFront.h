// Measurements of a spreading flow: front diameters, height profile, t500, stop time.
#pragma once

#include <optional>
#include <vector>

#include "sim/Particles.h"

namespace sccmix::sim {

struct SpreadMeasure {
  double diameter_x_m = 0;  ///< front diameter along x
  double diameter_y_m = 0;  ///< front diameter along y (perpendicular)
  double spread_m = 0;      ///< mean of the two perpendicular diameters (EN 12350-8)
};

struct FrontSettings {
  int rank = 5;                   ///< the rank-th farthest particle marks the front (ignores strays)
  double sector_half_angle_deg = 15.0;  ///< sector around each of +x, -x, +y, -y
  double max_height_m = 1e300;    ///< only particles below this height (on the plate)
  double edge_m = 0.0;            ///< added to the radius (half a particle spacing)
};

/// Front radius in each of the four sectors around +x, -x, +y, -y about the axis (0, 0):
/// the rank-th largest radial distance of the particles in the sector (robust to a few
/// stray particles) plus edge_m; diameter_x = R(+x) + R(-x), diameter_y likewise.
SpreadMeasure measureSpread(const Particles& P, const FrontSettings& s);

struct HeightProfilePoint {
  double radius_m;
  double height_m;
};

/// Height of the heap against radius: in radial bins of bin_m, the 3rd highest particle
/// plus edge_m (0 where the bin is empty).
std::vector<HeightProfilePoint> heightProfile(const Particles& P, double bin_m, double edge_m);

struct TimeValue {
  double time_s;
  double value;
};

/// First time at which value reaches `level`, linearly interpolated; nullopt if never.
std::optional<double> firstCrossing(const std::vector<TimeValue>& series, double level);

/// Stop criterion: the front moved less than speed_m_s * window_s (radius, i.e. half the
/// spread) over the last window_s. Returns the first time t at which
/// (D(t) - D(t - window)) / 2 < speed * window, searched from time `after_s`.
std::optional<double> stopTime(const std::vector<TimeValue>& spread, double speed_m_s,
                               double window_s, double after_s);

}  // namespace sccmix::sim
