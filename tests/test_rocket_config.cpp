// The airframe in the design file: the simple form (one diameter) and the general form (body
// parts of any diameter, several fin sets, rail guides), each part's own mass, and the rail
// travel from the aft guide. References: the simple form itself (the same rocket in both
// forms must be the same rocket to the last bit), closed forms of thin shells (2 pi R L t rho,
// the frustum's lateral area), the drag build-up's own guide term, and the geometry of the
// rail (travel = rail - aft guide's distance from the aft end).
#include <catch2/catch.hpp>
#include <cmath>

#include "lib/core/errors.hpp"
#include "lib/core/units.hpp"
#include "lib/io/config.hpp"
#include "lib/io/example_config.hpp"
#include "sim/flight2d.hpp"
#include "sim/flight6d.hpp"
#include "studies/design_report.hpp"

using namespace caliber;

namespace {

// The built-in example in the general form: its one tube and its fins as a list.
const char* kGeneral = R"(
name: irec-3km in the general form
site: {altitude: 1305.1 m}
rail: {length: 5.48 m, elevation: 83 deg, friction: 0.5}
wind: {speed: 5 m/s, heading: 90 deg}
rocket:
  body:
    - tube: {length: 2.126 m, diameter: 5 in}
  nose: {shape: ellipsoid, length: 0.254 m}
  fin_sets:
    - {shape: clipped-delta, size: 0.125 m, count: 3, thickness: 5 mm, position: aft}
  mass:
    empty: 21.9 kg
    cg: {loaded: 1.61 m, empty: 1.50 m}
    inertia:
      loaded: {roll: 0.079, pitch: 10.743, yaw: 10.743}
      empty: {roll: 0.066, pitch: 8.93, yaw: 8.93}
motor: {thrust: 1706 N, burn_time: 4.6 s, isp: 112 s}
aerodynamics: {cd: 0.3}
)";

Config general(const std::vector<Override>& o = {}) {
  return load_config_text(kGeneral, "general.yaml", ".", o);
}

