// The requirements section: rule presets (the framework's band, the Spaceport America Cup's and
// Launch Canada's rules, as their documents give them), keys given over a preset, the limits
// that moved from optimization, and the rows the design problem builds from them.
#include <catch2/catch.hpp>
#include <cmath>
#include <string>

#include "lib/core/errors.hpp"
#include "lib/io/config.hpp"
#include "lib/io/example_config.hpp"
#include "optimize/design_problem.hpp"

using namespace caliber;
using Catch::Contains;

namespace {

std::string error_of(const std::vector<Override>& o, std::string text = "") {
  if (text.empty()) text = std::string(example_config_yaml());
  try {
    load_config_text(text, "rocket.yaml", ".", o);
  } catch (const InputError& e) {
    return e.what();
  }
  FAIL("expected an InputError");
  return "";
}

std::string example_with(const std::string& from, const std::string& to) {
  std::string text(example_config_yaml());
  const auto at = text.find(from);
  REQUIRE(at != std::string::npos);
  return text.replace(at, from.size(), to);
}

}  // namespace

TEST_CASE("Rule presets set the margin band and the launch limits", "[requirements]") {
  // The framework (docs/models.md): 1 <= static margin <= 2 calibers over the whole ascent.
  const RequirementsConfig f = load_example_config().requirements;
  CHECK(f.preset == RulePreset::framework);
  CHECK(f.static_margin_min == 1.0);
  REQUIRE(f.static_margin_max.has_value());
  CHECK(*f.static_margin_max == 2.0);
  CHECK(f.launch_wind_margin == 1.0);
  CHECK_FALSE(f.min_launch_wind.has_value());
  CHECK_FALSE(f.min_rail_exit_speed.has_value());
  // Spaceport America Cup (Design, Test & Evaluation Guide): 1.5 cal at rail departure, 2
  // nominal; rail departure at 100 ft/s = 30.48 m/s exactly; thrust-to-weight 5:1.
  const RequirementsConfig s =
      load_example_config({{"requirements.preset", "spaceport-america-cup"}}).requirements;
  CHECK(s.static_margin_min == 2.0);
  CHECK_FALSE(s.static_margin_max.has_value());
  CHECK(s.launch_wind_margin == 1.5);
  REQUIRE(s.min_rail_exit_speed.has_value());
  CHECK(*s.min_rail_exit_speed == Approx(30.48).epsilon(1e-15));
  REQUIRE(s.min_thrust_to_weight.has_value());
  CHECK(*s.min_thrust_to_weight == 5.0);
  // Launch Canada: max(1.5 cal, 10 % of the length) = max(1.5, 0.1 x 2.38 / 0.127) = 1.87402
  // calibers for the framework's rocket, at most 6.
  const RequirementsConfig l =
      load_example_config({{"requirements.preset", "launch-canada"}}).requirements;
  CHECK(l.static_margin_min == Approx(0.238 / 0.127).epsilon(1e-12));
  CHECK(l.static_margin_min == Approx(1.87402).margin(1e-5));
  CHECK(*l.static_margin_max == 6.0);
  CHECK(l.launch_wind_margin == l.static_margin_min);
  // A short fat rocket takes the 1.5 calibers.
  const RequirementsConfig shortened =
      load_example_config({{"requirements.preset", "launch-canada"},
                           {"rocket.length", "1.6"},
                           {"rocket.diameter", "0.15"}})
          .requirements;
  CHECK(shortened.static_margin_min == 1.5);
}

