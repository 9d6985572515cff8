// Which particles hang together with the material on the plate.
#pragma once

#include <cstdint>
#include <vector>

#include "sim/Types.h"

namespace sccmix::sim {

/// Marks (1) the particles that are not connected to the ground: connected means a chain
/// of particles, each within link_m of the next, down to a particle below ground_z_m.
/// Used when the cone is taken away: of what is then not connected to the spread, the part
/// reachable (reachableFrom) from particles touching the cone wall leaves with the cone.
std::vector<std::uint8_t> notConnectedToGround(const std::vector<Vec3>& x, double link_m,
                                               double ground_z_m);

/// Marks (1) the particles reached from the seeds through chains of allowed particles, each
/// within link_m of the next (seeds must be allowed).
std::vector<std::uint8_t> reachableFrom(const std::vector<Vec3>& x, double link_m,
                                        const std::vector<std::uint8_t>& seeds,
                                        const std::vector<std::uint8_t>& allowed);

}  // namespace sccmix::sim
