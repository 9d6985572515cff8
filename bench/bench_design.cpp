// Speed of the design search: one design of 4 mixes < 100 ms, the
// 5-grade mix table (35, 45, 60, 80, 100 MPa, 4 mixes each) < 1 s.
//   build/bench/bench_design --benchmark_min_time=1
#include <benchmark/benchmark.h>

#include "AppContext.h"
#include "RecipeFile.h"
#include "core/DesignSearch.h"
#include "tests/app/GradeJson.h"
#include "tests/core/TestMixes.h"

namespace {

/// A reference mix of data/mixes, read by the app's own reader (as `sccmix design` does).
sccmix::core::Recipe referenceMix(const std::string& id) {
  static const sccmix::app::AppContext ctx(sccmix::app::GlobalOptions{SCCMIX_DATA_DIR, "", true});
  return sccmix::app::loadRecipe(id, ctx);
}

sccmix::core::DesignRequest request(const std::vector<sccmix::core::Grade>& grades,
                                    const std::string& id) {
  sccmix::core::DesignRequest rq;
  rq.grade = sccmix::core::findGrade(grades, id);
  rq.materials = testmix::thesisLibrary();
  rq.reference_mix = referenceMix(rq.grade.reference_mix);
  rq.count = 4;
  return rq;
}

void BM_DesignGrade60FourMixes(benchmark::State& state) {
  const auto grades = testmix::dataGrades();
  const auto rq = request(grades, "60");
  for (auto _ : state) {
    auto r = sccmix::core::designMixes(rq);
    if (r.mixes.size() != 4) state.SkipWithError("grade 60: fewer than 4 mixes");
    benchmark::DoNotOptimize(r);
  }
}
BENCHMARK(BM_DesignGrade60FourMixes)->Unit(benchmark::kMillisecond);

void BM_MixTableFiveGrades(benchmark::State& state) {
  const auto grades = testmix::dataGrades();
  std::vector<sccmix::core::DesignRequest> rqs;
  for (const char* id : {"35", "45", "60", "80", "100"}) rqs.push_back(request(grades, id));
  for (auto _ : state) {
    for (const auto& rq : rqs) {
      auto r = sccmix::core::designMixes(rq);
      if (r.mixes.size() != 4) state.SkipWithError("a grade gave fewer than 4 mixes");
      benchmark::DoNotOptimize(r);
    }
  }
}
BENCHMARK(BM_MixTableFiveGrades)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
