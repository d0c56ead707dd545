// The catalog search of the example over every motor of the shipped catalog that fits its
// 5 in body (each optimized for empty mass and fin size, the best re-checked with the 6DOF
// loop), on 1 and 2 threads. Target (issue 14): under 5 s on 2 cores.
#include <benchmark/benchmark.h>

#include "lib/io/config.hpp"
#include "studies/catalog_study.hpp"

namespace {

using namespace caliber;

void BM_catalog_search(benchmark::State& state) {
  const Config c = load_example_config({{"motor.catalog.top", "1"}});
  std::size_t fitted = 0;
  for (auto _ : state) {
    const CatalogStudy s = compute_catalog_study(c, static_cast<int>(state.range(0)));
    fitted = s.ranked.size();
    benchmark::DoNotOptimize(s);
  }
  state.counters["motors"] = static_cast<double>(fitted);
}

}  // namespace

BENCHMARK(BM_catalog_search)->Arg(1)->Arg(2)->Unit(benchmark::kSecond)->UseRealTime();
