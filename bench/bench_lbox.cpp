// Timed run of the L-box scene (not a test; prints figures).
// usage: sccmix_bench_lbox [particles=59568] [until_s=0 (to the level-off)] [bars=3]
//                          [tau_y=12] [eta=9.69] [key=value ...]
// keys: spacing (m), gate (gate speed, m/s), layer (friction layer, m), friction, a1 (CFL number),
// coarse (PPE coarse cells in spacings, 0: Jacobi), late (levelling dt_max, 0: none),
// iso, a1iso, la3 (levelling drop rule and body-force coefficient), siso, sa1iso (the drop rule
// from the start), vws (viscous warm start 0/1), drel (PPE density relaxation per step),
// drate (the same per second: alpha = min(dmax, rate dt)), dmax, maxstep (largest step length, m),
// fsurf (1: friction's slip law at the wall surface, WallContact::friction_at_surface),
// noslip (no-slip fraction of every wall; with friction=0 for a no-slip box), ppetol, visctol
// (the PPE's and the viscous solve's CG tolerances), onesided (1: the PPE's density term
// corrects only compression next to the free surface),
// diag (seconds between prints of the five particles with the smallest own step bound: speed,
// position, fluid / all neighbours, distance to the nearest wall, the bound, the size of the
// cluster connected through the neighbour lists, "5000+" for the bulk), track (comma-separated
// particle ids whose state is printed with each diag line instead), gen, v (verbose)
#include <omp.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <numeric>
#include <string>
#include <vector>

#include "sim/scenes/LBoxScene.h"

using namespace sccmix::sim;

