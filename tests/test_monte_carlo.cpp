// Monte Carlo: reproducibility for any thread count, the random streams and distributions
// against their analytic moments, the statistics against textbook references, and failed
// samples recorded with their reasons.
#include <unistd.h>

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <numeric>
#include <sstream>

#include "lib/core/errors.hpp"
#include "lib/core/numbers.hpp"
#include "lib/core/units.hpp"
#include "lib/environment/rail.hpp"
#include "lib/io/config.hpp"
#include "lib/io/config_schema.hpp"
#include "lib/io/output_file.hpp"
#include "sim/monte_carlo.hpp"
#include "studies/design_report.hpp"
#include "studies/html_report.hpp"
#include "studies/mc_study.hpp"
#include "tests/scratch.hpp"

using namespace caliber;

namespace {

namespace fs = std::filesystem;

using caliber::testing::read_text;
using caliber::testing::scratch_dir;

Distribution nominal_normal(double sd) {
  Distribution d{DistributionKind::normal, 0.0, sd, 0.0, 0.0};
  d.mean_is_nominal = true;
  return d;
}

// Constant thrust between 1500 and 1900 N (the example flies 1706 N): every sample flies.
MonteCarloConfig thrust_study(int samples, FlightModel model) {
  MonteCarloConfig mc;
  mc.samples = samples;
  mc.model = model;
  mc.parameters.push_back({"motor.thrust",
                           {DistributionKind::uniform, 1500.0, 1900.0, 0.0, 0.0},
                           Quantity::force,
                           std::string(1, 'N')});
  return mc;
}

McRunSettings quiet(int threads = 1) {
  McRunSettings s;
  s.threads = threads;
  s.progress = false;
  return s;
}

MonteCarloConfig everything(int samples) {
  const std::string file = std::string(CALIBER_SOURCE_DIR).append("/studies/mc_everything.yaml");
  MonteCarloConfig mc = load_study_file(file);
  mc.samples = samples;
  return mc;
}

}  // namespace

TEST_CASE("The same seed gives the same samples bit for bit on 1 and 2 threads", "[mc]") {
  const MonteCarloConfig mc = everything(48);
  const MonteCarloRunner runner(load_example_config(), mc);
  std::vector<std::size_t> idx(48);
  std::iota(idx.begin(), idx.end(), 0);
  const auto one = runner.run(idx, 1, nullptr);
  const auto two = runner.run(idx, 2, nullptr);
  REQUIRE(one.size() == two.size());
  for (std::size_t i = 0; i < one.size(); ++i) {
    CHECK(one[i].index == two[i].index);
    CHECK(one[i].ok == two[i].ok);
    CHECK(one[i].inputs == two[i].inputs);
    for (int k = 0; k < kMcOutputCount; ++k) {
      CHECK(std::memcmp(&one[i].outputs[k], &two[i].outputs[k], sizeof(double)) == 0);
    }
  }
  // A sample replayed alone is the same sample.
  const McSample alone = runner.run_sample(17);
  CHECK(alone.inputs == one[17].inputs);
  CHECK(std::memcmp(alone.outputs.data(), one[17].outputs.data(), sizeof(alone.outputs)) == 0);
}

TEST_CASE("Random streams have the moments of their distributions", "[mc]") {
  // 2e5 draws: the sample mean of U(0,1) has sd 0.29/sqrt(n) = 6.5e-4 and that of N(0,1)
  // 2.2e-3; 5 sd bounds make a false failure practically impossible.
  double su = 0, sn = 0, sn2 = 0;
  const int n = 200000;
  for (int i = 0; i < n; ++i) {
    SampleRandom r(7, static_cast<std::uint64_t>(i));
    const double u = r.uniform(), z = r.normal();
    su += u;
    sn += z;
    sn2 += z * z;
  }
  CHECK(su / n == Approx(0.5).margin(5 * 6.5e-4));
  CHECK(sn / n == Approx(0.0).margin(5 * 2.2e-3));
  CHECK(sn2 / n == Approx(1.0).margin(5 * 3.2e-3));
  // Distributions: triangular mean (a + b + c)/3, truncated normal inside its bounds,
  // log-normal median.
  Distribution tri{DistributionKind::triangular, 1.0, 2.0, 6.0, 0.0};
  Distribution tn{DistributionKind::truncated_normal, 0.0, 1.0, -0.5, 2.0};
  Distribution ln{DistributionKind::lognormal, 3.0, 0.4, 0.0, 0.0};
  double st = 0;
  int below = 0;
  SampleRandom r(11, 0);
  for (int i = 0; i < n; ++i) {
    st += tri.sample(r);
    const double x = tn.sample(r);
    CHECK((x >= -0.5 && x <= 2.0));
    below += ln.sample(r) < 3.0;
  }
  CHECK(st / n == Approx(3.0).margin(5 * 1.08 / std::sqrt(n)));  // sd of Tri(1,2,6) = 1.08
  CHECK(static_cast<double>(below) / n == Approx(0.5).margin(5 * 0.5 / std::sqrt(n)));
}

