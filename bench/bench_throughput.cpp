// The engine's throughput and its distance to the machine's memory bandwidth (not a test;
// prints two markdown tables).
// usage: bench_throughput [window_s=0.3] [box_steps=30] [threads=1,2]
//
// Scenes: the slump (Mix 4, the scene's default 23,581 particles asked, lattice), the L-box
// (3 bars, the scene's default resolution) and a periodic box (a Taylor-Green vortex in a fully
// periodic 32^3 lattice: no wall, no free surface). The slump and the L-box run window_s of
// flow from the start of the test, the box box_steps steps; each at every thread count.
//
// Throughput: particle-steps per second of the step's phases (SolverStats::total_s), per core
// (divided by the threads), with the iterations per step of both solves and the phase split.
//
// Bandwidth: halfway through the run, the pressure and the viscous operators of that step
// (PressureSolver_ShaoLo2003::applyOperator, ViscositySolver::applyOperator: the rows the CG
// applies) are applied kApplies times; their bytes are the least one application has to move:
// per entry the column index and the weight F (8 bytes), per row its start and count (12), the
// diagonal (8, a 3x3 block of 72 for the viscous rows), sqrt(eta) (8, viscous), x read and y
// written (8 + 8 per unknown), the Dirichlet flag (1, pressure). A STREAM triad a = b + s c over
// three arrays of the same total bytes runs right after on the same threads. The ratio of the
// two rates says how far the operator is from streaming its data at the machine's speed (1:
// at the limit).
#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <sstream>
#include <string>
#include <vector>

#include "sim/scenes/LBoxScene.h"
#include "sim/scenes/SlumpFlowScene.h"

using namespace sccmix::sim;

namespace {
using Clock = std::chrono::steady_clock;
constexpr int kApplies = 20;         // applications of each operator (best taken)
constexpr int kTriadRepeats = 20;    // triads (best taken, as STREAM does)
constexpr int kBoxPerSide = 32;      // periodic box: particles per side
constexpr double kBoxSide_m = 0.1;   // its side
constexpr double kBoxSpeed_m_s = 1;  // the vortex's speed amplitude
constexpr double kBytesPerGB = 1e9;
// The least bytes of one operator application (see the header): per fluid entry, per row.
constexpr double kEntryBytes = 4 + 4;                  // column index, weight F
constexpr double kRowIndexBytes = 8 + 4;               // the row's start and fluid count
constexpr double kPressureRowBytes = 1 + 8 + 8 + 8;    // Dirichlet flag, diagonal, x, y
constexpr double kViscousRowBytes = 72 + 8 + 24 + 24;  // 3x3 diagonal block, sqrt(eta), x, y

double since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

struct Bandwidth {
  double bytes = 0;       ///< least bytes of one application
  double op_gb_s = 0;     ///< bytes / best application time
  double triad_gb_s = 0;  ///< STREAM triad over the same bytes
};

/// Best time of kTriadRepeats triads a = b + s c over arrays of bytes / 3 each, GB/s.
double triadGbPerS(double bytes) {
  const std::size_t n = std::max<std::size_t>(1, static_cast<std::size_t>(bytes / 24.0));
  std::vector<double> a(n, 0.0), b(n, 1.0), c(n, 2.0);
  const double s = 3.0;
  double best = 1e300;
  for (int r = 0; r < kTriadRepeats; ++r) {
    const auto t0 = Clock::now();
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i) a[i] = b[i] + s * c[i];
    best = std::min(best, since(t0));
  }
  if (a[n / 2] != 7.0) std::fprintf(stderr, "triad: wrong result\n");
  return 24.0 * static_cast<double>(n) / best / kBytesPerGB;
}

/// Best time of kApplies applications of `apply` (y = A x), GB/s of `bytes` each.
double applyGbPerS(
    const std::function<void(const std::vector<double>&, std::vector<double>&)>& apply,
    std::size_t unknowns, double bytes) {
  std::vector<double> x(unknowns), y(unknowns);
  for (std::size_t i = 0; i < unknowns; ++i) x[i] = std::sin(0.001 * static_cast<double>(i));
  double best = 1e300;
  for (int r = 0; r < kApplies; ++r) {
    const auto t0 = Clock::now();
    apply(x, y);
    best = std::min(best, since(t0));
  }
  return bytes / best / kBytesPerGB;
}

struct OperatorFigures {
  Bandwidth pressure, viscous;
  bool measured = false;
};

