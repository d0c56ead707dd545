// Hardening of the physics (issue 13): lookups that stay inside their tables on NaN, flights
// that stop with a located reason when their state stops being finite, the adaptive step that
// retries a non-finite trial, the 2DOF rail phase at the signed along-rail speed against the
// closed-form motion of a kick-pause-burn motor, and the messages of each failure.
#include <catch2/catch.hpp>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iomanip>
#include <limits>
#include <memory>
#include <span>
#include <sstream>
#include <string>
#include <string_view>
#include <tuple>
#include <vector>

#include "lib/aero/aero_tables.hpp"
#include "lib/aero/drag.hpp"
#include "lib/core/errors.hpp"
#include "lib/core/units.hpp"
#include "lib/environment/atmosphere.hpp"
#include "lib/environment/wind.hpp"
#include "lib/io/config.hpp"
#include "lib/propulsion/motor.hpp"
#include "sim/flight2d.hpp"
#include "sim/flight6d.hpp"
#include "sim/flight_driver.hpp"

using namespace caliber;

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kG = 9.80665;

// ---------------------------------------------------------------------------------------
// The kick-pause-burn rail reference.

// A thrust curve that kicks the rocket part way up the rail, lets it stop there, then burns
// it off the rail: 300 N for 0.3 s, 0.69 s of nothing, 300 N to 3 s.
Motor kick_pause_burn() {
  return Motor::from_curve({{0.0, 300.0},
                            {0.3, 300.0},
                            {0.31, 0.0},
                            {1.0, 0.0},
                            {1.01, 300.0},
                            {3.0, 300.0},
                            {3.01, 0.0}},
                           1e-9, "kick-pause-burn");
}

constexpr double kRocketMass = 10.0;  // [kg] constant to 1e-10 (1e-9 kg of propellant)
constexpr double kRailLength = 5.0;   // [m] vertical

// The closed-form motion along a frictionless vertical rail without drag: on each linear
// piece of the thrust curve the acceleration a = T(t)/m - g is linear in time, so the speed
// is quadratic and the travel cubic in closed form. The rocket rests (does not slide back)
// while it is stopped and a <= 0. Roots of these polynomials are found by bisection to
// round-off. Returns the time and speed at which the travel reaches kRailLength, or the
// time it comes to rest after burnout as exit_time < 0.
struct RailExit {
  double time, speed, rest_time, rest_travel;
};

RailExit closed_form_rail(const Motor& motor) {
  const std::vector<ThrustPoint>& p = motor.points();
  double x = 0.0, v = 0.0, rest_time = 0.0, rest_travel = 0.0;
  bool resting = p.front().thrust / kRocketMass - kG <= 0.0;
  auto bisect = [](auto f, double lo, double hi) {
    for (int i = 0; i < 200; ++i) {
      const double mid = 0.5 * (lo + hi);
      ((f(lo) > 0.0) == (f(mid) > 0.0) ? lo : hi) = mid;
    }
    return 0.5 * (lo + hi);
  };
  for (std::size_t i = 0; i + 1 < p.size() + 1; ++i) {
    // Piece i: [t0, t1] with a(tau) = a0 + k tau; after the last point the thrust is zero.
    const bool after = i + 1 >= p.size();
    const double t0 = p[std::min(i, p.size() - 1)].time;
    const double t1 = after ? t0 + 100.0 : p[i + 1].time;
    const double a0 = (after ? 0.0 : p[i].thrust) / kRocketMass - kG;
    const double k = after ? 0.0 : (p[i + 1].thrust - p[i].thrust) / kRocketMass / (t1 - t0);
    double tau = 0.0;  // time into the piece
    const double len = t1 - t0;
    auto acc = [&](double s) { return a0 + k * s; };
    while (tau < len) {
      if (resting) {
        // Starts again where a turns positive (a is linear in the piece).
        if (acc(len) <= 0.0) break;
        tau = acc(tau) > 0.0 ? tau : bisect(acc, tau, len);
        resting = false;
        continue;
      }
      const double x0 = x, v0 = v, s0 = tau;
      auto speed = [&](double s) {
        const double d = s - s0;
        return v0 + acc(s0) * d + 0.5 * k * d * d;
      };
      auto travel = [&](double s) {
        const double d = s - s0;
        return x0 + v0 * d + 0.5 * acc(s0) * d * d + k * d * d * d / 6.0;
      };
      // The first zero of the speed, then of travel - L, in the piece (a fine scan brackets
      // them; the speed is quadratic, so 1000 cells cannot hide two roots in one).
      double stop = -1.0, exit = -1.0;
      const int cells = 1000;
      for (int c = 0; c < cells && stop < 0.0 && exit < 0.0; ++c) {
        const double a = s0 + (len - s0) * c / cells, b = s0 + (len - s0) * (c + 1) / cells;
        if (travel(b) >= kRailLength) {
          exit = bisect([&](double s) { return travel(s) - kRailLength; }, a, b);
        } else if (speed(b) < 0.0) {
          stop = bisect(speed, a, b);
        }
      }
      if (exit >= 0.0) return {t0 + exit, speed(exit), -1.0, 0.0};
      if (stop >= 0.0) {
        x = travel(stop);
        v = 0.0;
        resting = true;
        rest_time = t0 + stop;
        rest_travel = x;
        if (after) return {-1.0, 0.0, rest_time, rest_travel};
        tau = stop;
        continue;
      }
      x = travel(len);
      v = speed(len);
      tau = len;
    }
    if (after && resting) return {-1.0, 0.0, rest_time, rest_travel};
  }
  return {-1.0, 0.0, rest_time, rest_travel};
}

