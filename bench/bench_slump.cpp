// Timed run of the slump-flow scene (not a test; prints figures).
// usage: sccmix_bench_slump [particles=23581] [until_s=2.2] [tau_y=12] [friction=0.55]
//                           [eta=9.69] [key=value ...]
// keys: a1, gen=random|lattice (default random, as in the thesis), visc=implicit|explicit, etamax,
//       ppetol, visctol, shift=lind2012|none, shiftA (shifting coefficient), surf, settle, noslip,
//       seed, inverted, lift, rho, dens (PPE density relaxation per step), drate (the same per
//       second), dmax (its largest alpha), hr, max, layer, dtmax, a3, removal (cone removal height,
//       m), ring (J-ring bars), ringd (their diameter, m), maxstep (largest step length, m),
//       law=friction|navier|noslip|free (the plate's WallLaw), platec (the plate's friction,
//       N s/m; the cone keeps `friction`)
#include <omp.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "sim/scenes/SlumpFlowScene.h"

using namespace sccmix::sim;

int main(int argc, char** argv) {
  SlumpFlowParams p;
  p.generation = "random";
  p.particles = argc > 1 ? std::atoi(argv[1]) : 23581;
  p.run.until_s = argc > 2 ? std::atof(argv[2]) : 2.2;
  p.solver.yield_stress_pa = argc > 3 ? std::atof(argv[3]) : 12.0;
  p.wall_friction_n_s_m = argc > 4 ? std::atof(argv[4]) : 0.55;
  p.solver.plastic_viscosity_pa_s = argc > 5 ? std::atof(argv[5]) : 9.69;
  int ringBars = 0;
  double ringBarDiameter_m = 0;
  bool verbose = false, debug = false;
  for (int i = 6; i < argc; ++i) {
    std::string a = argv[i];
    const auto eq = a.find('=');
    const std::string k = a.substr(0, eq), v = eq == std::string::npos ? "" : a.substr(eq + 1);
    if (k == "a1")
      p.solver.a1 = std::atof(v.c_str());
    else if (k == "gen")
      p.generation = v;
    else if (k == "visc")
      p.solver.viscosity = v;
    else if (k == "etamax")
      p.solver.eta_max_pa_s = std::atof(v.c_str());
    else if (k == "ppetol")
      p.solver.pressure.tolerance = std::atof(v.c_str());
    else if (k == "visctol")
      p.solver.viscous.tolerance = std::atof(v.c_str());
    else if (k == "shift")
      p.solver.shifting = v;
    else if (k == "shiftA")
      p.solver.shifting_coefficient = std::atof(v.c_str());
    else if (k == "surf")
      p.solver.surface_threshold = std::atof(v.c_str());
    else if (k == "settle")
      p.run.settle_s = std::atof(v.c_str());
    else if (k == "law")
      p.wall_law = v == "noslip"   ? WallLaw::NoSlip
                   : v == "free"   ? WallLaw::FreeSlip
                   : v == "navier" ? WallLaw::NavierSlip
                                   : WallLaw::Friction;
    else if (k == "platec")
      p.plate_friction_n_s_m = std::atof(v.c_str());
    else if (k == "noslip")
      p.plate_no_slip_fraction = std::atof(v.c_str());
    else if (k == "seed")
      p.seed = std::strtoull(v.c_str(), nullptr, 10);
    else if (k == "inverted")
      p.inverted = true;
    else if (k == "lift")
      p.lift_speed_m_s = std::atof(v.c_str());
    else if (k == "rho")
      p.solver.density_kg_m3 = std::atof(v.c_str());
    else if (k == "dens")
      p.solver.pressure.density_relaxation = std::atof(v.c_str());
    else if (k == "drate")
      p.solver.pressure.density_relaxation_rate_per_s = std::atof(v.c_str());
    else if (k == "dmax")
      p.solver.pressure.density_relaxation_max = std::atof(v.c_str());
    else if (k == "hr")
      p.solver.h_over_spacing = std::atof(v.c_str());
    else if (k == "max")
      p.run.max_time_s = std::atof(v.c_str());
    else if (k == "layer")
      p.wall_friction_layer_m = std::atof(v.c_str());
    else if (k == "dtmax")
      p.solver.dt_max_s = std::atof(v.c_str());
    else if (k == "a3")
      p.solver.a3 = std::atof(v.c_str());
    else if (k == "removal")
      p.cone_removal_height_m = std::atof(v.c_str());
    else if (k == "ring")
      ringBars = std::atoi(v.c_str());
    else if (k == "ringd")
      ringBarDiameter_m = std::atof(v.c_str());
    else if (k == "maxstep")
      p.solver.max_step_length_m = std::atof(v.c_str());
    else if (k == "v")
      verbose = true;
    else if (k == "dbg")
      debug = true;
    else {
      std::fprintf(stderr, "unknown key %s\n", k.c_str());
      return 2;
    }
  }
  if (ringBars > 0) {
    p.ring = JRing{};
    p.ring->bars = ringBars;
    if (ringBarDiameter_m > 0) p.ring->bar_diameter_m = ringBarDiameter_m;
  }
  std::printf(
      "threads %d, particles %d, until %.3g s, tau_y %.4g Pa, friction %.4g N s/m, eta %.4g Pa s\n",
      omp_get_max_threads(), p.particles, p.run.until_s, p.solver.yield_stress_pa,
      p.wall_friction_n_s_m, p.solver.plastic_viscosity_pa_s);
  double lastPrint = -1;
  auto cb = [&](const RunProgress& g) {
    if (verbose && g.time_s - lastPrint >= 0.1) {
      lastPrint = g.time_s;
      std::printf("  t %.3f s  steps %ld  dt %.2e  spread %.1f mm  vmax %.3f m/s  wall %.1f s\n",
                  g.time_s, g.steps, g.dt_s, 1e3 * g.length_m, g.max_speed_m_s, g.wall_time_s);
      std::fflush(stdout);
    }
    return true;
  };
  double lastDbg = -1;
  SnapshotCallback snap = [&](const Solver& sv, long) {
    if (!debug || sv.time_s() - lastDbg < 0.1) return;
    lastDbg = sv.time_s();
    const Particles& P = sv.particles();
    std::size_t im = 0;
    for (std::size_t i = 0; i < P.size(); ++i)
      if (P.v[i].squaredNorm() > P.v[im].squaredNorm()) im = i;
    const StepData& d = sv.stepData();
    {
      int outside = 0, below = 0;
      double zb = sv.time_s() > 0 ? p.lift_speed_m_s * sv.time_s() : 0.0;
      for (std::size_t i = 0; i < P.size(); ++i) {
        const double r = std::hypot(P.x[i].x(), P.x[i].y()), z = P.x[i].z();
        const double R = 0.1 - 0.05 * (z - zb) / 0.3;
        if (z > zb + 0.01 && z < zb + 0.3 && r > R + 0.005) ++outside;
        if (z < zb) ++below;
      }
      std::printf("    t %.3f: outside the cone wall %d, below the rim %d\n", sv.time_s(), outside,
                  below);
    }
    std::printf(
        "    fastest: x (%.3f %.3f %.3f) v (%.3f %.3f %.3f) surf %d p %.1f eta %.3g S %.3f nb "
        "%d/%d\n",
        P.x[im].x(), P.x[im].y(), P.x[im].z(), P.v[im].x(), P.v[im].y(), P.v[im].z(), P.surface[im],
        P.p[im], P.eta[im], im < d.corrAll.S.size() ? d.corrAll.S[im] : 0.0,
        im < d.nl.count.size() ? d.nl.countFluid[im] : 0,
        im < d.nl.count.size() ? d.nl.count[im] : 0);
  };
  const SlumpFlowResult r = runSlumpFlow(p, cb, snap);
  const SolverStats& s = r.stats;
  std::printf("particles %d  spacing %.3f mm  steps %ld  simulated %.3f s  wall %.2f s\n",
              r.particles, 1e3 * r.spacing_m, r.steps, r.simulated_time_s, r.wall_time_s);
  std::printf(
      "t500 %s s  spread %.1f mm  stopped %d  final %.1f mm at %.2f s  vol err %.2f %% (max %.2f "
      "%%)\n",
      r.t500_s ? std::to_string(*r.t500_s).c_str() : "n/a", 1e3 * r.spread_m, r.stopped ? 1 : 0,
      r.final_spread_m ? 1e3 * *r.final_spread_m : 0.0, r.stop_time_s ? *r.stop_time_s : 0.0,
      r.volume_error_pct, r.max_volume_error_pct);
  std::printf("particle-steps/s %.3g  time/step %.2f ms\n",
              static_cast<double>(r.particles) * static_cast<double>(r.steps) / s.total_s,
              1e3 * s.total_s / static_cast<double>(r.steps));
  std::printf(
      "split: neighbours %.1f s, corrections+rheology %.1f s, viscosity %.1f s, pressure %.1f s, "
      "rest %.1f s (total %.1f s)\n",
      s.neighbour_s, s.correction_s, s.viscosity_s, s.pressure_s, s.rest_s, s.total_s);
  std::printf(
      "iterations/step: pressure %.1f, viscosity %.1f; nonconverged: pressure %ld, viscosity %ld; "
      "clamps %ld, limited %ld; "
      "neighbours %.1f (searches that counted first: %ld, rows moved: %ld); dummies %zu; surface "
      "%zu\n",
      static_cast<double>(s.pressure_iterations) / static_cast<double>(s.steps),
      static_cast<double>(s.viscosity_iterations) / static_cast<double>(s.steps),
      s.pressure_nonconverged, s.viscosity_nonconverged, s.clamps, s.limited, s.mean_neighbours,
      s.neighbour_recounts, s.neighbour_moved_rows, s.wall_dummies, s.surface_particles);
  const SpreadSample* worst = nullptr;
  for (const auto& h : r.history)
    if (std::isfinite(h.volume_error) &&
        (!worst || std::abs(h.volume_error) > std::abs(worst->volume_error)))
      worst = &h;
  if (worst)
    std::printf("largest volume error %.2f %% at %.2f s\n", 100 * worst->volume_error,
                worst->time_s);
  const auto s17 = r.spreadAt(17.0);
  if (s17) std::printf("spread at 17 s: %.1f mm\n", 1e3 * *s17);
  return 0;
}
