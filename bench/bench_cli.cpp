// Speed of the sccmix commands end to end (process start, data
// files, project database, design search, output), on the built executable:
//   build/bench/bench_cli --benchmark_min_time=2
// Targets: the whole 5-grade table under 1 s; one design of
// 4 mixes under 100 ms (the core alone: bench_design).
#include <benchmark/benchmark.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <string>

namespace {

std::string dbPath() {
  static const std::string p = "/tmp/sccmix_bench_cli_" + std::to_string(::getpid()) + ".db";
  return p;
}

void runCommand(benchmark::State& state, const std::string& args) {
  const std::string cmd = "SCCMIX_DATA_DIR='" SCCMIX_DATA_DIR "' SCCMIX_DB='" + dbPath() +
                          "' '" SCCMIX_EXE "' " + args + " > /dev/null";
  for (auto _ : state) {
    const int status = std::system(cmd.c_str());
    if (status != 0) {
      state.SkipWithError(("failed: " + cmd).c_str());
      break;
    }
  }
}

void BM_MixTableFiveGrades(benchmark::State& state) {
  runCommand(state, "mix-table --grades 35,45,60,80,100");
}
BENCHMARK(BM_MixTableFiveGrades)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_MixTableFiveGradesJson(benchmark::State& state) {
  runCommand(state, "mix-table --grades 35,45,60,80,100 --format json");
}
BENCHMARK(BM_MixTableFiveGradesJson)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_DesignGrade60FourMixes(benchmark::State& state) {
  // Stores the design in the database each time (one transaction).
  runCommand(state, "design --grade 60 --count 4 --json");
}
BENCHMARK(BM_DesignGrade60FourMixes)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_ProportionWorkedExample(benchmark::State& state) {
  runCommand(state, "proportion --paste-viscosity 0.40 --json");
}
BENCHMARK(BM_ProportionWorkedExample)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_VersionOnly(benchmark::State& state) {  // process start-up, for reference
  runCommand(state, "--version");
}
BENCHMARK(BM_VersionOnly)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  for (const char* s : {"", "-wal", "-shm"}) std::remove((dbPath() + s).c_str());
  return 0;
}
