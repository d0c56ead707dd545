// A full optimization of the example (feasible variant: drag build-up, static margin <= 3.5)
// for each local solver: wall time and 2DOF evaluations. Target: under 1 s for any local solver.
#include <benchmark/benchmark.h>

#include "lib/io/config.hpp"
#include "optimize/design_problem.hpp"
#include "optimize/solvers.hpp"
#include "studies/design_study.hpp"

namespace {

using namespace caliber;

void run(benchmark::State& state, SolverKind solver) {
  const Config c = load_example_config(
      {{"aerodynamics.cd", "build-up"}, {"requirements.static_margin_max", "3.5"}});
  long evaluations = 0;
  for (auto _ : state) {
    const DesignProblem p(c);
    const SolverResult r = solve_design(p, solver);
    evaluations = r.evaluations;
    benchmark::DoNotOptimize(r);
  }
  state.counters["flights"] = static_cast<double>(evaluations);
}

void BM_optimize_slsqp(benchmark::State& s) { run(s, SolverKind::slsqp); }
void BM_optimize_cobyla(benchmark::State& s) { run(s, SolverKind::cobyla); }
void BM_optimize_ipopt(benchmark::State& s) { run(s, SolverKind::ipopt); }
void BM_optimize_multistart(benchmark::State& s) { run(s, SolverKind::multistart); }

// Issue 11's measure: one `caliber optimize` of the built-in example as the command runs it
// (SLSQP, the least-violation phases when needed, the 6DOF verification loop). Target < 0.5 s.
void BM_optimize_example_verified(benchmark::State& state) {
  const Config c = load_example_config();
  for (auto _ : state) {
    const OptimizeStudy s = compute_optimize_study(c, true);
    benchmark::DoNotOptimize(s);
  }
}

}  // namespace

BENCHMARK(BM_optimize_example_verified)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_optimize_slsqp)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_optimize_cobyla)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_optimize_ipopt)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_optimize_multistart)->Unit(benchmark::kMillisecond);