std::string error_of(const std::string& text, const std::vector<Override>& o = {}) {
  try {
    load_config_text(text, "rocket.yaml", ".", o);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST_CASE("The simple form and the general form of one rocket fly the same", "[rocket-config]") {
  const Config simple = load_example_config();
  const Config gen = general();
  CHECK(gen.rocket.general_form());
  CHECK(gen.rocket.diameter == simple.rocket.diameter);
  CHECK(gen.rocket.length == Approx(simple.rocket.length).epsilon(1e-15));
  CHECK(gen.rocket.fins.position == Approx(simple.rocket.fins.position).epsilon(1e-15));
  // The same airframe but for the section's name and the rounding of 2.38 - 0.254 m.
  Airframe a = simple.rocket.airframe(), b = gen.rocket.airframe();
  CHECK(b.sections[0].length == Approx(a.sections[0].length).epsilon(1e-15));
  b.sections[0].name = a.sections[0].name;
  b.sections[0].length = a.sections[0].length;
  b.fin_sets[0].position = a.fin_sets[0].position;
  CHECK(b.roughness == Approx(a.roughness).epsilon(1e-15));  // 20 um and 20e-6 m
  b.roughness = a.roughness;
  CHECK(a.nose == b.nose);
  CHECK(a.fin_sets == b.fin_sets);
  CHECK(a == b);
  CHECK(fly_2dof(gen).result.apogee == Approx(fly_2dof(simple).result.apogee).epsilon(1e-12));
  // A boattail of the simple form is a transition of the general form.
  const Config tail =
      load_example_config({{"rocket.boattail", "{length: 0.1 m, aft_diameter: 0.1 m}"}});
  const Config tail_gen = general({{"rocket.body[0].tube.length", "2.026"},
                                   {"rocket.body",
                                    "[{tube: {length: 2.026 m, diameter: 5 in}}, "
                                    "{transition: {length: 0.1 m, aft_diameter: "
                                    "0.1 m}}]"}});
  CHECK(tail_gen.rocket.boattail_length == Approx(0.1).epsilon(1e-12));
  const SemiEmpiricalAero x = aero_model(tail), y = aero_model(tail_gen);
  CHECK(y.x_cp(0.0, 0.3) == Approx(x.x_cp(0.0, 0.3)).epsilon(1e-12));
  CHECK(y.drag(0.5, false).total == Approx(x.drag(0.5, false).total).epsilon(1e-12));
  // The written form reads back to the same design.
  const Config back = load_config_text(resolved_config_yaml(tail_gen), "back.yaml", ".");
  CHECK(back.same_values(tail_gen));
}

TEST_CASE("Several fin sets, elliptical fins and cant from the design file", "[rocket-config]") {
  // Canards near the nose on top of the main fins: more normal force, the CP forward.
  const Config one = general();
  const Config two = general({{"rocket.fin_sets",
                               "[{shape: clipped-delta, size: 0.125 m, count: 3, thickness: 5 mm, "
                               "position: aft}, {name: canards, shape: elliptical, root_chord: "
                               "0.08 m, span: 0.05 m, count: 4, thickness: 3 mm, position: 0.4 m, "
                               "cant: 1 deg}]"}});
  REQUIRE(two.rocket.more_fins.size() == 1);
  CHECK(two.rocket.fins.name == "fins");
  CHECK(two.rocket.more_fins[0].name == "canards");
  CHECK(two.rocket.more_fins[0].tip_chord == 0.0);
  CHECK(two.rocket.more_fins[0].cant == Approx(deg_to_rad(1.0)));
  const SemiEmpiricalAero a = aero_model(one), b = aero_model(two);
  CHECK(b.cn_alpha(0.3) > a.cn_alpha(0.3));
  CHECK(b.x_cp(0.0, 0.3) < a.x_cp(0.0, 0.3));
  CHECK(b.cll_delta(0.3) != 0.0);
  // The report's drawing shows both sets (two panels each) and the body.
  const std::string svg = rocket_profile_svg(two);
  std::size_t polygons = 0;
  for (std::size_t p = 0; (p = svg.find("<polygon", p)) != std::string::npos; ++p) ++polygons;
  CHECK(polygons == 4);
}

TEST_CASE("The rail travel follows the aft rail guide", "[rocket-config]") {
  // The rocket stands at the rail's foot: it is free when its aft guide leaves the rail's top,
  // after rail length - (rocket length - aft guide) of travel.
  const Config c = load_example_config({{"rocket.rail_buttons", "{fore: 1.0 m, aft: 2.0 m}"}});
  CHECK(c.rail_travel() == Approx(5.48 - (2.38 - 2.0)).epsilon(1e-15));
  CHECK(LaunchConditions::from_config(c).rail_length == c.rail_travel());
  const Config l = load_example_config({{"rocket.launch_lug", "{fore: 1.8 m, aft: 1.9 m}"}});
  CHECK(l.rail_travel() == Approx(5.48 - (2.38 - 1.9)).epsilon(1e-15));
  // Without guides the rail's length is the travel, as before.
  CHECK(load_example_config().rail_travel() == 5.48);
  // A shorter travel leaves the rail slower.
  CHECK(fly_2dof(c).result.rail_exit_speed <
        fly_2dof(load_example_config()).result.rail_exit_speed);
  // Buttons with a size add their drag to the build-up (and only then).
  const auto guides = [](const Config& x) { return aero_model(x).drag(0.3, false).guides; };
  CHECK(guides(c) == 0.0);
  const Config sized = load_example_config(
      {{"rocket.rail_buttons", "{fore: 1.0 m, aft: 2.0 m, height: 10 mm, diameter: 12 mm}"}});
  CHECK(guides(sized) > 0.0);
}

TEST_CASE("Each part's wall or mass goes into the mass model", "[rocket-config]") {
  // A tube of wall t, density rho: 2 pi R L t rho (thin wall); a transition given its mass;
  // the nose given its mass; a fin set given its mass.
  const Config c = general({{"rocket.mass.empty", "30 kg"},
                            {"rocket.nose.mass", "1.2 kg"},
                            {"rocket.body",
                             "[{tube: {length: 1.926 m, diameter: 5 in, wall: "
                             "{thickness: 2 mm, density: 1850}}}, {transition: "
                             "{length: 0.2 m, aft_diameter: 0.1 m, mass: 0.4 kg}}]"},
                            {"rocket.fin_sets[0].mass", "0.9 kg"}});
  const MassModelParameters p = c.mass_parameters();
  double nose = NAN, tube = NAN, transition = NAN;
  for (const MassComponent& m : p.components) {
    if (m.name == "nose") nose = m.mass;
    if (m.name == "tube 1") tube = m.mass;
    if (m.name == "transition 2") transition = m.mass;
  }
  CHECK(nose == 1.2);
  CHECK(tube == Approx(2 * kPi * 0.0635 * 1.926 * 0.002 * 1850).epsilon(1e-12));
  CHECK(transition == 0.4);
  REQUIRE(p.fin_sets.size() == 1);
  // The fin set's density follows from its mass: n A t rho = 0.9 kg.
  const FinConfig& f = c.rocket.fins;
  const double area = 0.5 * (f.root_chord + f.tip_chord) * f.span;
  CHECK(p.fin_sets[0].density * f.count * area * f.thickness == Approx(0.9).epsilon(1e-12));
}

TEST_CASE("Airframes that cannot be are errors in words", "[rocket-config]") {
  const std::string g = kGeneral;
  // Both forms at once.
  CHECK_THAT(error_of(g, {{"rocket.diameter", "5 in"}}),
             Catch::Contains("rocket.diameter: is only used when rocket.body is not given"));
  CHECK_THAT(error_of(std::string(example_config_yaml()), {{"rocket.fin_sets", "[]"}}),
             Catch::Contains("rocket.fin_sets: is only used when rocket.body is given"));
  // The first part gives the diameter the nose joins.
  CHECK_THAT(error_of(g, {{"rocket.body", "[{tube: {length: 2.126 m}}]"}}),
             Catch::Contains("rocket.body[0].tube.diameter") &&
                 Catch::Contains("the first body part gives the diameter"));
  // A step in diameter.
  CHECK_THAT(error_of(g, {{"rocket.body",
                           "[{tube: {length: 1 m, diameter: 5 in}}, {tube: "
                           "{length: 1.126 m, diameter: 4 in}}]"}}),
             Catch::Contains("rocket.body[1].tube.diameter") && Catch::Contains("a step from") &&
                 Catch::Contains("with a transition"));
  // A part that is both or neither.
  CHECK_THAT(error_of(g, {{"rocket.body",
                           "[{tube: {length: 1 m, diameter: 5 in}, transition: "
                           "{length: 1 m, aft_diameter: 4 in}}]"}}),
             Catch::Contains("rocket.body[0].tube") && Catch::Contains("one part"));
  // No fin set, fins off the body.
  CHECK_THAT(error_of(g, {{"rocket.fin_sets", "[]"}}),
             Catch::Contains("needs at least one fin set"));
  CHECK_THAT(
      error_of(g, {{"rocket.fin_sets[0].position", "2.2 m"}}),
      Catch::Contains("rocket.fin_sets[0].position") && Catch::Contains("must lie on the body"));
  // Guides behind the rocket, or a rail shorter than the guide's distance from the aft end.
  CHECK_THAT(error_of(g, {{"rocket.rail_buttons", "{fore: 1 m, aft: 2.5 m}"}}),
             Catch::Contains("rocket.rail_buttons.aft") && Catch::Contains("behind the rocket"));
  CHECK_THAT(
      error_of(g, {{"rocket.rail_buttons", "{fore: 0.5 m, aft: 1 m}"}, {"rail.length", "1 m"}}),
      Catch::Contains("rail.length") && Catch::Contains("free before it moves"));
  CHECK_THAT(error_of(g, {{"rocket.rail_buttons", "{fore: 1 m, aft: 2 m}"},
                          {"rocket.launch_lug", "{fore: 1 m, aft: 1.1 m}"}}),
             Catch::Contains("not both"));
  CHECK_THAT(error_of(g, {{"rocket.rail_buttons", "{fore: 2 m, aft: 1 m}"}}),
             Catch::Contains("aft guide must lie aft"));
  CHECK_THAT(error_of(g, {{"rocket.nose.mass", "1 kg"},
                          {"rocket.nose.wall", "{thickness: 2 mm, density: 1850}"}}),
             Catch::Contains("a wall or a mass, not both"));
}
