// The max-probability objective (issue 15, optimize/robust.hpp): the sample-average estimator,
// its logistic surrogate and the staged solver on one-variable problems whose probability is
// known in closed form, bit-identical results for 1 and 2 threads, the in-loop count against
// `caliber mc`'s own grading of the same samples, and the robust design of the second rocket
// against its nominal optimum in a fresh Monte Carlo with another seed.
#include <catch2/catch.hpp>
#include <cmath>
#include <nlohmann/json.hpp>
#include <numeric>
#include <string>
#include <vector>

#include "lib/core/errors.hpp"
#include "lib/core/random.hpp"
#include "lib/io/config.hpp"
#include "optimize/robust.hpp"
#include "optimize/solvers.hpp"
#include "studies/design_report.hpp"
#include "studies/design_study.hpp"
#include "studies/mc_study.hpp"

using namespace caliber;
using Catch::Contains;

namespace {

const std::string kSecond =
    std::string(CALIBER_SOURCE_DIR) + "/tests/data/design/second_rocket.yaml";

double phi(double x) { return 0.5 * std::erfc(-x / std::sqrt(2.0)); }

// A one-variable toy: the apogee a_i(x) of sample i in a band [lo, hi], x = 2500 + 1000 z over
// z in [0, 1]; margins (a - lo)/tol and (hi - a)/tol with tol the band's half width.
struct Toy {
  double lo = 0.0, hi = 0.0;
  bool lognormal = false;
  double spread = 0.0;    // s [m] of the normal error; sigma of the lognormal factor
  std::vector<double> z;  // the common standard normal draws
  static double x_of(double u) { return 2500.0 + 1000.0 * u; }
  double apogee(std::size_t i, double x) const {
    return lognormal ? x * std::exp(spread * z[i]) : x + spread * z[i];
  }
  double exact(double x) const {
    if (lognormal) return phi(std::log(hi / x) / spread) - phi(std::log(lo / x) / spread);
    return phi((hi - x) / spread) - phi((lo - x) / spread);
  }
  SampleMargins margins(double x) const {
    const double tol = 0.5 * (hi - lo);
    return [this, x, tol](std::size_t i, double* m) {
      const double a = apogee(i, x);
      m[0] = (a - lo) / tol;
      m[1] = (hi - a) / tol;
      return true;
    };
  }
};

Toy make_toy(double lo, double hi, bool lognormal, double spread, std::size_t n) {
  Toy t{lo, hi, lognormal, spread, {}};
  for (std::size_t i = 0; i < n; ++i) t.z.push_back(SampleRandom(11, i).normal());
  return t;
}

const MarginLayout kBand{{0, 0}, 1};

double solve_toy(const Toy& t, double start) {
  ProbabilitySearchOptions o;
  o.max_evaluations = 200;
  const SmoothProbability p = [&](const std::vector<double>& z, double width) {
    return estimate_probability(t.margins(Toy::x_of(z[0])), kBand, t.z.size(), width, 2).smooth;
  };
  const ProbabilitySearchResult r = maximize_probability(p, 0, {}, {start}, o);
  return Toy::x_of(r.z[0]);
}

// The second rocket with the framework's robustness study (studies/design_report.hpp) as its
// monte_carlo section, flown with the 2DOF and `samples` common samples.
Config second_with_study(int samples) {
  Config c = load_config_file(kSecond);
  MonteCarloConfig mc = default_robustness_study(c);
  mc.model = FlightModel::point_mass_2dof;
  c.monte_carlo = mc;
  c.optimization.objective = Objective::max_probability;
  c.optimization.samples = samples;
  return c;
}

// P(all requirements) of a design in a fresh 2DOF Monte Carlo: `caliber mc`'s own summary.
Probability fresh_probability(const Config& design, MonteCarloConfig study, std::uint64_t seed,
                              int samples) {
  study.seed = seed;
  study.samples = samples;
  study.model = FlightModel::point_mass_2dof;
  const MonteCarloRunner runner(design, study);
  std::vector<std::size_t> idx(static_cast<std::size_t>(samples));
  std::iota(idx.begin(), idx.end(), std::size_t{0});
  const McSummary m =
      summarise_monte_carlo(design, study, runner.input_names(), runner.run(idx, 2, {}));
  // "all requirements together" follows the requirements (McRequirements order).
  return m.probabilities[McRequirements(design.requirements).size()].probability;
}

}  // namespace