TEST_CASE("Keys given in the file override the preset's values", "[requirements]") {
  const RequirementsConfig r =
      load_example_config({{"requirements.preset", "spaceport-america-cup"},
                           {"requirements.static_margin_min", "1.8"},
                           {"requirements.static_margin_max", "4"},
                           {"requirements.min_rail_exit_speed", "25"},
                           {"requirements.min_launch_wind", "7"}})
          .requirements;
  CHECK(r.static_margin_min == 1.8);
  CHECK(*r.static_margin_max == 4.0);
  CHECK(*r.min_rail_exit_speed == 25.0);
  CHECK(r.launch_wind_margin == 1.5);  // still the preset's
  CHECK(*r.min_launch_wind == 7.0);
  const RequirementsConfig none = load_example_config({{"requirements.preset", "none"},
                                                       {"requirements.static_margin_min", "0.5"}})
                                      .requirements;
  CHECK(none.static_margin_min == 0.5);
  CHECK_FALSE(none.static_margin_max.has_value());
  CHECK(none.launch_wind_margin == 0.5);
}

TEST_CASE("Requirement errors name the key and what was expected", "[requirements]") {
  CHECK_THAT(error_of({{"requirements.preset", "none"}}),
             Contains("requirements.static_margin_min") && Contains("required with preset none"));
  CHECK_THAT(error_of({{"requirements.preset", "irec"}}),
             Contains("requirements.preset") && Contains("spaceport-america-cup"));
  CHECK_THAT(error_of({{"requirements.static_margin_max", "0.8"}}),
             Contains("requirements.static_margin_max") &&
                 Contains("must be greater than static_margin_min (1 cal)"));
  CHECK_THAT(error_of({{"requirements.min_probability", "1.5"}}),
             Contains("requirements.min_probability"));
  // The limits that moved from optimization to requirements are named where they now live,
  // with the line of the file that still has them.
  const std::string moved =
      error_of({}, example_with("  design_wind: 5 m/s", "  design_wind: 5 m/s\n  max_mach: 0.7"));
  CHECK_THAT(moved, Contains("rocket.yaml:") && Contains("optimization.max_mach") &&
                        Contains("write it as requirements.max_mach"));
  CHECK_THAT(error_of({{"optimization.min_rail_exit_speed", "20"}}),
             Contains("write it as requirements.min_rail_exit_speed"));
  CHECK_THAT(error_of({{"optimization.max_acceleration", "15 g"}}),
             Contains("write it as requirements.max_acceleration"));
}

TEST_CASE("The design problem's requirement rows follow the configuration", "[requirements]") {
  using Kind = Requirement::Kind;
  const std::vector<Requirement> f = design_requirements(load_example_config());
  REQUIRE(f.size() == 5);
  CHECK(f[0].kind == Kind::apogee);
  CHECK(f[0].text() == "apogee 3000 +- 100 m");
  CHECK(f[1].text() == "static margin over the ascent >= 1 cal");
  CHECK(f[2].text() == "static margin over the ascent <= 2 cal");
  CHECK(f[3].kind == Kind::max_mach);
  CHECK(f[4].kind == Kind::structure_mass);
  CHECK(f[4].physical);
  const std::vector<Requirement> s = design_requirements(load_example_config(
      {{"requirements.preset", "spaceport-america-cup"}, {"requirements.min_launch_wind", "6"}}));
  std::vector<Kind> kinds;
  for (const Requirement& q : s) kinds.push_back(q.kind);
  CHECK(kinds == std::vector<Kind>{Kind::apogee, Kind::margin_min, Kind::launch_wind,
                                   Kind::max_mach, Kind::min_rail_exit_speed,
                                   Kind::min_thrust_to_weight, Kind::structure_mass});
  CHECK(s[2].text() == "static margin at rail exit in a 6 m/s cross wind >= 1.5 cal");
  // Scaled rows: one unit of violation is the tolerance, a caliber, or the limit itself.
  DesignEvaluation e;
  e.flight.apogee = 3050.0;
  e.margins.min.margin = 0.75;
  e.flight.rail_exit_speed = 27.432;  // 90 % of 30.48
  CHECK(s[0].scaled(e) == Approx(0.5));
  CHECK(s[1].scaled(e) == Approx(1.25));
  CHECK(s[4].scaled(e) == Approx(0.1));
  CHECK(s[0].met(3099.0));
  CHECK_FALSE(s[0].met(3101.0));
}
