// Configuration: the built-in example, units, strict checking with locations, overrides and
// the resolved file. Reference values: docs/models.md, "Full flight" inputs.
#include <catch2/catch.hpp>
#include <string>

#include "lib/core/errors.hpp"
#include "lib/core/units.hpp"
#include "lib/environment/rail.hpp"
#include "lib/io/config.hpp"
#include "lib/io/example_config.hpp"
#include "lib/mass/component.hpp"

using namespace caliber;

namespace {

std::string example_with(const std::string& from, const std::string& to) {
  std::string text(example_config_yaml());
  const auto pos = text.find(from);
  REQUIRE(pos != std::string::npos);
  text.replace(pos, from.size(), to);
  return text;
}

Config load_text(const std::string& text, const std::vector<Override>& o = {}) {
  return load_config_text(text, "rocket.yaml", ".", o);
}

std::string error_of(const std::string& text, const std::vector<Override>& o = {}) {
  try {
    load_text(text, o);
  } catch (const InputError& e) {
    return e.what();
  }
  FAIL("expected an InputError");
  return "";
}

}  // namespace

TEST_CASE("The built-in example is the framework's full-flight rocket", "[config]") {
  const Config c = load_example_config();
  CHECK(c.name == "irec-3km");
  CHECK(c.site.altitude == Approx(1305.1));
  CHECK(c.rail.length == Approx(5.48));
  CHECK(c.rail.elevation == Approx(deg_to_rad(83.0)));
  CHECK(c.rail.friction == Approx(0.5));
  CHECK(c.wind.speed == Approx(5.0));
  CHECK(c.wind.heading == Approx(deg_to_rad(90.0)));
  CHECK(c.rocket.diameter == Approx(0.127));
  CHECK(c.rocket.length == Approx(2.38));
  // The mass model is the component breakdown of tests/test_mass.cpp ("A component breakdown
  // reproduces the framework's mass properties"), checked here to half a unit of the
  // framework's last published digit; its loaded pitch moment 10.743 is about its empty CG,
  // 1.50 m (tests/test_mass.cpp explains why), and is held to 0.005 kg m^2, the precision of
  // the empty pitch moment 8.93 it is built on: the example scales its structure to exactly
  // 21.9 kg, which moves the pitch moment by 0.002 from test_mass's unscaled breakdown.
  const MassModel m = c.mass_model();
  CHECK(m.loaded().cg == Approx(1.61).margin(0.005));
  CHECK(m.empty().cg == Approx(1.50).margin(0.005));
  CHECK(transverse_inertia_about(m.loaded(), m.loaded().inertia.y(), 1.50) ==
        Approx(10.743).margin(0.005));
  CHECK(m.empty().inertia.x() == Approx(0.066).margin(0.0005));
  CHECK(m.empty().mass == Approx(21.9).epsilon(1e-12));
  CHECK(c.motor.total_impulse() == Approx(1706.0 * 4.6));
  CHECK(c.motor.burn_time() == Approx(4.6));
  // m_p = I / (Isp g0) with Isp 112 s: 7.145 kg, so 29.0 kg at lift-off as in models.md.
  CHECK(c.motor.propellant_mass() == Approx(7847.6 / (112.0 * 9.80665)));
  CHECK(c.mass_model().loaded().mass == Approx(29.0).epsilon(0.01));
  CHECK(c.rocket.fins.root_chord == Approx(2 * c.rocket.fins.size));
  CHECK(c.rocket.fins.position == Approx(2.38 - c.rocket.fins.root_chord));
  CHECK(c.aero.drag.cd(0.5, true) == Approx(0.3));
}

TEST_CASE("Values carry units and convert once", "[config]") {
  const Config c = load_text(example_with("diameter: 5 in", "diameter: 127 mm").replace(0, 0, ""));
  CHECK(c.rocket.diameter == Approx(0.127));
  const Config d = load_text(example_with("elevation: 83 deg", "elevation: 1.4486 rad"));
  CHECK(d.rail.elevation == Approx(1.4486));
  const Config e = load_text(example_with("empty: 21.9 kg", "empty: 48.28 lb"));
  CHECK(e.rocket.mass.empty == Approx(21.9).epsilon(1e-3));
  const Config f = load_text(example_with("apogee: 3000 m", "apogee: 10000 ft"));
  CHECK(f.requirements.apogee == Approx(3048.0));
}

