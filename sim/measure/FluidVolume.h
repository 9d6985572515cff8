// Geometric volume of the fluid: the region inside the iso-surface of the SPH colour
// function, counted on a voxel grid. Unlike the mean kernel sum of the particles, it
// does not change when the particles rearrange at a fixed volume (a lattice that
// becomes disordered raises the mean kernel sum by 2-4 % at h = 1.3 r0).
//
// References:
//   Müller M., Charypar D., Gross M. (2003) Particle-based fluid simulation for
//   interactive applications. SCA 2003 (colour field, its iso-surface as the surface).
#pragma once

#include <vector>

#include "sim/Types.h"

namespace sccmix::sim {

struct FluidVolumeSettings {
  double voxel_fraction = 0.5;  ///< voxel edge / particle spacing
  /// h of the colour function's cubic spline / particle spacing. Smaller h follows edges
  /// more closely (h = 1.3 r0: a lattice cube's edges lose 2.1 %) but sees the arrangement
  /// (h = 0.8 r0: a jittered lattice reads 0.5 % less); 1.0 keeps both near 1 % or below
  /// (tests/sim/FluidVolumeTest.cpp).
  double smoothing_fraction = 1.0;
  double level = 0.5;  ///< iso-level of C (1 inside the continuum)
  /// > 0: count a voxel by the ramp clamp((C - level) / (2 ramp) + 1/2, 0, 1) instead of the
  /// step C >= level. The step flips whole voxels where a thin sheet's C hovers at the
  /// level; the ramp changes continuously with the particle positions.
  double ramp = 0.0;
  /// Flat walls (a point on the wall, unit normal into the fluid): only voxels on the fluid
  /// side count, so a first layer pressed closer than r0/2 to a wall is not counted beyond it.
  struct Plane {
    Vec3 point, normal;
  };
  std::vector<Plane> walls;
  /// Also mirror the particles within one colour support of a wall behind it (and behind
  /// both walls of a corner), so that C does not fall off at the wall: fluid is then counted
  /// up to the wall wherever its first layer sits, i.e. a gap between the wall and the first
  /// layer counts as fluid (in the dam break that reads 3 % more by T = 3, docs/sph.md).
  bool mirror_at_walls = false;
};

/// Volume of { x : C(x) >= level } (or the ramp's integral), C(x) = sum_b V W(|x - x_b|, h_c), over
/// the voxel centres of a grid of edge voxel_fraction * spacing_m, in m^3. Periodic axes of
/// `domain` wrap (their length should be a multiple of the voxel edge; the edge is adjusted
/// to divide it). Deterministic (serial splatting). A sheet thinner than about two spacings
/// has C < level everywhere and is under-counted, and convex edges are rounded off by about
/// h_c: the measure is meant for bulk flows and for changes of one shape's volume.
double fluidVolume_m3(const std::vector<Vec3>& x, double particleVolume_m3, double spacing_m,
                      const Domain& domain, const FluidVolumeSettings& settings = {});

}  // namespace sccmix::sim
