// Streaming statistics of the Monte Carlo (issue 13: constant memory, the same numbers for
// any order of the samples): the exact sum against Python's math.fsum test cases and exact
// integer sums, the order statistics against sorting, the file reader against the whole-text
// parser, and a run's summary against the same samples in memory in another order.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>
#include <vector>

#include "lib/core/errors.hpp"
#include "lib/io/config.hpp"
#include "lib/io/csv.hpp"
#include "sim/statistics.hpp"
#include "studies/mc_study.hpp"
#include "tests/scratch.hpp"

using namespace caliber;

namespace {

double exact_sum(const std::vector<double>& v) {
  ExactSum s;
  for (double x : v) s.add(x);
  return s.value();
}

}  // namespace

TEST_CASE("The exact sum is correctly rounded and the same in any order", "[statistics]") {
  // Cases of CPython's test_math.testFsum (the reference implementation of the algorithm).
  CHECK(exact_sum({}) == 0.0);
  CHECK(exact_sum({1e16, 1.0, -1e16}) == 1.0);  // a naive sum gives 0
  CHECK(exact_sum({1e100, 1.0, -1e100, 1e-100, 1e50, -1.0, -1e50}) == 1e-100);
  CHECK(exact_sum(std::vector<double>(10, 0.1)) == 1.0);  // a naive sum gives 0.9999999999999999
  // Half-way cases: 2^53 + 1 + 2^-50 rounds up, 2^53 + 1 rounds to even (2^53).
  CHECK(exact_sum({std::ldexp(1.0, 53), 1.0, std::ldexp(1.0, -50)}) == std::ldexp(1.0, 53) + 2.0);
  CHECK(exact_sum({std::ldexp(1.0, 53), 1.0}) == std::ldexp(1.0, 53));
  CHECK(std::isnan(exact_sum({1.0, INFINITY})));

  // Multiples of 2^-20 of mixed magnitude: their exact sum is an integer sum.
  std::mt19937_64 rng(7);
  std::uniform_int_distribution<long long> k(-(1LL << 40), 1LL << 40);
  std::vector<double> v;
  long long exact = 0;
  for (int i = 0; i < 5000; ++i) {
    const long long n = k(rng) >> (i % 30);
    exact += n;
    v.push_back(std::ldexp(static_cast<double>(n), -20));
  }
  const double reference = std::ldexp(static_cast<double>(exact), -20);
  CHECK(exact_sum(v) == reference);
  for (int shuffle = 0; shuffle < 10; ++shuffle) {
    std::shuffle(v.begin(), v.end(), rng);
    CHECK(exact_sum(v) == reference);
  }
}

TEST_CASE("Order statistics found in passes are those of the sorted values", "[statistics]") {
  std::mt19937_64 rng(11);
  std::normal_distribution<double> normal(3000.0, 40.0);
  std::vector<double> v;
  // A spread part, many ties (values rounded to 0.5 m) and a heavy atom (a third of the
  // samples on one value): the narrowing must settle each.
  for (int i = 0; i < 30000; ++i) v.push_back(normal(rng));
  for (int i = 0; i < 20000; ++i) v.push_back(std::round(2.0 * normal(rng)) / 2.0);
  for (int i = 0; i < 25000; ++i) v.push_back(2999.25);
  const long n = static_cast<long>(v.size());
  std::vector<double> sorted = v;
  std::sort(sorted.begin(), sorted.end());
  std::vector<long> ranks{0, 1, 749, 750, n / 2, n / 2 + 1, n - 751, n - 2, n - 1};
  // Few bins and a small keep force several passes (the defaults take one or two).
  OrderStatistics order(ranks, n, sorted.front(), sorted.back(), 16, 64);
  int passes = 0;
  while (!order.done()) {
    std::shuffle(v.begin(), v.end(), rng);  // every pass in another order
    for (double x : v) order.add(x);
    order.end_pass();
    ++passes;
    REQUIRE(passes < 60);
  }
  CHECK(passes > 2);
  for (std::size_t i = 0; i < ranks.size(); ++i) {
    INFO("rank " << ranks[i]);
    CHECK(order.value(i) == sorted[static_cast<std::size_t>(ranks[i])]);
  }
  // Hyndman & Fan definition 7: the median of 1..5 is rank 2; p = 0.3 of 11 values is 3.
  CHECK(quantile_ranks(5, 0.5).below == 2);
  CHECK(quantile_ranks(5, 0.5).weight == 0.0);
  CHECK(quantile_ranks(11, 0.3).below == 3);
  CHECK(quantile_ranks(11, 0.3).above == 4);
  CHECK(quantile_ranks(1, 0.99).above == 0);
}

