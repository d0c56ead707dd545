// Weather in the design file: site.atmosphere (a CSV profile or a sounding instead of ISA),
// the wind laws and profiles of the wind section, and the descent's drift in them. References:
// ISA itself (a profile sampled from it), the hand-built vehicles of test_environment_flight
// (the same air and wind built without the design file, bit for bit), the power law's
// formula, the meteorological convention of wind directions, and the quasi-steady closed form
// of a descent's drift in a linear wind profile.
#include <catch2/catch.hpp>
#include <cmath>

#include "lib/core/errors.hpp"
#include "lib/core/units.hpp"
#include "lib/io/atmosphere_file.hpp"
#include "lib/io/config.hpp"
#include "sim/flight2d.hpp"
#include "sim/flight6d.hpp"

using namespace caliber;

namespace {

const std::string kData = std::string(CALIBER_SOURCE_DIR) + "/tests/data/atmosphere/";

double rel(double a, double b) { return std::abs(a - b) / std::abs(b); }

Flight6DResult fly6(const Config& c) {
  return fly_6dof(RigidBodyVehicle::from_config(c), Flight6DOptions::from_config(c.simulation))
      .result;
}

std::string error_of(const std::vector<Override>& o) {
  try {
    load_example_config(o);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST_CASE("site.atmosphere with a profile sampled from ISA flies ISA's apogee to 1e-6",
          "[weather-config]") {
  // The profile equals ISA to 1e-9 at and between its nodes (test_environment.cpp); the same
  // right-hand side integrated the same way gives the same apogee far inside 1e-6.
  const Config isa = load_example_config();
  const Config prof = load_example_config({{"site.atmosphere.file", kData + "isa_profile.csv"}});
  REQUIRE(prof.site.atmosphere);
  CHECK(rel(fly_2dof(prof).result.apogee, fly_2dof(isa).result.apogee) < 1e-6);
  const Flight6DResult a = fly6(isa), b = fly6(prof);
  CHECK(rel(b.flight.apogee, a.flight.apogee) < 1e-6);
  CHECK(std::abs(b.apogee_crossrange - a.apogee_crossrange) < 1e-6 * a.flight.apogee);
  // The temperature offset shifts the profile as it shifts ISA.
  const Config hot = load_example_config({{"site.temperature_offset", "15"}});
  const Config hot_prof = load_example_config(
      {{"site.atmosphere.file", kData + "isa_profile.csv"}, {"site.temperature_offset", "15"}});
  CHECK(rel(fly_2dof(hot_prof).result.apogee, fly_2dof(hot).result.apogee) < 1e-6);
  CHECK(b.above_atmosphere_data == 0.0);
}

TEST_CASE("A sounding in the design file is the air and wind of the hand-built flight",
          "[weather-config]") {
  // The OUN sounding (test_environment_flight.cpp builds this flight by hand: the example
  // rocket at the sounding's surface, 345 m, rail pointing north): through site.atmosphere and
  // wind.model profile the design file must fly it bit for bit, and its wind moves the
  // landing point downwind.
  const std::string oun = kData + "oun_20110522_12z.txt";
  const Config c = load_example_config({{"site.altitude", "345"},
                                        {"site.atmosphere.file", oun},
                                        {"rail.azimuth", "0"},
                                        {"wind.model", "profile"},
                                        {"wind.file", oun},
                                        {"simulation.to_landing", "true"}});
  const AtmosphereData d = read_wyoming_sounding(oun);
  RigidBodyVehicle v = RigidBodyVehicle::from_config(load_example_config());
  v.launch.site_altitude = 345.0;
  v.launch.atmosphere = Atmosphere::from_profile(d.profile(0.0));
  v.wind = d.wind(345.0, 0.0);
  const Flight6DResult by_hand = fly_6dof(v, Flight6DOptions::from_config(c.simulation)).result;
  const Flight6DResult file = fly6(c);
  CHECK(file.flight.apogee == by_hand.flight.apogee);
  CHECK(file.apogee_crossrange == by_hand.apogee_crossrange);
  // Hot air: a higher apogee than ISA's of the same site (test_environment_flight).
  const Config isa = load_example_config({{"site.altitude", "345"}, {"wind.speed", "0"}});
  CHECK(file.flight.apogee > fly6(isa).flight.apogee);
  // The descent drifts with the sounding's wind: the landing lies downwind of the apogee
  // (along the wind averaged over the heights it falls through).
  REQUIRE(file.descent);
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (double h = 0.0; h < file.flight.apogee; h += 10.0) mean += v.wind->velocity(h);
  const Eigen::Vector2d drift = file.descent->landing_point - file.apogee_position.head<2>();
  CHECK(drift.dot(mean.head<2>()) > 0.0);
  CHECK(drift.norm() > 100.0);
}

TEST_CASE("A descent drifts in a linear wind profile as the quasi-steady closed form says",
          "[weather-config]") {
  // w(h) = a + b h from the west, the rail pointing east (X): the 2DOF's apogee lies
  // downrange, the main opens at once, and in quasi-steady descent at the local terminal
  // speed v_d(h) = sqrt(2 m g / (rho(h) C_D A)) the rocket drifts dx/dh = w(h) / v_d(h), so
  //   x_land = x_apogee + integral_0^H (a + b h) / v_d(h) dh   (Simpson, 4000 intervals).
  // What the closed form leaves out is the lag of a body of time constant tau = v_d / g
  // behind the air: the fall from rest takes tau ln 2 longer than H / v_d (quadratic drag,
  // t = tau arccosh(exp(H / (v_d tau)))), at about w(H); the apogee's horizontal speed u_0
  // relaxes to w(H) within about tau; and in the shear the rocket keeps tau b v_d more than
  // the local wind over the descent time, b tau H. The tolerance is twice their sum at the
  // largest tau, v_d(H) / g, plus 0.1 % for the slow change of v_d with height.
  const Config c =
      load_example_config({{"rail.azimuth", "90"},
                           {"wind.model", "profile"},
                           {"wind.file", kData + "linear_wind.csv"},
                           {"simulation.to_landing", "true"},
                           {"recovery.parachutes", "[{name: main, cd_area: 10 m^2}]"}});
  const Flight2DOutput f = fly_2dof(c);
  REQUIRE(f.descent);
  const double a = 2.0, b = 0.01;
  const double m = c.mass_model().empty().mass, g = c.site.gravity;
  const double cda = 10.0 + c.aero.cd * c.rocket.reference_area();
  const Atmosphere air = c.atmosphere();
  auto v_d = [&](double h) {
    return std::sqrt(2.0 * m * g / (air.at(c.site.altitude + h).density * cda));
  };
  const double H = f.result.apogee;
  const int n = 4000;
  double integral = 0.0;
  for (int i = 0; i <= n; ++i) {
    const double h = H * i / n;
    const double w = (i == 0 || i == n) ? 1.0 : (i % 2 ? 4.0 : 2.0);
    integral += w * (a + b * h) / v_d(h);
  }
  integral *= H / n / 3.0;
  const double predicted = f.result.apogee_downrange + integral;
  const double tau = v_d(H) / g, w_top = a + b * H;
  const double tolerance =
      2.0 * tau * (w_top * std::log(2.0) + std::abs(f.result.apogee_speed - w_top) + b * H) +
      1e-3 * integral;
  INFO("landing " << f.descent->landing_point.x() << " m, closed form " << predicted
                  << " m, tolerance " << tolerance << " m (drift " << integral << " m)");
  CHECK(std::abs(f.descent->landing_point.x() - predicted) < tolerance);
  CHECK(tolerance < 0.05 * integral);  // the check means something
  CHECK(std::abs(f.descent->landing_point.y()) < 1e-6);
  // The same wind without its shear (a = 2 m/s everywhere) lands far closer: the profile, not
  // the surface wind, sets the drift.
  const Config calm_top =
      load_example_config({{"rail.azimuth", "90"},
                           {"wind.speed", "2"},
                           {"wind.from", "270"},
                           {"simulation.to_landing", "true"},
                           {"recovery.parachutes", "[{name: main, cd_area: 10 m^2}]"}});
  CHECK(fly_2dof(calm_top).descent->landing_point.x() < 0.5 * f.descent->landing_point.x());
}

TEST_CASE("Wind directions and laws of the design file", "[weather-config]") {
  // From 213 deg (north-north-east... a south-south-west wind blowing toward 33 deg) with the
  // rail pointing to 45 deg: in the launch frame it blows 12 deg to the left of X.
  const Config c =
      load_example_config({{"rail.azimuth", "45"}, {"wind.from", "213"}, {"wind.speed", "4"}});
  const Eigen::Vector3d w = c.wind_model()->velocity(50.0);
  CHECK(std::atan2(w.y(), w.x()) == Approx(deg_to_rad(-12.0)).epsilon(1e-12));
  CHECK(w.norm() == Approx(4.0).epsilon(1e-12));
  // The power law v_ref (h / h_ref)^a, and the wind at the rail's top (the design wind's
  // default; the example gives its own).
  const Config p = load_example_config({{"wind.model", "power-law"},
                                        {"wind.speed", "5"},
                                        {"wind.reference_height", "10"},
                                        {"wind.exponent", "0.143"}});
  CHECK(p.wind_model()->velocity(200.0).norm() == Approx(5.0 * std::pow(20.0, 0.143)));
  const double top = p.rail_top_height();
  CHECK(top == Approx(5.48 * std::sin(deg_to_rad(83.0))));
  CHECK(p.rail_top_wind_speed() == Approx(5.0 * std::pow(top / 10.0, 0.143)));
  // The 2DOF takes the cross wind at the rail's top: heading 90 deg, all of it across.
  CHECK(PointMassVehicle::from_config(p).crosswind == Approx(p.rail_top_wind_speed()));
  // Logarithmic: v_ref ln(h / z0) / ln(h_ref / z0).
  const Config l = load_example_config(
      {{"wind.model", "logarithmic"}, {"wind.speed", "5"}, {"wind.roughness", "0.03"}});
  CHECK(l.wind_model()->velocity(100.0).norm() ==
        Approx(5.0 * std::log(100.0 / 0.03) / std::log(10.0 / 0.03)));
}

TEST_CASE("Weather keys that do not fit are errors in words", "[weather-config]") {
  CHECK_THAT(error_of({{"wind.from", "200"}}),
             Catch::Contains("wind.from") && Catch::Contains("needs rail.azimuth"));
  CHECK_THAT(error_of({{"wind.from", "200"}, {"wind.heading", "10"}, {"rail.azimuth", "0"}}),
             Catch::Contains("give one of heading"));
  CHECK_THAT(
      error_of({{"wind.exponent", "0.2"}}),
      Catch::Contains("wind.exponent") && Catch::Contains("only used when model is power-law"));
  CHECK_THAT(error_of({{"wind.model", "power-law"}}),
             Catch::Contains("wind.exponent") && Catch::Contains("missing"));
  CHECK_THAT(error_of({{"wind.model", "profile"},
                       {"rail.azimuth", "0"},
                       {"wind.file", kData + "isa_profile.csv"}}),
             Catch::Contains("wind.file") && Catch::Contains("has no wind speed and direction"));
  CHECK_THAT(
      error_of({{"site.atmosphere.file", kData + "linear_wind.csv"}}),
      Catch::Contains("site.atmosphere.file") && Catch::Contains("has no temperature or pressure"));
  CHECK_THAT(error_of({{"wind.model", "profile"}, {"wind.file", kData + "linear_wind.csv"}}),
             Catch::Contains("needs rail.azimuth"));
  CHECK_THAT(error_of({{"site.latitude", "40"}}),
             Catch::Contains("give both latitude and longitude"));
  CHECK_THAT(error_of({{"site.atmosphere.file", kData + "no_such_file.csv"}}),
             Catch::Contains("site.atmosphere.file") && Catch::Contains("no_such_file.csv"));
}