PointMassVehicle rail_rocket(const Motor& motor) {
  PointMassVehicle v;
  v.motor = motor;
  v.mass = MassModel::linear({{kRocketMass + 1e-9, 0.0, Eigen::Vector3d::Ones()},
                              {kRocketMass, 0.0, Eigen::Vector3d::Ones()}});
  v.reference_area = 0.0126;
  v.drag = DragCurve::constant(0.0);
  v.launch.gravity = kG;
  v.launch.rail_length = kRailLength;
  v.launch.rail_elevation = kPi / 2;
  return v;
}

// The same rocket as a rigid body with zero aerodynamic coefficients.
RigidBodyVehicle rail_rigid_body(const Motor& motor) {
  RigidBodyVehicle v;
  v.motor = motor;
  v.mass = MassModel::linear({{kRocketMass + 1e-9, 1.5, Eigen::Vector3d(0.08, 10.0, 10.0)},
                              {kRocketMass, 1.5, Eigen::Vector3d(0.08, 10.0, 10.0)}});
  std::vector<double> axis{-0.5, 0.5};
  std::array<std::vector<double>, kCoefficientCount> c;
  for (auto& t : c) t.assign(4, 0.0);
  v.tables = std::make_shared<const AeroTables>(axis, axis, std::vector<double>{0.1}, std::move(c),
                                                AeroReference{0.0126, 0.127, 0.127, 1.5});
  v.diameter = 0.127;
  v.launch.gravity = kG;
  v.launch.rail_length = kRailLength;
  v.launch.rail_elevation = kPi / 2;
  return v;
}

Flight2DOptions rk4_2d(double step) {
  Flight2DOptions o;
  o.integrator.method = Integrator::rk4;
  o.integrator.step = step;
  return o;
}

Flight6DOptions options_6d(Integrator m, double step, double tolerance = 1e-8) {
  Flight6DOptions o;
  o.integrator.method = m;
  o.integrator.step = step;
  o.integrator.tolerance = tolerance;
  return o;
}

// ---------------------------------------------------------------------------------------
// A toy system for the driver: free flight of dy/dt = -y (exact e^-t) whose right-hand side
// is NaN for y < 0, a region the solution never enters but a long explicit trial step does.

struct DecaySystem {
  using State = Eigen::Matrix<double, 1, 1>;
  State derivative(double, const State& y, Phase) const {
    State d;
    d[0] = y[0] < 0.0 ? kNaN : -y[0];
    return d;
  }
  double rail_travel(const State&) const { return 0.0; }
  double rail_speed(const State&) const { return 0.0; }
  double rail_length() const { return 1.0; }
  double climb_rate(const State&) const { return 1.0; }
  double speed_rate(const State&, const State&) const { return 0.0; }
  std::span<const double> breakpoints() const { return {}; }
  void normalise(State&) const {}
  void check(double, const State&) const {}
  std::string_view model_name() const { return "decay"; }
  std::string_view quantity_name(int) const { return "y"; }
};

