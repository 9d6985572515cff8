#include "sim/ParticleGenerator.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <sstream>
#include <stdexcept>

namespace sccmix::sim {

namespace {
/// Random sequential addition gives up after this many attempts per particle.
constexpr long kMaxAttemptsPerParticle = 2000;
/// Slack of the lattice count extent / spacing, in spacings: an extent that is a whole
/// number of spacings up to rounding gets all its points.
constexpr double kLatticeRounding = 1e-9;
}  // namespace

GeneratedParticles generateRandom(const RegionSdf& sdf, const Vec3& lo, const Vec3& hi,
                                  double regionVolume_m3, int count, std::uint64_t seed,
                                  double min_distance_fraction, double margin_fraction) {
  if (count <= 0) throw std::invalid_argument("particle count must be positive");
  GeneratedParticles g;
  g.volume_m3 = regionVolume_m3 / count;
  g.spacing_m = std::cbrt(g.volume_m3);
  const double dmin = min_distance_fraction * g.spacing_m;
  const double margin = margin_fraction * g.spacing_m;
  const Vec3 ext = hi - lo;
  int dims[3];
  for (int k = 0; k < 3; ++k) dims[k] = std::max(1, static_cast<int>(ext[k] / dmin) + 1);
  std::vector<std::vector<int>> cells(static_cast<std::size_t>(dims[0]) *
                                      static_cast<std::size_t>(dims[1]) *
                                      static_cast<std::size_t>(dims[2]));
  auto cellOf = [&](const Vec3& p, int c[3]) {
    for (int k = 0; k < 3; ++k)
      c[k] = std::clamp(static_cast<int>((p[k] - lo[k]) / dmin), 0, dims[k] - 1);
  };
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> U(0.0, 1.0);
  const double d2 = dmin * dmin;
  long attempts = 0;
  const long maxAttempts = kMaxAttemptsPerParticle * count;
  g.x.reserve(static_cast<std::size_t>(count));
  while (static_cast<int>(g.x.size()) < count) {
    if (++attempts > maxAttempts)
      throw std::runtime_error("random particle generation did not converge");
    const Vec3 p(lo[0] + U(rng) * ext[0], lo[1] + U(rng) * ext[1], lo[2] + U(rng) * ext[2]);
    if (sdf(p) < margin) continue;
    int c[3];
    cellOf(p, c);
    bool ok = true;
    for (int dz = -1; dz <= 1 && ok; ++dz)
      for (int dy = -1; dy <= 1 && ok; ++dy)
        for (int dx = -1; dx <= 1 && ok; ++dx) {
          const int cx = c[0] + dx, cy = c[1] + dy, cz = c[2] + dz;
          if (cx < 0 || cy < 0 || cz < 0 || cx >= dims[0] || cy >= dims[1] || cz >= dims[2])
            continue;
          for (int q : cells[(static_cast<std::size_t>(cz) * static_cast<std::size_t>(dims[1]) +
                              static_cast<std::size_t>(cy)) *
                                 static_cast<std::size_t>(dims[0]) +
                             static_cast<std::size_t>(cx)])
            if ((g.x[static_cast<std::size_t>(q)] - p).squaredNorm() < d2) {
              ok = false;
              break;
            }
        }
    if (!ok) continue;
    cells[(static_cast<std::size_t>(c[2]) * static_cast<std::size_t>(dims[1]) +
           static_cast<std::size_t>(c[1])) *
              static_cast<std::size_t>(dims[0]) +
          static_cast<std::size_t>(c[0])]
        .push_back(static_cast<int>(g.x.size()));
    g.x.push_back(p);
  }
  return g;
}

GeneratedParticles generateLattice(const RegionSdf& sdf, const Vec3& lo, const Vec3& hi,
                                   double regionVolume_m3, double spacing_m) {
  GeneratedParticles g;
  const Vec3 ext = hi - lo;
  const long n0 = static_cast<long>(ext[0] / spacing_m + kLatticeRounding);
  const long n1 = static_cast<long>(ext[1] / spacing_m + kLatticeRounding);
  const long n2 = static_cast<long>(ext[2] / spacing_m + kLatticeRounding);
  for (long k = 0; k < n2; ++k)
    for (long j = 0; j < n1; ++j)
      for (long i = 0; i < n0; ++i) {
        const Vec3 p =
            lo + spacing_m * Vec3(static_cast<double>(i) + 0.5, static_cast<double>(j) + 0.5,
                                  static_cast<double>(k) + 0.5);
        if (sdf(p) > 0) g.x.push_back(p);
      }
  if (g.x.empty()) {
    std::ostringstream m;
    m << "a particle spacing of " << 1e3 * spacing_m << " mm is too coarse for the region ("
      << 1e3 * ext[0] << " x " << 1e3 * ext[1] << " x " << 1e3 * ext[2]
      << " mm): no lattice point falls inside it";
    throw std::invalid_argument(m.str());
  }
  g.volume_m3 = regionVolume_m3 / static_cast<double>(g.x.size());
  g.spacing_m = std::cbrt(g.volume_m3);
  return g;
}

Particles generateFluid(const RegionSdf& sdf, const Vec3& lo, const Vec3& hi,
                        double regionVolume_m3, const std::string& method, int count,
                        double spacing_m, std::uint64_t seed) {
  GeneratedParticles g;
  if (spacing_m > 0) {
    // the count a spacing implies, checked before anything is allocated
    const double implied = regionVolume_m3 / std::pow(spacing_m, 3);
    if (!(implied >= 1 && implied <= kMaxGeneratedParticles)) {
      std::ostringstream m;
      m << "a particle spacing of " << 1e3 * spacing_m << " mm gives " << implied
        << " particles in the region of " << 1e3 * regionVolume_m3 << " l; it must give 1 to "
        << kMaxGeneratedParticles;
      throw std::invalid_argument(m.str());
    }
  }
  if (method == "random") {
    const int n = spacing_m > 0
                      ? static_cast<int>(std::lround(regionVolume_m3 / std::pow(spacing_m, 3)))
                      : count;
    g = generateRandom(sdf, lo, hi, regionVolume_m3, n, seed);
  } else if (method == "lattice") {
    g = generateLattice(sdf, lo, hi, regionVolume_m3,
                        spacing_m > 0 ? spacing_m : std::cbrt(regionVolume_m3 / count));
  } else {
    throw std::invalid_argument("unknown generation method '" + method + "' (random, lattice)");
  }
  Particles P;
  P.resize(g.x.size());
  P.x = g.x;
  P.volume_m3 = g.volume_m3;
  for (std::size_t i = 0; i < P.size(); ++i) P.id[i] = static_cast<int>(i);
  return P;
}

}  // namespace sccmix::sim
