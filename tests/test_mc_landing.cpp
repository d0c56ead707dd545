// The Monte Carlo to landing: per-sample turbulence (wind.turbulence) and the landing point
// of every sample; the landing area on a map. References: reproducibility by (seed, sample)
// for any thread count (each sample's field comes from its own stream), the mean wind alone
// when the turbulence is off, and the landing statistics of sim/landing against the samples.
#include <catch2/catch.hpp>
#include <cmath>
#include <cstring>
#include <numeric>

#include "lib/io/config.hpp"
#include "lib/io/config_schema.hpp"
#include "lib/io/kml.hpp"
#include "sim/landing.hpp"
#include "sim/monte_carlo.hpp"
#include "studies/landing_output.hpp"
#include "studies/mc_study.hpp"

using namespace caliber;

namespace {

const std::vector<Override> kToLanding{
    {"simulation.to_landing", "true"},
    {"recovery.parachutes",
     "[{name: drogue, cd_area: 0.6 m^2}, {name: main, cd_area: 8 m^2, deploy: altitude, "
     "altitude: 300 m}]"}};

MonteCarloConfig study(int samples) {
  MonteCarloConfig mc;
  mc.samples = samples;
  mc.seed = 5;
  mc.model = FlightModel::rigid_body_6dof;
  mc.parameters.push_back(uncertain_parameter(
      "wind.speed", Distribution{DistributionKind::normal, 0.0, 1.0, 0.0, 0.0, true, false}));
  return mc;
}

std::vector<McSample> run(const Config& design, int samples, int threads) {
  const MonteCarloRunner runner(design, study(samples));
  std::vector<std::size_t> idx(static_cast<std::size_t>(samples));
  std::iota(idx.begin(), idx.end(), 0);
  return runner.run(idx, threads, nullptr);
}

}  // namespace

TEST_CASE("Monte Carlo samples fly to landing, with turbulence per sample", "[mc-landing]") {
  std::vector<Override> o = kToLanding;
  o.push_back({"wind.turbulence", "{intensity: moderate, top: 4000 m}"});
  const Config design = load_example_config(o);
  const std::vector<McSample> one = run(design, 12, 1), two = run(design, 12, 2);
  std::vector<Eigen::Vector2d> points;
  for (std::size_t i = 0; i < one.size(); ++i) {
    INFO("sample " << i << ": " << one[i].reason);
    REQUIRE(one[i].ok);
    // The same sample on any thread: bit for bit, turbulence included.
    CHECK(std::memcmp(one[i].outputs.data(), two[i].outputs.data(), sizeof(one[i].outputs)) == 0);
    for (int k = kFirstLandingOutput; k < kMcOutputCount; ++k)
      CHECK(std::isfinite(one[i].outputs[k]));
    CHECK(one[i].outputs[kLandingTime] > one[i].outputs[kApogeeTime]);
    points.push_back({one[i].outputs[kLandingDownrange], one[i].outputs[kLandingCrossrange]});
  }
  // Without the turbulence the same inputs land elsewhere: the field acted.
  const std::vector<McSample> mean = run(load_example_config(kToLanding), 12, 1);
  int moved = 0;
  for (std::size_t i = 0; i < mean.size(); ++i) {
    REQUIRE(mean[i].ok);
    CHECK(mean[i].inputs == one[i].inputs);
    const double d =
        std::hypot(mean[i].outputs[kLandingDownrange] - one[i].outputs[kLandingDownrange],
                   mean[i].outputs[kLandingCrossrange] - one[i].outputs[kLandingCrossrange]);
    moved += d > 1.0;
  }
  CHECK(moved == 12);
  // The landing area: ellipses of the samples' scatter, on a map.
  const LandingDispersion disp = landing_dispersion(points);
  CHECK(probability_inside(points, disp.ellipses[2]).estimate > 0.5);
  Config mapped = load_example_config({{"site.latitude", "38.98"},
                                       {"site.longitude", "-110.16"},
                                       {"rail.azimuth", "0"},
                                       {"requirements.landing_radius", "1500"}});
  const std::string kml = kml_document(dispersion_kml_scene(mapped, points, disp));
  CHECK_THAT(kml, Catch::Contains("95 % landing ellipse") &&
                      Catch::Contains("landing radius 1500 m") && Catch::Contains("landing 12"));
}

TEST_CASE("Monte Carlo samples that end at apogee have no landing", "[mc-landing]") {
  const std::vector<McSample> s = run(load_example_config(), 4, 1);
  for (const McSample& x : s) {
    REQUIRE(x.ok);
    for (int k = kFirstLandingOutput; k < kMcOutputCount; ++k) CHECK(std::isnan(x.outputs[k]));
  }
}