struct LastState {
  double t = 0.0, y = 0.0;
  void step(double tt, const DecaySystem::State& yy, const DecaySystem::State&, const Phase&) {
    t = tt;
    y = yy[0];
  }
  void event(FlightEvent, double, const DecaySystem::State&, const DecaySystem::State&,
             const Phase&) {}
  void sample(double, const DecaySystem::State&, const DecaySystem::State&, const Phase&) {}
};

}  // namespace

// ---------------------------------------------------------------------------------------

TEST_CASE("Lookups return NaN for a NaN argument and stay inside their tables", "[hardening]") {
  // Before issue 13 each of these binary-searched on NaN and read one element past its array
  // (AddressSanitizer: heap-buffer-overflow); under the sanitizer build a read out of bounds
  // fails this test, and the NaN must reach the caller rather than a finite edge value.
  const Motor curve =
      Motor::from_curve({{0.0, 0.0}, {0.1, 100.0}, {1.0, 80.0}, {1.2, 0.0}}, 0.1, "curve");
  CHECK(std::isnan(curve.thrust(kNaN)));
  CHECK(std::isnan(curve.impulse_delivered(kNaN)));
  CHECK(std::isnan(curve.burned_fraction(kNaN)));
  CHECK(std::isnan(Motor::constant(100.0, 1.0, 0.1).thrust(kNaN)));
  // Finite arguments are unchanged: the trapezoid of the first corner, 0.5 * 0.1 s * 100 N.
  CHECK(curve.impulse_delivered(0.1) == Approx(5.0).epsilon(1e-12));

  const DragCurve drag({0.0, 0.5, 1.0, 1.5}, {0.3, 0.32, 0.5, 0.45}, {0.35, 0.37, 0.55, 0.5});
  CHECK(std::isnan(drag.cd(kNaN, true)));
  CHECK(std::isnan(drag.cd(kNaN, false)));
  CHECK(drag.cd(0.5, true) == Approx(0.32).epsilon(1e-12));

  std::vector<double> angles{-0.2, 0.0, 0.2};
  std::array<std::vector<double>, kCoefficientCount> c;
  for (auto& t : c) t.assign(3 * 3 * 2, 1.0);
  const AeroTables tables(angles, angles, {0.1, 0.8}, c, AeroReference{0.0126, 0.127, 0.127, 1.5},
                          {0.05, 0.05});
  for (const auto& [a, b, m] :
       {std::tuple{kNaN, 0.0, 0.5}, std::tuple{0.0, kNaN, 0.5}, std::tuple{0.0, 0.0, kNaN}}) {
    MachSlopes slopes;
    const CoefficientSet v = tables.evaluate(a, b, m, slopes);
    for (double x : v) CHECK(std::isnan(x));
  }
  CHECK(std::isnan(tables.power_on_ca_reduction(kNaN)));
  CHECK(std::isnan(tables.slopes(kNaN).cn_alpha));
  CHECK(tables.evaluate(0.1, 0.0, 0.5)[kCA] == Approx(1.0).epsilon(1e-12));

  const AtmosphereProfile profile({0.0, 1000.0, 3000.0}, {288.0, 282.0, 270.0}, {});
  CHECK(std::isnan(profile.at(kNaN).density));
  CHECK(std::isnan(Atmosphere().at(kNaN).density));
  const TabulatedWind wind({0.0, 100.0, 1000.0}, {1.0, 2.0, 3.0}, {0.0, 0.0, 1.0});
  CHECK(std::isnan(wind.velocity(kNaN).x()));
}