TEST_CASE("A relative sd is a fraction of the design's own value when drawn", "[mc]") {
  // The default robustness study gives inertias a 10 % sd (docs/models.md, group 4); the
  // nominal is the mass model's value, known only when the runner resolves the path. 4000
  // draws: the sample sd has a relative sd of 1/sqrt(2n) = 1.1 %, so 5 % is over 4 sd and a
  // 25 % error in the fraction (or an absolute 0.1 kg m^2) fails.
  const Config design = load_example_config();
  MonteCarloConfig mc;
  mc.samples = 4000;
  Distribution d = nominal_normal(0.1);
  d.sd_is_relative = true;
  mc.parameters.push_back({"rocket.mass.inertia.loaded.pitch", d, Quantity::inertia, "kg m^2"});
  const MonteCarloRunner runner(design, mc);
  const double nominal = design.mass_model().loaded().inertia.y();
  double s = 0, s2 = 0;
  for (int i = 0; i < mc.samples; ++i) {
    std::vector<double> inputs;
    std::array<double, 6> aero{};
    runner.sample_config(static_cast<std::size_t>(i), inputs, aero);
    s += inputs[0];
    s2 += inputs[0] * inputs[0];
  }
  const double mean = s / mc.samples;
  const double sd = std::sqrt(s2 / mc.samples - mean * mean);
  CHECK(mean == Approx(nominal).epsilon(5 * 0.1 / std::sqrt(mc.samples)));
  CHECK(sd == Approx(0.1 * nominal).epsilon(0.05));
}

TEST_CASE("A relative uniform spans its fractions of the design's own value", "[mc]") {
  // The framework's thrust U(1400 N, 2000 N) about its 1706 N, as fractions (-17.9 %, +17.2 %),
  // on a design that flies 2000 N: 400 draws fill the range to within 1 % of its width at
  // either end (the chance of missing one end's 1 % is 0.99^400 = 2 %, the seed is fixed), and
  // none leaves it; absolute ends (or the framework's) would be far off.
  const Config design = load_example_config({{"motor.thrust", "2000 N"}});
  MonteCarloConfig mc;
  mc.samples = 400;
  Distribution d{DistributionKind::uniform, 1400.0 / 1706.0 - 1.0, 2000.0 / 1706.0 - 1.0, 0, 0};
  d.bounds_are_relative = true;
  mc.parameters.push_back({"motor.thrust", d, Quantity::force, "N"});
  const MonteCarloRunner runner(design, mc);
  const double lo = 2000.0 * 1400.0 / 1706.0, hi = 2000.0 * 2000.0 / 1706.0;
  double min = INFINITY, max = -INFINITY;
  for (int i = 0; i < mc.samples; ++i) {
    std::vector<double> inputs;
    std::array<double, 6> aero{};
    runner.sample_config(static_cast<std::size_t>(i), inputs, aero);
    min = std::min(min, inputs[0]);
    max = std::max(max, inputs[0]);
  }
  CHECK(min >= lo);
  CHECK(max <= hi);
  CHECK(min < lo + 0.01 * (hi - lo));
  CHECK(max > hi - 0.01 * (hi - lo));
  CHECK_THAT(d.describe(1.0, "N"), Catch::Contains("U(-17.9367 %, +17.2333 %) of nominal"));
}

TEST_CASE("The framework's wind study fits a design whose wind is a power law from north", "[mc]") {
  // NDRT 2020 (examples/): a power-law wind given as `from` (true north). The study's heading
  // (toward, from the rail's direction) replaces that direction, and a negative speed of
  // N(0, 2.3 m/s) is the same wind blowing the other way (the power law takes speeds >= 0):
  // every sample flies.
  const Config design =
      load_config_file(std::string(CALIBER_SOURCE_DIR) + "/examples/ndrt_2020.yaml");
  REQUIRE(design.wind.from.has_value());
  MonteCarloConfig mc = load_study_file(std::string(CALIBER_SOURCE_DIR) + "/studies/mc_wind.yaml");
  mc.samples = 60;
  mc.model = FlightModel::point_mass_2dof;
  const MonteCarloRunner runner(design, mc);
  int negative = 0;
  for (std::size_t i = 0; i < 60; ++i) {
    std::vector<double> inputs;
    std::array<double, 6> aero{};
    const Config c = runner.sample_config(i, inputs, aero);
    REQUIRE(inputs.size() == 2);
    CHECK_FALSE(c.wind.from.has_value());
    CHECK(c.wind.speed == std::abs(inputs[0]));
    CHECK(c.wind.heading == Approx(inputs[0] < 0 ? inputs[1] + kPi : inputs[1]).margin(1e-12));
    negative += inputs[0] < 0;
    const McSample s = runner.run_sample(i);
    INFO(s.reason);
    CHECK(s.ok);
  }
  CHECK(negative > 15);  // about half of 60
}

