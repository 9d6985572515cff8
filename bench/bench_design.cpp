// Speed of the design search (issue 3): one design of 4 mixes < 100 ms, the
// 5-grade mix table (35, 45, 60, 80, 100 MPa, 4 mixes each) < 1 s.
//   build-core/bench/bench_design --benchmark_min_time=1
#include <benchmark/benchmark.h>

#include <map>

#include "core/DesignSearch.h"
#include "tests/core/GradeJson.h"
#include "tests/core/TestMixes.h"

namespace {

core::Recipe referenceMix(const std::string& id) {
  static const std::map<std::string, std::vector<std::pair<std::string, double>>> kMixes = {
      {"mix1",
       {{"cement", 210},
        {"ggbs", 151.3},
        {"limestone_powder", 232},
        {"sand", 713.6},
        {"coarse_aggregate", 839.3},
        {"water", 203.3},
        {"superplasticiser", 1.83}}},
      {"mix2",
       {{"cement", 230},
        {"ggbs", 151.9},
        {"limestone_powder", 210.3},
        {"sand", 716.4},
        {"coarse_aggregate", 842.6},
        {"water", 210.3},
        {"superplasticiser", 4.21}}},
      {"mix3",
       {{"cement", 294},
        {"ggbs", 98},
        {"limestone_powder", 176},
        {"sand", 732.6},
        {"coarse_aggregate", 896.3},
        {"water", 196},
        {"superplasticiser", 3.92}}},
      {"mix4",
       {{"cement", 500},
        {"micro_silica", 75},
        {"limestone_powder", 200},
        {"sand", 700},
        {"coarse_aggregate", 833},
        {"water", 138},
        {"superplasticiser", 19.32}}},
      {"mix5",
       {{"cement", 500},
        {"micro_silica", 75},
        {"limestone_powder", 105},
        {"sand", 660},
        {"coarse_aggregate", 990},
        {"water", 133.5},
        {"superplasticiser", 16.02}}}};
  return testmix::makeRecipe(kMixes.at(id));
}

core::DesignRequest request(const std::vector<core::Grade>& grades, const std::string& id) {
  core::DesignRequest rq;
  rq.grade = core::findGrade(grades, id);
  rq.materials = testmix::thesisLibrary();
  rq.reference_mix = referenceMix(rq.grade.reference_mix);
  rq.count = 4;
  return rq;
}

void BM_DesignGrade60FourMixes(benchmark::State& state) {
  const auto grades = testmix::dataGrades();
  const auto rq = request(grades, "60");
  for (auto _ : state) {
    auto r = core::designMixes(rq);
    if (r.mixes.size() != 4) state.SkipWithError("grade 60: fewer than 4 mixes");
    benchmark::DoNotOptimize(r);
  }
}
BENCHMARK(BM_DesignGrade60FourMixes)->Unit(benchmark::kMillisecond);

void BM_MixTableFiveGrades(benchmark::State& state) {
  const auto grades = testmix::dataGrades();
  std::vector<core::DesignRequest> rqs;
  for (const char* id : {"35", "45", "60", "80", "100"}) rqs.push_back(request(grades, id));
  for (auto _ : state) {
    for (const auto& rq : rqs) {
      auto r = core::designMixes(rq);
      if (r.mixes.size() != 4) state.SkipWithError("a grade gave fewer than 4 mixes");
      benchmark::DoNotOptimize(r);
    }
  }
}
BENCHMARK(BM_MixTableFiveGrades)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