TEST_CASE("robust: the sample average and its surrogate agree with the closed form", "[robust]") {
  // Reference: a = x + e, e ~ N(0, 100 m), band 3000 +- 100 m: P(x) = Phi((3100 - x)/s) -
  // Phi((2900 - x)/s) = 0.6827 at x = 3000. With 20000 samples the count's standard error is
  // 0.0033: 4 standard errors (0.013) bound it.
  const Toy t = make_toy(2900, 3100, false, 100, 20000);
  const ProbabilityEstimate e = estimate_probability(t.margins(3000), kBand, t.z.size(), 0.02, 2);
  CHECK(e.samples == 20000);
  CHECK(e.met_all == e.met[0]);
  CHECK(std::abs(e.all().estimate - t.exact(3000)) < 0.013);
  // The surrogate tends to the count as the width shrinks: a logistic of width w blurs each
  // edge by ~w tolerances, here 2 m of the 100 m band: the density there (0.24/100 per m) times
  // the blur keeps them within 0.005.
  CHECK(std::abs(e.smooth - e.all().estimate) < 0.005);
  // At the widest stage the blur is 30 m: the surrogate is far lower (the product of two
  // logistics is below 1 even inside the band).
  const ProbabilityEstimate wide = estimate_probability(t.margins(3000), kBand, t.z.size(), 0.3, 2);
  CHECK(wide.smooth < e.smooth - 0.05);
}

TEST_CASE("robust: the solver finds the closed-form optimum of a band", "[robust]") {
  SECTION("normal error: the band's centre") {
    // Reference: P(x) = Phi((3100 - x)/s) - Phi((2900 - x)/s) is symmetric about 3000 and
    // maximal there. 200000 common samples: the sample-average optimum moves by about
    // s / sqrt(N) = 0.2 m; 1e-3 relative is 3 m.
    const Toy t = make_toy(2900, 3100, false, 100, 200000);
    const double x = solve_toy(t, 0.1);
    CHECK(std::abs(x - 3000.0) / 3000.0 < 1e-3);
  }
  SECTION("lognormal error: off the centre, at sqrt(lo hi)") {
    // Reference: a = x exp(sigma Z): P(x) = Phi(ln(hi/x)/sigma) - Phi(ln(lo/x)/sigma);
    // dP/dx = 0 where phi(ln(hi/x)/sigma) = phi(ln(lo/x)/sigma), i.e. x* = sqrt(lo hi) =
    // 2958.04 m for the band 2500 to 3500 m, 1.4 % below the centre (so aiming at the centre
    // fails the 1e-3 check). sigma = 0.1: spread ~300 m, sampling moves the optimum ~1 m.
    const Toy t = make_toy(2500, 3500, true, 0.1, 200000);
    const double best = std::sqrt(2500.0 * 3500.0);
    const double x = solve_toy(t, 0.9);
    CHECK(std::abs(x - best) / best < 1e-3);
    CHECK(std::abs(3000.0 - best) / best > 1e-2);
    // And it is the maximum of the closed form: 1 m either side is lower.
    CHECK(t.exact(best) > t.exact(best + 1.0));
    CHECK(t.exact(best) > t.exact(best - 1.0));
  }
}