TEST_CASE("studies/mc_everything.yaml is the study design and mc fly without one", "[mc]") {
  const MonteCarloConfig file = everything(20000);
  const MonteCarloConfig built = default_robustness_study(load_example_config());
  REQUIRE(file.parameters.size() == built.parameters.size());
  for (std::size_t i = 0; i < file.parameters.size(); ++i) {
    const Distribution &a = file.parameters[i].distribution, &b = built.parameters[i].distribution;
    INFO(file.parameters[i].path);
    CHECK(file.parameters[i].path == built.parameters[i].path);
    CHECK(a.kind == b.kind);
    CHECK(a.mean_is_nominal == b.mean_is_nominal);
    CHECK(a.sd_is_relative == b.sd_is_relative);
    CHECK(a.bounds_are_relative == b.bounds_are_relative);
    // Degrees converted to radians in another order may differ in the last bit.
    CHECK(a.a == Approx(b.a).margin(1e-15));
    CHECK(a.b == Approx(b.b).margin(1e-15));
  }
  REQUIRE(file.aero_error);
  CHECK(*file.aero_error == *built.aero_error);
  CHECK(file.seed == built.seed);
}

TEST_CASE("A uniform takes absolute or relative ends, and the aerodynamic error absolute ones",
          "[mc][config]") {
  const auto study = [](const std::string& text) {
    const std::string file = (caliber::testing::scratch_dir("uniform") / "s.yaml").string();
    std::ofstream(file) << text;
    return load_study_file(file);
  };
  CHECK_THROWS_WITH(study("monte_carlo:\n  parameters:\n    motor.thrust: {distribution: "
                          "uniform, min: 1400 N, relative_max: 0.1}\n"),
                    Catch::Contains("give min and max, or relative_min and relative_max"));
  CHECK_THROWS_WITH(
      study("monte_carlo:\n  parameters:\n    motor.thrust: {distribution: "
            "uniform, relative_min: 0.1, relative_max: -0.1}\n"),
      Catch::Contains("relative_max") && Catch::Contains("must not be less than relative_min"));
  CHECK_THROWS_WITH(study("monte_carlo:\n  aero_error: {distribution: uniform, relative_min: "
                          "-0.3, relative_max: 0.3}\n"),
                    Catch::Contains("the aerodynamic error is a fraction already"));
  const MonteCarloConfig ok = study(
      "monte_carlo:\n  parameters:\n    motor.thrust: {distribution: uniform, relative_min: "
      "-0.2, relative_max: 0.1}\n");
  CHECK(ok.parameters.at(0).distribution.bounds_are_relative);
  CHECK(ok.parameters.at(0).distribution.a == -0.2);
}

TEST_CASE("Statistics: percentiles, standard error and Wilson intervals", "[mc]") {
  std::vector<double> v;
  for (int i = 1; i <= 101; ++i) v.push_back(i);
  const OutputStatistics s = output_statistics(v);
  CHECK(s.mean == 51.0);
  CHECK(s.p50 == 51.0);
  CHECK(s.p5 == Approx(6.0));
  CHECK(s.min == 1.0);
  CHECK(s.max == 101.0);
  CHECK(s.sd == Approx(std::sqrt(101.0 * 102.0 / 12.0)).epsilon(1e-12));  // discrete uniform
  CHECK(s.standard_error == Approx(s.sd / std::sqrt(101.0)));
  // Newcombe, Statistics in Medicine 17 (1998), Table II: 81/263 -> Wilson 0.2553 to 0.3662;
  // 0/10 -> 0 to 0.2775.
  const Probability a = wilson_interval(81, 263);
  CHECK(a.low == Approx(0.2553).margin(1e-4));
  CHECK(a.high == Approx(0.3662).margin(1e-4));
  const Probability b = wilson_interval(0, 10);
  CHECK(b.low == 0.0);
  CHECK(b.high == Approx(0.2775).margin(1e-4));
}

TEST_CASE("Rank regression ranks the input that drives the output first", "[mc]") {
  std::vector<std::vector<double>> x(2);
  std::vector<double> y;
  for (int i = 0; i < 2000; ++i) {
    SampleRandom r(3, static_cast<std::uint64_t>(i));
    const double a = r.normal(), b = r.normal();
    x[0].push_back(a);
    x[1].push_back(b);
    y.push_back(std::exp(2 * a) + 0.2 * b);  // monotone in a, weakly in b
  }
  const Sensitivity s = rank_regression(x, y);
  REQUIRE(s.srrc.size() == 2);
  CHECK(std::abs(s.srrc[0]) > 5 * std::abs(s.srrc[1]));
  CHECK(s.srrc[0] > 0.9);
  CHECK(s.r2 > 0.95);
}

TEST_CASE("A failed sample is recorded with its reason and the run goes on", "[mc]") {
  MonteCarloConfig mc;
  mc.samples = 40;
  mc.model = FlightModel::point_mass_2dof;
  mc.parameters.push_back({"motor.thrust",
                           {DistributionKind::uniform, 100.0, 2000.0, 0.0, 0.0},
                           Quantity::force,
                           std::string(1, 'N')});
  const Config design = load_example_config();
  const MonteCarloRunner runner(design, mc);
  std::vector<std::size_t> idx(40);
  std::iota(idx.begin(), idx.end(), 0);
  const auto samples = runner.run(idx, 2, nullptr);
  // The thrust alone varies and keeps the impulse, so the lift-off mass is the design's: a
  // sample fails exactly when its thrust does not exceed m g (sin e + mu cos e) along the rail.
  const double holding =
      rail_holding_force(design.rocket.mass.empty + design.motor.propellant_mass(),
                         design.site.gravity, design.rail.elevation, design.rail.friction);
  CHECK(holding == Approx(29.045 * 9.80665 * 1.05348).epsilon(1e-3));  // 300.1 N, by hand
  int failed = 0, ok = 0;
  for (const McSample& s : samples) {
    INFO("sample " << s.index << ", thrust " << s.inputs[0] << " N: " << s.reason);
    CHECK(s.ok == (s.inputs[0] > holding));
    if (s.ok) {
      ++ok;
      CHECK(s.reason.empty());
    } else {
      ++failed;
      CHECK_THAT(s.reason,
                 Catch::Contains("cannot leave the rail") && Catch::EndsWith("(t = 0 s)"));
      for (double x : s.outputs) CHECK(std::isnan(x));
    }
  }
  // U(100, 2000) N: P(thrust <= 300.1 N) = 10.5 %, so 40 samples hold both kinds.
  CHECK(failed > 0);
  CHECK(ok > failed);
}

