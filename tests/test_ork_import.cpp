// caliber import: an OpenRocket design as a design file. References: OpenRocket's own stored
// results in the same file (tests/data/openrocket/3D_printable_nose_cone_and_fins.ork): the
// stability in calibers, CG and mass at burnout of its simulations, which the imported design
// (its airframe with caliber's classical-Barrowman option, its masses with the motor of the
// same RASP file) must reproduce; and the file's own component tree.
#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>

#include "lib/core/errors.hpp"
#include "lib/io/config.hpp"
#include "lib/io/ork_import.hpp"

using namespace caliber;

namespace {

std::string data_file(const std::string& name) {
  return std::string(CALIBER_SOURCE_DIR) + "/tests/data/openrocket/" + name;
}

OrkImportSettings settings() {
  OrkImportSettings s;
  s.output_dir = std::filesystem::temp_directory_path().string();
  s.motor_folders = {std::string(CALIBER_SOURCE_DIR) + "/examples/motors"};
  return s;
}

OrkImport printable(const std::string& config_id) {
  OrkImportOptions o;
  o.config_id = config_id;
  return import_ork(read_ork_file(data_file("3D_printable_nose_cone_and_fins.ork"), o), settings());
}

const OrkSimulation& simulation(const OrkDesign& d, const std::string& name) {
  for (const OrkSimulation& s : d.simulations) {
    if (s.name == name) return s;
  }
  throw std::runtime_error("no simulation " + name);
}

constexpr const char* kA8 = "da326836-0959-4c94-bcd5-49dee07235a4";  // Simulation 1
constexpr const char* kC6 = "e1dc7488-77c0-403a-b54f-c01db07aba2f";  // Simulation 4

}  // namespace

// The static margin as OpenRocket's BarrowmanCalculator takes it at an angle of attack
// (openrocket/openrocket core/.../aerodynamics/barrowman: SymmetricComponentCalc, FinSetCalc):
// every body component's Barrowman CN_a sinc(alpha) at its CP, plus Galejs' body lift
// K (A_plan / A_ref) sin(alpha) sinc(alpha), K = 1.1 (BODY_LIFT_K), at the planform centroid
// (summed over the components it is the whole body's planform), and the fins' CN_a at theirs.
// The CN_a and CP of each component are caliber's classical option, which reproduces
// OpenRocket's at alpha = 0 (tests/data/openrocket-classical.md, test_aero.cpp).
double openrocket_margin(const SemiEmpiricalAero& aero, const Airframe& a, double alpha,
                         double mach, double cg) {
  std::size_t body = 1;  // the nose, then one component per transition
  for (const BodySection& s : a.sections) body += s.is_tube() ? 0 : 1;
  const double sinc = std::sin(alpha) / alpha;
  const std::vector<NormalForceComponent> parts = aero.components(mach);
  double w = 0.0, wx = 0.0;
  for (std::size_t i = 0; i < parts.size(); ++i) {
    const double weight = parts[i].cn_alpha * (i < body ? sinc : 1.0);
    w += weight;
    wx += weight * parts[i].x_cp;
  }
  const double lift =
      1.1 * aero.body().planform_area / aero.reference_area() * std::sin(alpha) * sinc;
  w += lift;
  wx += lift * aero.body().planform_centroid;
  return (wx / w - cg) / aero.diameter();
}

TEST_CASE("An imported .ork design holds OpenRocket's stability at burnout within 0.1 cal",
          "[ork-import]") {
  // OpenRocket stores the stability at the flight's own state: the CG of that instant, its
  // Mach number and its angle of attack (its body lift grows with alpha). The imported
  // design (classical interference) is compared the same way, OpenRocket's formula above at
  // the stored Mach and angle of attack with the imported design's own burnout CG. At
  // alpha = 0 the A8 row is 1.20 cal against OpenRocket's 1.035: that slow flight (25 m/s)
  // burns out at 0.04 rad, and the figure OpenRocket stores is not an alpha = 0 margin.
  // 0.1 cal is 2.5 mm of CP or CG on this 25 mm rocket; the stored values are rounded to
  // 1e-3 cal and 1 mm.
  const OrkDesign d = read_ork_file(data_file("3D_printable_nose_cone_and_fins.ork"));
  for (const auto& [config, sim] :
       {std::pair{kA8, "Simulation 1"}, std::pair{kC6, "Simulation 4"}}) {
    INFO(sim);
    const OrkImport im = printable(config);
    const OrkSimulation& s = simulation(d, sim);
    REQUIRE(s.burnout);
    const SemiEmpiricalAero aero = aero_model(im.config);
    const double cg = im.config.mass_model().empty().cg;
    // The CG at burnout as OpenRocket stores it (rounded to 1 mm): the same masses.
    CHECK(cg == Approx(*s.burnout->cg).margin(0.6e-3));
    const double margin = openrocket_margin(aero, im.config.rocket.airframe(),
                                            *s.burnout->angle_of_attack, *s.burnout->mach, cg);
    CHECK(margin == Approx(*s.burnout->stability).margin(0.1));
  }
  // At alpha = 0 the A8 row misses OpenRocket's figure by more than the tolerance.
  const OrkImport a8 = printable(kA8);
  const double cg = a8.config.mass_model().empty().cg;
  const double at_zero = aero_model(a8.config).static_margin(0.0, 0.072, cg);
  CHECK(at_zero - 1.035 > 0.1);
}

