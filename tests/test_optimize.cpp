// The design loop (issue 11): the design variables move the masses (fins, propellant, case),
// gradients against central differences, every solver on the same feasible and least-violation
// designs (the built-in example and a second, different rocket), a least-violation point known
// by an independent one-dimensional search, the diagnosis of an infeasible problem (each
// relaxation checked to be the nearest that works), the verdict, and the derivation map.
#include <unistd.h>

#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <string>

#include "lib/core/errors.hpp"
#include "lib/io/config.hpp"
#include "lib/io/csv.hpp"
#include "lib/mass/component.hpp"
#include "lib/mass/mass_model.hpp"
#include "optimize/derive.hpp"
#include "optimize/design_problem.hpp"
#include "optimize/diagnosis.hpp"
#include "optimize/solvers.hpp"
#include "optimize/verdict.hpp"
#include "sim/integrators.hpp"
#include "studies/design_study.hpp"
#include "tests/scratch.hpp"

using namespace caliber;
using Catch::Contains;

namespace {

const std::string kSecond =
    std::string(CALIBER_SOURCE_DIR) + "/tests/data/design/second_rocket.yaml";

// The example with a launch-wind requirement of 5 m/s, the framework's wind: no design meets
// it with the 1-2 cal band (the wind's 12 deg at rail exit costs ~0.9 cal).
Config windy_example() { return load_example_config({{"requirements.min_launch_wind", "5"}}); }

// The second rocket with a band Launch Canada's 2.16 to 3 cal and a 6 m/s launch wind.
Config windy_second() {
  return load_config_file(
      kSecond, {{"requirements.static_margin_max", "3"}, {"requirements.min_launch_wind", "6"}});
}

// Agreement of two designs in the problem's scaled variables (each variable's range = 1).
double scaled_distance(const DesignProblem& p, const DesignPoint& a, const DesignPoint& b) {
  const std::vector<double> za = p.scaled(a), zb = p.scaled(b);
  double d = 0.0;
  for (std::size_t k = 0; k < za.size(); ++k) d = std::max(d, std::abs(za[k] - zb[k]));
  return d;
}

const SolverKind kAll[] = {SolverKind::slsqp, SolverKind::ipopt, SolverKind::cobyla,
                           SolverKind::multistart};

// Every solver reaches the design of the SLSQP solve, to 1e-3 of each variable's range (the
// issue's acceptance; observed: 1e-6 and below).
void check_agreement(const Config& c, bool feasible) {
  const DesignProblem p(c);
  const DesignSolution ref = solve_requirements(c, SolverKind::slsqp);
  CHECK(ref.feasible == feasible);
  CHECK(ref.least_violation == !feasible);
  for (SolverKind s : kAll) {
    INFO(solver_name(s));
    const DesignSolution r = solve_requirements(c, s);
    CHECK(r.feasible == feasible);
    CHECK(scaled_distance(p, r.result.point, ref.result.point) < 1e-3);
    if (!feasible) CHECK(r.violation == Approx(ref.violation).epsilon(1e-4));
  }
}

}  // namespace