/// Measures both operators of the solver's last step.
OperatorFigures measureOperators(const Solver& sv) {
  OperatorFigures f;
  const StepData& d = sv.stepData();
  const NeighbourLists& nl = d.nl;
  const std::vector<std::uint8_t>& dir = sv.pressureSolver().dirichlet();
  const std::size_t n = static_cast<std::size_t>(d.nF);
  double pBytes = 0, vBytes = 0;
  for (std::size_t a = 0; a < n; ++a) {
    const double entries = kEntryBytes * nl.countFluid[a];
    pBytes += kPressureRowBytes + (dir[a] ? 0.0 : kRowIndexBytes + entries);
    vBytes += kRowIndexBytes + kViscousRowBytes + entries;
  }
  f.pressure.bytes = pBytes;
  f.pressure.op_gb_s =
      applyGbPerS([&](const std::vector<double>& x,
                      std::vector<double>& y) { sv.pressureSolver().applyOperator(d, x, y); },
                  n, pBytes);
  f.pressure.triad_gb_s = triadGbPerS(pBytes);
  f.measured = true;
  {  // whether the method has an operator (explicit: none); freed before the timed arrays
    std::vector<double> probe(3 * n, 0.0), out;
    if (!sv.viscositySolver().applyOperator(probe, out)) return f;
  }
  f.viscous.bytes = vBytes;
  f.viscous.op_gb_s =
      applyGbPerS([&](const std::vector<double>& x,
                      std::vector<double>& y) { sv.viscositySolver().applyOperator(x, y); },
                  3 * n, vBytes);
  f.viscous.triad_gb_s = triadGbPerS(vBytes);
  return f;
}

struct RunFigures {
  std::string scene;
  int threads = 0;
  int particles = 0;
  SolverStats stats;
  OperatorFigures ops;
};

/// A snapshot callback that measures the operators once, at the first step at or after t_s.
SnapshotCallback measureAt(double t_s, OperatorFigures& out) {
  return [t_s, &out](const Solver& sv, long) {
    if (!out.measured && sv.time_s() >= t_s) out = measureOperators(sv);
  };
}

/// window_s of a scene's flow, run by run(params, snapshot) -> its result, the operators
/// measured halfway.
template <class Params, class Run>
RunFigures runWindow(const char* scene, Params p, double window_s, const Run& run) {
  p.run.until_s = window_s;
  RunFigures f{scene, omp_get_max_threads(), 0, {}, {}};
  const auto r = run(p, measureAt(0.5 * window_s, f.ops));
  f.particles = r.particles;
  f.stats = r.stats;
  return f;
}

RunFigures runSlump(double window_s) {
  return runWindow("slump (Mix 4)", SlumpFlowParams{}, window_s,
                   [](const SlumpFlowParams& p, const SnapshotCallback& snap) {
                     return runSlumpFlow(p, {}, snap);
                   });
}

RunFigures runLBoxWindow(double window_s) {
  LBoxParams p;
  p.bars = 3;
  return runWindow(
      "L-box (3 bars)", p, window_s,
      [](const LBoxParams& q, const SnapshotCallback& snap) { return runLBox(q, {}, snap); });
}

/// A fully periodic box with a Taylor-Green vortex (as tests/sim/test_taylor_green.cpp).
RunFigures runPeriodicBox(int steps) {
  const double L = kBoxSide_m, s = L / kBoxPerSide, k = 2 * M_PI / L;
  SolverParams p;
  p.density_kg_m3 = 1000;
  p.plastic_viscosity_pa_s = 10.0;
  p.spacing_m = s;
  p.gravity_m_s2 = Vec3::Zero();
  p.dt_max_s = 1e-4;
  for (int a = 0; a < 3; ++a) p.domain.periodic[a] = true;
  p.domain.hi = Vec3(L, L, L);
  Particles P;
  const std::size_t N = static_cast<std::size_t>(kBoxPerSide) * kBoxPerSide * kBoxPerSide;
  P.resize(N);
  std::size_t i = 0;
  for (int z = 0; z < kBoxPerSide; ++z)
    for (int y = 0; y < kBoxPerSide; ++y)
      for (int x = 0; x < kBoxPerSide; ++x, ++i) {
        P.x[i] = s * Vec3(x + 0.5, y + 0.5, z + 0.5);
        P.id[i] = static_cast<int>(i);
        const Vec3& q = P.x[i];
        P.v[i] = kBoxSpeed_m_s *
                 Vec3(std::sin(k * q.x()) * std::cos(k * q.y()) * std::cos(k * q.z()),
                      -std::cos(k * q.x()) * std::sin(k * q.y()) * std::cos(k * q.z()), 0.0);
      }
  P.volume_m3 = s * s * s;
  Solver solver(p, std::move(P), {});
  RunFigures f{"periodic box", omp_get_max_threads(), static_cast<int>(N), {}, {}};
  for (int st = 0; st < steps; ++st) {
    solver.step();
    if (st == steps / 2) f.ops = measureOperators(solver);
  }
  f.stats = solver.stats();
  return f;
}

