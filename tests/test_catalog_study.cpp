// Choosing a motor from a catalog: a two-motor catalog whose right choice is known by hand,
// the fit to the airframe, the same ranking for any thread count, a catalog motor never
// rescaled, and the motors closest to a motor to be designed.
#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <mutex>
#include <string>
#include <utility>

#include "lib/core/errors.hpp"
#include "lib/core/units.hpp"
#include "lib/io/config.hpp"
#include "lib/io/motor_catalog.hpp"
#include "optimize/robust.hpp"
#include "studies/catalog_study.hpp"
#include "studies/design_study.hpp"

using namespace caliber;

namespace {

const std::string kToyCatalog = std::string(CALIBER_SOURCE_DIR) + "/tests/data/motors/toy_catalog";

// The example rocket choosing from the toy catalog: Cesaroni M1520 (7579 N s, 98 mm) and K360
// (1281 N s, 54 mm). The margin band is widened to 1-2.5 cal: with the M1520's CG travel the
// example's 1-2 cal band is 0.04 cal too narrow, and this test is about the choice, so that
// one motor can meet everything.
Config toy_design(std::vector<Override> more = {}) {
  std::vector<Override> o{{"motor.catalog.folder", kToyCatalog},
                          {"requirements.static_margin_max", "2.5"}};
  o.insert(o.end(), more.begin(), more.end());
  return load_example_config(o);
}

}  // namespace

TEST_CASE("A two-motor catalog: the motor that can reach the band is chosen", "[catalog]") {
  const Config design = toy_design();
  const CatalogStudy s = compute_catalog_study(design, 1);
  REQUIRE(s.catalog_size == 2);
  REQUIRE(s.ranked.size() == 2);
  CHECK(s.unfit.empty());
  const CatalogCandidate& first = s.ranked[0];
  const CatalogCandidate& second = s.ranked[1];
  CHECK(first.motor.designation == "M1520-BS");
  REQUIRE(first.error.empty());
  CHECK(first.study.feasible);
  CHECK(std::abs(first.study.two.flight.apogee - 3000.0) <= 100.0);
  // By hand: the K360 (1280 N s, 0.747 kg of propellant, 3.5 s) on the lightest rocket of the
  // search (18 kg empty, the example's bound) gains at most dv = (I / m_p) ln(18.747 / 18) =
  // 69.6 m/s, so it climbs at most dv t_b + dv^2 / 2g = 244 + 247 = 491 m: far below the band's
  // 2900 m, and it is not worth an optimization.
  CHECK(second.motor.designation == "1281-K360-WH-13A");
  CHECK_FALSE(second.study.feasible);
  const double mp = second.motor.propellant_mass,
               dv = second.motor.total_impulse / mp * std::log((18.0 + mp) / 18.0);
  const double bound = dv * second.motor.burn_time + dv * dv / (2 * kStandardGravity);
  CHECK(bound == Approx(491.0).margin(5.0));
  CHECK_THAT(second.unreachable,
             Catch::Contains("at most " + std::to_string(std::lround(bound)) + " m without drag"));
  CHECK(second.violation == Approx((2900.0 - bound) / 100.0).epsilon(1e-9));
  // The winner (top 1) is flown by the 6DOF too: on this rocket the 6DOF apogee is within a
  // few per cent of the 2DOF one (the 2DOF has no angle of attack and no rail friction
  // moment); the other is a 2DOF result only.
  REQUIRE(std::isfinite(first.apogee_6dof));
  CHECK(first.apogee_6dof == Approx(first.study.two.flight.apogee).epsilon(0.03));
  CHECK(std::isnan(second.apogee_6dof));
}