TEST_CASE("The design variables move the fins' mass and the propellant's CG", "[optimize]") {
  // Hand calculations from the component breakdown (tests/test_mass.cpp). At a fixed empty-mass
  // target a larger fin set takes its extra mass from the structure, whose parts scale about
  // their own CG: the empty CG moves by dm_f (x_fin - x_structure) / E plus the fins' own shift.
  const Config c = load_example_config();
  const DesignProblem p(c);
  const DesignPoint a{c.motor.total_impulse(), 21.9, 0.10, 1.0}, b{a.impulse, 21.9, 0.16, 1.0};
  const DesignEvaluation ea = p.evaluate(a), eb = p.evaluate(b);
  // Fins: 3 x 1.5 D^2 x 5 mm x 1850 kg/m^3.
  CHECK(ea.fin_mass == Approx(3 * 1.5 * 0.01 * 0.005 * 1850).epsilon(1e-12));
  CHECK(eb.fin_mass == Approx(3 * 1.5 * 0.0256 * 0.005 * 1850).epsilon(1e-12));
  auto parts_of = [&](const DesignPoint& x) {
    MassModelParameters m = p.design_config(x).mass_parameters();
    return dry_parts(m);
  };
  double x_fin_a = 0, x_fin_b = 0, m_s = 0, mx_s = 0;
  for (const MassComponent& part : parts_of(a)) {
    if (part.role == MassRole::fins) x_fin_a = part.cg;
    if (part.role == MassRole::structure) {
      m_s += part.mass;
      mx_s += part.mass * part.cg;
    }
  }
  for (const MassComponent& part : parts_of(b))
    if (part.role == MassRole::fins) x_fin_b = part.cg;
  const double x_s = mx_s / m_s;  // the structure's CG (scaling keeps it)
  const double dm = eb.fin_mass - ea.fin_mass;
  const double expected = (eb.fin_mass * x_fin_b - ea.fin_mass * x_fin_a - dm * x_s) / 21.9;
  CHECK(eb.cg_empty - ea.cg_empty == Approx(expected).epsilon(1e-9));
  CHECK(eb.cg_empty - ea.cg_empty > 0.003);  // aft by ~4 mm: 0.03 cal a fin mass would miss
  // Propellant: the grain grows forward with the impulse, I / (Isp g0), from its aft face 33 mm
  // ahead of the nozzle exit; the loaded CG is (E x_e + m_p x_p) / (E + m_p). At 1.3 times the
  // impulse the designed case alone weighs 14.6 kg, so the empty mass is raised to 26 kg to
  // leave the structure a positive mass (at 21.9 kg it would be flown at its floor).
  const double E = 26.0;
  const DesignPoint big{1.3 * c.motor.total_impulse(), E, 0.125, 1.0};
  const DesignEvaluation e = p.evaluate(big);
  const double mp = big.impulse / (112.0 * 9.80665);
  CHECK(e.propellant_mass == Approx(mp).epsilon(1e-12));
  const double length = 0.80 * mp / c.motor.propellant_mass();
  const double x_p = 2.38 - 0.033 - 0.5 * length;  // 1.827 m
  CHECK(e.cg_loaded == Approx((E * e.cg_empty + mp * x_p) / (E + mp)).epsilon(1e-12));
  // The CG travel this gives (about 0.08 m): none at all if the propellant sat at the dry CG.
  CHECK(e.cg_loaded - e.cg_empty == Approx(mp * (x_p - e.cg_empty) / (E + mp)).epsilon(1e-12));
  CHECK(e.cg_loaded - e.cg_empty > 0.06);
  // The designed case follows the propellant: m_case = eps/(1 - eps) m_p, eps 0.6116.
  const MassModelParameters m = p.design_config(big).mass_parameters();
  CHECK(m.motor.case_mass == Approx(0.6116 / (1 - 0.6116) * mp).epsilon(1e-12));
  // ... and the structure gives up what the case and fins took (empty mass held at E).
  CHECK(e.structure_slack ==
        Approx(E - 4.5 - 1.21 - 1.0 - m.motor.case_mass - 3 * 1.5 * 0.125 * 0.125 * 0.005 * 1850)
            .epsilon(1e-9));
  CHECK(e.structure_slack > 0.0);
}

TEST_CASE("A design file written from a design reads back to the same rocket", "[optimize]") {
  const Config c = load_config_file(kSecond);
  const DesignProblem p(c);
  const DesignPoint x{1.2 * c.motor.total_impulse(), 14.0, 0.09, 1.0};
  const Config d = p.design_config(x);
  const Config back = load_config_text(resolved_config_yaml(d), "design.yaml", ".");
  CHECK(back.motor.total_impulse() == Approx(x.impulse).epsilon(1e-12));
  CHECK(back.motor.burn_time() == Approx(d.motor.burn_time()).epsilon(1e-12));
  CHECK(back.mass_model().loaded().cg == Approx(d.mass_model().loaded().cg).epsilon(1e-12));
  CHECK(back.rocket.fins.span == Approx(0.09).epsilon(1e-12));
  const Config e = load_example_config();
  const Config de = DesignProblem(e).design_config({8500.0, 23.0, 0.1, 1.0});
  const Config eb = load_config_text(resolved_config_yaml(de), "design.yaml", ".");
  CHECK(eb.motor.total_impulse() == Approx(8500.0).epsilon(1e-12));  // constant thrust too
  CHECK(eb.mass_model().empty().cg == Approx(de.mass_model().empty().cg).epsilon(1e-12));
}

