// Monte Carlo: reproducibility for any thread count, the random streams and distributions
// against their analytic moments, the statistics against textbook references, and failed
// samples recorded with their reasons.
#include <catch2/catch.hpp>
#include <cmath>
#include <numeric>

#include "lib/io/config.hpp"
#include "lib/core/units.hpp"
#include "sim/monte_carlo.hpp"
#include "studies/mc_study.hpp"

using namespace caliber;

namespace {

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
  const MonteCarloRunner runner(load_example_config(), mc);
  std::vector<std::size_t> idx(40);
  std::iota(idx.begin(), idx.end(), 0);
  const auto samples = runner.run(idx, 2, nullptr);
  int failed = 0, ok = 0;
  for (const McSample& s : samples) {
    if (s.ok) {
      ++ok;
    } else {
      ++failed;
      CHECK_THAT(s.reason, Catch::Contains("cannot leave the rail"));
      CHECK(s.inputs[0] <
            29.1 * 9.80665 * (std::sin(deg_to_rad(83)) + 0.5 * std::cos(deg_to_rad(83))));
    }
  }
  CHECK(failed > 0);
  CHECK(ok > 0);
}

TEST_CASE("Study files are strict like design files", "[mc][config]") {
  const std::string file = std::string(CALIBER_SOURCE_DIR).append("/tests/data/bad_study.yaml");
  CHECK_THROWS_WITH(load_study_file(file),
                    Catch::Contains("bad_study.yaml:5:") && Catch::Contains("rocket.fins.size") &&
                        Catch::Contains("cannot be varied") && Catch::Contains("wind.speed.sd"));
}
