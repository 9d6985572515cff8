#include "sim/scenes/LBoxTest.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <functional>
#include <stdexcept>
#include <sstream>
#include <string>

#include "sim/ParticleGenerator.h"
#include "sim/Wall_Cylinders.h"
#include "sim/Wall_Gate.h"
#include "sim/measure/FlowFront.h"

namespace sccmix::sim {

namespace {
/// Front along the trough: the 5th farthest particle on the floor (within 2 r0 of it), plus r0/2.
double frontX(const Particles& P, double r0) {
  std::vector<double> xs;
  for (const Vec3& x : P.x)
    if (x.z() < 2 * r0) xs.push_back(x.x());
  if (xs.empty()) return 0.0;
  const std::size_t k = std::min<std::size_t>(4, xs.size() - 1);
  std::nth_element(xs.begin(), xs.begin() + static_cast<long>(k), xs.end(), std::greater<double>());
  return xs[k] + 0.5 * r0;
}
}  // namespace

LBoxResult runLBoxTest(const LBoxParams& prm, const SlumpProgressCallback& progress, const SnapshotCallback& snapshot) {
  const auto wall0 = std::chrono::steady_clock::now();
  const double D = prm.leg_depth_m, W = prm.width_m;
  if (prm.bars < 0 || prm.bars > 6) throw std::invalid_argument("L-box: 0 to 6 bars");
  // A lattice must fit the leg: with an arbitrary spacing its last plane can sit 1 mm from the
  // gate (59,568 particles: 6.01 mm in a 100 mm leg), and the wall safeguard then pushes a
  // whole plane at once (at the default resolution a particle reached 68 m/s in the settling).
  // So the spacing is fitted to the leg's depth (an integer number of spacings across it and
  // across the width) and the fill height to the volume: the default 59,568 particles become
  // 17 x 34 x 110 = 63,580 at 5.88 mm, 12.94 L.
  double fillHeight = prm.fill_volume_m3 / (D * W);
  double s0 = prm.spacing_m > 0 ? prm.spacing_m : std::cbrt(prm.fill_volume_m3 / prm.particles);
  if (prm.generation == "lattice") {
    const int nx = std::max(1, static_cast<int>(std::lround(D / s0)));
    s0 = D / nx;
    const int nz = std::max(1, static_cast<int>(std::lround(fillHeight / s0)));
    fillHeight = nz * s0;
  }
  if (fillHeight > prm.leg_height_m)
    throw std::invalid_argument("L-box: the fill stands higher than the vertical leg's walls");
  const double fillVolume = D * W * fillHeight;
  RegionSdf sdf = [=](const Vec3& x) { return std::min({x.x(), D - x.x(), x.y(), W - x.y(), x.z(), fillHeight - x.z()}); };
  const Vec3 lo(0, 0, 0), hi(D, W, fillHeight);
  Particles P = generateFluid(sdf, lo, hi, prm.generation == "lattice" ? fillVolume : prm.fill_volume_m3, prm.generation,
                              prm.particles, prm.generation == "lattice" ? s0 : prm.spacing_m, prm.seed);
  const double r0 = std::cbrt(P.volume_m3);  // the particle spacing

  // H1 next to the gate in the vertical leg, H2 at the far end: mean depths across the width.
  // Coarse runs (a few spacings across the leg) take a margin of at most a quarter of the leg
  // and a region of at most what the margins leave.
  if (!(prm.depth_region_length_m > 0) || !(prm.depth_wall_margin_spacings >= 0)) {
    std::ostringstream m;
    m << "L-box: depth_region_length_mm " << 1e3 * prm.depth_region_length_m << " must be > 0 and "
      << "depth_wall_margin_spacings " << prm.depth_wall_margin_spacings << " >= 0 (where H1 and H2 are read)";
    throw std::invalid_argument(m.str());
  }
  const double margin = std::min(prm.depth_wall_margin_spacings * r0, 0.25 * D);
  const double regionLength = std::min(prm.depth_region_length_m, D - 2 * margin);
  SolverParams sp = prm.solver;
  sp.density_kg_m3 = prm.density_kg_m3;
  sp.plastic_viscosity_pa_s = prm.plastic_viscosity_pa_s;
  sp.yield_stress_pa = prm.yield_stress_pa;
  sp.spacing_m = r0;
  const int layers = wallLayersNeeded(sp);
  const double xEnd = D + prm.trough_length_m;
  std::vector<std::unique_ptr<Wall>> walls;
  // the box: back wall, end wall, side walls, floor (open top)
  auto box = std::make_unique<Wall_Box>(Vec3(0, 0, 0), Vec3(xEnd, W, prm.leg_height_m),
                                        std::array<bool, 6>{true, true, true, true, true, false}, r0, layers, sp.domain);
  box->setContact({prm.wall_no_slip_fraction, prm.wall_friction_n_s_m, prm.wall_friction_layer_m, prm.wall_friction_at_surface});
  auto gate = std::make_unique<Wall_Gate>(D, 0.0, W, prm.leg_height_m, prm.opening_height_m, r0, layers,
                                          prm.gate_speed_m_s, 0.0);
  gate->setContact({prm.wall_no_slip_fraction, prm.wall_friction_n_s_m, 0.0, prm.wall_friction_at_surface});
  const double xBars = gate->downstreamX() + prm.bar_offset_m;
  Wall_Gate* gatePtr = gate.get();
  walls.push_back(std::move(box));
  walls.push_back(std::move(gate));
  if (prm.bars > 0) {
    // bars evenly across the width: gaps (W - n d) / (n + 1) (41 mm for 3, 59 mm for 2)
    std::vector<Cylinder> bars;
    const double gap = (W - prm.bars * prm.bar_diameter_m) / (prm.bars + 1);
    if (gap <= 0) throw std::invalid_argument("L-box: the bars do not fit across the width");
    for (int k = 0; k < prm.bars; ++k) {
      Cylinder c{Vec3(xBars, (k + 1) * gap + (k + 0.5) * prm.bar_diameter_m, 0.0), Vec3::UnitZ(), prm.opening_height_m,
                 0.5 * prm.bar_diameter_m};
      c.capped_base = false;  // from the floor
      c.capped_end = false;   // to the frame above the opening
      bars.push_back(c);
    }
    auto w = std::make_unique<Wall_Cylinders>(std::move(bars), r0, layers);
    w->setContact({prm.wall_no_slip_fraction, prm.wall_friction_n_s_m, 0.0, prm.wall_friction_at_surface});
    walls.push_back(std::move(w));
  }
  Solver solver(sp, std::move(P), std::move(walls), -prm.settle_s);

  LBoxResult res;
  res.params = prm;
  res.particles = static_cast<int>(solver.particles().size());
  res.spacing_m = r0;
  res.fill_volume_m3 = static_cast<double>(solver.particles().size()) * solver.particles().volume_m3;
  res.depth_region_length_m = regionLength;
  res.depth_wall_margin_m = margin;
  const double endTime = prm.until_s > 0 ? prm.until_s : prm.max_time_s;
  auto depthH1 = [&](const Particles& Q) {
    return meanDepthIn(Q, D - margin - regionLength, D - margin, margin, W - margin, 2.0 * r0);
  };
  auto depthH2 = [&](const Particles& Q) {
    return meanDepthIn(Q, xEnd - margin - regionLength, xEnd - margin, margin, W - margin, 2.0 * r0);
  };
  std::vector<TimeValue> frontSeries, h1Series, h2Series;
  double nextSample = 0.0;
  bool interrupted = false;
  while (solver.time_s() < endTime - 1e-12) {
    solver.step();
    if (snapshot) snapshot(solver, solver.stats().steps);
    const double t = solver.time_s();
    if (t < 0 || t + 1e-12 < nextSample) continue;
    nextSample += prm.sample_interval_s;
    const Particles& Q = solver.particles();
    LBoxSample s;
    s.time_s = t;
    s.front_m = std::max(0.0, frontX(Q, r0) - D);
    s.h1_m = depthH1(Q);
    s.h2_m = depthH2(Q);
    s.max_speed_m_s = solver.maxSpeed_m_s();
    res.history.push_back(s);
    if (!res.late_step_from_s && prm.late_time_step_max_s > 0 && s.front_m >= prm.trough_length_m - 2.0 * r0) {
      solver.setTimeStepCaps(prm.late_a3, prm.late_time_step_max_s);
      solver.setIsolatedRule(prm.late_isolated_neighbours, prm.late_a1_isolated);
      res.late_step_from_s = t;
    }
    frontSeries.push_back({t, s.front_m});
    h1Series.push_back({t, s.h1_m});
    h2Series.push_back({t, s.h2_m});
    if (progress) {
      SlumpProgress pg{t, endTime, solver.stats().steps,
                       std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count(), s.front_m,
                       s.max_speed_m_s, solver.dt_s()};
      if (!progress(pg)) {
        interrupted = true;
        break;
      }
    }
    if (!res.level_off_s && gatePtr->bottomZ() >= prm.opening_height_m - 1e-12 && t >= prm.level_window_s) {
      const std::size_t e = frontSeries.size() - 1;
      const auto sf = trailingSlope(frontSeries, e, prm.level_window_s);
      const auto s1 = trailingSlope(h1Series, e, prm.level_window_s);
      const auto s2 = trailingSlope(h2Series, e, prm.level_window_s);
      if (sf && s1 && s2 && std::abs(*sf) < prm.level_speed_m_s && std::abs(*s1) < prm.level_speed_m_s &&
          std::abs(*s2) < prm.level_speed_m_s) {
        res.level_off_s = t;
        if (prm.until_s <= 0) break;
      }
    }
  }
  res.interrupted = interrupted;
  res.t200_s = firstCrossing(frontSeries, 0.2);
  res.t400_s = firstCrossing(frontSeries, 0.4);
  const Particles& Q = solver.particles();
  res.front_m = std::max(0.0, frontX(Q, r0) - D);
  res.h1_m = depthH1(Q);
  res.h2_m = depthH2(Q);
  res.passing_ratio = res.h1_m > 0 ? res.h2_m / res.h1_m : 0.0;
  std::size_t behind = 0;
  for (const Vec3& x : Q.x) behind += x.x() < xBars ? 1 : 0;
  res.behind_bars_pct = Q.size() ? 100.0 * static_cast<double>(behind) / static_cast<double>(Q.size()) : 0.0;
  res.simulated_time_s = std::max(0.0, solver.time_s());
  res.steps = solver.stats().steps;
  res.stats = solver.stats();
  res.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  return res;
}

}  // namespace sccmix::sim