TEST_CASE("The CSV file reader gives the records of the whole-text parser", "[statistics][csv]") {
  const auto dir = testing::scratch_dir("csv_stream");
  const std::string text =
      "index,status,reason\r\n1,ok,\"\"\r\n\n2,failed,\"the rocket tumbles, \"\"hard\"\"\nat "
      "t = 2 s\"\n3,ok,\"cut";
  std::ofstream(dir / "f.csv", std::ios::binary) << text;
  CsvReadOptions options;
  options.allow_cut_last_record = true;
  const std::vector<CsvRecord> whole = parse_csv(text, (dir / "f.csv").string(), options);
  CsvFileReader reader(dir / "f.csv", options);
  CsvRecord r;
  std::size_t i = 0;
  while (reader.next(r)) {
    REQUIRE(i < whole.size());
    CHECK(r.line == whole[i].line);
    CHECK(r.terminated == whole[i].terminated);
    REQUIRE(r.fields.size() == whole[i].fields.size());
    for (std::size_t f = 0; f < r.fields.size(); ++f) {
      CHECK(r.fields[f].text == whole[i].fields[f].text);
      CHECK(r.fields[f].where.line == whole[i].fields[f].where.line);
      CHECK(r.fields[f].where.column == whole[i].fields[f].where.column);
    }
    ++i;
  }
  CHECK(i == 4);
  CHECK(whole.size() == 4);
  // An error names the line of the record in the file.
  std::ofstream(dir / "g.csv", std::ios::binary) << "a,b\n1,2\n3,x\"y\n";
  CsvFileReader bad(dir / "g.csv");
  REQUIRE(bad.next(r));
  REQUIRE(bad.next(r));
  CHECK_THROWS_WITH(bad.next(r), Catch::Contains("g.csv:3:4"));
}

TEST_CASE("A run's summary from samples.csv is that of its samples in any order",
          "[statistics][mc]") {
  const Config design = load_example_config();
  MonteCarloConfig mc;
  mc.samples = 600;
  mc.model = FlightModel::point_mass_2dof;
  Distribution thrust{DistributionKind::normal, 0.0, 0.05, 0.0, 0.0};
  thrust.mean_is_nominal = true;
  thrust.sd_is_relative = true;
  mc.parameters.push_back({"motor.thrust", thrust, Quantity::force, "N"});
  mc.parameters.push_back({"rocket.mass.empty",
                           {DistributionKind::uniform, 22.0, 24.0, 0.0, 0.0},
                           Quantity::mass,
                           "kg"});
  const auto dir = testing::scratch_dir("mc_stream");
  McRunSettings settings;
  settings.threads = 2;
  settings.progress = false;
  const McRun run = run_monte_carlo_run(design, mc, settings, dir);
  const MonteCarloRunner runner(design, mc);
  std::vector<McSample> samples;
  for_each_mc_sample(dir / "samples.csv", runner, [&](const McSample& s) { samples.push_back(s); });
  REQUIRE(samples.size() == 600);
  std::mt19937_64 rng(3);
  std::shuffle(samples.begin(), samples.end(), rng);
  const McSummary again = summarise_monte_carlo(design, mc, runner.input_names(), samples);
  const McSummary& m = run.summary;
  for (int k = 0; k < kMcOutputCount; ++k) {
    const OutputStatistics &a = m.statistics[static_cast<std::size_t>(k)],
                           &b = again.statistics[static_cast<std::size_t>(k)];
    INFO(mc_outputs()[k].column);
    CHECK(a.count == b.count);
    // Bit for bit, NaN (no value) alike.
    for (auto [x, y] : {std::pair{a.mean, b.mean},
                        {a.sd, b.sd},
                        {a.p1, b.p1},
                        {a.p50, b.p50},
                        {a.p99, b.p99},
                        {a.min, b.min}}) {
      CHECK((x == y || (std::isnan(x) && std::isnan(y))));
    }
  }
  // The percentiles are those of the sorted values (Hyndman & Fan 7), the mean the plain mean.
  std::vector<double> apogees;
  for (const McSample& s : samples) {
    if (s.ok) apogees.push_back(s.outputs[kApogee]);
  }
  std::sort(apogees.begin(), apogees.end());
  REQUIRE(apogees.size() > 500);
  const double h = (static_cast<double>(apogees.size()) - 1) * 0.95;
  const std::size_t i = static_cast<std::size_t>(h);
  const double p95 = apogees[i] + (h - static_cast<double>(i)) * (apogees[i + 1] - apogees[i]);
  CHECK(m.statistics[kApogee].p95 == Approx(p95).epsilon(1e-14));
  double sum = 0;
  for (double a : apogees) sum += a;
  CHECK(m.statistics[kApogee].mean == Approx(sum / static_cast<double>(apogees.size())));
  // The spread is the thrust's: a 5 % sd on thrust moves the apogee by tens of metres.
  CHECK(m.statistics[kApogee].sd > 20.0);
  CHECK(m.sensitivity_of_all);
  REQUIRE(m.probabilities.size() == again.probabilities.size());
  for (std::size_t p = 0; p < m.probabilities.size(); ++p)
    CHECK(m.probabilities[p].met == again.probabilities[p].met);
}
