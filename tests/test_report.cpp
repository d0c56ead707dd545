// The design report's building blocks: base64 (RFC 4648 test vectors), the rocket drawing and
// the default robustness study.
#include <catch2/catch.hpp>

#include "lib/io/config.hpp"
#include "lib/io/config_schema.hpp"
#include "studies/design_report.hpp"

using namespace caliber;

TEST_CASE("base64 matches the RFC 4648 test vectors", "[report]") {
  // RFC 4648, section 10.
  CHECK(base64("") == "");
  CHECK(base64("f") == "Zg==");
  CHECK(base64("fo") == "Zm8=");
  CHECK(base64("foo") == "Zm9v");
  CHECK(base64("foob") == "Zm9vYg==");
  CHECK(base64("fooba") == "Zm9vYmE=");
  CHECK(base64("foobar") == "Zm9vYmFy");
}

TEST_CASE("The profile drawing marks both CGs and the CP", "[report]") {
  const std::string svg = rocket_profile_svg(load_example_config());
  CHECK_THAT(svg, Catch::StartsWith("<svg") && Catch::Contains("CG loaded 1.610 m") &&
                      Catch::Contains("CG empty 1.500 m") && Catch::Contains("CP ") &&
                      Catch::Contains("</svg>"));
  CHECK(std::count(svg.begin(), svg.end(), '\n') > 5);
}

TEST_CASE("The main job's study takes the samples and seed the user gave", "[report]") {
  // Issue 10, defect 3: `caliber design` ran 20000 samples with seed 4 whatever
  // monte_carlo.samples and monte_carlo.seed said.
  const Config plain = load_example_config();
  const Config given =
      load_example_config({{"monte_carlo.samples", "64"}, {"monte_carlo.seed", "9"}});
  const MonteCarloConfig a = design_job_study(given, plain);
  CHECK(a.samples == 64);
  CHECK(a.seed == 9);
  CHECK(a.parameters == default_robustness_study(plain).parameters);
  // Without a monte_carlo section: the framework's 20000 samples and group 4's seed.
  const MonteCarloConfig b = design_job_study(plain, plain);
  CHECK(b.samples == 20000);
  CHECK(b.seed == 4);
  // A file that writes its own uncertainty model: the job flies that model (what `caliber mc`
  // and the max-probability objective use), not the framework's.
  const Config own = load_example_config(
      {{"monte_carlo.name", "ours"},
       {"monte_carlo.aero_error", "{distribution: uniform, min: -0.1, max: 0.1}"}});
  REQUIRE(own.monte_carlo);
  const MonteCarloConfig c = design_job_study(own, plain);
  CHECK(c.name == "ours");
  CHECK(c.parameters.empty());
  REQUIRE(c.aero_error);
  CHECK(c.aero_error->b == 0.1);
}

TEST_CASE("The default robustness study is the framework's group 4 about the design", "[report]") {
  Config c = load_example_config();
  const MonteCarloConfig mc = default_robustness_study(c);
  CHECK(mc.samples == 20000);
  CHECK(mc.parameters.size() == 15);
  REQUIRE(mc.aero_error.has_value());
  CHECK(mc.aero_error->a == -0.3);
  for (const UncertainParameter& p : mc.parameters) {
    // Units and quantities from the configuration schema, as a study file would have them.
    if (p.path == "wind.heading") {
      CHECK(p.unit == "deg");
      CHECK(p.quantity == Quantity::angle);
      CHECK(p.distribution.b == Approx(2 * kPi));
    }
    if (p.path == "rocket.mass.inertia.loaded.pitch") {
      CHECK(p.unit == "kg m^2");
      // 10 % of the design's own value when drawn (framework: 1.08 of 10.74 kg m^2).
      CHECK(p.distribution.sd_is_relative);
      CHECK(p.distribution.b == Approx(0.1));
    }
    if (p.path == "motor.thrust") {
      // U(1400, 2000) N about the framework's 1706 N, as fractions of the design's thrust.
      const double t = c.motor.average_thrust();
      CHECK(p.distribution.bounds_are_relative);
      CHECK(t * (1 + p.distribution.a) == Approx(1400.0 * t / 1706.0).epsilon(1e-12));
      CHECK(t * (1 + p.distribution.b) == Approx(2000.0 * t / 1706.0).epsilon(1e-12));
    }
    if (p.path == "motor.total_impulse") {
      CHECK(p.distribution.mean_is_nominal);
      CHECK(p.distribution.sd_is_relative);
      // 5 % of 7847.6 N s (framework: 393 of 7848).
      CHECK(p.distribution.b * c.motor.total_impulse() == Approx(392.38).epsilon(1e-3));
    }
  }
}