TEST_CASE("robust: the multistart reaches the optimum from a start on the bound", "[robust]") {
  // The lognormal toy above (x* = sqrt(lo hi)) from z = 0 (x = 2500 m, P = 0.5 there): the
  // first stage also starts from 4 Halton points, the best goes on. (Observed: the sample
  // optimum of the 200000 draws is 1 m below x*, the solver ends 0.4 m from it.)
  const Toy t = make_toy(2500, 3500, true, 0.1, 200000);
  ProbabilitySearchOptions o;
  o.max_evaluations = 200;
  o.multistart = 4;
  const SmoothProbability p = [&](const std::vector<double>& z, double width) {
    return estimate_probability(t.margins(Toy::x_of(z[0])), kBand, t.z.size(), width, 2).smooth;
  };
  const ProbabilitySearchResult r = maximize_probability(p, 0, {}, {0.0}, o);
  const double best = std::sqrt(2500.0 * 3500.0);
  CHECK(std::abs(Toy::x_of(r.z[0]) - best) / best < 1e-3);
  CHECK_THAT(r.solver, Contains("first from 5 starts"));
}

TEST_CASE("robust: estimates are bit-identical for 1 and 2 threads", "[robust]") {
  const Toy t = make_toy(2500, 3500, true, 0.1, 50001);
  const ProbabilityEstimate a = estimate_probability(t.margins(2950), kBand, t.z.size(), 0.05, 1);
  const ProbabilityEstimate b = estimate_probability(t.margins(2950), kBand, t.z.size(), 0.05, 2);
  CHECK(a.smooth == b.smooth);  // exact: the sum is taken in index order
  CHECK(a.met_all == b.met_all);
  // The flights too: the second rocket's common 2DOF samples.
  const Config c = second_with_study(100);
  const ProbabilityProblem p(c);
  const DesignPoint x = p.design().point(p.design().start());
  const ProbabilityEstimate f1 = p.estimate(x, 0.05, 1), f2 = p.estimate(x, 0.05, 2);
  CHECK(f1.smooth == f2.smooth);
  CHECK(f1.met == f2.met);
  CHECK(f1.met_all == f2.met_all);
  // A whole search: the same design bit for bit.
  const RobustSolution s1 = solve_max_probability(p, x, SolverKind::cobyla, 1);
  const RobustSolution s2 = solve_max_probability(p, x, SolverKind::cobyla, 2);
  CHECK(s1.point.impulse == s2.point.impulse);
  CHECK(s1.point.empty_mass == s2.point.empty_mass);
  CHECK(s1.point.fin_size == s2.point.fin_size);
  CHECK(s1.estimate.smooth == s2.estimate.smooth);
}

TEST_CASE("robust: the in-loop count is caliber mc's grading of the same samples", "[robust]") {
  // One definition of "met" (McRequirements): the estimator's count at a design equals the
  // count of `caliber mc`'s summary of a 2DOF run of the same study, seed and samples.
  const Config c = second_with_study(300);
  const ProbabilityProblem p(c);
  const DesignPoint x = p.design().point(p.design().start());
  const ProbabilityEstimate e = p.estimate(x, 0.02, 2);
  const Config d = p.sample_design(x);
  const MonteCarloRunner runner(d, p.study());
  std::vector<std::size_t> idx(300);
  std::iota(idx.begin(), idx.end(), std::size_t{0});
  const McSummary m =
      summarise_monte_carlo(d, p.study(), runner.input_names(), runner.run(idx, 2, {}));
  REQUIRE(m.probabilities.size() >= p.graded().size() + 1);
  for (std::size_t i = 0; i < p.graded().size(); ++i) CHECK(m.probabilities[i].met == e.met[i]);
  CHECK(m.probabilities[p.graded().size()].met == e.met_all);
}

TEST_CASE("robust: max-probability needs an uncertainty model", "[robust]") {
  Config c = load_config_file(kSecond);
  c.optimization.objective = Objective::max_probability;
  CHECK_THROWS_WITH(ProbabilityProblem(c),
                    Contains("optimization.objective max-probability needs a monte_carlo "
                             "section") &&
                        Contains("the design has none") && Contains("second_rocket.yaml"));
  c.monte_carlo = MonteCarloConfig{};
  CHECK_THROWS_WITH(ProbabilityProblem(c), Contains("varies nothing"));
  c = second_with_study(100);
  c.monte_carlo->nominal = {{"wind.speed", "0"}};
  CHECK_THROWS_WITH(ProbabilityProblem(c), Contains("monte_carlo.nominal"));
}

