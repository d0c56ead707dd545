#pragma once
// `caliber mc`: a Monte Carlo robustness check of a design. Flying the samples (streamed to
// samples.csv, resumable), their statistics (McSummary, computed from the samples alone) and
// the renderers (printed text, summary CSV and JSON, dispersion ellipses, gnuplot script) are
// separate functions; run_monte_carlo strings them together.
#include <array>
#include <cstddef>
#include <filesystem>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "lib/core/progress.hpp"
#include "lib/io/config.hpp"
#include "sim/landing.hpp"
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

/// One output's histogram over the samples that have a finite value of it, binned in C++ (a
/// failed sample's empty row would otherwise split a plotting program's counting).
struct Histogram {
  double low = 0.0, width = 0.0;  ///< first bin's lower edge and the bin width, report units
  std::vector<long> counts;       ///< per bin; bin i is [low + i width, low + (i+1) width)
  long binned = 0;                ///< samples counted in the bins
  long failed = 0;                ///< failed samples, excluded
  long no_value = 0;              ///< successful samples without a finite value, excluded
  /// Requirement limits on this output (report units): drawn as vertical lines.
  std::vector<double> band;
};
/// Histogram of the finite values in `bins` equal bins from their minimum to their maximum (the
/// maximum falls in the last bin); no bins when fewer than two distinct finite values.
Histogram histogram(const std::vector<double>& values, int bins);

/// One requirement's probability over all samples (a failed sample does not meet it).
struct RequirementProbability {
  std::string name;  ///< in SI (the JSON key)
  long met = 0;
  Probability probability;
  std::optional<double> landing_radius;  ///< [m] the landing row's radius, which its name gives
};

/// "landing within 500 m of the site" in a unit system.
std::string landing_requirement_name(double radius, const Display& display);
/// A probability's name for people, in a unit system.
std::string shown_name(const RequirementProbability& p, const Display& display);

/// What drives one output's spread.
struct OutputDrivers {
  int output = 0;                  ///< McOutput
  Sensitivity sensitivity;         ///< empty when there are too few successful samples
  std::vector<std::size_t> order;  ///< inputs by decreasing |SRRC|
};

/// The statistics of a Monte Carlo run, computed from its samples. Statistics are in report
/// units (mc_outputs(): degrees for angles), from the values exactly as samples.csv holds them.
struct McSummary {
  std::string design;  ///< the design's name
  MonteCarloConfig study;
  std::vector<std::string> input_names;
  long samples = 0, failed = 0;
  std::map<std::string, int> failures;  ///< failed samples by kind of failure
  std::size_t flown = 0, resumed = 0;   ///< flown by this run, read back from samples.csv
  double seconds = 0.0;                 ///< [s] wall time of the flights of this run
  std::array<OutputStatistics, kMcOutputCount> statistics;
  std::vector<RequirementProbability> probabilities;  ///< those that apply to the design
  std::vector<OutputDrivers> drivers;                 ///< apogee, max speed, ... in print order
  /// Apogee positions' 1, 2 and 3 sigma ellipses of the sample covariance: for each sigma,
  /// 101 (downrange, cross-range) points [m]; empty with fewer than 3 successful samples.
  std::vector<std::vector<std::array<double, 2>>> ellipses;
  std::array<Histogram, kMcOutputCount> histograms;  ///< 40 bins each
  /// Landing points (downrange, cross-range) [m] of the successful samples among the first
  /// 20 000 flown to landing, in index order (for the map), and the dispersion of all of them
  /// (with three points or more).
  std::vector<Eigen::Vector2d> landing_points;
  std::optional<LandingDispersion> landing;  ///< of every sample that landed
  /// The successful samples the drivers were ranked on: those among the first 20 000 (all of
  /// them when sensitivity_of_all).
  long sensitivity_samples = 0;
  bool sensitivity_of_all = true;
};

/// Hands every sample of a run to the visitor, in any order; called once per pass of the
/// statistics (the samples are read back from samples.csv each time).
using McSampleSource = std::function<void(const std::function<void(const McSample&)>&)>;

/// The statistics of samples of `study` on `design` (their inputs named `input_names`), in
/// passes over the source: exact sums and exact percentiles, the same for any order of the
/// samples, in memory that does not grow with their number (sim/statistics.hpp).
McSummary summarise_monte_carlo(const Config& design, const MonteCarloConfig& study,
                                const std::vector<std::string>& input_names,
                                const McSampleSource& source);
/// The same for samples in memory.
McSummary summarise_monte_carlo(const Config& design, const MonteCarloConfig& study,
                                const std::vector<std::string>& input_names,
                                const std::vector<McSample>& samples);

/// The kind of failure of a sample, for counting ("left the aerodynamic tables", ...).
std::string failure_kind(const std::string& reason);