TEST_CASE("A flight whose state stops being finite names the time, the phase and the quantity",
          "[hardening]") {
  // The reproducer: an empty mass of 1e-300 kg (accepted before the range was
  // tightened) overflows the acceleration at burnout. The physics below is driven directly so
  // that the driver's check, not the config range, is what is tested.
  Config c = load_example_config({});
  PointMassVehicle v = PointMassVehicle::from_config(c);
  v.mass = MassModel::linear({{1e-300 + c.motor.propellant_mass(), 1.6, Eigen::Vector3d::Ones()},
                              {1e-300, 1.5, Eigen::Vector3d::Ones()}});
  try {
    fly_2dof(v, rk4_2d(0.01));
    FAIL("the flight should have stopped");
  } catch (const SimulationError& e) {
    const std::string what = e.what();
    CHECK_THAT(what, Catch::Contains("the 2DOF state became non-finite in free flight"));
    CHECK_THAT(what, Catch::Contains("velocity is"));
    CHECK_THAT(what, Catch::Contains("fixed step 0.01 s"));
    // The coast after burnout (4.6 s) is where the drag over 1e-300 kg overflows.
    CHECK(e.time() == Approx(c.motor.burn_time()).margin(0.02));
  }
  // The 6DOF reproducer, sim --model 6dof --set simulation.step=1: RK4 at 1 s
  // diverges within a few steps of rail exit.
  const RigidBodyVehicle rb = RigidBodyVehicle::from_config(c);
  Flight6DOptions o = Flight6DOptions::from_config(c.simulation);
  o.integrator.step = 1.0;
  CHECK_THROWS_WITH(fly_6dof(rb, o), Catch::Contains("the 6DOF state became non-finite") &&
                                         Catch::Contains("in free flight") &&
                                         Catch::Contains("fixed step 1 s"));
}

TEST_CASE("A flown result with a non-finite output is refused by name", "[hardening]") {
  FlightResult r;
  r.apogee = 3000.0;
  r.apogee_time = 30.0;
  CHECK_NOTHROW(require_finite_result(r, "2DOF"));
  r.static_margin_rail_exit = kNaN;  // what a 1e-300 m diameter gave, printed as -nan
  CHECK_THROWS_WITH(require_finite_result(r, "2DOF"),
                    Catch::Contains("its static margin at rail exit is nan"));
  // Without a stability model the 6DOF's margins are NaN by design.
  CHECK_NOTHROW(require_finite_result(r, "6DOF", false));
  r.apogee = INFINITY;
  CHECK_THROWS_WITH(require_finite_result(r, "6DOF", false), Catch::Contains("apogee is inf"));
}

TEST_CASE("Dormand-Prince retries a trial step that is not finite", "[hardening][integrators]") {
  // dy/dt = -y from y = 1 with a first step of 10 s: the trial's stages go below zero, where
  // the right-hand side is NaN. The step must be rejected and retried shorter; the solution
  // then follows e^-t to the tolerance (1e-8 per step, a few hundred steps: 1e-6 is ample).
  DecaySystem sys;
  IntegratorSettings s;
  s.method = Integrator::dopri;
  s.step = 10.0;
  s.tolerance = 1e-8;
  s.max_time = 5.0;
  s.free_flight = true;
  LastState last;
  IntegrationStats stats;
  DecaySystem::State y0;
  y0[0] = 1.0;
  const double t_end = integrate_flight(sys, y0, s, last, &stats);
  CHECK(t_end == Approx(5.0));
  CHECK(last.y == Approx(std::exp(-5.0)).epsilon(1e-6));
  CHECK(stats.rejected >= 1);
  // A fixed step cannot retry: RK4 at 10 s stops, naming the quantity and the step.
  s.method = Integrator::rk4;
  s.max_time = 50.0;
  CHECK_THROWS_WITH(integrate_flight(sys, y0, s, last),
                    Catch::Contains("the decay state became non-finite in free flight") &&
                        Catch::Contains("fixed step 10 s"));
}

TEST_CASE("The 6DOF Dormand-Prince flies the example's 5 m/s wind at every tolerance",
          "[hardening][integrators][6dof]") {
  // Before issue 13 a non-finite trial step at rail exit aborted the flight at every
  // tolerance >= 3e-5. Reference: the same flight at 1e-10 (converged to well under 1 mm, see
  // docs/notes/integrator-tolerance.md). Tolerances up to 1e-3 stay within 0.5 m of it (the
  // measured error at 1e-3 is below 0.1 m); a 25 % change of apogee is 800 m.
  const Config c = load_example_config({});
  REQUIRE(c.wind.speed == Approx(5.0));
  const RigidBodyVehicle rb = RigidBodyVehicle::from_config(c);
  const double reference =
      fly_6dof(rb, options_6d(Integrator::dopri, 0.01, 1e-10)).result.flight.apogee;
  for (double tol : {1e-3, 3e-4, 1e-4, 3e-5, 1e-5, 1e-6}) {
    INFO("tolerance " << tol);
    const Flight6DOutput out = fly_6dof(rb, options_6d(Integrator::dopri, 0.01, tol));
    CHECK(out.result.flight.apogee == Approx(reference).margin(0.5));
    // The retried trials after rail exit reached Mach 73 and 141 deg of angle of attack; the
    // flight itself stays at Mach 0.77 and 12 deg, inside the tables: no count of rejected
    // trials may reach its diagnostics.
    CHECK(out.result.table_range_evaluations == 0);
    CHECK(out.result.max_mach_beyond_tables == 0.0);
  }
}