TEST_CASE("The nominal flight on a map: ascent, descent and landing at the site", "[mc-landing]") {
  // The launch frame placed at the site (lib/io/kml.hpp): the landing mark's coordinates are
  // the descent's last point through to_geodetic.
  std::vector<Override> o = kToLanding;
  o.push_back({"site.latitude", "38.98"});
  o.push_back({"site.longitude", "-110.16"});
  o.push_back({"rail.azimuth", "30"});
  const Config c = load_example_config(o);
  RigidBodyVehicle v = RigidBodyVehicle::from_config(c);
  Flight6DOptions opt = Flight6DOptions::from_config(c.simulation);
  opt.record_trajectory = true;
  const Flight6DOutput f = fly_6dof(v, opt);
  REQUIRE(f.result.descent);
  REQUIRE(f.descent_track.size() > 2);
  std::vector<Eigen::Vector3d> ascent;
  for (const Trajectory6DSample& p : f.trajectory) ascent.push_back(p.position);
  const KmlScene scene = flight_kml_scene(c, ascent, f.descent_track);
  REQUIRE(scene.paths.size() == 2);
  const Eigen::Vector3d land = f.descent_track.back().position;
  CHECK(std::hypot(land.x() - f.result.descent->landing_point.x(),
                   land.y() - f.result.descent->landing_point.y()) < 1e-6);
  const GeodeticPosition g = to_geodetic(scene.site, {land.x(), land.y(), 0.0});
  const std::string kml = kml_document(scene);
  char lon[32];
  std::snprintf(lon, sizeof lon, "%.6f", rad_to_deg(g.longitude));
  CHECK_THAT(kml, Catch::Contains(std::string(lon).substr(0, 9)));
  // A design without a position has no map, and says which keys it needs.
  CHECK_THROWS_WITH(launch_site(load_example_config()), Catch::Contains("site.latitude"));
}

TEST_CASE("The Monte Carlo summary counts the landings within the radius", "[mc-landing]") {
  // Reference: counted by hand. Five samples land at (3, 4), (0, 10), (6, 8), (20, 0) and
  // (0, -1) m: at 5, 10, 10, 20 and 1 m from the site, four of them within 10 m (on the circle
  // counts as inside); one more flies without a landing and one fails: both count as outside,
  // as a failed sample does for every requirement. 4 of 7; mean point (5.8, 4.2) m.
  const Config design = load_example_config({{"requirements.landing_radius", "10 m"}});
  const double points[5][2] = {{3, 4}, {0, 10}, {6, 8}, {20, 0}, {0, -1}};
  std::vector<McSample> samples;
  for (std::size_t i = 0; i < 7; ++i) {
    McSample s;
    s.index = i;
    s.ok = i != 6;
    s.outputs.fill(i < 5 ? 1.0 : NAN);
    if (i < 5) {
      s.outputs[kLandingDownrange] = points[i][0];
      s.outputs[kLandingCrossrange] = points[i][1];
    } else if (i == 5) {
      for (int k = 0; k < kFirstLandingOutput; ++k) s.outputs[k] = 1.0;
    }
    samples.push_back(s);
  }
  const McSummary m = summarise_monte_carlo(design, MonteCarloConfig{}, {}, samples);
  REQUIRE(m.landing_points.size() == 5);
  REQUIRE(m.landing);
  CHECK(m.landing->mean.x() == Approx(5.8).epsilon(1e-12));
  CHECK(m.landing->mean.y() == Approx(4.2).epsilon(1e-12));
  const RequirementProbability& p = m.probabilities.back();
  CHECK(p.name == "landing within 10 m of the site");
  CHECK(p.met == 4);
  CHECK(p.probability.estimate == Approx(4.0 / 7.0).epsilon(1e-12));
  // The landing rows count only the flights that landed (the one that did not is no sample of
  // them); the text shows the dispersion.
  CHECK(m.statistics[kLandingDownrange].count == 5);
  CHECK(m.statistics[kApogee].count == 6);
  const std::string text = format_mc_text(m);
  CHECK_THAT(text, Catch::Contains("landing dispersion (5 samples): mean point 5.8 m downrange, "
                                   "4.2 m cross-range") &&
                       Catch::Contains("95 % ellipse: semi-axes"));
  CHECK_THAT(mc_summary_json(m),
             Catch::Contains("\"landing\"") && Catch::Contains("\"semi_major_m\""));
  // Without landings: no landing rows in the text, no landing probability.
  std::vector<McSample> apogee_only(samples.begin() + 5, samples.end());
  const McSummary none = summarise_monte_carlo(design, MonteCarloConfig{}, {}, apogee_only);
  CHECK_FALSE(none.landing);
  CHECK(none.probabilities.back().name == "all requirements together");
  CHECK_THAT(format_mc_text(none), !Catch::Contains("landing"));
}