/// The printed summary (without the list of files written).
std::string format_mc_text(const McSummary& summary, const Display& display = Display());
/// An output's quantity (length, speed, acceleration; dimensionless for s, cal and deg, which
/// both unit systems show alike) and its unit in a unit system.
Quantity mc_output_quantity(const McOutputInfo& info);
std::string mc_output_unit(const McOutputInfo& info, const Display& display);
/// summary.csv: one row of statistics per output, in report units.
std::string mc_summary_csv(const McSummary& summary);
/// summary.json: study, counts, statistics, probabilities and sensitivities.
std::string mc_summary_json(const McSummary& summary);
/// ellipses.csv: sigma, downrange_m, crossrange_m, a blank line after each ellipse.
std::string mc_ellipses_csv(const McSummary& summary);
/// hist_<output>.csv: bin_low, bin_high, bin_centre, count (report units).
std::string mc_histogram_csv(const Histogram& histogram);
/// The caption of a histogram: "1234 samples; 5 failed samples excluded".
std::string histogram_caption(const Histogram& histogram);
/// mc.gp: a histogram per output that varies, drawn as boxes from its hist_<output>.csv with
/// the requirement band as vertical lines, and the dispersion plot from samples.csv (whose
/// first output is column `first_output_column`, 1-based) and ellipses.csv.
std::string mc_gnuplot_script(const McSummary& summary, std::size_t first_output_column);

/// samples.csv: its header and one sample's row (inputs and outputs in report units).
std::vector<std::string> mc_samples_header(const MonteCarloRunner& runner);
std::string mc_sample_row(const MonteCarloRunner& runner, const McSample& sample);
/// Reads the rows of samples.csv back one at a time (a run's own, for its statistics, or an
/// interrupted one's, to resume it); the last row may be cut off by an interruption and is
/// then dropped. Values were written in the shortest form that reads back exactly, so a
/// resumed run ends with the same numbers. Throws InputError with file:line:column for
/// anything else that is not such a row (a sample twice among them).
void for_each_mc_sample(const std::filesystem::path& file, const MonteCarloRunner& runner,
                        const std::function<void(const McSample&)>& visit);

struct McRunSettings {
  std::optional<int> samples;
  std::optional<long> seed;
  std::optional<FlightModel> model;
  int threads = 0;  ///< 0: all cores
  bool resume = false;
  bool progress = true;  ///< only shown when stderr is a terminal
  /// Where the samples' progress goes (e.g. the design job's stage line); none: a line of the
  /// run's own, "caliber mc: done/total samples ...", when `progress` is set.
  ProgressFn report;
  int rank = 0, ranks = 1;  ///< MPI split of the sample indices
};

/// Runs the study, streaming samples to dir/samples.csv (rank 0 of an MPI run gathers the
/// others' samples through `gather`), and returns the printed summary.
std::string run_monte_carlo_study(
    const ConfigSource& source, const std::vector<Override>& overrides,
    const std::optional<std::string>& study_file, const McRunSettings& settings,
    const std::filesystem::path& dir,
    const std::function<std::vector<McSample>(std::vector<McSample>)>& gather = {});

/// Flies every sample of the runner's study on `threads` threads to dir/samples.csv (with
/// samples.id; no progress line) and returns their statistics read back from it: memory does
/// not grow with the sample count. For a run inside another computation (the robust design's
/// fresh check), without the outputs of `caliber mc`.
McSummary fly_and_summarise(const MonteCarloRunner& runner, int threads,
                            const std::filesystem::path& dir);

/// A Monte Carlo run's statistics and its printed summary.
struct McRun {
  McSummary summary;
  std::string text;  ///< "" on MPI ranks other than 0
};

/// The same for a design and study already loaded (the study's nominal changes applied).
/// Writes samples.csv, summary.csv, summary.json, ellipses.csv, hist_<output>.csv,
/// config.resolved.yaml, for a study flown to landing at a site with a position landing.kml,
/// and with gnuplot, mc.gp and its plots. The design job's verdict takes the summary's
/// probabilities.
McRun run_monte_carlo_run(
    const Config& design, const MonteCarloConfig& study, const McRunSettings& settings,
    const std::filesystem::path& dir,
    const std::function<std::vector<McSample>(std::vector<McSample>)>& gather = {});
/// run_monte_carlo_run's text. Returns "" on MPI ranks other than 0.
std::string run_monte_carlo(
    const Config& design, const MonteCarloConfig& study, const McRunSettings& settings,
    const std::filesystem::path& dir,
    const std::function<std::vector<McSample>(std::vector<McSample>)>& gather = {});

/// Reruns sample `index` alone and returns its inputs and full flight; writes its trajectory.
std::string replay_monte_carlo_sample(const ConfigSource& source,
                                      const std::vector<Override>& overrides,
                                      const std::optional<std::string>& study_file,
                                      const McRunSettings& settings, std::size_t index,
                                      const std::filesystem::path& dir);

}  // namespace caliber
