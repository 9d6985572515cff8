// Time per step of the slump scene against the particle count (short runs).
// usage: sccmix_bench_scaling [until_s=0.03] [N ...]   (default N: 10000 23581 50000 100000)
#include <omp.h>

#include <cstdio>
#include <cstdlib>
#include <vector>

#include "sim/scenes/SlumpFlowScene.h"

using namespace sccmix::sim;

int main(int argc, char** argv) {
  const double until = argc > 1 ? std::atof(argv[1]) : 0.03;
  std::vector<int> counts;
  for (int i = 2; i < argc; ++i) counts.push_back(std::atoi(argv[i]));
  if (counts.empty()) counts = {10000, 23581, 50000, 100000};
  std::printf("threads %d; slump scene, lattice, from rest (settle 0.02 s), %.3f s of lifting\n",
              omp_get_max_threads(), until);
  std::printf("%10s %8s %12s %12s %12s %12s %12s %14s\n", "particles", "steps", "ms/step",
              "neigh ms", "visc ms", "press ms", "ppe it/step", "particle-st/s");
  for (int n : counts) {
    SlumpFlowParams p;
    p.particles = n;
    p.generation = "lattice";
    p.run.settle_s = 0.02;
    p.run.until_s = until;
    const SlumpFlowResult r = runSlumpFlow(p);
    const SolverStats& s = r.stats;
    const double st = static_cast<double>(s.steps);
    std::printf("%10d %8ld %12.1f %12.1f %12.1f %12.1f %12.1f %14.3g\n", r.particles, s.steps,
                1e3 * s.total_s / st, 1e3 * s.neighbour_s / st, 1e3 * s.viscosity_s / st,
                1e3 * s.pressure_s / st, static_cast<double>(s.pressure_iterations) / st,
                r.particles * st / s.total_s);
    std::fflush(stdout);
  }
  return 0;
}