TEST_CASE("Design gradients agree with central differences to 1e-6 relative", "[optimize]") {
  // Constant C_D and the drag build-up (a C^1 curve in Mach) alike.
  const bool build_up = GENERATE(false, true);
  const DesignProblem p(build_up ? load_example_config({{"aerodynamics.cd", "build-up"}})
                                 : load_example_config());
  const std::vector<double> z{0.4, 0.45, 0.35};
  std::vector<double> c, grad, jac;
  p.fitness_gradient(z, c, grad, jac);
  // Reference: central differences with a step 100 times larger (truncation ~1e-8).
  const double h = 1e-4;
  for (std::size_t k = 0; k < z.size(); ++k) {
    std::vector<double> zp = z, zm = z, cp, cm;
    zp[k] += h;
    zm[k] -= h;
    const double fp = p.fitness(zp, cp), fm = p.fitness(zm, cm);
    CHECK(grad[k] == Approx((fp - fm) / (2 * h)).epsilon(1e-6).margin(1e-9));
    for (std::size_t i = 0; i < c.size(); ++i) {
      INFO("constraint " << p.constraints()[i].name << ", variable " << k);
      CHECK(jac[i * z.size() + k] == Approx((cp[i] - cm[i]) / (2 * h)).epsilon(1e-6).margin(1e-7));
    }
  }
}

TEST_CASE("Every solver reaches the example's design in the framework's band", "[optimize]") {
  check_agreement(load_example_config(), true);
  const DesignSolution s = solve_requirements(load_example_config(), SolverKind::slsqp);
  const DesignEvaluation e = DesignProblem(load_example_config()).evaluate(s.result.point);
  // The lightest impulse spans the band edge to edge: the heavier the rocket the less its CG
  // travels, and the empty mass grows until the spread is the band's 1 cal.
  CHECK(e.margins.min.margin == Approx(1.0).margin(1e-5));
  CHECK(e.margins.max.margin == Approx(2.0).margin(1e-5));
  CHECK(e.flight.apogee == Approx(3000.0).margin(1e-3));
}

TEST_CASE("Every solver reaches the same least-violation design", "[optimize]") {
  SECTION("the example with a 5 m/s launch wind") { check_agreement(windy_example(), false); }
  SECTION("the second rocket: feasible, then with a narrow band and a 6 m/s wind") {
    check_agreement(load_config_file(kSecond), true);
    check_agreement(windy_second(), false);
  }
}

TEST_CASE("Least violation: a point known by a one-dimensional search", "[optimize]") {
  // Only the fins free, a 1 to 1.5 cal band half as wide as the margin's spread: the least
  // violation is the fin size minimising (1 - SM_min)^2 + (SM_max - 1.5)^2, found here by a
  // golden-section search on the flights alone (no NLP), to 1e-7 of the range.
  const Config c = load_example_config({{"optimization.impulse.frozen", "true"},
                                        {"optimization.empty_mass.frozen", "true"},
                                        {"requirements.static_margin_max", "1.5"}});
  const DesignProblem p(c);
  REQUIRE(p.dimension() == 1);
  auto v = [&](double z) {
    const DesignEvaluation e = p.evaluate(p.point({z}));
    const double a = std::max(1.0 - e.margins.min.margin, 0.0);
    const double b = std::max(e.margins.max.margin - 1.5, 0.0);
    return a * a + b * b;
  };
  double lo = 0.0, hi = 1.0;
  const double g = 0.5 * (std::sqrt(5.0) - 1.0);
  double x1 = hi - g * (hi - lo), x2 = lo + g * (hi - lo), f1 = v(x1), f2 = v(x2);
  while (hi - lo > 1e-7) {
    if (f1 < f2) {
      hi = x2;
      x2 = x1;
      f2 = f1;
      x1 = hi - g * (hi - lo);
      f1 = v(x1);
    } else {
      lo = x1;
      x1 = x2;
      f1 = f2;
      x2 = lo + g * (hi - lo);
      f2 = v(x2);
    }
  }
  const double known = 0.5 * (lo + hi);
  for (SolverKind s : kAll) {
    INFO(solver_name(s));
    const DesignSolution r = solve_requirements(c, s);
    CHECK(r.least_violation);
    // Phase two moves it within the 1e-5 cal its relaxation allows (~3e-6 of the range).
    CHECK(p.scaled(r.result.point)[0] == Approx(known).margin(1e-4));
  }
}