TEST_CASE("The 2DOF rail phase follows the signed along-rail speed of a kick-pause-burn motor",
          "[hardening][flight2d]") {
  // Reference: the closed-form motion above. Every piece of it is a polynomial of degree <= 3
  // in time that RK4 integrates exactly, the thrust corners are step ends, and the stop and
  // restart are roots of exact interpolants: what is left is round-off and the 1e-10 relative
  // mass change, so 1e-7 is a wide tolerance. Before issue 13 the along-rail speed was
  // |V|: the rocket kept climbing the rail while falling during the pause and left it at
  // 1.495 s and 9.19 m/s instead of 1.466 s and 9.27 m/s, and its vertical velocity went
  // negative on the rail, which this test catches.
  const Motor motor = kick_pause_burn();
  const RailExit ref = closed_form_rail(motor);
  REQUIRE(ref.time > 1.0);  // it stops on the rail during the pause and leaves after 1.01 s
  Flight2DOptions o = rk4_2d(0.01);
  o.record_trajectory = true;
  o.integrator.output_interval = 0.01;
  const Flight2DOutput out = fly_2dof(rail_rocket(motor), o);
  CHECK(out.result.rail_exit_time == Approx(ref.time).epsilon(1e-7));
  CHECK(out.result.rail_exit_speed == Approx(ref.speed).epsilon(1e-7));
  // While on the rail it never moves down it, and during the pause it rests where it stopped.
  const RailExit stop =
      closed_form_rail(Motor::from_curve({{0.0, 300.0}, {0.3, 300.0}, {0.31, 0.0}}, 1e-9, "kick"));
  for (const TrajectorySample& s : out.trajectory) {
    if (!s.on_rail) break;
    CHECK(s.velocity_up >= -1e-9);
    if (s.time > stop.rest_time + 1e-6 && s.time < 1.0) {
      CHECK(s.altitude == Approx(stop.rest_travel).epsilon(1e-7));
      CHECK(s.velocity_up == Approx(0.0).margin(1e-9));
    }
  }
  // The 6DOF flies the same rail phase (its rail equations are the same along-rail motion).
  const Flight6DOutput rb = fly_6dof(rail_rigid_body(motor), options_6d(Integrator::rk4, 0.01));
  CHECK(rb.result.flight.rail_exit_time == Approx(ref.time).epsilon(1e-7));
  CHECK(rb.result.flight.rail_exit_speed == Approx(ref.speed).epsilon(1e-7));
}

TEST_CASE("A rocket that comes to rest on the rail after burnout did not leave the rail",
          "[hardening][flight2d][6dof]") {
  // A kick alone: it stops 2.78 m up the 5 m rail (closed form) after the motor burned out.
  const Motor kick = Motor::from_curve({{0.0, 300.0}, {0.3, 300.0}, {0.31, 0.0}}, 1e-9, "kick");
  const RailExit ref = closed_form_rail(kick);
  REQUIRE(ref.time < 0.0);
  std::ostringstream where;  // the travel to two decimals, truncated: "came to rest 2.78"
  where << "came to rest " << std::fixed << std::setprecision(2)
        << std::floor(ref.rest_travel * 100.0) / 100.0;
  for (bool six : {false, true}) {
    INFO((six ? "6DOF" : "2DOF"));
    try {
      if (six) {
        fly_6dof(rail_rigid_body(kick), options_6d(Integrator::rk4, 0.01));
      } else {
        fly_2dof(rail_rocket(kick), rk4_2d(0.01));
      }
      FAIL("the flight should have stopped on the rail");
    } catch (const SimulationError& e) {
      CHECK_THAT(e.what(), Catch::Contains("the rocket did not leave the rail") &&
                               Catch::Contains(where.str()) &&
                               Catch::Contains("after the motor burned"));
      CHECK(e.time() == Approx(ref.rest_time).epsilon(1e-7));
    }
  }
  // Kick, pause and a second burn too weak to move it: held until burnout.
  const Motor weak = Motor::from_curve(
      {{0.0, 300.0}, {0.3, 300.0}, {0.31, 0.0}, {1.0, 0.0}, {1.01, 50.0}, {2.0, 50.0}}, 1e-9,
      "weak");
  CHECK_THROWS_WITH(fly_2dof(rail_rocket(weak), rk4_2d(0.01)),
                    Catch::Contains("did not leave the rail") &&
                        Catch::Contains("before its thrust could move it again"));
}

