// The 2DOF point-mass flight against closed-form solutions, the RK4 order of convergence,
// and the smoothness of the event-interpolated outputs that the optimizer differentiates.
#include <catch2/catch.hpp>
#include <cmath>

#include "lib/core/errors.hpp"
#include "lib/core/units.hpp"
#include "lib/io/config.hpp"
#include "sim/flight2d.hpp"

using namespace caliber;

namespace {

PointMassVehicle vertical_vacuum_rocket() {
  PointMassVehicle v;
  v.motor = Motor::constant(1000.0, 3.0, 6.0);
  // A point mass: 14 kg dry and the motor's 6 kg of propellant (CG and inertia do not enter).
  v.mass = MassModel::linear(
      {{20.0, 0.0, Eigen::Vector3d::Ones()}, {14.0, 0.0, Eigen::Vector3d::Ones()}});
  v.reference_area = 0.0126;
  v.drag = DragCurve::constant(0.0);
  v.launch.gravity = 9.80665;
  v.launch.rail_length = 5.0;
  v.launch.rail_elevation = kPi / 2;
  return v;
}

Flight2DOptions rk4(double step) {
  Flight2DOptions o;
  o.integrator.method = Integrator::rk4;
  o.integrator.step = step;
  return o;
}

double apogee(const PointMassVehicle& v, const Flight2DOptions& o) {
  return fly_2dof(v, o).result.apogee;
}

}  // namespace

TEST_CASE("Vacuum vertical flight matches the rocket equation", "[flight2d]") {
  // Closed form for constant thrust T, mass flow mdot = m_p / t_b, vertical, no drag:
  // v(t) = c ln(m0/m) - g t, h(t) = (c/mdot)(m ln(m/m0) + m0 - m) - g t^2 / 2, c = T/mdot;
  // then a ballistic coast: apogee = h_b + v_b^2 / (2 g) at t_b + v_b / g.
  const PointMassVehicle v = vertical_vacuum_rocket();
  const double T = 1000.0, tb = 3.0, mp = 6.0, m0 = 20.0, g = 9.80665;
  const double mdot = mp / tb, c = T / mdot, mb = m0 - mp;
  const double vb = c * std::log(m0 / mb) - g * tb;
  const double hb = (c / mdot) * (mb * std::log(mb / m0) + m0 - mb) - 0.5 * g * tb * tb;
  const FlightResult r = fly_2dof(v, rk4(0.01)).result;
  // RK4 at 0.01 s on this smooth problem is accurate to ~1e-9 relative; 1e-8 leaves room.
  CHECK(r.burnout_speed == Approx(vb).epsilon(1e-8));
  CHECK(r.burnout_altitude == Approx(hb).epsilon(1e-8));
  CHECK(r.apogee == Approx(hb + vb * vb / (2 * g)).epsilon(1e-8));
  CHECK(r.apogee_time == Approx(tb + vb / g).epsilon(1e-8));
  CHECK(r.apogee_speed == Approx(0.0).margin(1e-6));
  CHECK(r.max_speed == Approx(vb).epsilon(1e-8));
  CHECK(r.max_speed_time == Approx(tb).epsilon(1e-12));
  // Rail exit where h(t) = rail length: solve the closed form by bisection.
  auto h = [&](double t) {
    const double m = m0 - mdot * t;
    return (c / mdot) * (m * std::log(m / m0) + m0 - m) - 0.5 * g * t * t;
  };
  double lo = 0.0, hi = tb;
  for (int i = 0; i < 200; ++i) (h(0.5 * (lo + hi)) < 5.0 ? lo : hi) = 0.5 * (lo + hi);
  const double te = 0.5 * (lo + hi);
  CHECK(r.rail_exit_time == Approx(te).epsilon(1e-8));
  CHECK(r.rail_exit_speed == Approx(c * std::log(m0 / (m0 - mdot * te)) - g * te).epsilon(1e-8));
  // Max acceleration is at burnout (lightest with full thrust): T/m_b - g.
  CHECK(r.max_acceleration == Approx(T / mb - g).epsilon(1e-12));
}

