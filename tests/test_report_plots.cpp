// The report's SVG plots (studies/report_plots.hpp): tick steps, the k-sigma ellipse
// probabilities of a bivariate normal, the trajectory with its ground track and the landing
// map, checked against the data they were drawn from.
#include <catch2/catch.hpp>
#include <cmath>
#include <regex>
#include <string>

#include "studies/report_plots.hpp"

using namespace caliber;

namespace {

std::size_t count(const std::string& s, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t at = s.find(what); at != std::string::npos; at = s.find(what, at + 1)) ++n;
  return n;
}

}  // namespace

TEST_CASE("Tick steps are 1, 2 or 5 times a power of ten", "[report][plots]") {
  CHECK(nice_tick_step(10.0) == 2.0);
  CHECK(nice_tick_step(7.0) == 1.0);
  CHECK(nice_tick_step(3000.0) == 500.0);
  CHECK(nice_tick_step(0.04) == Approx(0.01));
  CHECK(nice_tick_step(0.0) == 1.0);
}

TEST_CASE("k-sigma ellipses hold 1 - exp(-k^2/2) of a bivariate normal", "[report][plots]") {
  // Chi-square with 2 degrees of freedom at k^2: 39.35, 86.47, 98.89 %.
  CHECK(sigma_ellipse_probability(1) == Approx(0.393469).epsilon(1e-6));
  CHECK(sigma_ellipse_probability(2) == Approx(0.864665).epsilon(1e-6));
  CHECK(sigma_ellipse_probability(3) == Approx(0.988891).epsilon(1e-6));
}

TEST_CASE("The trajectory plot draws the ascent, the ground track and marks the apogee",
          "[report][plots]") {
  // A ballistic arc: x = 20 t, y = 5 t, altitude 100 t - 5 t^2 (apogee 500 m at t = 10 s,
  // x 200 m, y 50 m: 206 m from the site).
  std::vector<Trajectory6DSample> tr;
  for (int i = 0; i <= 200; ++i) {
    Trajectory6DSample s{};
    s.velocity = s.rates = Eigen::Vector3d::Zero();
    s.time = 0.1 * i;
    s.position = Eigen::Vector3d(20 * s.time, 5 * s.time, -(100 * s.time - 5 * s.time * s.time));
    tr.push_back(s);
  }
  const std::string svg = trajectory_svg(tr);
  CHECK_THAT(svg, Catch::StartsWith("<svg xmlns=\"http://www.w3.org/2000/svg\"") &&
                      Catch::EndsWith("</svg>\n"));
  CHECK_THAT(svg, Catch::Contains("apogee 500 m at 206 m from the site") &&
                      Catch::Contains("ground track") && Catch::Contains("launch point"));
  CHECK(count(svg, "<polyline") == 2);
  // Each polyline has every sample.
  const std::size_t at = svg.find("<polyline");
  const std::string line = svg.substr(at, svg.find("/>", at) - at);
  CHECK(count(line, ",") == tr.size());
  CHECK(trajectory_svg({}).empty());
}

TEST_CASE("The landing map has the points, three sigma ellipses and the radius circle",
          "[report][plots]") {
  std::vector<Eigen::Vector2d> pts;
  for (int i = 0; i < 50; ++i) {
    pts.emplace_back(300 + 40 * std::cos(i * 0.7), 100 + 15 * std::sin(i * 1.3));
  }
  const LandingDispersion d = landing_dispersion(pts);
  const std::string svg = landing_svg(pts, d, 500.0);
  CHECK(count(svg, "<circle") == 50);                // the points
  CHECK(count(svg, "<polygon fill=\"none\"") == 4);  // three ellipses and the radius circle
  CHECK_THAT(svg, Catch::Contains("1 sigma (39.3 %)") && Catch::Contains("2 sigma (86.5 %)") &&
                      Catch::Contains("3 sigma (98.9 %)") &&
                      Catch::Contains("required landing radius 500 m") &&
                      Catch::Contains("50 landed"));
  const std::string none = landing_svg(pts, d, std::nullopt, 10);
  CHECK(none.find("landing radius") == std::string::npos);
  CHECK(count(none, "<circle") == 10);  // at most max_dots points
}