TEST_CASE("A stable rocket at a too-long fixed step is not reported as tumbling",
          "[hardening][6dof]") {
  // The reproducer: the example (static margin 1.1 to 2.0 calibers) at RK4 0.5 s.
  const Config c = load_example_config({});
  const RigidBodyVehicle rb = RigidBodyVehicle::from_config(c);
  Flight6DOptions o = Flight6DOptions::from_config(c.simulation);
  o.integrator.step = 0.5;
  try {
    fly_6dof(rb, o);
    FAIL("RK4 at 0.5 s should diverge");
  } catch (const SimulationError& e) {
    const std::string what = e.what();
    // Either check may catch the divergence first (the oscillation's growth, or the state
    // leaving the numbers when the large-alpha aerodynamics push it further): both name the
    // step and the remedy, and neither blames the rocket.
    CHECK_THAT(what, Catch::Contains("the integration became unstable, not the rocket") ||
                         Catch::Contains("fixed step 0.5 s"));
    CHECK_THAT(what, Catch::Contains("simulation.step") && Catch::Contains("dopri"));
    CHECK_THAT(what, !Catch::Contains("tumbles") && !Catch::Contains("statically unstable"));
  }
  // At 0.1 s (a tenth of the period) it flies to within 1 m of the 0.01 s apogee.
  o.integrator.step = 0.01;
  const double fine = fly_6dof(rb, o).result.flight.apogee;
  o.integrator.step = 0.1;
  CHECK(fly_6dof(rb, o).result.flight.apogee == Approx(fine).margin(1.0));
}

TEST_CASE("Dormand-Prince tolerance study: apogee error and time per 6DOF flight",
          "[.tolerance-study]") {
  // Not a check: the measurement behind monte_carlo.tolerance's default
  // (docs/notes/integrator-tolerance.md). Run: caliber_tests "[tolerance-study]".
  // The example's 6DOF with its 5 m/s wind, against the same flight at 1e-11.
  const Config c = load_example_config({});
  const RigidBodyVehicle rb = RigidBodyVehicle::from_config(c);
  const Flight6DResult ref = fly_6dof(rb, options_6d(Integrator::dopri, 0.01, 1e-11)).result;
  std::printf("reference (1e-11): apogee %.6f m, %d steps\n", ref.flight.apogee, ref.flight.steps);
  std::printf("%-9s %14s %14s %14s %8s %12s\n", "tol", "apogee_m", "error_m", "crossrange_err_m",
              "steps", "ms/flight");
  for (double tol : {1e-3, 3e-4, 1e-4, 3e-5, 1e-5, 3e-6, 1e-6, 3e-7, 1e-7, 1e-8, 1e-9}) {
    const int repeats = 20;
    Flight6DResult r;
    const auto start = std::chrono::steady_clock::now();
    for (int i = 0; i < repeats; ++i) {
      r = fly_6dof(rb, options_6d(Integrator::dopri, 0.01, tol)).result;
    }
    const double ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
            .count() /
        repeats;
    std::printf("%-9.0e %14.6f %14.6f %14.6f %8d %12.3f\n", tol, r.flight.apogee,
                r.flight.apogee - ref.flight.apogee, r.apogee_crossrange - ref.apogee_crossrange,
                r.flight.steps, ms);
  }
}