TEST_CASE("A vertical coast with drag matches the closed form of dv/dt = -g - k v^2",
          "[flight2d]") {
  // With constant density, the coast from burnout (h_b, v_b) reaches
  // h_b + ln(1 + k v_b^2 / g) / (2k) after atan(v_b sqrt(k/g)) / sqrt(g k), k = rho S C_D / (2 m).
  PointMassVehicle v = vertical_vacuum_rocket();
  v.drag = DragCurve::constant(0.4);
  v.launch.atmosphere = Atmosphere::uniform(1.1, 288.15);
  const FlightResult r = fly_2dof(v, rk4(0.005)).result;
  const double k = 1.1 * v.reference_area * 0.4 / (2.0 * v.mass.empty().mass);
  const double g = v.launch.gravity, vb = r.burnout_speed;
  CHECK(r.apogee - r.burnout_altitude ==
        Approx(std::log1p(k * vb * vb / g) / (2 * k)).epsilon(1e-9));
  CHECK(r.apogee_time - r.burnout_time ==
        Approx(std::atan(vb * std::sqrt(k / g)) / std::sqrt(g * k)).epsilon(1e-9));
}

TEST_CASE("RK4 apogee error falls 16x when the step halves", "[flight2d]") {
  // The example flight (ISA, drag, rail with friction, 83 deg), against RK4 at 1e-4 s.
  const Config c = load_example_config();
  const PointMassVehicle v = PointMassVehicle::from_config(c);
  const double reference = apogee(v, rk4(1e-4));
  const double e1 = std::abs(apogee(v, rk4(0.08)) - reference);
  const double e2 = std::abs(apogee(v, rk4(0.04)) - reference);
  const double e3 = std::abs(apogee(v, rk4(0.02)) - reference);
  INFO("errors " << e1 << " " << e2 << " " << e3);
  // Fourth order: ratio 2^4 = 16, within 20 % (higher-order terms at the coarsest step).
  CHECK(e1 / e2 == Approx(16.0).epsilon(0.2));
  CHECK(e2 / e3 == Approx(16.0).epsilon(0.2));
}

TEST_CASE("Apogee is a smooth function of C_D", "[flight2d]") {
  // Events are located inside the step, so the central-difference derivative of apogee with
  // respect to C_D is the same for perturbations 1e-3 ... 1e-5 (relative) to 1e-4.
  const Config c = load_example_config();
  PointMassVehicle v = PointMassVehicle::from_config(c);
  auto apogee_at = [&](double cd) {
    v.drag = DragCurve::constant(cd);
    return apogee(v, rk4(0.01));
  };
  const double cd = 0.3;
  double derivative[3];
  int i = 0;
  for (double rel : {1e-3, 1e-4, 1e-5}) {
    const double d = cd * rel;
    derivative[i++] = (apogee_at(cd + d) - apogee_at(cd - d)) / (2 * d);
  }
  INFO("dA/dCD = " << derivative[0] << " " << derivative[1] << " " << derivative[2]);
  CHECK(derivative[0] < 0.0);
  CHECK(derivative[1] == Approx(derivative[0]).epsilon(1e-4));
  CHECK(derivative[2] == Approx(derivative[0]).epsilon(1e-4));
  // The same for the rail-exit speed, which is located by the rail-length event.
  auto exit_speed = [&](double length) {
    v.drag = DragCurve::constant(cd);
    v.launch.rail_length = length;
    return fly_2dof(v, rk4(0.01)).result.rail_exit_speed;
  };
  const double s1 = (exit_speed(5.48 + 1e-3) - exit_speed(5.48 - 1e-3)) / 2e-3;
  const double s2 = (exit_speed(5.48 + 1e-5) - exit_speed(5.48 - 1e-5)) / 2e-5;
  CHECK(s2 == Approx(s1).epsilon(1e-4));
}

TEST_CASE("Adaptive Dormand-Prince agrees with the converged RK4 apogee", "[flight2d]") {
  const Config c = load_example_config();
  const PointMassVehicle v = PointMassVehicle::from_config(c);
  const double reference = apogee(v, rk4(1e-4));
  Flight2DOptions o;
  o.integrator.method = Integrator::dopri;
  o.integrator.tolerance = c.simulation.tolerance;
  const FlightResult r = fly_2dof(v, o).result;
  // The bench target: 0.05 m of the reference with the default tolerance.
  CHECK(std::abs(r.apogee - reference) < 0.05);
  CHECK(r.steps < 300);
}