TEST_CASE("A catalog motor is flown as it is: never rescaled", "[catalog]") {
  const Config design = toy_design();
  const CatalogStudy s = compute_catalog_study(design, 1);
  for (const CatalogCandidate& c : s.ranked) {
    REQUIRE(c.error.empty());
    if (!c.unreachable.empty()) continue;  // not optimized
    // The optimized design's motor is the file's: its impulse, its propellant, scaling fixed.
    CHECK(c.study.design.motor_spec.scaling == MotorScaling::fixed);
    CHECK(c.study.design.motor_spec.file == c.motor.file);
    CHECK(c.study.design.motor.total_impulse() == c.motor.total_impulse);
    CHECK(c.study.two.point.impulse == c.motor.total_impulse);
    CHECK(c.study.design.motor.propellant_mass() == c.motor.propellant_mass);
  }
  // The case mass of the file (total less propellant: 6.718 - 3.737 kg for the M1520) is in
  // the mass model: the loaded rocket weighs the empty mass plus the propellant.
  const Config m = with_catalog_motor(design, s.ranked[0].motor);
  CHECK(m.motor_facts.case_mass.value() == Approx(6.718 - 3.737).epsilon(1e-12));
  CHECK(m.mass_model().loaded().mass - m.mass_model().empty().mass == Approx(3.737).epsilon(1e-9));
}

TEST_CASE("The same ranking and numbers on 1 and 2 threads", "[catalog]") {
  const Config design = toy_design();
  const CatalogStudy one = compute_catalog_study(design, 1);
  const CatalogStudy two = compute_catalog_study(design, 2);
  REQUIRE(one.ranked.size() == two.ranked.size());
  for (std::size_t i = 0; i < one.ranked.size(); ++i) {
    CHECK(one.ranked[i].motor.file == two.ranked[i].motor.file);
    CHECK(one.ranked[i].study.two.flight.apogee == two.ranked[i].study.two.flight.apogee);
    CHECK(one.ranked[i].study.two.point.fin_size == two.ranked[i].study.two.point.fin_size);
  }
}

TEST_CASE("Motors the airframe cannot take are left out with the reason", "[catalog]") {
  // A 54 mm mount: the 98 mm M1520 does not fit.
  const CatalogStudy s =
      compute_catalog_study(toy_design({{"motor.catalog.diameter", "54 mm"}}), 1);
  REQUIRE(s.ranked.size() == 1);
  CHECK(s.ranked[0].motor.designation == "1281-K360-WH-13A");
  REQUIRE(s.unfit.size() == 1);
  CHECK(s.unfit[0].rejected == "98.0 mm wide, the mount takes 54.0 mm");
  // A mount 0.3 m long: the 548 mm M1520 does not fit, the 236 mm K360 does.
  const CatalogStudy l =
      compute_catalog_study(toy_design({{"motor.catalog.max_length", "0.3 m"}}), 1);
  REQUIRE(l.unfit.size() == 1);
  CHECK(l.unfit[0].rejected == "548 mm long, the mount takes 300 mm");
  // Filters: class M only leaves the M1520.
  const CatalogStudy m = compute_catalog_study(toy_design({{"motor.catalog.class", "M"}}), 1);
  CHECK(m.matching == 1);
  CHECK(m.ranked.size() == 1);
}

TEST_CASE("The catalog section is checked when read", "[catalog][config]") {
  try {
    toy_design({{"motor.catalog.class", "K..Mx"}});
    FAIL("accepted a bad class range");
  } catch (const InputError& e) {
    CHECK_THAT(e.what(), Catch::Contains("motor.catalog.class"));
  }
  try {
    toy_design({{"motor.catalog.impulse", "8000..4000Ns"}});
    FAIL("accepted an empty impulse range");
  } catch (const InputError& e) {
    CHECK_THAT(e.what(), Catch::Contains("motor.catalog.impulse"));
  }
  // Without the section there is nothing to choose from.
  CHECK_THROWS_AS(compute_catalog_study(load_example_config(), 1), InputError);
}

TEST_CASE("The catalog motors closest to a motor to be designed", "[catalog]") {
  // By hand: distance = hypot(ln(I/I0), ln(t/t0)) from 6000 N s in 4 s.
  //   A 6000 N s 4 s: 0; B 7000 N s 4 s: ln(7/6) = 0.154; C 6000 N s 8 s: ln 2 = 0.693;
  //   D 3000 N s 2 s: hypot(ln 2, ln 2) = 0.980.
  const auto motor = [](std::string name, double impulse, double burn) {
    CatalogMotor m{std::move(name), "", "", 0, 0, 0, 0, 0, 0, 0, 0, 0, Motor::constant(1, 1, 1)};
    m.total_impulse = impulse;
    m.burn_time = burn;
    return m;
  };
  const std::vector<CatalogMotor> motors{motor("D", 3000, 2), motor("C", 6000, 8),
                                         motor("B", 7000, 4), motor("A", 6000, 4)};
  const std::vector<CatalogMotor> near = closest_catalog_motors(motors, 6000, 4, 3);
  REQUIRE(near.size() == 3);
  CHECK(near[0].designation == "A");
  CHECK(near[1].designation == "B");
  CHECK(near[2].designation == "C");
}

