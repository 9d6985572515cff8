// Small scene builders for the verification tests.
#pragma once

#include <array>
#include <cmath>
#include <memory>
#include <vector>

#include "sim/Solver.h"
#include "sim/Walls.h"

namespace sccmix::sim::scenes {

/// Lattice block of fluid [lo, hi] with spacing s (points at (i + 1/2) s from lo).
inline Particles latticeBlock(const Vec3& lo, const Vec3& hi, double s) {
  Particles P;
  const long nx = std::lround((hi.x() - lo.x()) / s), ny = std::lround((hi.y() - lo.y()) / s),
             nz = std::lround((hi.z() - lo.z()) / s);
  P.resize(static_cast<std::size_t>(nx * ny * nz));
  std::size_t i = 0;
  for (long k = 0; k < nz; ++k)
    for (long j = 0; j < ny; ++j)
      for (long q = 0; q < nx; ++q) {
        P.x[i] = lo + s * Vec3(static_cast<double>(q) + 0.5, static_cast<double>(j) + 0.5,
                               static_cast<double>(k) + 0.5);
        P.id[i] = static_cast<int>(i);
        ++i;
      }
  P.volume_m3 = s * s * s;
  return P;
}

inline int wallLayers(const SolverParams& p) {
  return wallLayersNeeded(p);
}

/// Height of openTopBox's walls, m (above any test's fluid).
constexpr double kOpenTopBoxHeight_m = 1.0;

/// A no-slip box W x W in plan, open at the top, dummies at spacing s.
inline std::vector<std::unique_ptr<Wall>> openTopBox(double W, double s, const SolverParams& p) {
  std::vector<std::unique_ptr<Wall>> walls;
  walls.push_back(std::make_unique<Wall_Box>(
      Vec3(0, 0, 0), Vec3(W, W, kOpenTopBoxHeight_m),
      std::array<bool, 6>{true, true, true, true, true, false}, s, wallLayers(p), p.domain));
  walls[0]->setContact({1.0, 0.0});
  return walls;
}

}  // namespace sccmix::sim::scenes