TEST_CASE("Among the least-violation designs the objective chooses", "[optimize]") {
  // An impulse bound too low for the band: the least violation flies the most impulse on the
  // lightest rocket; the fins do not change that (constant C_D, empty mass fixed), so phase
  // two's objective (smallest impulse, ties to the smallest fins) takes the smallest fins that
  // meet the margin band there, the fin window's lower edge.
  const Config c = load_example_config(
      {{"optimization.impulse.max", "6000"}, {"optimization.empty_mass.min", "21"}});
  const DesignProblem p(c);
  const FinWindow w = fin_window(p, {6000.0, 21.0, 0.125, 1.0});
  REQUIRE_FALSE(w.empty);
  for (SolverKind s : {SolverKind::slsqp, SolverKind::ipopt, SolverKind::cobyla}) {
    INFO(solver_name(s));
    const DesignSolution r = solve_requirements(c, s);
    CHECK(r.least_violation);
    CHECK(r.result.point.impulse == Approx(6000.0).epsilon(1e-6));
    CHECK(r.result.point.empty_mass == Approx(21.0).epsilon(1e-6));
    CHECK(r.result.point.fin_size == Approx(w.lower).margin(1e-3 * 0.19));
  }
  // What would make it feasible: the extra impulse, checked to be the nearest that works.
  const DesignSolution s = solve_requirements(c, SolverKind::slsqp);
  const Diagnosis d = diagnose(c, s, SolverKind::slsqp);
  const Relaxation* more = nullptr;
  for (const Relaxation& x : d.relaxations)
    if (x.what == "total impulse") more = &x;
  REQUIRE(more != nullptr);
  CHECK(more->suffices);
  CHECK_THAT(more->text, Contains("N s more than the bound"));
  Config enough = c, short_of = c;
  enough.optimization.impulse.max = more->needed + 5.0;
  short_of.optimization.impulse.max = more->needed - 5.0;
  CHECK(solve_requirements(enough, SolverKind::slsqp).feasible);
  CHECK_FALSE(solve_requirements(short_of, SolverKind::slsqp).feasible);
}

