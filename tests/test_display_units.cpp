// Units for the user (issue 16, item 3): printed and reported values in the design's unit
// system (units: si | imperial), CSV and JSON in SI. References: 1 ft = 0.3048 m, 1 lb =
// 0.45359237 kg (both exact, international yard and pound agreement 1959), 1 lbf =
// 4.4482216152605 N (lb x standard gravity 9.80665 m/s^2, exact).
#include <catch2/catch.hpp>
#include <regex>

#include "lib/core/numbers.hpp"
#include "lib/core/units.hpp"
#include "lib/io/config.hpp"
#include "optimize/design_problem.hpp"
#include "optimize/verdict.hpp"
#include "studies/design_study.hpp"
#include "studies/html_report.hpp"
#include "studies/mc_study.hpp"
#include "studies/output.hpp"
#include "tests/scratch.hpp"

using namespace caliber;
using Catch::Contains;

namespace {

constexpr double kFoot = 0.3048, kPound = 0.45359237, kPoundForce = 4.4482216152605;
const Display kImperial(UnitSystem::imperial);

// The first SI unit printed after a number in `text` ("12.5 m", "3.1 kg", "[m/s]"), or "" when
// there is none: an imperial text must show every dimensional value converted.
std::string si_unit_left(const std::string& text) {
  static const std::regex si(
      R"(([0-9] (m|m/s|m/s\^2|kg|N|N s|mm|J)([ ,;:)]|$))|(\[(m|m/s|m/s\^2|kg|N|N s)\]))");
  std::smatch m;
  for (std::sregex_iterator it(text.begin(), text.end(), si), end; it != end; ++it) {
    const std::size_t at = static_cast<std::size_t>(it->position());
    const std::size_t bol = text.rfind('\n', at) == std::string::npos ? 0 : text.rfind('\n', at);
    const std::size_t eol = text.find('\n', at);
    return text.substr(bol, eol == std::string::npos ? std::string::npos : eol - bol);
  }
  return "";
}

}  // namespace

TEST_CASE("A Display formats SI values in the user's units with the exact factors", "[units]") {
  const Display si;
  // 3000 m / 0.3048 = 9842.52 ft; 100 m = 328.08 ft.
  CHECK(kImperial.with_unit("%.1f", 3000.0, Quantity::length) == "9842.5 ft");
  CHECK(kImperial.given(3000.0, Quantity::length) == "9842.5");
  CHECK(kImperial.given(100.0, Quantity::length) == "328.1");
  CHECK(si.given(3000.0, Quantity::length) == "3000");
  // Typed values read back as typed; a derived limit (Launch Canada's 10 % of a 2.2 m rocket
  // on a 102 mm body, 2.1568627450980395 cal) to 6 significant digits.
  CHECK(si.given(0.95, Quantity::dimensionless) == "0.95");
  CHECK(si.given(3048.125, Quantity::length) == "3048.125");
  CHECK(si.given(12345.6789, Quantity::length) == "12345.6789");
  CHECK(si.given(0.000123456789, Quantity::length) == "0.000123456789");
  CHECK(si.given(0.22 / 0.102, Quantity::dimensionless) == "2.15686");
  CHECK(si.with_unit("%.1f", 3000.0, Quantity::length) == "3000.0 m");
  CHECK(kImperial.value(7848.0, Quantity::impulse) == Approx(7848.0 / kPoundForce).epsilon(1e-14));
  CHECK(kImperial.value(21.9, Quantity::mass) == Approx(21.9 / kPound).epsilon(1e-14));
  CHECK(kImperial.value(30.0, Quantity::speed) == Approx(30.0 / kFoot).epsilon(1e-14));
  // g0 = 9.80665 m/s^2 = 32.174048556 ft/s^2.
  CHECK(kImperial.value(9.80665, Quantity::acceleration) == Approx(32.174048556).epsilon(1e-10));
  CHECK(kImperial.unit_for("m/s^2") == "ft/s^2");
  CHECK(kImperial.unit_for("N s") == "lbf s");
  CHECK(kImperial.unit_for("cal") == "cal");  // calibers, Mach and degrees stay as they are
  CHECK(kImperial.value_for(2.5, "cal") == 2.5);
  CHECK(kImperial.value_for(1.0, "J") == Approx(1.0 / (kFoot * kPoundForce)).epsilon(1e-14));
  CHECK(si.unit_for("m") == "m");
  CHECK(si.value_for(1.2345, "m") == 1.2345);
  CHECK(kImperial.short_length("%.2f", 0.0254) == "1.00 in");
  CHECK(si.short_length("%.1f", 0.0123) == "12.3 mm");
}

TEST_CASE("The requirements read in the user's units, SI unchanged", "[units]") {
  const std::vector<Requirement> r = design_requirements(load_example_config());
  REQUIRE(r.front().kind == Requirement::Kind::apogee);
  CHECK(r.front().text() == "apogee 3000 +- 100 m");
  CHECK(r.front().text(kImperial) == "apogee 9842.5 +- 328.1 ft");
  for (const Requirement& q : r) {
    CHECK(q.text() == q.text(Display()));
    if (q.kind == Requirement::Kind::min_rail_exit_speed)
      CHECK_THAT(q.text(kImperial), Contains(" ft/s"));
    if (q.kind == Requirement::Kind::margin_min) CHECK(q.text(kImperial) == q.text());
  }
}