int main(int argc, char** argv) {
  LBoxParams p;
  p.particles = argc > 1 ? std::atoi(argv[1]) : 59568;
  p.run.until_s = argc > 2 ? std::atof(argv[2]) : 0.0;
  p.bars = argc > 3 ? std::atoi(argv[3]) : 3;
  p.solver.yield_stress_pa = argc > 4 ? std::atof(argv[4]) : 12.0;
  p.solver.plastic_viscosity_pa_s = argc > 5 ? std::atof(argv[5]) : 9.69;
  bool verbose = false;
  double diagEvery = 0;
  std::vector<int> track;
  for (int i = 6; i < argc; ++i) {
    const std::string a = argv[i];
    const auto eq = a.find('=');
    const std::string k = a.substr(0, eq), v = eq == std::string::npos ? "" : a.substr(eq + 1);
    if (k == "spacing")
      p.spacing_m = std::atof(v.c_str());
    else if (k == "gate")
      p.gate_speed_m_s = std::atof(v.c_str());
    else if (k == "layer")
      p.wall_friction_layer_m = std::atof(v.c_str());
    else if (k == "friction")
      p.wall_friction_n_s_m = std::atof(v.c_str());
    else if (k == "gen")
      p.generation = v;
    else if (k == "coarse")
      p.solver.pressure.coarse_cell_spacings = std::atof(v.c_str());
    else if (k == "a1")
      p.solver.a1 = std::atof(v.c_str());
    else if (k == "late")
      p.late_time_step_max_s = std::atof(v.c_str());
    else if (k == "iso")
      p.late_isolated_neighbours = std::atoi(v.c_str());
    else if (k == "a1iso")
      p.late_a1_isolated = std::atof(v.c_str());
    else if (k == "la3")
      p.late_a3 = std::atof(v.c_str());
    else if (k == "vws")
      p.solver.viscous_warm_start = p.solver.viscous.tolerance_relative_to_viscous_force =
          std::atoi(v.c_str()) != 0;
    else if (k == "siso")
      p.solver.isolated_neighbours = std::atoi(v.c_str());
    else if (k == "sa1iso")
      p.solver.a1_isolated = std::atof(v.c_str());
    else if (k == "drel")
      p.solver.pressure.density_relaxation = std::atof(v.c_str());
    else if (k == "drate")
      p.solver.pressure.density_relaxation_rate_per_s = std::atof(v.c_str());
    else if (k == "dmax")
      p.solver.pressure.density_relaxation_max = std::atof(v.c_str());
    else if (k == "ppetol")
      p.solver.pressure.tolerance = std::atof(v.c_str());
    else if (k == "visctol")
      p.solver.viscous.tolerance = std::atof(v.c_str());
    else if (k == "noslip")
      p.wall_no_slip_fraction = std::atof(v.c_str());
    else if (k == "fsurf")
      p.wall_friction_at_surface = std::atoi(v.c_str()) != 0;
    else if (k == "onesided")
      p.solver.pressure.one_sided_near_surface = std::atoi(v.c_str()) != 0;
    else if (k == "maxstep")
      p.solver.max_step_length_m = std::atof(v.c_str());
    else if (k == "diag")
      diagEvery = std::atof(v.c_str());
    else if (k == "track") {
      for (std::size_t q = 0; q < v.size();) {
        const std::size_t e = std::min(v.find(',', q), v.size());
        track.push_back(std::atoi(v.substr(q, e - q).c_str()));
        q = e + 1;
      }
    } else if (k == "v")
      verbose = true;
    else {
      std::fprintf(stderr, "unknown key %s\n", k.c_str());
      return 2;
    }
  }
  std::printf("threads %d, particles %d, bars %d, tau_y %.4g Pa, eta %.4g Pa s\n",
              omp_get_max_threads(), p.particles, p.bars, p.solver.yield_stress_pa,
              p.solver.plastic_viscosity_pa_s);
  double last = -1, lastDiag = -1e9;
  auto diag = [&](const Solver& sv, long) {
    if (diagEvery <= 0 || sv.time_s() < 0 || sv.time_s() - lastDiag < diagEvery) return;
    lastDiag = sv.time_s();
    const Particles& P = sv.particles();
    const StepData& d = sv.stepData();
    const double r0 = sv.params().spacing_m;
    // each particle's own step bound (SolverParams: a1 r0 and max_step_length_m, or the
    // isolated droplets' a1_isolated r0, over its speed); the five smallest are shown
    const SolverParams& sp = sv.params();
    const bool haveLists = d.nl.countFluid.size() == P.size();
    auto bound = [&](std::size_t a) {
      const double v = P.v[a].norm();
      if (v <= 0) return 1e30;
      const bool iso = haveLists && d.nl.countFluid[a] < sp.isolated_neighbours;
      const double reach =
          sp.max_step_length_m > 0 ? std::min(sp.a1 * r0, sp.max_step_length_m) : sp.a1 * r0;
      return (iso ? sp.a1_isolated * r0 : reach) / v;
    };
    std::vector<int> idx(P.size());
    std::iota(idx.begin(), idx.end(), 0);
    const std::size_t k = std::min<std::size_t>(5, idx.size());
    std::partial_sort(
        idx.begin(), idx.begin() + static_cast<long>(k), idx.end(), [&](int a, int b) {
          return bound(static_cast<std::size_t>(a)) < bound(static_cast<std::size_t>(b));
        });
    // the particle's cluster: fluid particles connected through the step's neighbour lists
    std::vector<std::uint8_t> seen;
    std::vector<int> queue;
    auto clusterSize = [&](std::size_t a) -> long {
      if (!haveLists) return -1;
      seen.assign(P.size(), 0);
      queue.assign(1, static_cast<int>(a));
      seen[a] = 1;
      for (std::size_t q = 0; q < queue.size() && queue.size() < 5000; ++q) {
        const int* jn = d.nl.index(queue[q]);
        for (int j = 0; j < d.nl.countFluid[static_cast<std::size_t>(queue[q])]; ++j)
          if (!seen[static_cast<std::size_t>(jn[j])]) {
            seen[static_cast<std::size_t>(jn[j])] = 1;
            queue.push_back(jn[j]);
          }
      }
      return static_cast<long>(queue.size());
    };
    long fast = 0;
    for (const Vec3& v : P.v) fast += v.norm() > 0.5 ? 1 : 0;
    std::printf("  diag t %.3f dt %.2e  |v|>0.5: %ld\n", sv.time_s(), sv.dt_s(), fast);
    auto show = [&](std::size_t a) {
      double wmin = 1e9;
      for (int w = 0; w < d.nWalls; ++w)
        wmin = std::min(wmin, d.distanceToWall(static_cast<int>(a), w));
      const long cluster = clusterSize(a);
      std::printf(
          "    id %d v %.3f (%.3f %.3f %.3f) x %.1f y %.1f z %.1f mm  nbrs %d/%d  wall %.2f r0  "
          "surf %d  eta %.3g  p %.3g"
          "  bound %.2f ms  cluster %ld%s\n",
          P.id[a], P.v[a].norm(), P.v[a].x(), P.v[a].y(), P.v[a].z(), 1e3 * P.x[a].x(),
          1e3 * P.x[a].y(), 1e3 * P.x[a].z(), haveLists ? d.nl.countFluid[a] : -1,
          haveLists ? d.nl.count[a] : -1, wmin / r0, int(P.surface[a]), P.eta[a], P.p[a],
          1e3 * bound(a), cluster, cluster >= 5000 ? "+" : "");
    };
    if (track.empty())
      for (std::size_t q = 0; q < k; ++q) show(static_cast<std::size_t>(idx[q]));
    for (int id : track)
      for (std::size_t a = 0; a < P.size(); ++a)
        if (P.id[a] == id) show(a);
    std::fflush(stdout);
  };
  const LBoxResult r = runLBox(
      p,
      [&](const RunProgress& g) {
        if (verbose && g.time_s - last >= 0.1) {
          last = g.time_s;
          std::printf("  t %.3f s  steps %ld  dt %.2e  front %.1f mm  vmax %.3f m/s  wall %.1f s\n",
                      g.time_s, g.steps, g.dt_s, 1e3 * g.length_m, g.max_speed_m_s, g.wall_time_s);
          std::fflush(stdout);
        }
        return true;
      },
      diag);
  const SolverStats& s = r.stats;
  auto opt = [](const std::optional<double>& x) { return x ? *x : -1.0; };
  std::printf("particles %d  spacing %.3f mm  steps %ld  simulated %.3f s  wall %.2f s\n",
              r.particles, 1e3 * r.spacing_m, r.steps, r.simulated_time_s, r.wall_time_s);
  std::printf("levelling time step from %.2f s\n", opt(r.late_step_from_s));
  std::printf(
      "t200 %.3f s  t400 %.3f s  level-off %.2f s  H1 %.1f mm  H2 %.1f mm  PL %.3f  behind bars "
      "%.1f %%\n",
      opt(r.t200_s), opt(r.t400_s), opt(r.level_off_s), 1e3 * r.h1_m, 1e3 * r.h2_m, r.passing_ratio,
      r.behind_bars_pct);
  std::printf("history (every 0.5 s): time_s front_mm h1_mm h2_mm vmax_m_s\n");
  double nextPrint = 0.0;
  for (const LBoxSample& h : r.history) {
    if (h.time_s + 1e-9 < nextPrint) continue;
    nextPrint += 0.5;
    std::printf("  %.2f %.1f %.1f %.1f %.3f\n", h.time_s, 1e3 * h.front_m, 1e3 * h.h1_m,
                1e3 * h.h2_m, h.max_speed_m_s);
  }
  std::printf("particle-steps/s %.3g  time/step %.2f ms\n",
              static_cast<double>(r.particles) * static_cast<double>(r.steps) / s.total_s,
              1e3 * s.total_s / static_cast<double>(r.steps));
  std::printf(
      "split: neighbours %.1f s, corrections+rheology %.1f s, viscosity %.1f s, pressure %.1f s, "
      "rest %.1f s\n",
      s.neighbour_s, s.correction_s, s.viscosity_s, s.pressure_s, s.rest_s);
  std::printf("iterations/step: pressure %.1f, viscosity %.1f\n",
              static_cast<double>(s.pressure_iterations) / static_cast<double>(s.steps),
              static_cast<double>(s.viscosity_iterations) / static_cast<double>(s.steps));
  return 0;
}