TEST_CASE("Infeasibility becomes requirements for the subsystems", "[optimize]") {
  const Config c = windy_example();
  const DesignSolution s = solve_requirements(c, SolverKind::slsqp);
  REQUIRE_FALSE(s.feasible);
  const Diagnosis d = diagnose(c, s, SolverKind::slsqp);
  // The budget adds up: spread = CG travel between the extremes + the CP's Mach shift.
  const MarginBudget& b = d.budget;
  CHECK(b.spread == Approx(b.cg_part + b.mach_part).epsilon(1e-12));
  // The launch-wind limit is where the margin at rail exit meets the minimum, by definition.
  const DesignProblem p(c);
  const DesignEvaluation e = p.evaluate(s.result.point);
  // The wind case's cost by hand: the CP's forward move from alpha 0 to the design wind's
  // angle of attack at the rail-exit Mach (a 25 % change in the CP travel shows).
  {
    const SemiEmpiricalAero a = aero_model(p.design_config(s.result.point));
    const double alpha = std::atan2(c.optimization.design_wind, e.flight.rail_exit_speed);
    const double mach = e.margins.rail_exit.mach;
    const double by_hand = (a.x_cp(0.0, mach) - a.x_cp(alpha, mach)) / a.diameter();
    CHECK(b.wind_part > 0.0);
    CHECK(b.wind_part == Approx(by_hand).epsilon(0.1));
  }
  const LaunchWindLimit lw = b.launch_wind;
  REQUIRE(lw.kind == LaunchWindLimit::Kind::found);
  const SemiEmpiricalAero aero = aero_model(p.design_config(s.result.point));
  const double mach = e.margins.rail_exit.mach / std::cos(lw.alpha);
  CHECK((aero.x_cp(lw.alpha, mach) - e.margins.rail_exit.x_cg) / aero.diameter() ==
        Approx(1.0).margin(1e-9));
  CHECK(lw.wind == Approx(e.flight.rail_exit_speed * std::tan(lw.alpha)).epsilon(1e-12));
  // The fin window is empty: the wind needs bigger fins than the upper margin limit allows.
  CHECK(d.fins.empty);
  CHECK(d.fins.needs_at_least > d.fins.allows_at_most);
  // The upper margin limit that would make it feasible, checked to be the nearest: 0.01 cal
  // more and the problem is feasible, 0.01 cal less and it is not.
  const Relaxation* band = nullptr;
  bool cg = false;
  for (const Relaxation& x : d.relaxations) {
    if (x.what == "upper limit of the static margin") band = &x;
    cg |= x.what == "CG travel";
  }
  REQUIRE(band != nullptr);
  CHECK(band->suffices);
  CHECK(cg);
  Config wider = c, narrower = c;
  wider.requirements.static_margin_max = band->needed + 0.01;
  narrower.requirements.static_margin_max = band->needed - 0.01;
  CHECK(solve_requirements(wider, SolverKind::slsqp).feasible);
  CHECK_FALSE(solve_requirements(narrower, SolverKind::slsqp).feasible);
}

TEST_CASE("The CG travel the structure must not exceed", "[optimize]") {
  // Without the wind requirement but with a 0.8 cal band (1 to 1.8): the CG travel is what
  // the band cannot hold; the largest travel factor that meets every requirement, checked by
  // the problem at that factor (feasible) and 1 % above it (not).
  const Config c = load_example_config({{"requirements.static_margin_max", "1.8"}});
  const DesignSolution s = solve_requirements(c, SolverKind::slsqp);
  REQUIRE_FALSE(s.feasible);
  const Diagnosis d = diagnose(c, s, SolverKind::slsqp);
  const Relaxation* cg = nullptr;
  for (const Relaxation& x : d.relaxations)
    if (x.what == "CG travel") cg = &x;
  REQUIRE(cg != nullptr);
  REQUIRE(cg->suffices);
  CHECK(cg->needed < d.budget.cg_travel);
  const double k = cg->design.cg_travel_factor;
  CHECK(k > 0.0);
  CHECK(k < 1.0);
  for (const auto& [factor, feasible] : {std::pair{k * 0.99, true}, std::pair{k * 1.01, false}}) {
    ProblemOptions o;
    o.start = cg->design;
    o.start->cg_travel_factor = factor;
    // The same problem with the factor held: the optimize formulation, frozen at `factor`.
    const DesignProblem at(c, o);
    const SolverResult r = solve_design(at, SolverKind::slsqp);
    DesignPoint x = r.point;
    x.cg_travel_factor = factor;
    bool met = true;
    const DesignEvaluation e = at.evaluate(x);
    for (const Requirement& q : at.requirements()) met &= q.met(q.value(e), 1e-5);
    CHECK(met == feasible);
  }
}

