// A full optimization of the example (feasible variant: drag build-up, static margin <= 3.5)
// for each local solver: wall time and 2DOF evaluations. Target: under 1 s for any local solver.
#include <benchmark/benchmark.h>

#include "lib/io/config.hpp"
#include "optimize/design_problem.hpp"
#include "optimize/robust.hpp"
#include "optimize/solvers.hpp"
#include "studies/design_report.hpp"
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

// Issue 15's measure: the max-probability search of the example (the feasible variant above)
// with 2000 common 2DOF samples of the framework's robustness study, from the nominal optimum
// (solved once, outside the timing), as `caliber optimize` runs it on all cores. Target < 30 s
// on 2 cores.
void BM_robust_example_2000(benchmark::State& state) {
  Config c = load_example_config(
      {{"aerodynamics.cd", "build-up"}, {"requirements.static_margin_max", "3.5"}});
  c.monte_carlo = default_robustness_study(c);
  const DesignSolution nominal = solve_requirements(c, SolverKind::slsqp);
  c.optimization.objective = Objective::max_probability;
  c.optimization.samples = 2000;
  long candidates = 0;
  double p_nominal = 0.0, p_robust = 0.0;
  for (auto _ : state) {
    const ProbabilityProblem p(c);
    const RobustSolution r = solve_max_probability(p, nominal.result.point, SolverKind::cobyla, 0);
    candidates = r.search.evaluations;
    p_robust = r.estimate.all().estimate;
    benchmark::DoNotOptimize(r);
  }
  p_nominal = ProbabilityProblem(c).estimate(nominal.result.point, 0.02, 0).all().estimate;
  state.counters["candidates"] = static_cast<double>(candidates);
  state.counters["P_nominal"] = p_nominal;
  state.counters["P_robust"] = p_robust;
}

}  // namespace

BENCHMARK(BM_robust_example_2000)
    ->Unit(benchmark::kSecond)
    ->UseRealTime()
    ->Iterations(1)
    ->Repetitions(3)
    ->ReportAggregatesOnly(true);
BENCHMARK(BM_optimize_example_verified)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_optimize_slsqp)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_optimize_cobyla)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_optimize_ipopt)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_optimize_multistart)->Unit(benchmark::kMillisecond);