TEST_CASE("A 6DOF sample flies its sampled C_D: it is the design flown with that C_D",
          "[mc][aero]") {
  // Issue 10, defect 1: the 6DOF's tables carried the nominal C_D whatever was sampled.
  MonteCarloConfig mc;
  mc.samples = 4;
  mc.model = FlightModel::rigid_body_6dof;
  mc.parameters.push_back(
      {"aerodynamics.cd", nominal_normal(0.03), Quantity::dimensionless, std::string()});
  const Config design = load_example_config();
  const MonteCarloRunner runner(design, mc);
  const double nominal =
      fly_6dof(RigidBodyVehicle::from_config(design), runner.options_6dof()).result.flight.apogee;
  double largest_change = 0.0;
  for (std::size_t i = 0; i < 4; ++i) {
    const McSample s = runner.run_sample(i);
    REQUIRE(s.ok);
    const Config with_cd = load_example_config({{"aerodynamics.cd", format_number(s.inputs[0])}});
    const double apogee = fly_6dof(RigidBodyVehicle::from_config(with_cd), runner.options_6dof())
                              .result.flight.apogee;
    // The sample's C_A is C_D,design x (C_D / C_D,design), the reference's C_D itself: they
    // differ by a rounding of C_A, which moves the apogee by far less than a micrometre.
    CHECK(s.outputs[kApogee] == Approx(apogee).margin(1e-6));
    largest_change = std::max(largest_change, std::abs(s.outputs[kApogee] - nominal));
  }
  // sd 0.03 on C_D 0.3: tens of metres (the check above would pass for the nominal flight).
  CHECK(largest_change > 10.0);
}

TEST_CASE("A 2DOF sample flies the aerodynamic error's C_X: the design with C_D (1 + e_X)",
          "[mc][aero]") {
  // Issue 10, defect 2: the point mass ignored the aerodynamic error. Of the six factors only
  // C_X's has a meaning for it (drag along the velocity).
  MonteCarloConfig mc;
  mc.samples = 6;
  mc.model = FlightModel::point_mass_2dof;
  mc.aero_error = Distribution{DistributionKind::uniform, -0.3, 0.3, 0.0, 0.0};
  const Config design = load_example_config();
  const MonteCarloRunner runner(design, mc);
  REQUIRE(runner.input_names().front() == "aero_error.C_X");
  const double nominal =
      fly_2dof(PointMassVehicle::from_config(design), runner.options_2dof()).result.apogee;
  double largest_change = 0.0;
  for (std::size_t i = 0; i < 6; ++i) {
    const McSample s = runner.run_sample(i);
    REQUIRE(s.ok);
    const double cd = design.aero.cd * (1.0 + s.inputs[0]);
    const Config with_cd = load_example_config({{"aerodynamics.cd", format_number(cd)}});
    const double apogee =
        fly_2dof(PointMassVehicle::from_config(with_cd), runner.options_2dof()).result.apogee;
    CHECK(s.outputs[kApogee] == Approx(apogee).margin(1e-6));  // a rounding of C_D apart
    largest_change = std::max(largest_change, std::abs(s.outputs[kApogee] - nominal));
  }
  CHECK(largest_change > 50.0);  // e_X in [-0.3, 0.3]: hundreds of metres
}

TEST_CASE("A study varies only what the design has as a number to vary", "[mc][config]") {
  MonteCarloConfig mc;
  mc.model = FlightModel::point_mass_2dof;
  mc.parameters.push_back(
      {"aerodynamics.cd", nominal_normal(0.03), Quantity::dimensionless, std::string()});
  CHECK_THROWS_WITH(MonteCarloRunner(load_example_config({{"aerodynamics.cd", "build-up"}}), mc),
                    "monte_carlo.parameters.aerodynamics.cd: the design's drag is caliber's "
                    "build-up, not a constant C_D to vary; vary the aerodynamic error's C_X "
                    "(aero_error) instead");
  mc.parameters.front().path = "rocket.diameter";
  CHECK_THROWS_WITH(MonteCarloRunner(load_example_config(), mc),
                    Catch::Contains("rocket.diameter: cannot be varied"));
  mc.parameters.front().path = "rocket.no_such_key";
  CHECK_THROWS_WITH(MonteCarloRunner(load_example_config(), mc),
                    Catch::Contains("rocket.no_such_key: not a number of the design file"));
}