TEST_CASE("The verdict names each failed check and where it fails", "[optimize]") {
  const Config c = load_example_config();
  const Verification v = verify_with_6dof(c, SolverKind::slsqp);
  const DesignProblem p(c);
  const DesignEvaluation two = p.evaluate(v.steps.back().solution.result.point);
  REQUIRE(v.six.error.empty());
  // The verification loop lands the 6DOF on the apogee and inside the band.
  const Verdict ok = make_verdict(p, two, v.six, std::nullopt);
  CHECK(ok.meets_every_requirement);
  CHECK_THAT(ok.summary, Contains("the Monte Carlo check is not part of this verdict"));
  CHECK(v.six.result.flight.apogee == Approx(3000.0).margin(5.0));
  // A Monte Carlo below the required 90 %: the verdict fails, naming it.
  const Verdict mc = make_verdict(p, two, v.six, MonteCarloOutcome{1000, 4, 0.001, 0.01});
  CHECK_FALSE(mc.meets_every_requirement);
  REQUIRE(mc.failures().size() == 1);
  CHECK_THAT(mc.failures()[0], Contains("Monte Carlo") && Contains(">= 90.0 %") &&
                                   Contains("0.400 %") && Contains("of 1000 samples"));
  // No 6DOF check: no verdict of "meets".
  CHECK_FALSE(make_verdict(p, two, std::nullopt, std::nullopt).meets_every_requirement);
  // A 6DOF that fails is a failed check with its reason.
  SixDofCheck crashed = v.six;
  crashed.error = "the rocket tumbles";
  const Verdict t = make_verdict(p, two, crashed, std::nullopt);
  CHECK_FALSE(t.meets_every_requirement);
  CHECK_THAT(t.summary, Contains("6DOF check: 6DOF flight to apogee failed: the rocket tumbles"));
  // A least-violation design: each failed requirement with where it fails.
  const Config w = windy_example();
  const DesignSolution s = solve_requirements(w, SolverKind::slsqp);
  const DesignProblem pw(w);
  const Verdict bad = make_verdict(pw, pw.evaluate(s.result.point),
                                   check_with_6dof(pw.design_config(s.result.point)), std::nullopt);
  CHECK_FALSE(bad.meets_every_requirement);
  bool margin = false, wind = false;
  for (const std::string& f : bad.failures()) {
    margin |= f.find("2DOF optimum: static margin over the ascent <= 2 cal") == 0 &&
              f.find("at burnout") != std::string::npos;
    wind |= f.find("in a 5 m/s cross wind") != std::string::npos &&
            f.find("at rail exit, alpha 12.") != std::string::npos;
  }
  CHECK(margin);
  CHECK(wind);
}

TEST_CASE("Requirement derivation: band edges, clipped intervals, fins re-sized per point",
          "[optimize]") {
  const Config c = load_config_file(kSecond);
  const DesignProblem p(c);
  const RequirementMap map = derive_requirements(p, 4, 3);
  REQUIRE(map.grid.size() == 12);
  const double d0 = c.rocket.fins.span;
  int interior = 0, clipped = 0;
  for (const MassInterval& iv : map.intervals) {
    // The thrust column of a curve stretched in time (scaling: time): the thrust stays, the
    // burn time grows with the impulse.
    CHECK(iv.thrust == Approx(c.motor.average_thrust()).epsilon(1e-9));
    CHECK(iv.burn_time ==
          Approx(c.motor.burn_time() * iv.impulse / c.motor.total_impulse()).epsilon(1e-9));
    if (std::isnan(iv.mass_min)) continue;
    CHECK(iv.mass_min <= iv.mass_max);
    const double a_max = p.evaluate({iv.impulse, iv.mass_max, d0, 1.0}).flight.apogee;
    if (iv.max_clipped) {
      CHECK(iv.mass_max == c.optimization.empty_mass.max);
      CHECK(a_max >= 3048.0 - 150.0);  // the band goes on past the bound
      ++clipped;
    } else {
      CHECK(a_max == Approx(3048.0 - 150.0).margin(1e-3));
      ++interior;
    }
  }
  CHECK(interior + clipped > 0);
  // Fins re-sized at each point: the smallest meeting Launch Canada's lower margin.
  int resized = 0;
  for (const MapPoint& pt : map.grid) {
    if (!pt.error.empty() || pt.fins.empty || pt.fins.lower_clipped) continue;
    CHECK(pt.resized_fin_size == Approx(pt.fins.lower).epsilon(1e-12));
    CHECK(pt.resized_margin_min == Approx(c.requirements.static_margin_min).margin(1e-6));
    ++resized;
  }
  CHECK(resized > 0);
}