TEST_CASE("An imported .ork design keeps OpenRocket's masses and airframe", "[ork-import]") {
  const OrkDesign d = read_ork_file(data_file("3D_printable_nose_cone_and_fins.ork"), [] {
    OrkImportOptions o;
    o.config_id = kA8;
    return o;
  }());
  const OrkImport im = import_ork(d, settings());
  const Config& c = im.config;
  // The structure: OpenRocket's own mass of every component, summed (ork_file's test holds
  // that sum against the stored mass); the A8's case from its file's header.
  CHECK(c.rocket.mass.empty == Approx(d.structure_mass() + (0.01635 - 0.00330)).epsilon(1e-9));
  // The airframe as parsed: the file's nose, tubes and fins, largest diameter as the reference,
  // to the 15 significant digits the import writes (NumberStyle::readable: 0.1524 m where the
  // parse's sums give 0.15239999999999998 m; %.15g reads back within 5e-16 relative).
  const auto same = [](double written, double parsed) {
    return written == Approx(parsed).epsilon(1e-15).margin(0.0);
  };
  const Airframe a = c.rocket.airframe();
  REQUIRE(a.sections.size() == d.airframe.sections.size());
  for (std::size_t i = 0; i < a.sections.size(); ++i) {
    CHECK(same(a.sections[i].length, d.airframe.sections[i].length));
    CHECK(same(a.sections[i].fore_diameter, d.airframe.sections[i].fore_diameter));
  }
  CHECK(same(a.fin_sets.front().root_chord, d.airframe.fin_sets.front().root_chord));
  CHECK(same(a.fin_sets.front().position, d.airframe.fin_sets.front().position));
  CHECK(a.guides.kind == RailGuides::Kind::lug);
  CHECK(same(c.rocket.diameter, d.airframe.reference_diameter()));
  // Its fins end flush with the aft end (0.2778 + 0.0508 = 0.1 + 0.1524 + 0.0762 m): the
  // rounded text keeps them on the body within the check's 1e-12 m.
  CHECK(std::abs(a.fin_sets.front().position + a.fin_sets.front().root_chord - c.rocket.length) <
        1e-12);
  // People read the file: no 17-digit lengths, angles in degrees.
  CHECK(im.yaml.find("length: 0.1524 m") != std::string::npos);
  CHECK(im.yaml.find("0.15239999999999998") == std::string::npos);
  CHECK(im.yaml.find(" rad\n") == std::string::npos);
  CHECK(im.yaml.find("elevation: ") != std::string::npos);
  // The motor from its designation, its aft end where OpenRocket's mount puts it.
  CHECK(c.motor.name() == "A8");
  CHECK(c.motor_spec.position == Approx(d.motor_mount()->motor_fore_end(0.070) + 0.070));
  // The recovery device, C_D A = 0.8 x pi 0.31^2 / 4 (the parser's test: auto C_D, 0.31 m).
  REQUIRE(c.recovery);
  REQUIRE(c.recovery->parachutes.size() == 1);
  CHECK(c.recovery->parachutes[0].cd_area == Approx(0.8 * M_PI * 0.31 * 0.31 / 4));
  // The written file reads back to the same design.
  const Config back = load_config_text(im.yaml, "back.yaml", settings().output_dir);
  CHECK(back.same_values(c));
}

TEST_CASE("Import errors name what is missing", "[ork-import]") {
  // The default configuration flies a B6, which is not among the test motors.
  const OrkDesign d = read_ork_file(data_file("3D_printable_nose_cone_and_fins.ork"));
  CHECK_THROWS_WITH(import_ork(d, settings()),
                    Catch::Contains("the motor Estes B6") && Catch::Contains("--motor FILE"));
  // A two-stage design: refused by the parser unless its sustainer is asked for.
  CHECK_THROWS_WITH(read_ork_file(data_file("Two_stage_high_power_rocket.ork")),
                    Catch::Contains("stage"));
}