TEST_CASE("robust: the second rocket's robust design beats its nominal optimum", "[robust]") {
  // The nominal optimum (min-impulse, every requirement met at the nominal point) against the
  // max-probability design from it, both graded by a fresh 2DOF Monte Carlo with another seed
  // (seed + 1) than the common samples: the robust design's Wilson interval lies wholly above
  // the nominal one (the "more than the two intervals").
  const int n = 400, fresh = 2000;
  const Config c = second_with_study(n);
  Config nominal_config = c;
  nominal_config.optimization.objective = Objective::min_impulse;
  const DesignSolution nominal = solve_requirements(nominal_config, SolverKind::slsqp);
  REQUIRE(nominal.feasible);
  const ProbabilityProblem p(c);
  const RobustSolution r = solve_max_probability(p, nominal.result.point, SolverKind::cobyla, 2);
  const ProbabilityEstimate at_nominal = p.estimate(nominal.result.point, 0.02, 2);
  CHECK(r.estimate.met_all > at_nominal.met_all);
  const std::uint64_t seed = c.monte_carlo->seed + 1;
  const Probability pn =
      fresh_probability(p.sample_design(nominal.result.point), p.study(), seed, fresh);
  const Probability pr = fresh_probability(p.sample_design(r.point), p.study(), seed, fresh);
  INFO("nominal " << pn.estimate << " [" << pn.low << ", " << pn.high << "], robust " << pr.estimate
                  << " [" << pr.low << ", " << pr.high << "]");
  CHECK(pr.low > pn.high);
  // The fresh estimate agrees with the in-loop one within the two intervals (the in-loop
  // count is optimistic by the selection on its own samples, not beyond sampling error).
  const Probability loop = r.estimate.all();
  CHECK(loop.low <= pr.high);
  CHECK(loop.high >= pr.low);
}

TEST_CASE("robust: the comparison's report and JSON", "[robust]") {
  // The CLI's path (compute_robust_comparison): both designs re-checked by a fresh 6DOF Monte
  // Carlo with seed + 1; the table and robust.json carry the same numbers.
  Config c = second_with_study(100);
  c.monte_carlo->samples = 60;
  Config nominal_config = c;
  nominal_config.optimization.objective = Objective::min_impulse;
  const DesignSolution nominal = solve_requirements(nominal_config, SolverKind::slsqp);
  const RobustComparison r = compute_robust_comparison(c, nominal.result.point, 2);
  CHECK(r.fresh_study.model == FlightModel::rigid_body_6dof);
  CHECK(r.fresh_study.seed == c.monte_carlo->seed + 1);
  CHECK(r.loop_study.model == FlightModel::point_mass_2dof);
  CHECK(r.nominal.fresh.samples == 60);
  CHECK(r.robust.in_loop.samples == 100);
  // The in-loop estimate at the robust design is the solution's own.
  CHECK(r.robust.in_loop.met_all == r.solution.estimate.met_all);
  const std::string text = format_robust_text(r);
  CHECK_THAT(text, Contains("nominal optimum") && Contains("robust design") &&
                       Contains("fresh Monte Carlo (6DOF, 60 samples, seed 5)") &&
                       Contains("in the loop (2DOF, 100 common samples, seed 4"));
  const nlohmann::json j = nlohmann::json::parse(robust_json(r));
  CHECK(j["fresh"]["seed"] == 5);
  CHECK(j["robust"]["total_impulse_Ns"].get<double>() == r.robust.point.impulse);
  CHECK(j["robust"]["in_loop"]["all requirements together"]["estimate"].get<double>() ==
        r.robust.in_loop.all().estimate);
  CHECK(j["nominal"]["fresh"]["all requirements together"]["estimate"].get<double>() ==
        r.nominal.fresh.probabilities[r.requirement_names.size()].probability.estimate);
}