TEST_CASE("caliber optimize reports in words and numbers", "[optimize]") {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() /
                                    ("caliber-test-optimize-" + std::to_string(getpid()));
  const OptimizeOutcome ok =
      run_optimize_study(load_example_config(), false, false, dir / "optimize-1");
  CHECK(ok.feasible);
  CHECK_THAT(ok.text, Contains("FEASIBLE design") && Contains("margin budget") &&
                          Contains("launch-wind limit") && Contains("fin window"));
  const OptimizeOutcome bad = run_optimize_study(windy_example(), false, false, dir / "optimize-2");
  CHECK_FALSE(bad.feasible);
  CHECK_THAT(bad.text, Contains("INFEASIBLE") && Contains("least-violation design") &&
                           Contains("the upper static-margin limit would have to be") &&
                           Contains("the largest launch wind") && Contains("FAIL"));
  std::filesystem::remove_all(dir);
}

TEST_CASE("Fins that cannot fit and flights that fail are reported", "[optimize]") {
  // Fins of 1.2 m and more no longer fit on the body.
  Config c = load_example_config();
  c.optimization.fin_size = {1.2, 1.5, false};
  CHECK_THROWS_WITH(DesignProblem(c), Contains("optimization.fin_size") &&
                                          Contains("no fin size in the bounds fits"));
  // A bound larger than what fits is lowered, and said so.
  c.optimization.fin_size = {0.06, 1.5, false};
  const DesignProblem p(c);
  CHECK(p.upper_bound(2) == Approx((2.38 - 0.254) / 2).epsilon(1e-8));
  REQUIRE(p.notes().size() == 1);
  CHECK_THAT(p.notes()[0], Contains("lowered to"));
}

TEST_CASE("derive reports the motor that was flown for each impulse", "[optimize][derive]") {
  // Issue 10, defect 5: with `scaling: time` the thrust column was scaled with the impulse,
  // though such a curve keeps its thrust and stretches its burn time.
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("caliber-test-derive-" + std::to_string(getpid()));
  const std::string eng =
      std::string(CALIBER_SOURCE_DIR).append("/examples/motors/Cesaroni_7579M1520-P.eng");
  struct Case {
    std::vector<Override> set;
    bool keeps_thrust;  // scaling time (else the burn time is kept: thrust = I / t_b)
  };
  const std::vector<Case> cases{
      {{{"motor.file", eng}, {"motor.scaling", "time"}}, true},
      {{{"motor.file", eng}, {"motor.scaling", "thrust"}}, false},
      {{}, false},  // the example's constant thrust: 1706 N for 4.6 s
  };
  for (const Case& k : cases) {
    const Config c = load_example_config(k.set);
    std::filesystem::remove_all(dir);
    run_derive_study(c, 3, 2, dir);
    const std::vector<CsvRecord> rows = read_csv_file(dir / "mass_intervals.csv");
    REQUIRE(rows.size() == 4);
    for (std::size_t i = 1; i < rows.size(); ++i) {
      const double impulse = csv_number(rows[i].fields[0]);
      const double thrust = csv_number(rows[i].fields[1]);
      const double burn_time = csv_number(rows[i].fields[2]);
      const double propellant = csv_number(rows[i].fields[3]);
      const double k_i = impulse / c.motor.total_impulse();
      INFO(c.motor.name() << " at " << impulse << " N s");
      // Relative 1e-9: the rescaled curve's integrals, exact but for rounding.
      CHECK(thrust ==
            Approx(c.motor.average_thrust() * (k.keeps_thrust ? 1.0 : k_i)).epsilon(1e-9));
      CHECK(propellant == Approx(c.motor.propellant_mass() * k_i).epsilon(1e-9));
      CHECK(burn_time == Approx(c.motor.burn_time() * (k.keeps_thrust ? k_i : 1.0)).epsilon(1e-9));
    }
  }
  std::filesystem::remove_all(dir);
}

