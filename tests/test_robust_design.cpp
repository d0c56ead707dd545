// The max-probability objective (issue 15, optimize/robust.hpp): the sample-average estimator,
// its logistic surrogate and the staged solver on one-variable problems whose probability is
// known in closed form, bit-identical results for 1 and 2 threads, the in-loop count against
// `caliber mc`'s own grading of the same samples, and the robust design of the second rocket
// against its nominal optimum in a fresh Monte Carlo with another seed.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <numeric>
#include <sstream>
#include <string>
#include <vector>

#include "lib/core/errors.hpp"
#include "lib/core/random.hpp"
#include "lib/core/units.hpp"
#include "lib/io/config.hpp"
#include "optimize/robust.hpp"
#include "optimize/solvers.hpp"
#include "sim/flight2d.hpp"
#include "studies/design_report.hpp"
#include "studies/design_study.hpp"
#include "studies/html_report.hpp"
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

// The CLI's comparison with few samples: 100 common, 60 fresh.
Config small_comparison_config() {
  Config c = second_with_study(100);
  c.monte_carlo->samples = 60;
  return c;
}

RobustComparison small_comparison(const Config& c) {
  Config nominal_config = c;
  nominal_config.optimization.objective = Objective::min_impulse;
  const DesignSolution nominal = solve_requirements(nominal_config, SolverKind::slsqp);
  return compute_robust_comparison(c, nominal.result.point, 2);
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

TEST_CASE("robust: a design file without an uncertainty model optimizes under the framework's",
          "[robust]") {
  // As `caliber mc` and `caliber design` do: no monte_carlo parameters means the framework's
  // "everything" study about the design (studies/design_report.hpp), with the samples and seed
  // of the file's section; the designs written keep the file's own (parameterless) section.
  Config c = load_config_file(kSecond);
  c.optimization.objective = Objective::max_probability;
  c.optimization.samples = 100;
  c.monte_carlo = MonteCarloConfig{};
  c.monte_carlo->samples = 60;
  c.monte_carlo->seed = 17;
  const OptimizeStudy s = compute_optimize_study(c, false, 2);
  REQUIRE(s.robust);
  CHECK_THAT(s.robust->study_source, Contains("framework's \"everything\" study"));
  CHECK(s.robust->loop_study.name == "everything");
  CHECK(s.robust->loop_study.parameters.size() == default_robustness_study(c).parameters.size());
  CHECK(s.robust->loop_study.seed == 17);
  CHECK(s.robust->fresh_study.samples == 60);
  CHECK(s.robust->fresh_study.seed == 18);
  CHECK(s.design.monte_carlo == c.monte_carlo);
  CHECK(s.nominal_design.monte_carlo == c.monte_carlo);
  CHECK_THAT(format_robust_text(*s.robust), Contains("under the framework's \"everything\""));
  // The variables in the user's units (1 lbf = 4.4482216152605 N, 1 lb = 0.45359237 kg exactly).
  const std::string imperial = format_robust_text(*s.robust, Display(UnitSystem::imperial));
  CHECK_THAT(imperial,
             Contains("total impulse [lbf s]") &&
                 Contains(format_fixed("%.1f", s.robust->robust.point.impulse / 4.4482216152605)) &&
                 Contains("empty mass [lb]") &&
                 Contains(format_fixed("%.3f", s.robust->robust.point.empty_mass / 0.45359237)));
  CHECK_THAT(imperial, !Contains("[N s]") && !Contains("[kg]"));
  // The design section is the nominal optimum's: its fin size D and the fins of that size, not
  // the robust design's (they were mixed before).
  const std::string text = format_optimize_text(s, false, Display());
  const std::string nominal_root = format_fixed("%.4f", s.nominal_design.rocket.fins.root_chord);
  const std::string robust_root = format_fixed("%.4f", s.design.rocket.fins.root_chord);
  CHECK_THAT(text, Contains(format_fixed("%10.4f", s.evaluation.point.fin_size) + " m (root " +
                            nominal_root));
  REQUIRE(nominal_root != robust_root);  // else this check could not tell them apart
  CHECK_THAT(text, !Contains("(root " + robust_root));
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
  const Config c = small_comparison_config();
  const RobustComparison r = small_comparison(c);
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

// --- Chance constraints (optimization.chance_constraints) -------------------------------------

namespace {

// The toy of the chance constraints: minimise x = 2500 + 1000 z subject to P(a >= lo) >= level
// (one margin, (a - lo) / 100 m) or P(lo <= a <= hi) >= level (the band's two margins).
double solve_chance_toy(const Toy& t, bool band, double level) {
  const MarginLayout one{{0}, 1};
  const auto margins = [&](double x) -> SampleMargins {
    if (band) return t.margins(x);
    return [&t, x](std::size_t i, double* m) {
      m[0] = (t.apogee(i, x) - t.lo) / 100.0;
      return true;
    };
  };
  ProbabilitySearchOptions o;
  o.widths = kChanceWidths;
  o.max_evaluations = 200;
  o.ftol = 1e-8;
  const SmoothProbabilities p = [&](const std::vector<double>& z, double width) {
    const ProbabilityEstimate e =
        estimate_probability(margins(Toy::x_of(z[0])), band ? kBand : one, t.z.size(), width, 2);
    return std::vector<double>{e.smooth_of[0], e.smooth};
  };
  const SearchObjective f = [](const std::vector<double>& z) { return z[0]; };
  const ChanceSearchResult r =
      minimize_with_chance_constraints(f, p, {{0, level}}, 0, {}, {0.9}, o);
  CHECK(r.feasible);
  return Toy::x_of(r.z[0]);
}

// The second rocket's file with lines added to its optimization section (its last section).
std::string second_with(const std::string& optimization_lines) {
  std::ifstream in(kSecond);
  std::stringstream text;
  text << in.rdbuf();
  return text.str() + optimization_lines;
}

std::string load_error(const std::string& yaml) {
  try {
    load_config_text(yaml, "second_rocket.yaml",
                     std::string(CALIBER_SOURCE_DIR) + "/tests/data/design");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST_CASE("chance constraints: the least x with P >= level in closed form", "[robust][chance]") {
  SECTION("one-sided: P(x + s Z >= lo) >= 0.9") {
    // Reference: Phi((x - lo)/s) >= 0.9 <=> x >= lo + s Phi^-1(0.9) = 2900 + 128.155 m. With
    // 200000 common samples the sample's 10 % quantile lies within s sqrt(0.09/N)/phi(1.2816)
    // = 0.4 m of it; the logistic of width 0.02 x 100 m widens the error's sd by 0.07 %, 0.1 m
    // of x; 1e-3 relative is 3 m.
    const Toy t = make_toy(2900, 1e9, false, 100, 200000);
    const double x = solve_chance_toy(t, false, 0.9);
    const double best = 2900.0 + 100.0 * 1.2815515655446004;
    CHECK(std::abs(x - best) / best < 1e-3);
    CHECK(std::abs(x - best) < 1.0);  // what the sampling allows, tighter than the 1e-3
  }
  SECTION("a band: Phi((hi - x)/s) - Phi((lo - x)/s) >= 0.9, the lower root") {
    // Reference: the least x of the closed form's 0.9 level set, found by bisection on it; the
    // band 2700 to 3300 m is wide enough (2 Phi(3) - 1 = 0.997 at its centre).
    const Toy t = make_toy(2700, 3300, false, 100, 200000);
    double a = 2700.0, b = 3000.0;
    for (int k = 0; k < 100; ++k) {
      const double m = 0.5 * (a + b);
      (t.exact(m) >= 0.9 ? b : a) = m;
    }
    const double x = solve_chance_toy(t, true, 0.9);
    CHECK(std::abs(x - b) / b < 1e-3);
    // At a 25 % different level the answer moves by 40 m: the test would see it.
    CHECK(std::abs(x - solve_chance_toy(t, true, 0.675)) > 30.0);
  }
}

TEST_CASE("chance constraints: the configuration", "[robust][chance][config]") {
  const Config c = load_config_text(
      second_with("  chance_constraints: {apogee: 0.9, static_margin: 0.95, all: 0.8}\n"),
      "second_rocket.yaml", std::string(CALIBER_SOURCE_DIR) + "/tests/data/design");
  CHECK(c.optimization.chance_constraints.apogee == 0.9);
  CHECK(c.optimization.chance_constraints.static_margin == 0.95);
  CHECK(c.optimization.chance_constraints.all == 0.8);
  CHECK(!c.optimization.chance_constraints.rail_exit_speed);
  // Levels in (0, 1), named by the file, line and key.
  CHECK_THAT(load_error(second_with("  chance_constraints: {apogee: 1.0}\n")),
             Contains("second_rocket.yaml:") &&
                 Contains("optimization.chance_constraints.apogee") && Contains("(0, 1)"));
  CHECK_THAT(load_error(second_with("  chance_constraints: {apogee: 0}\n")), Contains("(0, 1)"));
  // Unknown requirement names.
  CHECK_THAT(load_error(second_with("  chance_constraints: {apogee_band: 0.9}\n")),
             Contains("optimization.chance_constraints.apogee_band: unknown key") &&
                 Contains("static_margin"));
  // A rail-exit level needs a rail-exit requirement.
  CHECK_THAT(load_error(second_with("  chance_constraints: {rail_exit_speed: 0.9}\n")),
             Contains("min_rail_exit_speed"));
  // Only with an objective that they constrain.
  std::string other = second_with("  chance_constraints: {apogee: 0.9}\n");
  const std::string word = "objective: min-impulse";
  other.replace(other.find(word), word.size(), "objective: max-probability");
  CHECK_THAT(load_error(other), Contains("chance constraints go with the objective min-impulse or "
                                         "min-liftoff-mass"));
  // An uncertainty model is needed, as for max-probability.
  CHECK_THROWS_WITH(ProbabilityProblem(c), Contains("optimization.chance_constraints needs a "
                                                    "monte_carlo section"));
}

TEST_CASE("chance constraints: the second rocket's design meets its levels in the loop",
          "[robust][chance]") {
  // Minimum impulse subject to P(apogee in the band) >= 30 % and P(margin in the band) >= 80 %
  // on 400 common samples, from the nominal optimum (P(apogee) 37 %, P(margin) 56 % there).
  Config c = second_with_study(400);
  c.optimization.objective = Objective::min_impulse;
  c.optimization.chance_constraints.apogee = 0.30;
  c.optimization.chance_constraints.static_margin = 0.80;
  Config nominal_config = c;
  nominal_config.optimization.chance_constraints = {};
  const DesignSolution nominal = solve_requirements(nominal_config, SolverKind::slsqp);
  REQUIRE(nominal.feasible);
  const ProbabilityProblem p(c);
  REQUIRE(p.chance().size() == 2);
  // The graded requirements have levels: only the others stay nominal constraints.
  for (std::size_t i : p.nominal_rows()) {
    CHECK(p.design().requirements()[i].kind != Requirement::Kind::apogee);
    CHECK(p.design().requirements()[i].kind != Requirement::Kind::margin_min);
  }
  const ProbabilityEstimate at_nominal = p.estimate(nominal.result.point, 0.02, 2);
  REQUIRE(at_nominal.met[1] < 0.8 * 400);  // the start misses the margin's level
  const ChanceSolution s = solve_chance_constrained(p, nominal.result.point, 2);
  INFO(s.search.status << ", " << s.search.evaluations << " candidates, impulse " << s.point.impulse
                       << " N s, fin " << s.point.fin_size << " m, mass " << s.point.empty_mass
                       << ", nominal impulse " << nominal.result.point.impulse << ", apogee "
                       << s.estimate.met[0] << "/400, margin " << s.estimate.met[1] << "/400");
  CHECK(s.search.feasible);
  // The levels in the loop, counted (not smoothed).
  CHECK(s.estimate.met[0] >= 0.30 * 400);
  CHECK(s.estimate.met[1] >= 0.80 * 400);
  // The minimum: some level is active (a design with 3 % more of every probability would have
  // cost impulse the objective saved), and the nominal constraints hold.
  CHECK(std::min(s.estimate.met[0] - 0.30 * 400, s.estimate.met[1] - 0.80 * 400) < 12);
  std::vector<double> g(p.nominal_rows().size());
  p.constraints(s.point, g.data());
  for (double v : g) CHECK(v <= 0.0);
  // Bit-identical with 1 thread.
  const ChanceSolution s1 = solve_chance_constrained(p, nominal.result.point, 1);
  CHECK(s1.point.impulse == s.point.impulse);
  CHECK(s1.point.fin_size == s.point.fin_size);
}

TEST_CASE("robust: the report's comparison table and overlaid apogee histograms", "[robust]") {
  // The comparison of the CLI's path with few samples: the table carries the same numbers as
  // the comparison, the histograms bin every successful fresh sample of each design in common
  // bins and count the failed ones, the band drawn at the requirement's edges.
  const Config c = small_comparison_config();
  RobustComparison r = small_comparison(c);
  const ReportTable t = robust_comparison_table(r);
  CHECK(t.id == "robust-comparison");
  REQUIRE(t.header.size() == 3);
  CHECK(t.rows[0][1] == format_fixed("%.1f", r.nominal.point.impulse));
  CHECK(t.rows[0][2] == format_fixed("%.1f", r.robust.point.impulse));
  // 3 variables and the nominal apogee, then in the loop and fresh, each requirement and all
  // together.
  const std::size_t nr = r.requirement_names.size();
  REQUIRE(t.rows.size() == 4 + 2 * (nr + 1));
  CHECK(t.rows[3][2] == format_fixed("%.1f", r.robust.nominal_apogee));
  const Probability fa = r.robust.fresh.probabilities[nr].probability;
  CHECK_THAT(t.rows[4 + 2 * nr + 1][2], Contains(format_fixed("%.1f %%", 100 * fa.estimate)) &&
                                            Contains(format_fixed("%.1f", 100 * fa.low)));
  CHECK_THAT(t.rows[4 + 2 * nr + 1][0], Contains("fresh 6DOF") && Contains("seed 5"));
  for (const auto* d : {&r.nominal, &r.robust}) CHECK(d->binned + d->fresh.failed == 60);
  const std::string svg = robust_apogee_histogram_svg(r, c.requirements);
  for (const auto* d : {&r.nominal, &r.robust}) {
    CHECK_THAT(svg, Contains(std::to_string(d->binned) + " binned, " +
                             std::to_string(d->fresh.failed) + " failed (excluded)"));
  }
  CHECK_THAT(svg, Contains("<svg") && Contains("stroke=\"#c00\"") && Contains("</svg>"));
  // Every successful sample is in one of the common bins, which span both runs and the band.
  const double band_lo = c.requirements.apogee - c.requirements.apogee_tolerance;
  CHECK(r.apogee_lo <= band_lo);
  CHECK(r.apogee_hi >= c.requirements.apogee + c.requirements.apogee_tolerance);
  for (const auto* d : {&r.nominal, &r.robust}) {
    REQUIRE(d->apogee_bins.size() == std::size_t{RobustComparison::kApogeeBins});
    CHECK(std::accumulate(d->apogee_bins.begin(), d->apogee_bins.end(), 0L) == d->binned);
  }
  // The bars of both designs: as many rectangles as non-empty bins (plus the frame and the two
  // legend swatches).
  std::size_t rects = 0, nonempty = 0;
  for (std::size_t at = svg.find("<rect"); at != std::string::npos; at = svg.find("<rect", at + 1))
    ++rects;
  for (const auto* d : {&r.nominal, &r.robust})
    for (long n : d->apogee_bins) nonempty += n > 0;
  CHECK(rects == 3 + nonempty);
  // The fidelity note names the refinement's key when the in-loop P(all) misses the fresh
  // interval and no refinement ran.
  r.robust.disagrees = true;
  CHECK_THAT(format_robust_text(r), Contains("optimization.refine: 6dof re-runs the narrowest "
                                             "stage"));
}

TEST_CASE("robust: the 6DOF refinement starts from the 2DOF optimum and does not lose",
          "[robust]") {
  // The narrowest stage on 6DOF common samples: the in-loop study is the 6DOF with
  // refine_samples; the search returns the best point it evaluated, so its smoothed P at the
  // narrowest width is at least that of its start (the 2DOF optimum).
  Config c = second_with_study(200);
  c.optimization.refine_samples = 60;
  const ProbabilityProblem two(c);
  const DesignPoint x = two.design().point(two.design().start());
  const ProbabilityProblem six(c, FlightModel::rigid_body_6dof, c.optimization.refine_samples);
  CHECK(six.study().model == FlightModel::rigid_body_6dof);
  CHECK(six.study().samples == 60);
  CHECK(six.study().seed == two.study().seed);  // the same common random numbers
  const Refinement6dof r = refine_with_6dof(six, x, 2);
  CHECK(r.estimate.samples == 60);
  CHECK(r.evaluations > 1);
  CHECK(r.estimate.smooth >= r.at_start.smooth);
  // The 6DOF count differs from the 2DOF one at the same design (what the refinement is for):
  // the static margin of the 6DOF includes the angle of attack the 2DOF does not fly.
  const ProbabilityEstimate e2 =
      ProbabilityProblem(c, FlightModel::point_mass_2dof, 60).estimate(x, kChanceWidths.back(), 2);
  CHECK(e2.samples == 60);
  CHECK(e2.smooth != r.at_start.smooth);
}

TEST_CASE("chance constraints: a level is met only when every check reaches it",
          "[robust][chance]") {
  // One requirement at 90 %: the in-loop count and the whole fresh Wilson interval must reach
  // it; a fresh estimate below it is a miss, an interval across it is not shown met.
  RobustComparison r;
  r.chance = true;
  r.requirement_names = {"apogee within the band"};
  r.levels = {{0, 0.9}};
  r.robust.in_loop.samples = 1000;
  r.robust.in_loop.met = {900};
  r.robust.in_loop.met_all = 900;
  const auto with_fresh = [&](double estimate, double low, double high) {
    r.robust.fresh.probabilities = {{"apogee within the band", 0, {estimate, low, high}, {}},
                                    {"all requirements together", 0, {estimate, low, high}, {}}};
    return chance_verdicts(r).at(0);
  };
  ChanceVerdict v = with_fresh(0.93, 0.91, 0.95);
  CHECK((v.loop_met && v.fresh_met && !v.fresh_missed));
  CHECK_THAT(v.text(), Contains("met: the in-loop count and the whole fresh interval"));
  // The design job's verdict takes each level as a counted check: only "met" passes.
  CHECK(v.check().pass);
  CHECK(v.check().counted);
  CHECK(v.check().value == Approx(93.0));
  CHECK(v.check().limit == Approx(90.0));
  CHECK(v.check().requirement == "P(apogee within the band) >= 90.0 %");
  v = with_fresh(0.91, 0.89, 0.93);
  CHECK((v.loop_met && !v.fresh_met && !v.fresh_missed));
  CHECK_THAT(v.text(), Contains("not shown"));
  CHECK_FALSE(v.check().pass);
  v = with_fresh(0.88, 0.86, 0.90);
  CHECK(v.fresh_missed);
  CHECK_THAT(v.text(), Contains("MISSED by the fresh 6DOF check"));
  CHECK_FALSE(v.check().pass);
  r.robust.in_loop.met = {899};
  v = with_fresh(0.93, 0.91, 0.95);
  CHECK(!v.loop_met);
  CHECK_THAT(v.text(), Contains("MISSED in the loop: 899 of 1000"));
  CHECK_FALSE(v.check().pass);
  // A verdict that met everything fails once a missed level is added, and names it.
  Verdict verdict;
  verdict.six_dof_checked = true;
  verdict.monte_carlo_checked = true;
  verdict.add({"Monte Carlo", "probability >= 50 %", 60.0, 50.0, "%", true, true, ""});
  CHECK(verdict.meets_every_requirement);
  verdict.add(v.check());
  CHECK_FALSE(verdict.meets_every_requirement);
  REQUIRE(verdict.failures().size() == 1);
  CHECK_THAT(verdict.failures()[0],
             Contains("chance constraint: P(apogee within the band) >= 90.0 %"));
  CHECK_THAT(verdict.summary, Contains("does not meet every requirement: 1 check fails"));
  // After a 6DOF refinement the design was chosen on its samples: they are the loop's count.
  r.refinement = Refinement6dof{};
  r.refinement->estimate.samples = 300;
  r.refinement->estimate.met = {280};
  v = with_fresh(0.93, 0.91, 0.95);
  CHECK((v.loop_met && v.met == 280 && v.samples == 300));
}

TEST_CASE("chance constraints: a level the count misses is asked again until the count meets it",
          "[robust][chance]") {
  // The second rocket, framework study on 2000 common samples, {apogee: 0.35, static_margin:
  // 0.8}: the three stages end with the smoothed P(apogee) at its level but 696 of 2000
  // samples in the band (34.8 %). The verdict counts samples, so the search runs again with the
  // level raised by the shortfall; it ends with both counts at their levels.
  // `caliber optimize second_rocket.yaml --set optimization.objective=min-impulse --set
  // optimization.chance_constraints.apogee=0.35 --set ...static_margin=0.8` (from the nominal
  // optimum the 6DOF verification corrected).
  Config file = load_config_file(kSecond);
  file.optimization.objective = Objective::min_impulse;
  file.optimization.chance_constraints.apogee = 0.35;
  file.optimization.chance_constraints.static_margin = 0.80;
  // No monte_carlo parameters: the framework's study, as the CLI takes it; 200 fresh 6DOF
  // samples (the fresh check is not what this test is about).
  file.monte_carlo = MonteCarloConfig{};
  file.monte_carlo->samples = 200;
  const OptimizeStudy study = compute_optimize_study(file, true, 2);
  REQUIRE(study.robust);
  const ChanceSolution& s = study.robust->chance_solution;
  INFO("repairs " << s.repairs << ", apogee " << s.estimate.met[0] << ", margin "
                  << s.estimate.met[1] << " of " << s.estimate.samples);
  REQUIRE(s.estimate.samples == 2000);
  CHECK(s.repairs >= 1);
  CHECK(s.estimate.met[0] >= 700);
  CHECK(s.estimate.met[1] >= 1600);
  CHECK_THAT(format_robust_text(*study.robust), Contains("the search ran once more"));
  // The levels the verdict judges are the file's: the repair raised only its own copy.
  REQUIRE(study.robust->levels.size() == 2);
  CHECK(study.robust->levels[0].level == 0.35);
}

TEST_CASE("robust: which requirements stay nominal constraints", "[robust][chance]") {
  // Reference: the grading (McRequirements) and the rule of ProbabilityProblem: max-probability
  // grades every requirement of a flight (max Mach included) by the samples; chance constraints
  // keep the graded ones without a level nominal, unless `all` has a level. The launch-wind
  // case and the structure's mass are never graded.
  const auto nominal_kinds = [](const Config& c) {
    const ProbabilityProblem p(c);
    std::vector<Requirement::Kind> kinds;
    for (std::size_t i : p.nominal_rows()) kinds.push_back(p.design().requirements()[i].kind);
    return kinds;
  };
  const auto has = [](const std::vector<Requirement::Kind>& v, Requirement::Kind k) {
    return std::find(v.begin(), v.end(), k) != v.end();
  };
  Config c = second_with_study(20);
  std::vector<Requirement::Kind> k = nominal_kinds(c);
  CHECK_FALSE(has(k, Requirement::Kind::max_mach));
  CHECK_FALSE(has(k, Requirement::Kind::apogee));
  c.optimization.objective = Objective::min_impulse;
  c.optimization.chance_constraints.apogee = 0.5;
  k = nominal_kinds(c);
  CHECK(has(k, Requirement::Kind::max_mach));
  CHECK(has(k, Requirement::Kind::margin_min));
  CHECK_FALSE(has(k, Requirement::Kind::apogee));
  c.optimization.chance_constraints.all = 0.2;
  k = nominal_kinds(c);
  CHECK_FALSE(has(k, Requirement::Kind::max_mach));
  CHECK_FALSE(has(k, Requirement::Kind::margin_min));
}

TEST_CASE("chance constraints: the objective they minimise", "[robust][chance]") {
  // Reference: the nominal design's own values. min-impulse: the total impulse over the
  // nominal design's; min-liftoff-mass: the loaded mass over the nominal design's; each plus
  // the nominal problem's fin tie-break (kFinTieBreak per unit of the scaled fin size).
  Config c = second_with_study(100);
  c.optimization.objective = Objective::min_impulse;
  c.optimization.chance_constraints.apogee = 0.3;
  const ProbabilityProblem pi(c);
  const DesignPoint x = pi.design().point(pi.design().start());
  const double tie = kFinTieBreak * pi.design().scaled(x)[2];
  CHECK(pi.objective(x) == Approx(1.0 + tie).epsilon(1e-12));
  DesignPoint more = x;
  more.impulse *= 1.25;
  CHECK(pi.objective(more) == Approx(1.25 + tie).epsilon(1e-12));
  c.optimization.objective = Objective::min_liftoff_mass;
  const ProbabilityProblem pm(c);
  CHECK(pm.objective(x) == Approx(1.0 + tie).epsilon(1e-12));
  DesignPoint heavier = x;
  heavier.empty_mass += 1.0;  // the ballast takes it: the loaded mass grows by 1 kg
  const double m0 = c.mass_model().loaded().mass;
  CHECK(pm.objective(heavier) == Approx((m0 + 1.0) / m0 + tie).epsilon(1e-9));
}

// --- The rail elevation as a variable and the aimed apogee ------------------------------------

TEST_CASE("robust: the rail elevation as a variable of max-probability", "[robust][elevation]") {
  // The second rocket (a 4 m/s wind) with the framework's study: the fixed-elevation optimum
  // (rail.elevation 85 deg) against the search with the elevation free in [80, 88] deg from it.
  // The common samples are the same streams for both problems, so the ranged problem counts the
  // fixed optimum exactly as the fixed one does; the ranged search starts there.
  const int n = 200;
  const Config fixed = second_with_study(n);
  Config ranged = fixed;
  ranged.optimization.elevation = VariableRange{deg_to_rad(80.0), deg_to_rad(88.0)};
  Config nominal_config = fixed;
  nominal_config.optimization.objective = Objective::min_impulse;
  const DesignSolution nominal = solve_requirements(nominal_config, SolverKind::slsqp);
  REQUIRE(nominal.feasible);
  const ProbabilityProblem pf(fixed), pr(ranged);
  CHECK(pr.design().free_names().back() == "elevation");
  const RobustSolution rf = solve_max_probability(pf, nominal.result.point, SolverKind::cobyla, 2);
  CHECK(rf.point.elevation == fixed.rail.elevation);
  const ProbabilityEstimate same = pr.estimate(rf.point, rf.estimate.width, 2);
  CHECK(same.met_all == rf.estimate.met_all);
  CHECK(same.smooth == rf.estimate.smooth);
  const RobustSolution rr = solve_max_probability(pr, rf.point, SolverKind::cobyla, 2);
  INFO("fixed " << rf.estimate.met_all << "/" << n << ", ranged " << rr.estimate.met_all << "/" << n
                << " at " << rad_to_deg(rr.point.elevation) << " deg");
  // With the elevation free the first stage also starts from points spread over the box.
  CHECK_THAT(rr.search.solver, Contains("first from 5 starts"));
  CHECK_THAT(rf.search.solver, !Contains("starts"));
  CHECK(rr.point.elevation >= deg_to_rad(80.0));
  CHECK(rr.point.elevation <= deg_to_rad(88.0));
  // It can only do as well or better, up to the solver's tolerance: the search maximises the
  // surrogate at the narrowest width (0.02 of each margin's scale), not the count, and ends
  // within its ftol of 0.1/n; at the optimum the surrogate and the count differ by the samples
  // within ~0.02 of a band edge, of order one sample in a few hundred (2 of 200 allowed).
  CHECK(rr.estimate.smooth >= rf.estimate.smooth - 0.1 / n);
  CHECK(rr.estimate.met_all >= rf.estimate.met_all - 2);
  // The samples fly the chosen elevation: the design file says so.
  CHECK(pr.sample_design(rr.point).rail.elevation == rr.point.elevation);
  // Bit-identical for 1 and 2 threads.
  const RobustSolution r1 = solve_max_probability(pr, rf.point, SolverKind::cobyla, 1);
  CHECK(r1.point.elevation == rr.point.elevation);
  CHECK(r1.point.impulse == rr.point.impulse);
  CHECK(r1.point.empty_mass == rr.point.empty_mass);
  CHECK(r1.point.fin_size == rr.point.fin_size);
  CHECK(r1.estimate.smooth == rr.estimate.smooth);
  CHECK(r1.estimate.met_all == rr.estimate.met_all);
}

TEST_CASE("robust: the nominal problem flies the chosen elevation", "[robust][elevation]") {
  // The 2DOF at the design is flown at the elevation the point carries (the rail exit and the
  // wind case with it): a steeper rail reaches higher, as a vertical flight is the highest.
  Config c = load_config_file(kSecond);
  c.optimization.elevation = VariableRange{deg_to_rad(80.0), deg_to_rad(88.0)};
  const DesignProblem p(c);
  DesignPoint x = p.point(p.start());
  x.elevation = deg_to_rad(80.0);
  const DesignEvaluation low = p.evaluate(x);
  x.elevation = deg_to_rad(88.0);
  const DesignEvaluation high = p.evaluate(x);
  CHECK(high.flight.apogee > low.flight.apogee);
  // The same flight as the design file's own 2DOF (caliber sim) at that elevation.
  CHECK(high.flight.apogee == Approx(fly_2dof(p.design_config(x)).result.apogee).epsilon(1e-9));
  CHECK(p.scaled(x).back() == Approx(1.0));
}

TEST_CASE("robust: optimization.elevation in the file", "[robust][elevation][config]") {
  const Config c = load_config_text(second_with("  elevation: {min: 80 deg, max: 88 deg}\n"),
                                    "second_rocket.yaml",
                                    std::string(CALIBER_SOURCE_DIR) + "/tests/data/design");
  REQUIRE(c.optimization.elevation);
  CHECK(c.optimization.elevation->min == Approx(deg_to_rad(80.0)).epsilon(1e-15));
  CHECK(c.optimization.elevation->max == Approx(deg_to_rad(88.0)).epsilon(1e-15));
  // Absent by default: nothing changes for files without it.
  CHECK(!load_config_file(kSecond).optimization.elevation);
  CHECK(DesignProblem(load_config_file(kSecond)).free_names().size() == 3);
  // Errors name the file, the line and the key.
  CHECK_THAT(load_error(second_with("  elevation: {min: 88 deg, max: 80 deg}\n")),
             Contains("second_rocket.yaml:") && Contains("optimization.elevation.max") &&
                 Contains("greater than min"));
  CHECK_THAT(load_error(second_with("  elevation: {min: 80 deg, max: 95 deg}\n")),
             Contains("optimization.elevation.max") && Contains("90"));
  CHECK_THAT(load_error(second_with("  elevation: {min: 0 deg, max: 85 deg}\n")),
             Contains("optimization.elevation.min"));
  CHECK_THAT(load_error(second_with("  elevation: {min: 80 deg}\n")),
             Contains("optimization.elevation.max"));
}

TEST_CASE("robust: the comparison prints where each design aims", "[robust][elevation]") {
  // The nominal apogee (2DOF, no uncertainty) of both designs and the robust design's offset
  // from the band's centre. Reference: the design file's own 2DOF flight (caliber sim); the
  // nominal optimum (min-impulse, the apogee an equality) aims at the centre itself.
  Config c = small_comparison_config();
  c.optimization.elevation = VariableRange{deg_to_rad(80.0), deg_to_rad(88.0)};
  const RobustComparison r = small_comparison(c);
  const ProbabilityProblem p(c);
  const double flown = fly_2dof(p.sample_design(r.robust.point)).result.apogee;
  CHECK(r.robust.nominal_apogee == Approx(flown).epsilon(1e-9));
  CHECK(r.nominal.nominal_apogee ==
        Approx(fly_2dof(p.sample_design(r.nominal.point)).result.apogee).epsilon(1e-9));
  // slsqp holds the apogee equality to 1e-6 of the tolerance (150 m)
  CHECK(r.nominal.nominal_apogee == Approx(3048.0).margin(1e-3));
  CHECK(r.aim_offset() == Approx(flown - 3048.0).epsilon(1e-12));
  const std::string text = format_robust_text(r);
  char expect[64];
  std::snprintf(expect, sizeof expect, "%.1f", flown);
  CHECK_THAT(text, Contains("nominal apogee (2DOF) [m]") && Contains(expect));
  std::snprintf(expect, sizeof expect, "%.1f m %s the apogee band's centre", std::abs(flown - 3048),
                flown >= 3048 ? "above" : "below");
  CHECK_THAT(text, Contains(expect) && Contains("rail elevation [deg]"));
  const nlohmann::json j = nlohmann::json::parse(robust_json(r));
  CHECK(j["robust"]["nominal_apogee_m"].get<double>() == r.robust.nominal_apogee);
  CHECK(j["aim_offset_m"].get<double>() == r.aim_offset());
  CHECK(j["robust"]["rail_elevation_deg"].get<double>() == rad_to_deg(r.robust.point.elevation));
  CHECK(r.robust.point.elevation >= deg_to_rad(80.0));
  CHECK(r.robust.point.elevation <= deg_to_rad(88.0));
}