TEST_CASE("The units key and --set units choose the unit system; other words are refused",
          "[units][config]") {
  CHECK(load_example_config().units == UnitSystem::si);
  CHECK(load_example_config({{"units", "imperial"}}).units == UnitSystem::imperial);
  try {
    load_example_config({{"units", "metric"}});
    FAIL("units: metric was accepted");
  } catch (const InputError& e) {
    CHECK_THAT(std::string(e.what()), Contains("units") && Contains("imperial"));
  }
  // The resolved configuration keeps it.
  const Config c = load_example_config({{"units", "imperial"}});
  CHECK_THAT(resolved_config_yaml(c), Contains("units: imperial"));
}

TEST_CASE("The verdict's checks and failures are in the user's units", "[units][optimize]") {
  const Config c = load_example_config();
  const DesignProblem p(c);
  // The start point and a 6DOF-free verdict: the 2DOF checks alone, some of them failing.
  const DesignEvaluation two = p.evaluate(p.point(p.start()));
  const Verdict si = make_verdict(p, two, std::nullopt, MonteCarloOutcome{100, 95, 0.9, 0.98});
  const Verdict imp =
      make_verdict(p, two, std::nullopt, MonteCarloOutcome{100, 95, 0.9, 0.98}, kImperial);
  REQUIRE(si.checks.size() == imp.checks.size());
  const VerdictCheck& a = imp.checks.front();
  CHECK(a.requirement == "apogee 9842.5 +- 328.1 ft");
  CHECK(a.unit == "ft");
  CHECK(a.value == Approx(two.flight.apogee / kFoot).epsilon(1e-14));
  CHECK(a.limit == Approx(3000.0 / kFoot).epsilon(1e-14));
  CHECK(si.checks.front().requirement == "apogee 3000 +- 100 m");
  CHECK(si.checks.front().value == two.flight.apogee);
  for (std::size_t i = 0; i < si.checks.size(); ++i) {
    // The same judgement whatever the units.
    CHECK(si.checks[i].pass == imp.checks[i].pass);
    if (si.checks[i].unit == "cal" || si.checks[i].unit == "%" || si.checks[i].unit.empty())
      CHECK(si.checks[i].value == imp.checks[i].value);
  }
  CHECK(si.meets_every_requirement == imp.meets_every_requirement);
  std::string lines = imp.summary + "\n";
  for (const std::string& f : imp.failures()) lines += f + "\n";
  for (const VerdictCheck& k : imp.checks) lines += k.requirement + " " + k.where + "\n";
  CHECK(si_unit_left(lines).empty());
  CHECK_THAT(lines, Contains(" ft/s"));  // the launch-wind check and its design wind
  // The default is SI, as before.
  const Verdict plain = make_verdict(p, two, std::nullopt, MonteCarloOutcome{100, 95, 0.9, 0.98});
  CHECK(plain.summary == si.summary);
}

TEST_CASE("The optimize and design summary is in the user's units, SI unchanged",
          "[units][optimize]") {
  const OptimizeStudy s = compute_optimize_study(load_example_config(), false);
  const std::string si = format_optimize_text(s, true);
  const std::string imp = format_optimize_text(s, true, kImperial);
  CHECK_THAT(si, Contains("apogee 3000 +- 100 m"));
  CHECK_THAT(imp, Contains("apogee 9842.5 +- 328.1 ft"));
  const DesignEvaluation& e = s.evaluation;
  CHECK_THAT(imp, Contains("total impulse        " +
                           format_fixed("%10.1f", e.point.impulse / kPoundForce) + " lbf s"));
  CHECK_THAT(imp, Contains("empty mass           " +
                           format_fixed("%10.3f", e.point.empty_mass / kPound) + " lb"));
  CHECK_THAT(imp, Contains("apogee " + format_fixed("%.1f", e.flight.apogee / kFoot) + " ft"));
  // No dimensional value is left in SI; the SI text has them all.
  CHECK(si_unit_left(imp).empty());
  CHECK_FALSE(si_unit_left(si).empty());
  // The static margin stays in calibers.
  CHECK_THAT(imp, Contains(format_fixed("%.3f", e.margins.min.margin) + " to "));
}

TEST_CASE("The sim summary table is in the user's units; JSON stays SI", "[units]") {
  std::vector<OutputRow> rows{{"apogee_m", "apogee above the site", 3000.0, "m"},
                              {"max_mach", "max Mach", 0.9, ""},
                              {"max_acceleration_mps2", "max acceleration", 98.0665, "m/s^2"}};
  const std::string imp = format_table("t", rows, kImperial);
  CHECK_THAT(imp, Contains("9842.5  ft\n") && Contains("0.900  \n") && Contains("321.7  ft/s^2"));
  CHECK(format_table("t", rows) == format_table("t", rows, Display()));
  CHECK_THAT(format_table("t", rows), Contains("3000.0  m\n"));
  CHECK_THAT(format_json(rows), Contains("\"apogee_m\": 3000"));
}
