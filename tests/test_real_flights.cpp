// Two real flights built from their teams' published inputs (examples/bella_lui_2020.yaml,
// examples/ndrt_2020.yaml; the sources are named in each file), held against what their
// flight computers measured (tests/data/flights/*/flight_data.csv, README.md there), and
// the airframe with a diameter transition against Barrowman's method by hand.
#include <catch2/catch.hpp>
#include <cmath>
#include <fstream>
#include <sstream>

#include "lib/core/numbers.hpp"
#include "lib/io/config.hpp"
#include "sim/flight6d.hpp"

using namespace caliber;

namespace {

const std::string kRoot = std::string(CALIBER_SOURCE_DIR);

struct Logged {
  double apogee = 0.0;       ///< [m] above the pad
  double apogee_time = 0.0;  ///< [s]
  std::vector<double> t, z;
};

// The log's altitude column (with its time column) as numbers; `feet` converts.
Logged read_log(const std::string& file, std::size_t time_column, std::size_t altitude_column,
                bool feet) {
  std::ifstream in(kRoot + "/tests/data/flights/" + file);
  REQUIRE(in);
  std::string line;
  std::getline(in, line);  // header
  Logged log;
  while (std::getline(in, line)) {
    std::vector<std::string> f;
    std::stringstream ss(line);
    for (std::string cell; std::getline(ss, cell, ',');) f.push_back(cell);
    REQUIRE(f.size() > altitude_column);
    const double t = try_parse_number(f[time_column]).value();
    const double z = try_parse_number(f[altitude_column]).value() * (feet ? 0.3048 : 1.0);
    log.t.push_back(t);
    log.z.push_back(z);
    if (z > log.apogee) {
      log.apogee = z;
      log.apogee_time = t;
    }
  }
  return log;
}

Flight6DOutput fly(const Config& c) {
  return fly_6dof(RigidBodyVehicle::from_config(c), Flight6DOptions::from_config(c.simulation));
}

}  // namespace

// Tolerances. The published inputs carry their own uncertainty: the set-ups give 3 % on the
// total impulse and 5 to 10 % on C_D, which alone move these apogees by about 3 % each
// (1 sd). RocketPy holds its own flights of these rockets to 1.5 % of the measured apogee
// with the day's reanalysis weather; these fly ISA and one surface wind, so 3 %. The apogee
// time, which the same inputs set, to 5 %.
TEST_CASE("Bella Lui 2020: caliber's 6DOF against the measured flight", "[real-flights]") {
  // Columns: counter, counter, time [s], altitude above the pad [m], vertical speed.
  const Logged log = read_log("bella_lui_2020/flight_data.csv", 2, 3, false);
  CHECK(log.apogee == Approx(458.971));  // the README's measured apogee
  const Config c = load_config_file(kRoot + "/examples/bella_lui_2020.yaml");
  // The rail travel from the aft button: 4.2 m less its 0.6356 m from the aft end.
  CHECK(c.rail_travel() == Approx(4.2 - (2.6776 - 2.042)).epsilon(1e-12));
  const Flight6DOutput f = fly(c);
  CHECK(f.result.flight.apogee == Approx(log.apogee).epsilon(0.03));
  CHECK(f.result.flight.apogee_time == Approx(log.apogee_time).epsilon(0.05));
  // Under the drogue to the ground: the log's apogee to its zero crossing, 24.07 s. 6 %: the
  // descent time goes as sqrt(rho C_D A / m), the burnout mass known to about 3 %
  // (test_descent.cpp, the same descent from the measured apogee).
  REQUIRE(f.result.descent);
  double landed = NAN;
  for (std::size_t k = 1; k < log.z.size(); ++k) {
    if (log.t[k] > log.apogee_time && log.z[k - 1] > 0.0 && log.z[k] <= 0.0) {
      landed = log.t[k - 1] + (log.t[k] - log.t[k - 1]) * log.z[k - 1] / (log.z[k - 1] - log.z[k]);
      break;
    }
  }
  CHECK(landed - log.apogee_time == Approx(24.07).margin(0.01));
  CHECK(f.result.descent->descent_time == Approx(landed - log.apogee_time).epsilon(0.06));
}

TEST_CASE("NDRT 2020: caliber's 6DOF against the measured flight", "[real-flights]") {
  // Columns: time, acceleration, flags, time [s], altitude [ft AGL], flags. The log peaks at
  // 4331.9 ft (1320.4 m); the team reported 4320 ft.
  const Logged log = read_log("ndrt_2020/flight_data.csv", 3, 4, true);
  CHECK(log.apogee == Approx(4331.88 * 0.3048));
  const Config c = load_config_file(kRoot + "/examples/ndrt_2020.yaml");
  const Flight6DOutput f = fly(c);
  CHECK(f.result.flight.apogee == Approx(log.apogee).epsilon(0.03));
  CHECK(f.result.flight.apogee_time == Approx(log.apogee_time).epsilon(0.05));
  // Drogue, then the main at 550 ft: the rocket lands under the main, slowly.
  REQUIRE(f.result.descent);
  REQUIRE(f.result.descent->deployments.size() == 2);
  CHECK(f.result.descent->deployments[1].altitude == Approx(550 * 0.3048).epsilon(1e-6));
  CHECK(f.result.descent->landing_descent_rate < 6.0);
}

TEST_CASE("NDRT 2020: the diameter transition in the static margin, Barrowman by hand",
          "[real-flights]") {
  // Barrowman (NAR R&D report, 1967) at low speed, the classical interference 1 + R/(s + R)
  // with R the body radius at the fins, reference diameter d = 0.203 m (the largest), lift-off
  // CG 1.623 m:
  //   nose (tangent ogive): CN_a = 2 at 0.466 L_N = 0.28426 m;
  //   shoulder 0.203 -> 0.155 m over 0.127 m at 1.200 m: CN_a = 2 ((0.155/0.203)^2 - 1) =
  //     -0.833994 at 1.2 + (0.127/3)(1 + (1 - 1.30968)/(1 - 1.30968^2)) = 1.260660 m;
  //   4 fins, mid-chord line L_f = 0.165 m (sweep 0.038 = (C_r - C_t)/2):
  //     CN_a = 4 n (s/d)^2 / (1 + sqrt(1 + (2 L_f / (C_r + C_t))^2)) = 3.831014, times
  //     1 + 0.0775/0.2425 on the 0.155 m section = 5.055539, at 3.05 + 0.016889 + 0.029556 =
  //     3.096444 m.
  //   x_CP = 2.438522 m: margin (2.438522 - 1.623) / 0.203 = 4.0173 cal.
  // The same rocket of one 0.203 m diameter (no shoulder, factor 1 + 0.1015/0.2665): fins
  // 5.290059, x_CP = 2.324934 m, 3.4578 cal: the single diameter the design file could hold
  // before understated the margin by 0.56 cal.
  // Tolerance 0.02 cal (4 mm of CP): caliber integrates the nose's exact volume where
  // Barrowman rounds the ogive's CP to 0.466 L, and takes Mach 0.1's compressibility.
  const Config c = load_config_file(kRoot + "/examples/ndrt_2020.yaml");
  const SemiEmpiricalAero transition = aero_model(c);
  CHECK(transition.diameter() == 0.203);
  CHECK(transition.static_margin(0.0, 0.1, 1.623) == Approx(4.0173).margin(0.02));
  const Config one = load_config_file(kRoot + "/examples/ndrt_2020.yaml",
                                      {{"rocket.body[1].transition.aft_diameter", "0.203"}});
  CHECK(aero_model(one).static_margin(0.0, 0.1, 1.623) == Approx(3.4578).margin(0.02));
}