TEST_CASE("A design on the ballast's floor is the parts' mass exactly, not a rounding below",
          "[optimize]") {
  // tests/data/design/second_rocket.yaml's optimum has no ballast left; the solver returned an
  // empty mass 1e-13 kg below its parts, which the mass model (and the design file written
  // from it) refused. design_config puts such a point on the floor; a point clearly below
  // (10 g) stays below and is refused.
  const Config c =
      load_config_file(std::string(CALIBER_SOURCE_DIR) + "/tests/data/design/second_rocket.yaml");
  const DesignProblem problem(c);
  DesignPoint p;
  p.impulse = c.motor.total_impulse();
  p.fin_size =
      c.rocket.fins.shape == FinShape::clipped_delta ? c.rocket.fins.size : c.rocket.fins.span;
  p.empty_mass = c.rocket.mass.empty;
  const double slack = problem.evaluate(p).structure_slack;  // the ballast at the file's mass
  REQUIRE(slack > 0.0);
  p.empty_mass = c.rocket.mass.empty - slack - 1e-13;
  const Config floor = problem.design_config(p);
  CHECK(floor.rocket.mass.empty >= p.empty_mass);
  CHECK(floor.rocket.mass.empty == Approx(c.rocket.mass.empty - slack).epsilon(1e-12));
  CHECK_NOTHROW(floor.mass_model());
  p.empty_mass = c.rocket.mass.empty - slack - 0.01;
  CHECK_THROWS_WITH(problem.design_config(p).mass_model(),
                    Catch::Contains("the ballast that makes up the difference cannot be negative"));
}

TEST_CASE("The verification loop lowers the 2DOF's Mach limit until the 6DOF keeps it",
          "[optimize]") {
  // The example with the drag build-up and a 3.5 cal upper bound: the 2DOF optimum sits on
  // the Mach limit (0.8) and the 6DOF flew 0.801 there, failing its check. The loop lowers
  // the 2DOF's limit by the 6DOF's excess: the 6DOF then keeps 0.8 and the verdict passes.
  const Config c = load_example_config(
      {{"aerodynamics.cd", "build-up"}, {"requirements.static_margin_max", "3.5"}});
  const Verification v = verify_with_6dof(c, SolverKind::slsqp);
  REQUIRE(v.six.error.empty());
  REQUIRE(v.steps.size() >= 2);
  CHECK(v.steps.front().max_mach_2dof == 0.8);
  CHECK(v.steps.back().max_mach_2dof < 0.8);
  CHECK(v.steps.back().max_mach_2dof > 0.79);  // by the excess, a few thousandths
  CHECK(v.six.result.flight.max_mach <= 0.8);
  CHECK(v.six.result.flight.apogee == Approx(3000.0).margin(5.0));
  const DesignProblem p(c);
  const Verdict verdict =
      make_verdict(p, p.evaluate(v.steps.back().solution.result.point), v.six, std::nullopt);
  CHECK(verdict.meets_every_requirement);
}

TEST_CASE("The requirement map labels its contours and marks the chosen design", "[optimize]") {
  // Issue 16: contour lines that carry no values and no mark of the design.
  const DeriveStudy s = compute_derive_study(load_example_config(), 3, 2);
  const std::string plain = derive_gnuplot_script(s);
  CHECK_THAT(plain, Contains("with labels boxed"));  // each contour's level on it
  CHECK_THAT(plain, !Contains("with points"));
  const std::string marked =
      derive_gnuplot_script(s, {{7984.2, 23.15, "design: 7984 N s, 23.15 kg"}});
  CHECK_THAT(marked, Contains("set label 'design: 7984 N s, 23.15 kg' at 7984.2,23.15"));
  CHECK_THAT(marked, Contains("'-' using 1:2 with points") && Contains("\n7984.2 23.15\ne\n"));
  // A quote in a label cannot end gnuplot's string.
  CHECK_THAT(derive_gnuplot_script(s, {{1, 2, "it's"}}), Contains("set label 'it s'"));
}