TEST_CASE("A malformed samples.csv on --resume is reported with file, line and column",
          "[mc][resume]") {
  // Issue 10, defect 7: 'caliber: stod', exit 1, no file or line (and "1.5x" read as 1.5).
  const fs::path dir = scratch_dir("resume");
  const Config design = load_example_config();
  MonteCarloConfig mc = thrust_study(3, FlightModel::point_mass_2dof);
  run_monte_carlo(design, mc, quiet(), dir);
  const fs::path file = dir / "samples.csv";
  std::vector<std::string> lines;
  {
    std::istringstream in(read_text(file));
    for (std::string l; std::getline(in, l);) lines.push_back(l);
  }
  REQUIRE(lines.size() == 4);
  REQUIRE(lines[0].rfind("index,status,reason,motor.thrust_N,apogee_m,", 0) == 0);
  // Line 3: the thrust (4th field, after "i,ok,\"\",") made malformed.
  const std::size_t at = lines[2].find(",\"\",") + 4;
  const std::string column = std::to_string(at + 1);
  const std::string good = lines[2];
  mc.samples = 5;
  McRunSettings resume = quiet();
  resume.resume = true;
  for (const std::string bad : {"1.5x", "abc", ""}) {
    std::string line = good;
    line.replace(at, line.find(',', at) - at, bad);
    std::ofstream(file, std::ios::binary) << lines[0] << "\n" << lines[1] << "\n" << line << "\n";
    CHECK_THROWS_WITH(
        run_monte_carlo(design, mc, resume, dir),
        file.string() + ":3:" + column + ": expected a number (motor.thrust_N), got '" + bad + "'");
  }
  // A row that lost fields in the middle of the file (not the cut last line). The header's
  // 23 columns: index, status, reason, one input and the 19 outputs (4 of them the landing's).
  std::ofstream(file, std::ios::binary) << lines[0] << "\n"
                                        << "1,ok,\"\",1600\n"
                                        << lines[3] << "\n";
  CHECK_THROWS_WITH(run_monte_carlo(design, mc, resume, dir),
                    Catch::StartsWith(file.string() + ":2: expected 23 fields (the columns of the "
                                                      "header), got 4"));
  // A status that is neither ok nor failed.
  std::string unknown = good;
  unknown.replace(unknown.find(",ok,"), 4, ",fine,");
  std::ofstream(file, std::ios::binary) << lines[0] << "\n" << unknown << "\n";
  CHECK_THROWS_WITH(run_monte_carlo(design, mc, resume, dir),
                    Catch::Contains(":2:") && Catch::Contains("expected ok or failed, got 'fine'"));
}

TEST_CASE("A resumed run ends with the numbers of an uninterrupted one", "[mc][resume]") {
  const Config design = load_example_config();
  const MonteCarloConfig mc = thrust_study(8, FlightModel::point_mass_2dof);
  const fs::path full = scratch_dir("full"), cut = scratch_dir("cut");
  run_monte_carlo(design, mc, quiet(2), full);
  // Keep the header and 4 rows, then half a row as an interruption leaves it.
  std::istringstream in(read_text(full / "samples.csv"));
  std::string kept, l;
  for (int i = 0; i < 5 && std::getline(in, l); ++i) kept += l + "\n";
  std::getline(in, l);
  std::ofstream(cut / "samples.csv", std::ios::binary) << kept << l.substr(0, l.size() / 2);
  fs::copy_file(full / "samples.id", cut / "samples.id");
  McRunSettings resume = quiet();
  resume.resume = true;
  const std::string text = run_monte_carlo(design, mc, resume, cut);
  CHECK_THAT(text, Catch::Contains("4 flown") && Catch::Contains("4 resumed from samples.csv"));
  CHECK(read_text(cut / "summary.json") == read_text(full / "summary.json"));
}

TEST_CASE("A run streamed to its file gives the statistics of the samples held in memory", "[mc]") {
  // fly_and_summarise (the robust design's fresh check) writes samples.csv and reads it back in
  // passes; the numbers are written in the shortest text that reads back exactly, so its
  // summary is the in-memory one's bit for bit.
  const Config design = load_example_config();
  const MonteCarloConfig mc = everything(40);
  const MonteCarloRunner runner(design, mc);
  std::vector<std::size_t> idx(40);
  std::iota(idx.begin(), idx.end(), 0);
  const McSummary held =
      summarise_monte_carlo(design, mc, runner.input_names(), runner.run(idx, 2, nullptr));
  const fs::path dir = scratch_dir("streamed");
  const McSummary streamed = fly_and_summarise(runner, 2, dir);
  CHECK(fs::exists(dir / "samples.csv"));
  CHECK(streamed.flown == 40);
  REQUIRE(streamed.probabilities.size() == held.probabilities.size());
  for (std::size_t i = 0; i < held.probabilities.size(); ++i) {
    INFO(held.probabilities[i].name);
    CHECK(streamed.probabilities[i].met == held.probabilities[i].met);
    CHECK(streamed.probabilities[i].probability.low == held.probabilities[i].probability.low);
  }
  CHECK(streamed.failed == held.failed);
  CHECK(mc_summary_csv(streamed) == mc_summary_csv(held));
}