TEST_CASE("A thrust curve flies and its trajectory is sampled to apogee", "[flight2d]") {
  const std::string eng =
      std::string(CALIBER_SOURCE_DIR) + "/examples/motors/Cesaroni_7579M1520-P.eng";
  const Config c = load_example_config({{"motor.file", eng}});
  const Flight2DOutput out = fly_2dof(c, true);
  CHECK(out.result.apogee > 1000.0);
  CHECK(out.result.burnout_time == Approx(c.motor.burn_time()));
  REQUIRE(out.trajectory.size() > 10);
  CHECK(out.trajectory.front().time == 0.0);
  CHECK(out.trajectory[1].time == Approx(c.simulation.output_interval));
  CHECK(out.trajectory.back().altitude == Approx(out.result.apogee));
  CHECK(out.trajectory.front().on_rail);
  CHECK_FALSE(out.trajectory.back().on_rail);
  // Mass falls from lift-off to empty in proportion to the impulse delivered.
  CHECK(out.trajectory.front().mass == Approx(c.rocket.mass.empty + c.motor.propellant_mass()));
  CHECK(out.trajectory.back().mass == Approx(c.rocket.mass.empty));
}

TEST_CASE("The rocket does not slide back while thrust is below weight", "[flight2d]") {
  // A curve that starts below the weight: the rocket waits on the rail, then leaves.
  PointMassVehicle v = vertical_vacuum_rocket();
  v.motor = Motor::from_curve({{0.0, 0.0}, {1.0, 400.0}, {3.0, 400.0}, {3.1, 0.0}}, 2.0, "ramp");
  const Flight2DOutput out = fly_2dof(v, [] {
    Flight2DOptions o = rk4(0.01);
    o.record_trajectory = true;
    o.integrator.output_interval = 0.01;
    return o;
  }());
  for (const TrajectorySample& s : out.trajectory) CHECK(s.altitude >= 0.0);
  // Thrust equals weight (16 kg at t=0.5 * ... ) only after t = m g / 400 s of the ramp.
  CHECK(out.trajectory[20].altitude == 0.0);
}

TEST_CASE("Impossible flights are reported in words", "[flight2d]") {
  PointMassVehicle v = vertical_vacuum_rocket();
  v.motor = Motor::constant(50.0, 3.0, 6.0);
  CHECK_THROWS_WITH(fly_2dof(v, rk4(0.01)), Catch::Contains("cannot leave the rail"));
  CHECK_THROWS_WITH(MassModel::linear({{5.0, 0.0, Eigen::Vector3d::Ones()},
                                       {-1.0, 0.0, Eigen::Vector3d::Ones()}}),
                    Catch::Contains("mass must be finite and >= 0 kg, got -1 kg"));
  v = vertical_vacuum_rocket();
  v.motor = Motor::constant(1e6, 10.0, 6.0);
  CHECK_THROWS_WITH(fly_2dof(v, rk4(0.01)), Catch::Contains("top of the standard atmosphere"));
  v = vertical_vacuum_rocket();
  Flight2DOptions o = rk4(0.01);
  o.integrator.max_time = 5.0;
  CHECK_THROWS_WITH(fly_2dof(v, o), Catch::Contains("apogee was not reached within"));
}

TEST_CASE("The flight and the configuration refuse a marginal lift-off with the same words",
          "[flight2d][liftoff]") {
  // 230 N against 236.2 N of weight and friction along the rail (see test_config.cpp): the
  // configuration refuses it with friction; loaded without friction and flown with it, the
  // flight refuses it with the same sentence (one check, lib/environment/rail.hpp).
  PointMassVehicle v = PointMassVehicle::from_config(
      load_example_config({{"motor.thrust", "230 N"}, {"rail.friction", "0"}}));
  v.launch.rail_friction = 0.5;
  std::string flight;
  try {
    fly_2dof(v, rk4(0.01));
  } catch (const SimulationError& e) {
    flight = e.what();
  }
  std::string config;
  try {
    load_example_config({{"motor.thrust", "230 N"}});
  } catch (const InputError& e) {
    config = e.what();
  }
  REQUIRE_THAT(flight, Catch::StartsWith("the motor's peak thrust (230.0 N)"));
  CHECK_THAT(config, Catch::Contains(flight));
}
