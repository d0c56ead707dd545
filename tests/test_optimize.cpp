// The design problem and its solvers: gradients against central differences, agreement of
// the NLopt and Ipopt back ends, a problem with a known answer (a bracketing root solve),
// infeasibility reported in words, and exceptions carried out of the solvers' callbacks.
#include <unistd.h>

#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>

#include "lib/core/errors.hpp"
#include "lib/io/config.hpp"
#include "lib/io/csv.hpp"
#include "optimize/derive.hpp"
#include "optimize/design_problem.hpp"
#include "optimize/solvers.hpp"
#include "sim/integrators.hpp"
#include "studies/design_study.hpp"
#include "tests/scratch.hpp"

using namespace caliber;

namespace {

// The example with the drag build-up (fin size costs apogee, so D is determined) and an
// upper static-margin bound of 3.5 cal, which makes it feasible: with the framework's CG
// travel the 1-2 cal band is not reachable in caliber's aerodynamic model (see README).
Config feasible_example() {
  return load_example_config(
      {{"aerodynamics.cd", "build-up"}, {"requirements.static_margin_max", "3.5"}});
}

}  // namespace

TEST_CASE("Design gradients agree with central differences to 1e-6 relative", "[optimize]") {
  // Constant C_D and the drag build-up (a C^1 curve in Mach) alike.
  const bool build_up = GENERATE(false, true);
  const DesignProblem p(build_up
                            ? feasible_example()
                            : load_example_config({{"requirements.static_margin_max", "3.5"}}));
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

TEST_CASE("NLopt and Ipopt reach the same design", "[optimize]") {
  const DesignProblem p(feasible_example());
  const SolverResult a = solve_design(p, SolverKind::slsqp);
  const SolverResult b = solve_design(p, SolverKind::ipopt);
  const SolverResult c = solve_design(p, SolverKind::cobyla);
  CHECK(a.solver_converged);
  CHECK(b.solver_converged);
  for (const SolverResult* r : {&b, &c}) {
    CHECK(r->point.impulse == Approx(a.point.impulse).epsilon(1e-3));
    CHECK(r->point.empty_mass == Approx(a.point.empty_mass).epsilon(1e-3));
    CHECK(r->point.fin_size == Approx(a.point.fin_size).epsilon(1e-3));
  }
  CHECK(a.constraints[0] == Approx(0.0).margin(1e-6));  // apogee on target
}

TEST_CASE("Impulse alone free: the optimum is the root of apogee(I) = target", "[optimize]") {
  const Config c = load_example_config({{"optimization.empty_mass.frozen", "true"},
                                        {"optimization.fin_size.frozen", "true"},
                                        {"requirements.static_margin_min", "0"},
                                        {"requirements.static_margin_max", "10"}});
  const DesignProblem p(c);
  REQUIRE(p.dimension() == 1);
  auto miss = [&](double impulse) {
    return p.evaluate({impulse, c.rocket.mass.empty, c.rocket.fins.size}).flight.apogee - 3000.0;
  };
  const double lo = c.optimization.impulse.min, hi = c.optimization.impulse.max;
  const double root = find_root(miss, lo, hi, miss(lo), miss(hi));
  for (SolverKind s : {SolverKind::slsqp, SolverKind::ipopt}) {
    const SolverResult r = solve_design(p, s);
    CHECK(r.point.impulse == Approx(root).epsilon(1e-6));
  }
}

TEST_CASE("Infeasible requirements are reported, naming the requirement and by how much",
          "[optimize]") {
  // The example's static-margin band cannot be met with its CG travel and design wind.
  const OptimizeOutcome band = run_optimize_study(load_example_config(), false, false,
                                                  caliber::testing::scratch_dir("optimize-1"));
  CHECK_FALSE(band.feasible);
  CHECK_THAT(band.text, Catch::Contains("INFEASIBLE") &&
                            Catch::Contains("static margin at rail exit") &&
                            Catch::Contains("violated by"));
  // No impulse in the bounds reaches the target.
  const Config weak = feasible_example();
  Config c = weak;
  c.optimization.impulse = {3000.0, 4000.0, false};
  const OptimizeOutcome impulse =
      run_optimize_study(c, false, false, caliber::testing::scratch_dir("optimize-2"));
  CHECK_FALSE(impulse.feasible);
  CHECK_THAT(impulse.text, Catch::Contains("apogee in the band") && Catch::Contains("violated by"));
}

TEST_CASE("An exception in a callback stops the solver and is reported", "[optimize]") {
  // Fins of 1.2 m and more no longer fit on the body: every flight fails.
  Config c = feasible_example();
  c.optimization.fin_size = {1.2, 1.5, false};
  const DesignProblem p(c);
  for (SolverKind s : {SolverKind::slsqp, SolverKind::cobyla, SolverKind::ipopt}) {
    CHECK_THROWS_WITH(solve_design(p, s), Catch::Contains("no longer fit"));
  }
}

TEST_CASE("Requirement derivation: the mass interval's edges put the apogee on the band edges",
          "[optimize]") {
  const Config c = load_example_config();
  const DesignProblem p(c);
  const RequirementMap map = derive_requirements(p, 5, 4);
  REQUIRE(map.grid.size() == 20);
  int interior = 0;
  for (const MassInterval& iv : map.intervals) {
    if (std::isnan(iv.mass_min)) continue;
    CHECK(iv.mass_min <= iv.mass_max);
    const double a_max = p.evaluate({iv.impulse, iv.mass_max, c.rocket.fins.size}).flight.apogee;
    if (iv.mass_max < c.optimization.empty_mass.max) {
      CHECK(a_max == Approx(2900.0).margin(1e-3));
      ++interior;
    }
  }
  CHECK(interior > 0);
  // Apogee falls with mass along each impulse row (the property the root solve relies on).
  for (std::size_t i = 0; i < map.impulses.size(); ++i) {
    for (std::size_t j = 1; j < map.masses.size(); ++j) {
      CHECK(map.grid[i * 4 + j].apogee < map.grid[i * 4 + j - 1].apogee);
    }
  }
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
      const double propellant = csv_number(rows[i].fields[2]);
      const double k_i = impulse / c.motor.total_impulse();
      INFO(c.motor.name() << " at " << impulse << " N s");
      // Relative 1e-9: the rescaled curve's integrals, exact but for rounding.
      CHECK(thrust ==
            Approx(c.motor.average_thrust() * (k.keeps_thrust ? 1.0 : k_i)).epsilon(1e-9));
      CHECK(propellant == Approx(c.motor.propellant_mass() * k_i).epsilon(1e-9));
    }
  }
  std::filesystem::remove_all(dir);
}