TEST_CASE(
    "Every requirement of a single flight is graded: max Mach, acceleration, thrust-to-weight",
    "[mc][requirements]") {
  // Reference: the requirements' own definitions (optimize/design_problem.cpp): max Mach <=
  // limit, max acceleration <= limit, average thrust / lift-off weight >= minimum; each margin
  // relative to its limit. Before, "all requirements together" left these three out.
  RequirementsConfig r;
  r.max_mach = 0.8;
  const McRequirements plain(r);
  REQUIRE(plain.size() == 3);
  CHECK(plain.name(2) == "max Mach below the limit");
  CHECK_FALSE(plain.index(McRequirements::Kind::rail_exit_speed));
  CHECK(plain.index(McRequirements::Kind::max_mach) == std::size_t{2});
  r.min_rail_exit_speed = 20.0;
  r.max_acceleration = 100.0;
  r.min_thrust_to_weight = 5.0;
  const McRequirements g(r);
  REQUIRE(g.size() == 6);
  CHECK(g.name(2) == "rail-exit speed above the minimum");
  CHECK(g.name(3) == "max Mach below the limit");
  CHECK(g.name(4) == "max acceleration below the limit");
  CHECK(g.name(5) == "thrust-to-weight above the minimum");
  CHECK(g.index(McRequirements::Kind::thrust_to_weight) == std::size_t{5});
  std::array<double, kMcOutputCount> o{};
  o[kApogee] = r.apogee;
  o[kMarginMin] = o[kMarginMax] = 1.5;
  o[kRailExitSpeed] = 25.0;
  o[kMaxMach] = 0.79;
  o[kMaxAcceleration] = 90.0;
  o[kThrustToWeight] = 6.0;
  std::vector<double> m(g.margin_count());
  const auto met = [&](std::size_t i) {
    g.margins(o, m.data());
    return g.met(i, m.data());
  };
  for (std::size_t i = 0; i < g.size(); ++i) CHECK(met(i));
  o[kMaxMach] = 0.81;
  CHECK_FALSE(met(3));
  CHECK(m[m.size() - 3] == Approx((0.8 - 0.81) / 0.8).epsilon(1e-12));
  CHECK(met(4));
  o[kMaxAcceleration] = 101.0;
  CHECK_FALSE(met(4));
  CHECK(m[m.size() - 2] == Approx(-0.01).epsilon(1e-12));
  o[kThrustToWeight] = 4.9;
  CHECK_FALSE(met(5));
  CHECK(m.back() == Approx(-0.02).epsilon(1e-12));
  CHECK(met(0));
}

TEST_CASE("A sample records its max Mach and thrust-to-weight, and P(all) counts them",
          "[mc][requirements]") {
  // The thrust study on the example (2DOF): the sampled average thrust over the lift-off
  // weight is the output, and with the Mach limit at the samples' median about half of them
  // break it, so P(all) falls below P(max Mach) while the apogee's probability is unchanged.
  Config design = load_example_config();
  const MonteCarloConfig mc = thrust_study(24, FlightModel::point_mass_2dof);
  const MonteCarloRunner runner(design, mc);
  std::vector<std::size_t> idx(24);
  std::iota(idx.begin(), idx.end(), 0);
  const std::vector<McSample> flown = runner.run(idx, 2, nullptr);
  const double weight = design.mass_model().loaded().mass * design.site.gravity;
  std::vector<double> mach;
  for (const McSample& s : flown) {
    REQUIRE(s.ok);
    CHECK(s.outputs[kThrustToWeight] == Approx(s.inputs[0] / weight).epsilon(1e-12));
    CHECK(s.outputs[kMaxMach] > 0.3);
    mach.push_back(s.outputs[kMaxMach]);
  }
  std::sort(mach.begin(), mach.end());
  // A band wide enough for every apogee and margin of the thrust study: only Mach decides.
  design.requirements.apogee_tolerance = 5000.0;
  design.requirements.static_margin_min = -100.0;
  design.requirements.static_margin_max.reset();
  design.requirements.min_rail_exit_speed.reset();
  design.requirements.max_acceleration.reset();
  design.requirements.min_thrust_to_weight.reset();
  design.requirements.max_mach = 10.0;
  const McSummary loose = summarise_monte_carlo(design, mc, runner.input_names(), flown);
  design.requirements.max_mach = mach[11];
  const McSummary m = summarise_monte_carlo(design, mc, runner.input_names(), flown);
  const McRequirements g(design.requirements);
  const std::size_t at = *g.index(McRequirements::Kind::max_mach);
  CHECK(m.probabilities[at].name == "max Mach below the limit");
  CHECK(m.probabilities[at].met == 12);
  const RequirementProbability& all = m.probabilities[g.size()];
  CHECK(all.name == "all requirements together");
  // Without the Mach limit every sample meets everything; with it, exactly the 12 below it.
  CHECK(loose.probabilities[g.size()].met == 24);
  CHECK(all.met == 12);
  CHECK(m.probabilities[0].met == loose.probabilities[0].met);  // the apogee's own, unchanged
}