TEST_CASE("max-probability with a catalog: the best motors ranked on their robust designs",
          "[catalog][robust]") {
  // Three 98 mm M motors of the shipped catalog near the example's impulse, each able to meet
  // the requirements nominally; the robust pass gives each its max-probability design on the
  // same common samples (optimize/robust.hpp) and the choice is the one that most often meets
  // everything.
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / "caliber_test_catalog_probability";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const fs::path shipped = fs::path(CALIBER_SOURCE_DIR) / "examples/motors/catalog";
  for (const char* f :
       {"Cesaroni_7579M1520-P.eng", "Cesaroni_7545M1590-P.eng", "Cesaroni_8088M1790-P.eng"})
    fs::copy_file(shipped / f, dir / f);
  const Config design = toy_design({{"motor.catalog.folder", dir.string()},
                                    {"motor.catalog.top", "3"},
                                    {"optimization.objective", "max-probability"},
                                    {"optimization.samples", "200"}});
  // The progress ends at its total, and the total counts the probability searches after the
  // nominal steps (3 motors optimized, 3 verified, then one search each).
  std::mutex m;
  std::pair<long, long> last{0, 0};
  const CatalogStudy s = compute_catalog_study(design, 2, [&](long done, long total) {
    const std::lock_guard<std::mutex> lock(m);
    if (done > last.first) last = {done, total};
  });
  CHECK(last.first == last.second);
  CHECK(last.second == 9);
  CHECK(s.objective == Objective::max_probability);
  CHECK_THAT(s.probability_source, Catch::Contains("framework's \"everything\" study"));
  CHECK(s.probability_samples == 200);
  REQUIRE(s.ranked.size() == 3);
  // Every motor that meets the requirements among the best has its probability; the order
  // among them is the count meeting everything, highest first.
  std::size_t with = 0;
  while (with < s.ranked.size() && s.ranked[with].probability) ++with;
  REQUIRE(with >= 2);
  for (std::size_t i = 0; i < with; ++i) {
    const CatalogCandidate& c = s.ranked[i];
    CHECK(c.probability->samples == 200);
    if (i > 0) CHECK(s.ranked[i - 1].probability->met_all >= c.probability->met_all);
    // The count is that of the motor's own design on the common samples: the same number from
    // a new problem at the same point.
    std::string source;
    const ProbabilityProblem p(with_catalog_motor(with_uncertainty_model(design, source), c.motor));
    CHECK(p.estimate(c.probability_point, c.probability->width, 1).met_all ==
          c.probability->met_all);
    // A catalog motor is flown as it is: its impulse is not a variable of the robust design.
    CHECK(c.probability_point.impulse == Approx(c.motor.total_impulse).epsilon(1e-9));
  }
  // The robust design is at least as good as the motor's nominal optimum on the same samples
  // (the search starts there; the count may trail the surrogate by a few samples near an edge).
  const CatalogCandidate& best = s.ranked.front();
  std::string source;
  const ProbabilityProblem p(
      with_catalog_motor(with_uncertainty_model(design, source), best.motor));
  CHECK(best.probability->met_all + 3 >=
        p.estimate(best.study.solution.result.point, best.probability->width, 1).met_all);
  const std::string text = format_catalog_text(s);
  CHECK_THAT(text, Catch::Contains("P(every requirement) at each motor's max-probability design") &&
                       Catch::Contains("chosen: " + best.motor.designation));
  fs::remove_all(dir);
  // Chance constraints have no catalog search of their own: refused with what to do instead.
  const Config chance = toy_design(
      {{"motor.catalog.folder", dir.string()}, {"optimization.chance_constraints.apogee", "0.5"}});
  CHECK_THROWS_WITH(compute_catalog_study(chance, 1),
                    Catch::Contains("chance_constraints are not available in the catalog"));
}