TEST_CASE("Config errors give file:line:col, key path, found and expected", "[config]") {
  const std::string count = error_of(example_with("count: 3", "count: three"));
  CHECK_THAT(count, Catch::Contains("rocket.yaml:") && Catch::Contains("rocket.fins.count") &&
                        Catch::Contains("expected an integer in [3, 8]") &&
                        Catch::Contains("got 'three'"));
  const std::string unknown = error_of(example_with("  friction: 0.5", "  fricton: 0.5"));
  CHECK_THAT(unknown, Catch::Contains("rail.fricton: unknown key") && Catch::Contains("friction"));
  const std::string range = error_of(example_with("elevation: 83 deg", "elevation: 95 deg"));
  CHECK_THAT(range, Catch::Contains("rail.elevation") && Catch::Contains("(0, 90] deg") &&
                        Catch::Contains("got '95 deg'"));
  const std::string missing = error_of(example_with("  length: 5.48 m", "  # length: 5.48 m"));
  CHECK_THAT(missing, Catch::Contains("rail.length: missing; expected a length"));
  const std::string type = error_of(example_with("diameter: 5 in", "diameter: [5, in]"));
  CHECK_THAT(type,
             Catch::Contains("rocket.diameter: expected a length") && Catch::Contains("a list"));
  const std::string unit = error_of(example_with("diameter: 5 in", "diameter: 5 kg"));
  CHECK_THAT(unit, Catch::Contains("rocket.diameter") && Catch::Contains("unknown unit 'kg'"));
}

TEST_CASE("The line in an error is the line of the value", "[config]") {
  const std::string text = "site: {altitude: 100 m}\nrail:\n  length: 5 m\n  elevation: -3\n";
  const std::string e = error_of(text);
  CHECK_THAT(e, Catch::Contains("rocket.yaml:4:14: rail.elevation"));
}

TEST_CASE("All config errors are reported together", "[config]") {
  std::string text = example_with("count: 3", "count: 2");
  text = text.replace(text.find("cd: 0.3"), 7, "cd: -1");
  text = text.replace(text.find("step: 0.01 s"), 12, "step: 0.01 parsec");
  const std::string e = error_of(text);
  CHECK_THAT(e, Catch::Contains("3 problems") && Catch::Contains("rocket.fins.count") &&
                    Catch::Contains("aerodynamics.cd") && Catch::Contains("simulation.step"));
}

TEST_CASE("Physically impossible designs are reported in words", "[config]") {
  const std::string thrust = error_of(example_with("thrust: 1706 N", "thrust: 200 N"));
  CHECK_THAT(thrust, Catch::Contains("does not exceed the rocket's weight") &&
                         Catch::Contains("cannot leave the rail"));
  const std::string cg =
      error_of(example_with("# cg: {loaded: 1.61 m, empty: 1.50 m}", "cg: {loaded: 3.0 m}"));
  CHECK_THAT(cg,
             Catch::Contains("rocket.mass.cg.loaded") && Catch::Contains("must lie on the rocket"));
  const std::string nose = error_of(example_with("length: 0.254 m", "length: 3 m"));
  CHECK_THAT(nose,
             Catch::Contains("rocket.nose.length") && Catch::Contains("shorter than the rocket"));
  const std::string mass = error_of(example_with("empty: 21.9 kg", "empty: -2 kg"));
  CHECK_THAT(mass, Catch::Contains("rocket.mass.empty") &&
                       Catch::Contains("in [0.001, 100000] kg") && Catch::Contains("got '-2 kg'"));
}

TEST_CASE("The configuration's lift-off check counts the rail friction, as the flights do",
          "[config][liftoff]") {
  // Issue 10, defect 8. 230 N at a 4.6 s burn and Isp 112 s: 0.963 kg of propellant, 22.863 kg
  // at lift-off. Above its weight along the 83 deg rail (222.5 N), below weight plus friction
  // with mu = 0.5 (236.2 N): the flight cannot leave the rail, so the design file is refused.
  const std::string e = error_of(example_with("thrust: 1706 N", "thrust: 230 N"));
  CHECK_THAT(e,
             Catch::Contains("motor: the motor's peak thrust (230.0 N) does not exceed") &&
                 Catch::Contains("(236.2 N for 22.863 kg at lift-off, friction coefficient 0.5)") &&
                 Catch::Contains("cannot leave the rail"));
  // Without friction the same motor lifts the rocket.
  CHECK_NOTHROW(
      load_text(example_with("thrust: 1706 N", "thrust: 230 N"), {{"rail.friction", "0"}}));
  // The holding force against hand computations: m g (sin e + mu cos e), a block pushed up an
  // inclined plane. Vertical: the weight alone; horizontal: the friction alone.
  CHECK(rail_holding_force(10.0, 9.80665, deg_to_rad(90.0), 0.5) == Approx(98.0665));
  CHECK(rail_holding_force(10.0, 9.81, 0.0, 0.3) == Approx(29.43));
  CHECK(rail_holding_force(22.863267636902364, kStandardGravity, deg_to_rad(83.0), 0.5) ==
        Approx(236.20310933486243).epsilon(1e-12));
  CHECK_FALSE(liftoff_problem(236.3, 22.863267636902364, kStandardGravity, deg_to_rad(83.0), 0.5));
  CHECK(liftoff_problem(236.2, 22.863267636902364, kStandardGravity, deg_to_rad(83.0), 0.5));
}

