#pragma once
// `caliber mc`: a Monte Carlo robustness check of a design, its statistics, files and plots.
#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "lib/io/config.hpp"
#include "sim/monte_carlo.hpp"
#include "sim/statistics.hpp"  // Probability, wilson_interval

namespace caliber {

/// Mean, spread and percentiles of one output over the successful samples.
struct OutputStatistics {
  int count = 0;
  double mean = NAN, sd = NAN, min = NAN, max = NAN, standard_error = NAN;
  double p1 = NAN, p5 = NAN, p50 = NAN, p95 = NAN, p99 = NAN;
};
OutputStatistics output_statistics(std::vector<double> values);

/// Standardised rank regression coefficients of an output on the inputs (Saltelli et al.,
/// "Sensitivity Analysis in Practice", 2004, sec. 1.2.5) and the R^2 of the rank regression.
struct Sensitivity {
  std::vector<double> srrc;
  double r2 = NAN;
};
Sensitivity rank_regression(const std::vector<std::vector<double>>& inputs,
                            const std::vector<double>& output);

struct McRunSettings {
  std::optional<int> samples;
  std::optional<long> seed;
  std::optional<FlightModel> model;
  int threads = 0;  ///< 0: all cores
  bool resume = false;
  bool progress = true;     ///< only shown when stderr is a terminal
  int rank = 0, ranks = 1;  ///< MPI split of the sample indices
};

/// Runs the study, streaming samples to dir/samples.csv (rank 0 of an MPI run gathers the
/// others' samples through `gather`), and returns the printed summary.
std::string run_monte_carlo_study(
    const ConfigSource& source, const std::vector<Override>& overrides,
    const std::optional<std::string>& study_file, const McRunSettings& settings,
    const std::filesystem::path& dir,
    const std::function<std::vector<McSample>(std::vector<McSample>)>& gather = {});

/// How many samples met each requirement (failed samples count as not met).
struct McRequirementCounts {
  long samples = 0, apogee = 0, margin = 0, rail_exit = 0, all = 0;
};

/// The same for a design and study already loaded (the study's nominal changes applied);
/// `counts`, when given, receives the samples that met the requirements (the design job's
/// verdict).
std::string run_monte_carlo(
    const Config& design, const MonteCarloConfig& study, const McRunSettings& settings,
    const std::filesystem::path& dir,
    const std::function<std::vector<McSample>(std::vector<McSample>)>& gather = {},
    McRequirementCounts* counts = nullptr);

/// Reruns sample `index` alone and returns its inputs and full flight; writes its trajectory.
std::string replay_monte_carlo_sample(const ConfigSource& source,
                                      const std::vector<Override>& overrides,
                                      const std::optional<std::string>& study_file,
                                      const McRunSettings& settings, std::size_t index,
                                      const std::filesystem::path& dir);

}  // namespace caliber
