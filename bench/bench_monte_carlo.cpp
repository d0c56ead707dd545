// Monte Carlo throughput: the framework's "everything" group with the 6DOF, 400 samples per
// iteration on 1 and 2 threads; samples per second as a counter. Target: 20000 samples in
// under 20 s on this 2-core machine (1000 samples/s) and near-linear scaling. And the memory
// of a million-sample 2DOF run (below).
#include <benchmark/benchmark.h>
#include <unistd.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <numeric>
#include <string>

#include "lib/io/config.hpp"
#include "sim/monte_carlo.hpp"
#include "studies/mc_study.hpp"

#ifndef CALIBER_SOURCE_DIR
#define CALIBER_SOURCE_DIR "."
#endif

namespace {

using namespace caliber;

void BM_mc_everything_6dof(benchmark::State& state) {
  MonteCarloConfig mc =
      load_study_file(std::string(CALIBER_SOURCE_DIR) + "/studies/mc_everything.yaml");
  const MonteCarloRunner runner(load_example_config(), mc);
  std::vector<std::size_t> idx(400);
  std::iota(idx.begin(), idx.end(), 0);
  for (auto _ : state) {
    auto r = runner.run(idx, static_cast<int>(state.range(0)), nullptr);
    benchmark::DoNotOptimize(r);
  }
  state.counters["samples_per_s"] = benchmark::Counter(
      static_cast<double>(idx.size()) * state.iterations(), benchmark::Counter::kIsRate);
}

}  // namespace

BENCHMARK(BM_mc_everything_6dof)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

namespace {

// [MiB] a line of /proc/self/status ("VmHWM:", "VmRSS:").
double status_mib(const char* key) {
  std::ifstream in("/proc/self/status");
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind(key, 0) == 0) return std::stod(line.substr(std::strlen(key))) / 1024.0;
  }
  return NAN;
}

// Issue 13: a 10^6-sample 2DOF Monte Carlo of the example under the framework's "everything"
// group, written to samples.csv and summarised from it, in memory that does not grow with
// the sample count. Target: peak resident memory under 64 MiB. The peak is reset before the
// run (/proc/self/clear_refs, 5), so the counter is this run's, not an earlier benchmark's.
// About 3 minutes on this 2-core machine; run it alone:
//   build/bench/caliber_bench --benchmark_filter=mc_2dof_million
void BM_mc_2dof_million(benchmark::State& state) {
  MonteCarloConfig mc =
      load_study_file(std::string(CALIBER_SOURCE_DIR) + "/studies/mc_everything.yaml");
  mc.model = FlightModel::point_mass_2dof;
  mc.samples = static_cast<int>(state.range(0));
  const Config design = load_example_config();
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("caliber-bench-mc-" + std::to_string(getpid()));
  McRunSettings settings;
  settings.progress = false;
  double peak = 0.0, before = 0.0;
  for (auto _ : state) {
    std::ofstream("/proc/self/clear_refs") << "5";
    before = status_mib("VmRSS:");
    McRun run = run_monte_carlo_run(design, mc, settings, dir);
    benchmark::DoNotOptimize(run);
    peak = status_mib("VmHWM:");
  }
  std::filesystem::remove_all(dir);
  state.counters["peak_MiB"] = peak;
  state.counters["rss_before_MiB"] = before;
  state.counters["samples_per_s"] = benchmark::Counter(
      static_cast<double>(mc.samples) * state.iterations(), benchmark::Counter::kIsRate);
}

}  // namespace

BENCHMARK(BM_mc_2dof_million)
    ->Arg(1000000)
    ->Arg(20000)
    ->Iterations(1)
    ->Unit(benchmark::kSecond)
    ->UseRealTime();