void printThroughput(const std::vector<RunFigures>& runs) {
  std::printf(
      "| scene | threads | particles | steps | step time, s | ms/step | particle-steps/s per core "
      "| speed-up | PPE it/step | viscous it/step | neighbours / corrections + rheology / "
      "viscosity / pressure / rest |\n|---|---|---|---|---|---|---|---|---|---|---|\n");
  for (const RunFigures& r : runs) {
    const SolverStats& s = r.stats;
    const double steps = static_cast<double>(s.steps);
    const double perCore = r.particles * steps / s.total_s / r.threads;
    double oneThread = 0;
    for (const RunFigures& q : runs)
      if (q.scene == r.scene && q.threads == 1) oneThread = q.stats.total_s / q.stats.steps;
    const double speedUp = oneThread > 0 ? oneThread / (s.total_s / steps) : 0.0;
    auto pct = [&](double t) { return static_cast<int>(std::lround(100.0 * t / s.total_s)); };
    std::printf(
        "| %s | %d | %d | %ld | %.2f | %.1f | %.3g | %.2f | %.1f | %.1f | %d / %d / %d / %d / %d "
        "%% |\n",
        r.scene.c_str(), r.threads, r.particles, s.steps, s.total_s, 1e3 * s.total_s / steps,
        perCore, speedUp, s.pressure_iterations / steps, s.viscosity_iterations / steps,
        pct(s.neighbour_s), pct(s.correction_s), pct(s.viscosity_s), pct(s.pressure_s),
        pct(s.rest_s));
  }
}

void printBandwidth(const std::vector<RunFigures>& runs) {
  std::printf(
      "\n| scene | threads | operator | MB per application | GB/s | triad GB/s (same bytes) | "
      "ratio |\n|---|---|---|---|---|---|---|\n");
  for (const RunFigures& r : runs) {
    if (!r.ops.measured) continue;
    for (const auto& [name, b] : {std::pair<const char*, Bandwidth>{"pressure", r.ops.pressure},
                                  {"viscous", r.ops.viscous}}) {
      if (b.bytes == 0) continue;  // not measured (a method without an operator)
      std::printf("| %s | %d | %s | %.1f | %.2f | %.2f | %.2f |\n", r.scene.c_str(), r.threads,
                  name, b.bytes / 1e6, b.op_gb_s, b.triad_gb_s, b.op_gb_s / b.triad_gb_s);
    }
  }
}
}  // namespace

int main(int argc, char** argv) {
  const double window_s = argc > 1 ? std::atof(argv[1]) : 0.3;
  const int boxSteps = argc > 2 ? std::atoi(argv[2]) : 30;
  std::vector<int> threads;
  std::stringstream list(argc > 3 ? argv[3] : "1,2");
  for (std::string t; std::getline(list, t, ',');) threads.push_back(std::atoi(t.c_str()));
  if (!(window_s > 0) || boxSteps < 2 || threads.empty()) {
    std::fprintf(stderr, "usage: bench_throughput [window_s > 0] [box_steps >= 2] [threads=1,2]\n");
    return 2;
  }
  std::vector<RunFigures> runs;
  for (int t : threads) {
    omp_set_num_threads(t);
    runs.push_back(runSlump(window_s));
    runs.push_back(runLBoxWindow(window_s));
    runs.push_back(runPeriodicBox(boxSteps));
  }
  std::stable_sort(runs.begin(), runs.end(),
                   [](const RunFigures& a, const RunFigures& b) { return a.scene < b.scene; });
  std::printf("window %.3g s of flow (slump, L-box), %d steps (box)\n\n", window_s, boxSteps);
  printThroughput(runs);
  printBandwidth(runs);
  return 0;
}
