#include "sim/scenes/SlumpTest.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "sim/ParticleGenerator.h"
#include "sim/Wall_Cylinders.h"
#include "sim/measure/Connectivity.h"

namespace sccmix::sim {

std::optional<double> SlumpResult::spreadAt(double t) const {
  for (std::size_t i = 1; i < history.size(); ++i) {
    if (history[i].time_s >= t && history[i - 1].time_s <= t) {
      const double dt = history[i].time_s - history[i - 1].time_s;
      const double f = dt > 0 ? (t - history[i - 1].time_s) / dt : 0.0;
      return history[i - 1].spread_m + f * (history[i].spread_m - history[i - 1].spread_m);
    }
  }
  return std::nullopt;
}

SlumpResult runSlumpTest(const SlumpParams& prm, const SlumpProgressCallback& progress,
                         const SnapshotCallback& snapshot) {
  const auto wall0 = std::chrono::steady_clock::now();
  const double H = prm.cone_height_m;
  double r1 = 0.5 * prm.cone_bottom_diameter_m, r2 = 0.5 * prm.cone_top_diameter_m;
  if (prm.inverted) std::swap(r1, r2);
  const double volume = M_PI * H / 3.0 * (r1 * r1 + r1 * r2 + r2 * r2);
  const double Ls = std::hypot(r2 - r1, H);
  const double nr = -H / Ls, nz = (r2 - r1) / Ls;
  RegionSdf sdf = [=](const Vec3& x) {
    const double r = std::hypot(x.x(), x.y());
    return std::min({x.z(), H - x.z(), (r - r1) * nr + x.z() * nz});
  };
  const double rmax = std::max(r1, r2);
  const Vec3 lo(-rmax, -rmax, 0), hi(rmax, rmax, H);
  Particles P = generateFluid(sdf, lo, hi, volume, prm.generation, prm.particles, prm.spacing_m, prm.seed);
  const double r0 = std::cbrt(P.volume_m3);  // the particle spacing

  SolverParams sp = prm.solver;
  sp.density_kg_m3 = prm.density_kg_m3;
  sp.plastic_viscosity_pa_s = prm.plastic_viscosity_pa_s;
  sp.yield_stress_pa = prm.yield_stress_pa;
  sp.spacing_m = r0;
  const int layers = wallLayersNeeded(sp);
  std::vector<std::unique_ptr<Wall>> walls;
  auto plate = std::make_unique<Wall_Plate>(0.0, r0, layers);
  // the friction layer on the plate only: on the cone it would lift a layer of that
  // thickness with the cone (a fifth of the cone's radius), see docs/sph.md
  plate->setContact({prm.plate_no_slip_fraction, prm.wall_friction_n_s_m, prm.wall_friction_layer_m});
  auto cone = std::make_unique<Wall_Cone>(r1, r2, H, r0, layers, prm.lift_speed_m_s, 0.0);
  cone->setContact({0.0, prm.wall_friction_n_s_m});
  if (prm.cone_removal_height_m > 0) cone->setRemovalHeight(prm.cone_removal_height_m);
  Wall_Cone* conePtr = cone.get();
  walls.push_back(std::move(plate));
  walls.push_back(std::move(cone));
  if (prm.ring_bars > 0) {
    if (prm.ring_bar_diameter_m <= 0 || prm.ring_bar_height_m <= 0 || prm.ring_diameter_m <= prm.ring_bar_diameter_m)
      throw std::invalid_argument("J-ring: bar diameter, height and ring diameter must be positive, ring wider than a bar");
    std::vector<Cylinder> bars;
    for (int k = 0; k < prm.ring_bars; ++k) {
      const double phi = 2 * M_PI * (k + 0.5) / prm.ring_bars;
      Cylinder c{Vec3(0.5 * prm.ring_diameter_m * std::cos(phi), 0.5 * prm.ring_diameter_m * std::sin(phi), 0.0),
                 Vec3::UnitZ(), prm.ring_bar_height_m, 0.5 * prm.ring_bar_diameter_m};
      c.capped_base = false;  // stands on the plate
      bars.push_back(c);
    }
    auto ring = std::make_unique<Wall_Cylinders>(std::move(bars), r0, layers);
    ring->setContact({0.0, prm.wall_friction_n_s_m});
    walls.push_back(std::move(ring));
  }
  Solver solver(sp, std::move(P), std::move(walls), -prm.settle_s);

  SlumpResult res;
  res.params = prm;
  res.particles = static_cast<int>(solver.particles().size());
  res.spacing_m = r0;
  FrontSettings fs;
  fs.edge_m = 0.5 * r0;
  fs.max_height_m = 2.0 * r0;
  const double endTime = prm.until_s > 0 ? prm.until_s : prm.max_time_s;
  std::vector<TimeValue> spreadSeries;
  double sRef = 0;
  double nextSample = 0.0;
  double coneClear = -1;  // time at which the cone rim cleared the fluid
  bool interrupted = false;
  while (solver.time_s() < endTime - 1e-12) {
    solver.step();
    if (snapshot) snapshot(solver, solver.stats().steps);
    const double t = solver.time_s();
    if (t < 0) continue;
    if (sRef == 0) sRef = solver.meanInteriorKernelSum();
    if (conePtr->removed() && !res.cone_removed_s) {
      res.cone_removed_s = t;
      // what hangs on the cone leaves with it: particles not connected to the spread that
      // touch the cone's wall, and what hangs from them; drops in free fall stay (at twice
      // the default resolution they were 9 % of the sample at 2 s)
      const auto& x = solver.particles().x;
      const auto loose = notConnectedToGround(x, 1.5 * r0, r0);
      std::vector<std::uint8_t> onWall(x.size(), 0);
      for (std::size_t i = 0; i < x.size(); ++i) onWall[i] = loose[i] && conePtr->innerDistance(x[i]) < 1.5 * r0;
      const auto onCone = reachableFrom(x, 1.5 * r0, onWall, loose);
      res.cone_residue_particles = static_cast<int>(solver.removeParticles(onCone));
      res.cone_residue_pct = 100.0 * res.cone_residue_particles / static_cast<double>(res.particles);
      if (coneClear < 0) coneClear = t;
    }
    if (coneClear < 0) {
      double zmax = 0;
      for (const Vec3& x : solver.particles().x) zmax = std::max(zmax, x.z());
      if (conePtr->bottomZ() > zmax) coneClear = t;
    }
    if (t + 1e-12 >= nextSample) {
      nextSample += prm.sample_interval_s;
      const SpreadMeasure m = measureSpread(solver.particles(), fs);
      SpreadSample s;
      s.time_s = t;
      s.spread_m = m.spread_m;
      s.diameter_x_m = m.diameter_x_m;
      s.diameter_y_m = m.diameter_y_m;
      s.max_speed_m_s = solver.maxSpeed_m_s();
      // volume (compression) check while enough particles have a full neighbourhood
      const double S = solver.meanInteriorKernelSum();
      const std::size_t minInterior = std::max<std::size_t>(20, solver.particles().size() / 50);
      s.volume_error = std::numeric_limits<double>::quiet_NaN();
      if (S > 0 && sRef > 0 && solver.interiorCount() >= minInterior) {
        s.volume_error = sRef / S - 1.0;
        res.max_volume_error_pct = std::max(res.max_volume_error_pct, 100.0 * std::abs(s.volume_error));
        res.volume_error_pct = 100.0 * s.volume_error;
        res.volume_error_time_s = t;
      }
      res.history.push_back(s);
      spreadSeries.push_back({t, m.spread_m});
      if (progress) {
        SlumpProgress pg{t, endTime, solver.stats().steps,
                         std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count(),
                         m.spread_m, s.max_speed_m_s, solver.dt_s()};
        if (!progress(pg)) {
          interrupted = true;
          break;
        }
      }
      if (prm.late_front_speed_m_s > 0 && res.cone_removed_s && !res.late_step_from_s &&
          t >= *res.cone_removed_s + prm.late_window_s) {
        const auto slope = trailingSlope(spreadSeries, spreadSeries.size() - 1, prm.late_window_s);
        if (slope && 0.5 * *slope < prm.late_front_speed_m_s) {
          solver.setTimeStepCaps(prm.late_a3, prm.late_dt_max_s);
          res.late_step_from_s = t;
        }
      }
      if (coneClear >= 0 && !res.stopped) {
        if (stoppedAt(spreadSeries, spreadSeries.size() - 1, prm.stop_front_speed_m_s, prm.stop_window_s, coneClear)) {
          res.stopped = true;
          res.stop_time_s = t;
          res.final_spread_m = m.spread_m;
          if (prm.until_s <= 0 && prm.stop_when_stopped) break;
        }
      }
    }
  }
  res.interrupted = interrupted;
  res.t500_s = firstCrossing(spreadSeries, 0.5);
  const SpreadMeasure m = measureSpread(solver.particles(), fs);
  res.spread_m = m.spread_m;
  res.simulated_time_s = std::max(0.0, solver.time_s());
  res.steps = solver.stats().steps;
  res.max_speed_m_s = solver.maxSpeed_m_s();
  res.height_profile = heightProfile(solver.particles(), 2.0 * r0, 0.5 * r0);
  if (prm.ring_bars > 0) {
    // surface heights over discs of 2 r0 radius (the 3rd highest particle + r0/2)
    JRingMeasure jr;
    const double R = 0.5 * prm.ring_diameter_m + 0.5 * prm.ring_bar_diameter_m + prm.ring_outside_offset_m;
    jr.centre_height_m = surfaceHeightAt(solver.particles(), 0.0, 0.0, 2.0 * r0, 0.5 * r0);
    const double px[4] = {R, -R, 0, 0}, py[4] = {0, 0, R, -R};
    double mean = 0;
    for (int q = 0; q < 4; ++q) {
      jr.outside_height_m[q] = surfaceHeightAt(solver.particles(), px[q], py[q], 2.0 * r0, 0.5 * r0);
      mean += 0.25 * jr.outside_height_m[q];
    }
    jr.blocking_step_m = jr.centre_height_m - mean;
    res.jring = jr;
  }
  res.stats = solver.stats();
  res.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  return res;
}

}  // namespace sccmix::sim
