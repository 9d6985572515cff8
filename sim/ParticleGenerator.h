// Seeded particle generation in a region given by a signed distance function.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "sim/Particles.h"
#include "sim/Types.h"

namespace sccmix::sim {

/// The most particles a generation makes (about 10 GB of state); a spacing
/// that implies more is refused before anything is allocated.
inline constexpr double kMaxGeneratedParticles = 5e6;

/// Signed distance of a point to the region boundary, > 0 inside.
using RegionSdf = std::function<double(const Vec3&)>;

struct GeneratedParticles {
  std::vector<Vec3> x;
  double volume_m3 = 0;  ///< region volume / count
  double spacing_m = 0;  ///< cube root of volume_m3
};

/// Random generation as in the thesis: `count` points by random sequential addition
/// (std::mt19937_64 seeded with `seed`), each at least min_distance_fraction * r0 from
/// the others and margin_fraction * r0 inside the region, r0 = (volume / count)^(1/3).
/// Same seed, same points.
GeneratedParticles generateRandom(const RegionSdf& sdf, const Vec3& lo, const Vec3& hi,
                                  double regionVolume_m3, int count, std::uint64_t seed,
                                  double min_distance_fraction = 0.75,
                                  double margin_fraction = 0.5);

/// Simple cubic lattice of spacing r0 (points at (i + 1/2) r0 from lo) inside the region;
/// volume_m3 = regionVolume / number of points.
GeneratedParticles generateLattice(const RegionSdf& sdf, const Vec3& lo, const Vec3& hi,
                                   double regionVolume_m3, double spacing_m);

/// Fluid particles filling a region by `method` ("random" or "lattice"; throws for another):
/// `count` particles, or spacing_m (> 0) instead; ids 0, 1, ...; volume = region / count.
Particles generateFluid(const RegionSdf& sdf, const Vec3& lo, const Vec3& hi,
                        double regionVolume_m3, const std::string& method, int count,
                        double spacing_m, std::uint64_t seed);

}  // namespace sccmix::sim
