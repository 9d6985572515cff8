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
  int rank = 5;  ///< the rank-th farthest particle marks the front (ignores strays)
  double sector_half_angle_deg = 15.0;  ///< sector around each of +x, -x, +y, -y
  double max_height_m = 1e300;          ///< only particles below this height (on the plate)
  double edge_m = 0.0;                  ///< added to the radius (half a particle spacing)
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

/// Surface height at (x, y): the 3rd highest particle within a horizontal distance radius_m
/// of the point (the highest if fewer) plus edge_m; 0 where no particle is that close.
double surfaceHeightAt(const Particles& P, double x, double y, double radius_m, double edge_m);

/// Height of the material standing on the floor z = 0 at (x, y): of the particles within a
/// horizontal distance radius_m, the highest reached from the floor without a vertical gap
/// over gap_m, plus edge_m; 0 where nothing stands within gap_m of the floor. Drops falling
/// through the column (e.g. dripping from an L-box leg's walls) do not count, unlike in
/// surfaceHeightAt.
double columnHeightAt(const Particles& P, double x, double y, double radius_m, double edge_m,
                      double gap_m);

/// Mean depth of the material standing on the floor z = 0 over the rectangle [x0, x1] x
/// [y0, y1]: the particles above it that are reached from the floor without a vertical gap
/// over gap_m (drops falling through do not count, as in columnHeightAt), each with the share
/// of its cube (side r0 = cbrt(volume)) whose footprint lies in the rectangle, times the
/// particle volume, over the rectangle's area (exact for a lattice, whatever the rectangle).
/// A volume per area rather than a top particle: it moves smoothly as particles come and go
/// (a drop landing on the surface adds V / A, not up to gap_m), and it averages the surface
/// across the box as EN 12350-10's readings across the width do. 0 where nothing stands
/// within gap_m of the floor.
double meanDepthIn(const Particles& P, double x0, double x1, double y0, double y1, double gap_m);

struct TimeValue {
  double time_s;
  double value;
};

/// First time at which value reaches `level`, linearly interpolated; nullopt if never.
std::optional<double> firstCrossing(const std::vector<TimeValue>& series, double level);

/// Least-squares slope of value against time over the samples in [t_end - window_s, t_end],
/// t_end = s[end].time_s; nullopt if the series does not reach back a whole window.
std::optional<double> trailingSlope(const std::vector<TimeValue>& s, std::size_t end,
                                    double window_s);

/// Stop criterion at sample `end`: its time is at least after_s + window_s and the front
/// radius (half the spread) moves slower than speed_m_s, by the least-squares slope over the
/// last window_s.
bool stoppedAt(const std::vector<TimeValue>& spread, std::size_t end, double speed_m_s,
               double window_s, double after_s);

/// The first time at which stoppedAt() holds. A fit, not the two end points: the rank-based
/// front jumps by a millimetre or two when the particle that marks it changes, and with end
/// points over 0.5 s such a jump stops Mix 4 at 12.7 s while its front still moves at 3 mm/s.
std::optional<double> stopTime(const std::vector<TimeValue>& spread, double speed_m_s,
                               double window_s, double after_s);

}  // namespace sccmix::sim
