// Flow-time surrogates (core): a fit on 200 rows (target < 1 s, all four outputs) and one
// prediction (target < 10 us, the four times with their sds), for the Gaussian process, the
// quadratic surface and the monotone table; and the Gaussian process's two prediction loops
// for four outputs of 200 rows at each vector width this processor runs.
//   build/bench/bench_surrogate --benchmark_min_time=2
#include <benchmark/benchmark.h>

#include <Eigen/Dense>
#include <cmath>
#include <vector>

#include "core/FlowTimeSurrogate.h"
#include "core/GaussianProcessKernels.h"
#include "core/Surrogate_GaussianProcess.h"
#include "core/Surrogate_Monotone1D.h"
#include "core/Surrogate_Quadratic.h"

namespace {

using namespace sccmix::core;

/// 10 viscosities x 4 densities x 5 yield stresses = 200 rows, every output, from a smooth law
/// with a little deterministic scatter (as an engine's table has).
CorrelationTable table200() {
  CorrelationTable t;
  t.name = "bench200";
  int i = 0;
  for (double rho : {2300.0, 2380.0, 2460.0, 2550.0})
    for (double tau : {5.0, 15.0, 25.0, 35.0, 50.0})
      for (int k = 0; k < 10; ++k, ++i) {
        const double eta = 6 + 8.0 * k / 9;
        const double s = 1 + 0.01 * std::sin(12.9898 * i);
        const double base = std::pow(eta, 0.8) * std::pow(rho / 2400, 1.5) * (1 + 0.01 * tau) * s;
        t.plastic_viscosity_pa_s.push_back(eta);
        t.density_rows_kg_m3.push_back(rho);
        t.yield_stress_rows_pa.push_back(tau);
        t.t500_s.push_back(0.35 * base);
        t.t200_s.push_back(0.04 * base);
        t.t400_s.push_back(0.11 * base);
        t.level_off_s.push_back(1.1 * base);
      }
  return t;
}

void BM_FitGaussianProcess200(benchmark::State& st) {
  const FlowTimeSamples s = samplesFromTables({table200()});
  for (auto _ : st) benchmark::DoNotOptimize(Surrogate_GaussianProcess(s));
}
BENCHMARK(BM_FitGaussianProcess200)->Unit(benchmark::kMillisecond);

void BM_FitQuadratic200(benchmark::State& st) {
  const FlowTimeSamples s = samplesFromTables({table200()});
  for (auto _ : st) benchmark::DoNotOptimize(Surrogate_Quadratic(s));
}
BENCHMARK(BM_FitQuadratic200)->Unit(benchmark::kMillisecond);

template <class S>
void predictLoop(benchmark::State& st, const S& s) {
  double eta = 7.1;
  for (auto _ : st) {
    benchmark::DoNotOptimize(s.predict(eta, 2410, 22));
    eta = eta < 13 ? eta + 0.013 : 7.1;
  }
}

void BM_PredictGaussianProcess200(benchmark::State& st) {
  predictLoop(st, Surrogate_GaussianProcess(samplesFromTables({table200()})));
}
BENCHMARK(BM_PredictGaussianProcess200)->Unit(benchmark::kMicrosecond);

void BM_PredictGaussianProcess200OneOutput(benchmark::State& st) {
  const Surrogate_GaussianProcess gp(samplesFromTables({table200()}));
  double eta = 7.1;
  for (auto _ : st) {
    benchmark::DoNotOptimize(gp.predictLog(0, {eta, 2410, 22}));
    eta = eta < 13 ? eta + 0.013 : 7.1;
  }
}
BENCHMARK(BM_PredictGaussianProcess200OneOutput)->Unit(benchmark::kMicrosecond);

void BM_PredictQuadratic200(benchmark::State& st) {
  predictLoop(st, Surrogate_Quadratic(samplesFromTables({table200()})));
}
BENCHMARK(BM_PredictQuadratic200)->Unit(benchmark::kMicrosecond);

void BM_PredictMonotoneThesis(benchmark::State& st) {
  predictLoop(st, Surrogate_Monotone1D(thesisMix4Table()));
}
BENCHMARK(BM_PredictMonotoneThesis)->Unit(benchmark::kMicrosecond);

void BM_PredictGaussianProcessThesis(benchmark::State& st) {
  predictLoop(st, Surrogate_GaussianProcess(samplesFromTables({thesisMix4Table()})));
}
BENCHMARK(BM_PredictGaussianProcessThesis)->Unit(benchmark::kMicrosecond);

/// Four outputs' kernel vectors (3 inputs) and |L^-1 k|^2 on 200 rows at the width given.
void BM_GpKernels200FourOutputs(benchmark::State& st) {
  const auto simd = static_cast<GpSimd>(st.range(0));
  if (!runsGpSimd(simd)) {
    st.SkipWithError("this processor does not run this width");
    return;
  }
  st.SetLabel(gpSimdName(simd));
  constexpr Eigen::Index n = 200;
  const Eigen::MatrixXd Zw = Eigen::MatrixXd::Random(n, 3).array() + 1;
  std::vector<LowerTriangularPanels> panels;
  for (int k = 0; k < kFlowOutputs; ++k) panels.emplace_back(Eigen::MatrixXd::Random(n, n));
  std::vector<double> kernel(n);
  double zw[3] = {0.4, 1.1, 0.7};
  for (auto _ : st) {
    for (const LowerTriangularPanels& p : panels) {
      matern52Vector(Zw.data(), n, 3, zw, kernel.data(), simd);
      benchmark::DoNotOptimize(p.squaredNormOfProduct(kernel.data(), simd));
    }
    zw[0] = zw[0] < 1.9 ? zw[0] + 0.001 : 0.4;
  }
}
BENCHMARK(BM_GpKernels200FourOutputs)
    ->Arg(static_cast<int>(GpSimd::Width2))
    ->Arg(static_cast<int>(GpSimd::Avx2))
    ->Arg(static_cast<int>(GpSimd::Avx512))
    ->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