TEST_CASE("Command-line overrides (--set) change any value, with units, and is named in errors",
          "[config]") {
  const Config c = load_example_config({{"rail.elevation", "85"}, {"rocket.diameter", "6 in"}});
  CHECK(c.rail.elevation == Approx(deg_to_rad(85.0)));
  CHECK(c.rocket.diameter == Approx(0.1524));
  const std::string e = error_of(std::string(example_config_yaml()), {{"rail.elevation", "120"}});
  CHECK_THAT(e, Catch::Contains("--set rail.elevation: rail.elevation"));
  const std::string u = error_of(std::string(example_config_yaml()), {{"rail.lenght", "5"}});
  CHECK_THAT(u, Catch::Contains("rail.lenght: unknown key"));
  CHECK_THROWS_WITH(parse_override("rail.elevation"), Catch::Contains("expected path=value"));
}

TEST_CASE("Overriding motor values switches between constant thrust and a curve", "[config]") {
  const std::string eng =
      std::string(CALIBER_SOURCE_DIR) + "/examples/motors/Cesaroni_7579M1520-P.eng";
  const Config curve = load_example_config({{"motor.file", eng}});
  CHECK(curve.motor.name() == "M1520-BS");
  CHECK_FALSE(curve.motor.is_constant_thrust());
  CHECK(curve.motor.propellant_mass() == Approx(3.737));
  // A motor from a file is used as it is: a new impulse needs scaling (a motor to be designed).
  CHECK_THAT(error_of(std::string(example_config_yaml()),
                      {{"motor.file", eng}, {"motor.total_impulse", "7850"}}),
             Catch::Contains("a motor from a file is used as it is"));
  const Config scaled = load_example_config(
      {{"motor.file", eng}, {"motor.total_impulse", "7850"}, {"motor.scaling", "thrust"}});
  CHECK(scaled.motor.total_impulse() == Approx(7850.0));
  CHECK(scaled.motor.burn_time() == Approx(curve.motor.burn_time()));
  const Config stretched = load_example_config(
      {{"motor.file", eng}, {"motor.total_impulse", "7850"}, {"motor.scaling", "time"}});
  CHECK(stretched.motor.max_thrust() == Approx(curve.motor.max_thrust()));
  // A new impulse on a constant-thrust motor keeps the burn time (the framework's rule).
  const Config impulse = load_example_config({{"motor.total_impulse", "9200 N s"}});
  CHECK(impulse.motor.burn_time() == Approx(4.6));
  CHECK(impulse.motor.total_impulse() == Approx(9200.0));
  const Config mass = load_example_config({{"motor.propellant_mass", "7 kg"}});
  CHECK(mass.motor.propellant_mass() == Approx(7.0));
}

TEST_CASE("The resolved configuration loads back to the same values", "[config]") {
  const Config a = load_example_config({{"rail.elevation", "84.5 deg"}});
  const Config b = load_config_text(resolved_config_yaml(a), "resolved.yaml", ".");
  CHECK(b.rail.elevation == a.rail.elevation);
  CHECK(b.rocket.diameter == a.rocket.diameter);
  CHECK(b.motor.total_impulse() == Approx(a.motor.total_impulse()).epsilon(1e-15));
  CHECK(b.motor.propellant_mass() == a.motor.propellant_mass());
  CHECK(b.rocket.fins.position == a.rocket.fins.position);
  CHECK(b.mass_model().empty().inertia == a.mass_model().empty().inertia);
  CHECK(b.simulation.step == a.simulation.step);
  CHECK(resolved_config_yaml(b) == resolved_config_yaml(a));
}

TEST_CASE("Not YAML at all is an error with a line", "[config]") {
  CHECK_THAT(error_of("site: [1, 2\nrail: {"),
             Catch::Contains("rocket.yaml:") && Catch::Contains("not valid YAML"));
  CHECK_THAT(error_of("- a\n- b\n"), Catch::Contains("expected a mapping of sections"));
}