TEST_CASE("A temporary folder is private to the run and goes with everything in it", "[outputs]") {
  fs::path where;
  {
    const TemporaryFolder a("caliber-test"), b("caliber-test");
    where = a.path();
    CHECK(a.path() != b.path());
    CHECK(fs::is_directory(a.path()));
    CHECK(a.path().filename().string().rfind("caliber-test-", 0) == 0);
    // mkdtemp: readable and writable by this user only.
    CHECK((fs::status(a.path()).permissions() & fs::perms::others_all) == fs::perms::none);
    fs::create_directories(a.path() / "nominal");
    std::ofstream(a.path() / "nominal" / "samples.csv") << "index\n";
  }
  CHECK_FALSE(fs::exists(where));
}

TEST_CASE("A study that fails most of its samples says so first", "[mc]") {
  // Thrust U(100, 290) N, all below the 300 N the example needs to move on its rail (by hand,
  // in "A failed sample is recorded..."): every sample fails; U(1500, 1900) N: none does.
  const Config design = load_example_config();
  MonteCarloConfig weak = thrust_study(10, FlightModel::point_mass_2dof);
  weak.parameters[0].distribution = {DistributionKind::uniform, 100.0, 290.0, 0.0, 0.0};
  const std::string text = run_monte_carlo(design, weak, quiet(), scratch_dir("weak"));
  const std::size_t warning = text.find("WARNING: 10 of 10 samples failed");
  REQUIRE(warning != std::string::npos);
  CHECK(warning < text.find("varied:"));
  const std::string fine = run_monte_carlo(design, thrust_study(10, FlightModel::point_mass_2dof),
                                           quiet(), scratch_dir("fine"));
  CHECK_THAT(fine, !Catch::Contains("WARNING"));
}

TEST_CASE("A resumed run refuses the samples of another seed, model, design or study",
          "[mc][resume]") {
  // Issue 13: rows of another run were mixed in without a word. samples.id beside samples.csv
  // names what they belong to; each difference is refused by name, and more samples of the
  // same study are allowed (each sample depends on (seed, index) alone).
  const Config design = load_example_config();
  const MonteCarloConfig mc = thrust_study(6, FlightModel::point_mass_2dof);
  const fs::path dir = scratch_dir("identity");
  run_monte_carlo(design, mc, quiet(), dir);
  CHECK_THAT(read_text(dir / "samples.id"),
             Catch::StartsWith("seed=1\nmodel=2dof\ndesign=") && Catch::Contains("\nstudy="));
  McRunSettings resume = quiet();
  resume.resume = true;
  MonteCarloConfig seed = mc;
  seed.seed = 2;
  CHECK_THROWS_WITH(run_monte_carlo(design, seed, resume, dir),
                    Catch::Contains("samples.id") && Catch::Contains("another seed") &&
                        Catch::Contains("seed=1, this run seed=2"));
  MonteCarloConfig model = mc;
  model.model = FlightModel::rigid_body_6dof;
  CHECK_THROWS_WITH(run_monte_carlo(design, model, resume, dir),
                    Catch::Contains("another flight model"));
  const Config heavier = load_example_config({{"rocket.mass.empty", "22 kg"}});
  CHECK_THROWS_WITH(run_monte_carlo(heavier, mc, resume, dir), Catch::Contains("another design"));
  MonteCarloConfig wider = mc;
  wider.parameters[0].distribution.b = 1950.0;
  CHECK_THROWS_WITH(run_monte_carlo(design, wider, resume, dir),
                    Catch::Contains("another uncertainty model"));
  // More samples of the same study: resumed.
  MonteCarloConfig more = mc;
  more.samples = 8;
  CHECK_THAT(run_monte_carlo(design, more, resume, dir),
             Catch::Contains("2 flown") && Catch::Contains("6 resumed from samples.csv"));
  // Without samples.id nothing can be checked: refused, saying how to start anew.
  fs::remove(dir / "samples.id");
  CHECK_THROWS_WITH(run_monte_carlo(design, mc, resume, dir),
                    Catch::Contains("samples.id: missing") && Catch::Contains("start anew"));
}

TEST_CASE("summary.json keeps a study name with quotes and non-ASCII text, and the statistics",
          "[mc][json]") {
  // Issue 10, defect 9: a quote in the study name broke summary.json.
  const fs::path dir = scratch_dir("json");
  const Config design = load_example_config();
  MonteCarloConfig mc = thrust_study(5, FlightModel::point_mass_2dof);
  mc.name = "Überflug \"quoted\" \\ study";
  run_monte_carlo(design, mc, quiet(), dir);
  const nlohmann::json j = nlohmann::json::parse(read_text(dir / "summary.json"));
  CHECK(j["study"] == mc.name);
  CHECK(j["samples"] == 5);
  CHECK(j["failed"] == 0);
  // The mean and the extremes are those of the samples themselves (flown again alone).
  const MonteCarloRunner runner(design, mc);
  double sum = 0.0, low = INFINITY, high = -INFINITY;
  for (std::size_t i = 0; i < 5; ++i) {
    const double a = runner.run_sample(i).outputs[kApogee];
    sum += a;
    low = std::min(low, a);
    high = std::max(high, a);
  }
  CHECK(j["outputs"]["apogee_m"]["mean"].get<double>() == Approx(sum / 5).epsilon(1e-15));
  CHECK(j["outputs"]["apogee_m"]["min"].get<double>() == low);
  CHECK(j["outputs"]["apogee_m"]["max"].get<double>() == high);
  // 5 samples and one input: too few for the rank regression (n >= k + 3 holds, so it exists).
  CHECK(j["sensitivity"]["apogee_m"].contains("motor.thrust"));
  // The same name in the samples file's CSV and the text stays readable.
  CHECK_THAT(format_mc_text(
                 summarise_monte_carlo(design, mc, runner.input_names(), std::vector<McSample>{})),
             Catch::Contains("study " + mc.name));
}

TEST_CASE("Study files are strict like design files", "[mc][config]") {
  const std::string file = std::string(CALIBER_SOURCE_DIR).append("/tests/data/bad_study.yaml");
  CHECK_THROWS_WITH(load_study_file(file),
                    Catch::Contains("bad_study.yaml:5:") && Catch::Contains("rocket.fins.size") &&
                        Catch::Contains("cannot be varied") && Catch::Contains("wind.speed.sd"));
}

TEST_CASE("A sample file that cannot be written stops the run with its name", "[mc][outputs]") {
  // samples.csv is streamed as samples finish; a refused write (here the file is a link to a
  // full device) stops the run instead of losing the samples silently.
  const fs::path dir = scratch_dir("full");
  fs::create_symlink("/dev/full", dir / "samples.csv");
  const MonteCarloConfig mc = thrust_study(3, FlightModel::point_mass_2dof);
  CHECK_THROWS_WITH(run_monte_carlo(load_example_config(), mc, quiet(), dir),
                    (dir / "samples.csv").string() + ": cannot write: No space left on device");
  CHECK_FALSE(fs::exists(dir / "summary.json"));
  CHECK(fs::is_character_file("/dev/full"));
  // An exception from the per-sample callback stops the loop and comes out of run().
  const MonteCarloRunner runner(load_example_config(),
                                thrust_study(40, FlightModel::point_mass_2dof));
  std::vector<std::size_t> idx(40);
  std::iota(idx.begin(), idx.end(), 0);
  int calls = 0;
  CHECK_THROWS_WITH(runner.run(idx, 1,
                               [&](const McSample&) {
                                 if (++calls == 3) throw OutputError("disk full");
                               }),
                    "disk full");
  CHECK(calls == 3);  // one thread: the samples after the failure are not flown or reported
}

// Units for the user (issue 16): the printed summary in feet (1 ft = 0.3048 m exactly), the
// files in SI (test_display_units.cpp tests the Display itself).
TEST_CASE("The Monte Carlo summary is in the user's units; summary.json stays SI", "[units][mc]") {
  const std::filesystem::path dir = scratch_dir("units_mc");
  Config design = load_example_config();
  design.units = UnitSystem::imperial;
  const MonteCarloConfig mc = thrust_study(5, FlightModel::point_mass_2dof);
  const McRun run = run_monte_carlo_run(design, mc, quiet(), dir);
  const McSummary& m = run.summary;
  const OutputStatistics& apogee = m.statistics[kApogee];
  REQUIRE(apogee.count == 5);
  // The run's printed text follows the design's units: the apogee row in feet.
  CHECK_THAT(run.text, Catch::Contains("apogee above the site [ft]"));
  const std::string mean_ft = format_fixed(
      std::abs(apogee.mean / 0.3048) >= 1000 ? "%10.1f" : "%10.3f", apogee.mean / 0.3048);
  // The label padded to 30 characters, then the mean.
  CHECK_THAT(run.text, Catch::Contains("apogee above the site [ft]    " + mean_ft));
  // The varied thrust in lbf: U(1500, 1900) N = U(337.2, 427.1) lbf.
  CHECK_THAT(run.text, Catch::Contains("lbf"));
  // No row left in SI: every length and speed row is in feet.
  const std::string imperial = format_mc_text(m, Display(UnitSystem::imperial));
  CHECK(imperial.find("[m") == std::string::npos);
  CHECK(imperial.find(" m ") == std::string::npos);
  // SI as before.
  const std::string si = format_mc_text(m);
  CHECK_THAT(si, Catch::Contains("apogee above the site [m]"));
  CHECK_THAT(si,
             Catch::Contains(format_fixed(apogee.mean >= 1000 ? "%10.1f" : "%10.3f", apogee.mean)));
  // The files keep SI, the unit in the column name.
  const std::string json = read_text(dir / "summary.json");
  CHECK_THAT(json, Catch::Contains("\"apogee_m\""));
  CHECK_THAT(read_text(dir / "summary.csv"), Catch::Contains("apogee_m,m,"));
  // The report's statistics table too.
  const ReportTable t = mc_statistics_table(m, Display(UnitSystem::imperial));
  CHECK(t.rows.front()[1] == "ft");
  CHECK(t.rows.front()[2] ==
        format_fixed(apogee.mean / 0.3048 >= 1000 ? "%.1f" : "%.3f", apogee.mean / 0.3048));
  CHECK(mc_statistics_table(m).rows.front()[1] == "m");
}
