#include "studies/mc_study.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <numeric>
#include <optional>
#include <sstream>

#include "lib/core/errors.hpp"
#include "lib/core/units.hpp"
#include "lib/io/config_schema.hpp"
#include "lib/io/csv.hpp"
#include "lib/io/kml.hpp"
#include "studies/design_report.hpp"
#include "studies/json_output.hpp"
#include "studies/landing_output.hpp"
#include "studies/output.hpp"
#include "studies/plot.hpp"

namespace caliber {
namespace {

const auto fixed = format_fixed;

// The outputs ranked by what drives them, in print order.
// The successful samples among the first this many are kept for the rank regression and
// the landing map.
constexpr std::size_t kKeptSamples = 20000;

constexpr int kRanked[] = {kApogee,        kMaxSpeed,    kMaxAcceleration,
                           kRailExitSpeed, kApogeeSpeed, kMarginRailExit};

const char* const kStatisticNames[] = {"mean", "sd",        "min",      "p1",
                                       "p5",   "p50",       "p95",      "p99",
                                       "max",  "minus_3sd", "plus_3sd", "standard_error"};

std::array<double, 12> statistic_values(const OutputStatistics& s) {
  return {s.mean,
          s.sd,
          s.min,
          s.p1,
          s.p5,
          s.p50,
          s.p95,
          s.p99,
          s.max,
          s.mean - 3 * s.sd,
          s.mean + 3 * s.sd,
          s.standard_error};
}

std::vector<double> ranks(const std::vector<double>& x) {
  std::vector<std::size_t> order(x.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return x[a] < x[b]; });
  std::vector<double> r(x.size());
  for (std::size_t i = 0; i < order.size();) {
    std::size_t j = i;
    while (j + 1 < order.size() && x[order[j + 1]] == x[order[i]]) ++j;
    const double avg = 0.5 * static_cast<double>(i + j) + 1.0;  // ties share the mean rank
    for (std::size_t k = i; k <= j; ++k) r[order[k]] = avg;
    i = j + 1;
  }
  return r;
}

// The SI value that was written as `written` = value x factor: the quotient, or the double next
// to it whose product gives back exactly what was written (x f / f is not always x), so that
// a resumed run computes from the same report-unit values as an uninterrupted one.
double si_value(double written, double factor) {
  const double x = written / factor;
  if (!std::isfinite(x) || x * factor == written) return x;
  double up = x, down = x;
  for (int k = 0; k < 4; ++k) {
    up = std::nextafter(up, INFINITY);
    down = std::nextafter(down, -INFINITY);
    if (up * factor == written) return up;
    if (down * factor == written) return down;
  }
  return x;
}

// One output's statistics, computed in passes over the values (in any order): the count,
// extremes and exact sum first, then the exact sum of squared deviations, the histogram and
// the percentiles' order statistics, then more passes until those are found.
class StreamedOutput {
 public:
  void first(double v) {
    ++count_;
    min_ = std::min(min_, v);
    max_ = std::max(max_, v);
    sum_.add(v);
  }
  // After the first pass.
  void prepare(int bins) {
    mean_ = count_ > 0 ? sum_.value() / static_cast<double>(count_) : NAN;
    if (count_ == 0) return;
    std::vector<long> ranks;
    for (double p : kPercentiles) {
      const QuantileRanks q = quantile_ranks(count_, p);
      ranks.push_back(q.below);
      ranks.push_back(q.above);
    }
    order_.emplace(ranks, count_, min_, max_);
    if (max_ > min_ && bins > 0) {
      histogram_.low = min_;
      histogram_.width = (max_ - min_) / bins;
      histogram_.counts.assign(static_cast<std::size_t>(bins), 0);
    }
  }
  void second(double v) {
    squares_.add((v - mean_) * (v - mean_));
    if (!histogram_.counts.empty()) {
      const double bins = static_cast<double>(histogram_.counts.size());
      const double i = std::floor((v - histogram_.low) / histogram_.width);
      ++histogram_.counts[static_cast<std::size_t>(std::clamp(i, 0.0, bins - 1.0))];
    }
    ++histogram_.binned;
    if (order_) order_->add(v);
  }
  void later(double v) {
    if (order_ && !order_->done()) order_->add(v);
  }
  void end_pass() {
    if (order_ && !order_->done()) order_->end_pass();
  }
  bool needs_pass() const { return order_ && !order_->done(); }
  double mean() const { return mean_; }
  long count() const { return count_; }

  OutputStatistics result() const {
    OutputStatistics s;
    s.count = static_cast<int>(count_);
    if (count_ == 0) return s;
    s.mean = mean_;
    s.sd = count_ > 1 ? std::sqrt(squares_.value() / static_cast<double>(count_ - 1)) : 0.0;
    s.standard_error = s.sd / std::sqrt(static_cast<double>(count_));
    s.min = min_;
    s.max = max_;
    double* at[] = {&s.p1, &s.p5, &s.p50, &s.p95, &s.p99};
    for (std::size_t i = 0; i < std::size(kPercentiles); ++i) {
      const QuantileRanks q = quantile_ranks(count_, kPercentiles[i]);
      const double lo = order_->value(2 * i), hi = order_->value(2 * i + 1);
      *at[i] = lo + q.weight * (hi - lo);
    }
    return s;
  }
  Histogram histogram() const { return histogram_; }

 private:
  static constexpr double kPercentiles[] = {0.01, 0.05, 0.50, 0.95, 0.99};
  long count_ = 0;
  double min_ = INFINITY, max_ = -INFINITY, mean_ = NAN;
  ExactSum sum_, squares_;
  std::optional<OrderStatistics> order_;
  Histogram histogram_;
};

// Runs the passes of StreamedOutput over values that `each` hands out, as often as needed.
template <class Each>
StreamedOutput streamed(int bins, const Each& each) {
  StreamedOutput s;
  each([&](double v) { s.first(v); });
  s.prepare(bins);
  each([&](double v) { s.second(v); });
  s.end_pass();
  while (s.needs_pass()) {
    each([&](double v) { s.later(v); });
    s.end_pass();
  }
  return s;
}

struct LoadedStudy {
  MonteCarloConfig study;
  Config design;
};

LoadedStudy load_study(const ConfigSource& source, const std::vector<Override>& overrides,
                       const std::optional<std::string>& study_file,
                       const McRunSettings& settings) {
  LoadedStudy ls;
  if (study_file) {
    ls.study = load_study_file(*study_file);
  } else {
    // Without a study: the design file's own, else the framework's "everything" group about
    // the design's own values (what `caliber design` flies; docs/models.md, group 4).
    const Config plain = source.load(overrides);
    ls.study = plain.monte_carlo ? *plain.monte_carlo : default_robustness_study(plain);
  }
  if (settings.samples) ls.study.samples = *settings.samples;
  if (settings.seed) ls.study.seed = static_cast<std::uint64_t>(*settings.seed);
  if (settings.model) ls.study.model = *settings.model;
  std::vector<Override> all;
  for (const auto& [path, value] : ls.study.nominal) all.push_back({path, value});
  all.insert(all.end(), overrides.begin(), overrides.end());
  ls.design = source.load(all);
  return ls;
}

// How many samples a run flew and read back, and how long the flights took.
struct FlownSamples {
  std::size_t flown = 0, resumed = 0;
  double seconds = 0.0;
};

// FNV-1a, 64 bits (Fowler, Noll, Vo): a stable fingerprint of a text, the same on every
// machine and build (std::hash is not).
std::uint64_t fnv1a(std::string_view text) {
  std::uint64_t h = 14695981039346656037ull;
  for (const char ch : text) {
    h ^= static_cast<unsigned char>(ch);
    h *= 1099511628211ull;
  }
  return h;
}

// What samples.csv's rows belong to, one "key=value" line each, written beside it as
// samples.id: the seed, the flight model, and fingerprints of the resolved design and of the
// study without its sample count (a resumed run may ask for more samples of the same study).
std::string samples_identity(const MonteCarloRunner& runner) {
  const MonteCarloConfig& study = runner.study();
  Config design = runner.design();
  design.monte_carlo.reset();
  Config with_study = design;
  with_study.monte_carlo = study;
  with_study.monte_carlo->samples = 1;
  const std::uint64_t d = fnv1a(resolved_config_yaml(design));
  const std::uint64_t s = fnv1a(resolved_config_yaml(with_study)) ^ d;
  char hex[2][17];
  std::snprintf(hex[0], sizeof hex[0], "%016llx", static_cast<unsigned long long>(d));
  std::snprintf(hex[1], sizeof hex[1], "%016llx", static_cast<unsigned long long>(s));
  const auto& models = flight_model_words();
  return "seed=" + std::to_string(study.seed) + "\nmodel=" +
         std::string(models.words()[static_cast<std::size_t>(models.index(study.model))].word) +
         "\ndesign=" + hex[0] + "\nstudy=" + hex[1] + "\n";
}

// --resume continues the same study only: the rows of another seed, model, design or study
// would be mixed into this one's statistics without a word.
void check_samples_identity(const std::filesystem::path& id_file, const std::string& expected) {
  std::ifstream in(id_file, std::ios::binary);
  if (!in) {
    throw InputError(id_file.string() +
                     ": missing, so samples.csv beside it cannot be checked to belong to this "
                     "study; --resume continues a run of this version of caliber (remove "
                     "samples.csv to start anew)");
  }
  std::ostringstream found;
  found << in.rdbuf();
  const std::string text = found.str();
  static const char* names[] = {"seed", "model", "design", "study"};
  static const char* what[] = {
      "another seed", "another flight model",
      "another design (a value of the design file, of --set or of the study's nominal "
      "changes differs)",
      "another uncertainty model"};
  for (int k = 0; k < 4; ++k) {
    const auto line = [&](const std::string& t) {
      const std::string key = std::string(names[k]) + "=";
      const std::size_t at = t.find(key);
      return at == std::string::npos ? std::string() : t.substr(at, t.find('\n', at) - at);
    };
    if (line(text) != line(expected)) {
      throw InputError(id_file.string() + ": samples.csv holds the samples of " + what[k] + " (" +
                       line(text) + ", this run " + line(expected) +
                       "); --resume continues the same study only");
    }
  }
}

FlownSamples fly_samples(
    const MonteCarloRunner& runner, const McRunSettings& settings, const std::filesystem::path& dir,
    const std::function<std::vector<McSample>(std::vector<McSample>)>& gather) {
  const MonteCarloConfig& study = runner.study();
  const bool writer = settings.rank == 0;
  if (writer) make_output_dir(dir);
  const std::filesystem::path samples_file = dir / "samples.csv";
  const std::filesystem::path id_file = dir / "samples.id";
  const std::string identity = samples_identity(runner);
  const std::size_t total_samples = static_cast<std::size_t>(study.samples);
  // Which samples the earlier run flew: one bit per sample, the rows themselves stay on disk.
  std::vector<bool> earlier(total_samples, false);
  FlownSamples out;
  std::optional<OutputFile> stream;
  CsvWriter head;
  head.header(mc_samples_header(runner));
  if (settings.resume) {
    if (settings.ranks > 1) throw InputError("--resume runs in one process (not under mpirun)");
    check_samples_identity(id_file, identity);
    // The earlier rows are copied to a new file (header and rows as read back) that then
    // replaces samples.csv, so that a row cut off by the interruption does not remain.
    const std::filesystem::path part = dir / "samples.csv.part";
    OutputFile copy(part);
    copy.write(head.take());
    std::error_code ec;
    if (std::filesystem::exists(samples_file, ec)) {
      for_each_mc_sample(samples_file, runner, [&](const McSample& s) {
        if (s.index >= total_samples) {
          throw InputError(samples_file.string() + " holds sample " + std::to_string(s.index) +
                           ", beyond this run's " + std::to_string(study.samples) +
                           " samples: --resume continues the same study (give at least -n " +
                           std::to_string(s.index + 1) + ")");
        }
        earlier[s.index] = true;
        ++out.resumed;
        copy.write(mc_sample_row(runner, s) + "\n");
      });
    }
    copy.close();
    std::filesystem::rename(part, samples_file, ec);
    if (ec) throw OutputError(samples_file.string() + ": cannot be replaced: " + ec.message());
  }
  std::vector<std::size_t> indices;
  for (std::size_t i = 0; i < total_samples; ++i) {
    if (i % static_cast<std::size_t>(settings.ranks) != static_cast<std::size_t>(settings.rank))
      continue;
    if (earlier[i]) continue;
    indices.push_back(i);
  }
  if (writer) {
    write_text_file(id_file, identity);
    if (settings.resume) {
      stream.emplace(samples_file, OutputFile::Mode::append);
    } else {
      stream.emplace(samples_file);
      stream->write(head.take());
      stream->flush();
    }
  }
  const auto t0 = std::chrono::steady_clock::now();
  long finished = 0;
  const long total = static_cast<long>(indices.size());
  // Progress from the first rank only (the others' samples are not counted there).
  std::optional<ProgressLine> own;
  ProgressFn report = writer ? settings.report : ProgressFn{};
  if (writer && !report) {
    own.emplace("caliber mc", "samples", total, ProgressLine::terminal(settings.progress));
    report = own->fn();
  }
  // Rows go to samples.csv as samples finish; nothing of a sample stays in memory (the
  // statistics are computed from the file), except on the ranks of an MPI run, whose samples
  // are gathered to the first.
  std::vector<McSample> mine;
  const auto on_done = [&](const McSample& s) {
    ++finished;
    if (writer) {
      stream->write(mc_sample_row(runner, s) + "\n");
      if (finished % 256 == 0) stream->flush();
    }
    if (gather) mine.push_back(s);
    if (report) report(finished, total);
  };
  runner.run_each(indices, settings.threads, on_done);
  if (own) own->finish();
  out.flown = indices.size();
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (gather) {
    const std::vector<McSample> all = gather(std::move(mine));
    if (!writer) return out;
    for (const McSample& s : all) {
      if (s.index % static_cast<std::size_t>(settings.ranks) != 0) {
        stream->write(mc_sample_row(runner, s) + "\n");
      }
    }
  }
  if (writer) stream->close();
  return out;
}

}  // namespace

OutputStatistics output_statistics(std::vector<double> v) {
  return streamed(0,
                  [&](const auto& f) {
                    for (double x : v) f(x);
                  })
      .result();
}

Histogram histogram(const std::vector<double>& values, int bins) {
  long no_value = 0;
  for (double v : values) no_value += !std::isfinite(v);
  Histogram h = streamed(std::max(bins, 0), [&](const auto& f) {
                  for (double x : values) {
                    if (std::isfinite(x)) f(x);
                  }
                }).histogram();
  h.no_value = no_value;
  return h;
}

Sensitivity rank_regression(const std::vector<std::vector<double>>& inputs,
                            const std::vector<double>& y) {
  Sensitivity s;
  const std::size_t n = y.size(), k = inputs.size();
  if (n < k + 3 || k == 0) return s;
  Eigen::MatrixXd X(n, k);
  Eigen::VectorXd Y(n);
  auto standardise = [&](const std::vector<double>& x, auto&& put) {
    const std::vector<double> r = ranks(x);
    double m = 0.0, v = 0.0;
    for (double a : r) m += a;
    m /= static_cast<double>(n);
    for (double a : r) v += (a - m) * (a - m);
    const double sd = std::sqrt(v / static_cast<double>(n - 1));
    for (std::size_t i = 0; i < n; ++i) put(i, sd > 0 ? (r[i] - m) / sd : 0.0);
  };
  for (std::size_t j = 0; j < k; ++j)
    standardise(inputs[j], [&](std::size_t i, double v) {
      X(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) = v;
    });
  standardise(y, [&](std::size_t i, double v) { Y(static_cast<Eigen::Index>(i)) = v; });
  const Eigen::VectorXd b = X.colPivHouseholderQr().solve(Y);
  const double res = (X * b - Y).squaredNorm(), tot = Y.squaredNorm();
  s.srrc.assign(b.data(), b.data() + b.size());
  s.r2 = tot > 0 ? 1.0 - res / tot : NAN;
  return s;
}

std::string failure_kind(const std::string& reason) {
  std::string why = reason.substr(0, reason.find(" (t ="));
  // "expected a speed >= 0 m/s, got -0.02": one kind, whatever the value.
  why = why.substr(0, why.find(", got "));
  const auto colon = why.find(':');
  if (why.rfind("the rocket tumbles", 0) == 0 && colon != std::string::npos)
    why = why.substr(0, colon);
  if (why.rfind("left the aerodynamic tables", 0) == 0) why = "left the aerodynamic tables";
  return why;
}

McSummary summarise_monte_carlo(const Config& design, const MonteCarloConfig& study,
                                const std::vector<std::string>& input_names,
                                const McSampleSource& source) {
  McSummary m;
  m.design = design.name;
  m.study = study;
  m.input_names = input_names;
  const RequirementsConfig& req = design.requirements;
  // The statistics are computed in passes over the samples (they are read back from
  // samples.csv, in whatever order they finished): sums are exact and order statistics found
  // by narrowing (sim/statistics.hpp), so that the numbers do not depend on the order, and
  // memory does not grow with the sample count. The first pass counts, sums and keeps the
  // first samples for the rank regression and the landing map.
  const McRequirements graded(req);
  std::vector<double> margins(graded.margin_count());
  std::vector<long> met(graded.size(), 0);
  long ok = 0, all_ok = 0, landed = 0, within = 0;
  std::array<StreamedOutput, kMcOutputCount> outputs;
  std::array<long, kMcOutputCount> no_value{};
  struct Kept {
    std::size_t index;
    std::vector<double> inputs;
    std::array<double, std::size(kRanked)> ranked;
  };
  std::vector<Kept> kept;
  std::vector<std::pair<std::size_t, Eigen::Vector2d>> kept_landings;
  ExactSum landing_x, landing_y;
  // A sample's value of output k in report units, as samples.csv holds it; NaN when it has
  // none (a flight that ends at apogee has no landing values: they are not statistics).
  const auto value = [](const McSample& s, int k) {
    const double v = s.outputs[k] * mc_outputs()[k].factor;
    return std::isfinite(v) ? v : NAN;
  };
  const auto landing_of = [](const McSample& s) {
    return Eigen::Vector2d(s.outputs[kLandingDownrange], s.outputs[kLandingCrossrange]);
  };
  source([&](const McSample& s) {
    ++m.samples;
    if (!s.ok) {
      ++m.failures[failure_kind(s.reason)];
      return;
    }
    ++ok;
    for (int k = 0; k < kMcOutputCount; ++k) {
      const double v = value(s, k);
      if (std::isfinite(v)) {
        outputs[static_cast<std::size_t>(k)].first(v);
      } else if (k < kFirstLandingOutput || !std::isnan(s.outputs[k])) {
        ++no_value[static_cast<std::size_t>(k)];
      }
    }
    if (s.index < kKeptSamples) {
      Kept row{s.index, s.inputs, {}};
      for (std::size_t r = 0; r < std::size(kRanked); ++r) row.ranked[r] = value(s, kRanked[r]);
      kept.push_back(std::move(row));
    }
    graded.margins(s.outputs, margins.data());
    bool all = true;
    for (std::size_t i = 0; i < graded.size(); ++i) {
      const bool m_i = graded.met(i, margins.data());
      met[i] += m_i;
      all = all && m_i;
    }
    all_ok += all;
    const Eigen::Vector2d landing = landing_of(s);
    if (landing.allFinite()) {
      ++landed;
      landing_x.add(landing.x());
      landing_y.add(landing.y());
      if (req.landing_radius) within += landing.norm() <= *req.landing_radius;
      if (s.index < kKeptSamples) kept_landings.emplace_back(s.index, landing);
    }
  });
  m.failed = m.samples - ok;
  for (StreamedOutput& o : outputs) o.prepare(40);
  // The second pass: squared deviations, histograms, the first narrowing; the covariances of
  // the apogee and landing positions.
  const Eigen::Vector2d apogee_mean(outputs[kApogeeDownrange].mean(),
                                    outputs[kApogeeCrossrange].mean());
  const Eigen::Vector2d landing_mean =
      landed > 0 ? Eigen::Vector2d(landing_x.value() / landed, landing_y.value() / landed)
                 : Eigen::Vector2d::Zero();
  std::array<ExactSum, 3> apogee_cov, landing_cov;  // xx, xy, yy
  long apogee_pairs = 0;
  const auto add_cov = [](std::array<ExactSum, 3>& c, const Eigen::Vector2d& d) {
    c[0].add(d.x() * d.x());
    c[1].add(d.x() * d.y());
    c[2].add(d.y() * d.y());
  };
  source([&](const McSample& s) {
    if (!s.ok) return;
    for (int k = 0; k < kMcOutputCount; ++k) {
      const double v = value(s, k);
      if (std::isfinite(v)) outputs[static_cast<std::size_t>(k)].second(v);
    }
    const Eigen::Vector2d apogee(value(s, kApogeeDownrange), value(s, kApogeeCrossrange));
    if (apogee.allFinite()) {
      ++apogee_pairs;
      add_cov(apogee_cov, apogee - apogee_mean);
    }
    const Eigen::Vector2d landing = landing_of(s);
    if (landing.allFinite()) add_cov(landing_cov, landing - landing_mean);
  });
  for (StreamedOutput& o : outputs) o.end_pass();
  // More passes while a percentile's range still holds too many values to keep (one more
  // for a million samples).
  const auto needs_pass = [&] {
    return std::any_of(outputs.begin(), outputs.end(),
                       [](const StreamedOutput& o) { return o.needs_pass(); });
  };
  while (needs_pass()) {
    source([&](const McSample& s) {
      if (!s.ok) return;
      for (int k = 0; k < kMcOutputCount; ++k) {
        const double v = value(s, k);
        if (std::isfinite(v)) outputs[static_cast<std::size_t>(k)].later(v);
      }
    });
    for (StreamedOutput& o : outputs) o.end_pass();
  }
  for (int k = 0; k < kMcOutputCount; ++k) {
    m.statistics[static_cast<std::size_t>(k)] = outputs[static_cast<std::size_t>(k)].result();
  }
  const auto add = [&](const std::string& name, long n) {
    m.probabilities.push_back({name, n, wilson_interval(n, m.samples), std::nullopt});
  };
  // The rail-exit speed only when a minimum is configured (requirements.min_rail_exit_speed).
  for (std::size_t i = 0; i < graded.size(); ++i) add(graded.name(i), met[i]);
  add("all requirements together", all_ok);
  // Flights to landing: P(landing within the radius of the site), a failed sample or one that
  // did not land counting as outside, as for the others.
  if (req.landing_radius && landed > 0) {
    m.probabilities.push_back({landing_requirement_name(*req.landing_radius, Display()), within,
                               wilson_interval(within, m.samples), *req.landing_radius});
  }
  const auto covariance = [](const std::array<ExactSum, 3>& c, long n) {
    Eigen::Matrix2d cov;
    cov << c[0].value(), c[1].value(), c[1].value(), c[2].value();
    return Eigen::Matrix2d(cov / static_cast<double>(n - 1));
  };
  if (landed >= 3) {
    m.landing =
        landing_dispersion(static_cast<int>(landed), landing_mean, covariance(landing_cov, landed));
  }
  // The landing points of the first samples, in index order, for the map.
  std::sort(kept_landings.begin(), kept_landings.end(),
            [](const auto& a, const auto& b) { return a.first < b.first; });
  for (const auto& [i, p] : kept_landings) m.landing_points.push_back(p);
  // What drives the spread: the rank regression on the successful samples among the first
  // kKeptSamples (ranks need every value at once; SRRCs from 20 000 samples are known to
  // about 0.01).
  std::sort(kept.begin(), kept.end(),
            [](const Kept& a, const Kept& b) { return a.index < b.index; });
  m.sensitivity_samples = static_cast<long>(kept.size());
  m.sensitivity_of_all = ok == m.sensitivity_samples;
  for (std::size_t r = 0; r < std::size(kRanked); ++r) {
    std::vector<std::vector<double>> in_values(input_names.size());
    std::vector<double> y;
    for (const Kept& row : kept) {
      if (!std::isfinite(row.ranked[r])) continue;
      y.push_back(row.ranked[r]);
      for (std::size_t j = 0; j < in_values.size(); ++j)
        in_values[j].push_back(j < row.inputs.size() ? row.inputs[j] : NAN);
    }
    OutputDrivers d;
    d.output = kRanked[r];
    d.sensitivity = rank_regression(in_values, y);
    d.order.resize(d.sensitivity.srrc.size());
    std::iota(d.order.begin(), d.order.end(), 0);
    std::sort(d.order.begin(), d.order.end(), [&](std::size_t a, std::size_t b) {
      return std::abs(d.sensitivity.srrc[a]) > std::abs(d.sensitivity.srrc[b]);
    });
    m.drivers.push_back(std::move(d));
  }
  // Dispersion ellipses of the apogee position: 1, 2, 3 sigma of the sample covariance.
  if (apogee_pairs > 2) {
    const Eigen::Matrix2d cov = covariance(apogee_cov, apogee_pairs);
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> es(cov);
    for (int s = 1; s <= 3; ++s) {
      std::vector<std::array<double, 2>> ring;
      for (int i = 0; i <= 100; ++i) {
        const double a = 2 * kPi * i / 100.0;
        const Eigen::Vector2d p =
            es.eigenvectors() *
            Eigen::Vector2d(s * std::sqrt(std::max(es.eigenvalues()[0], 0.0)) * std::cos(a),
                            s * std::sqrt(std::max(es.eigenvalues()[1], 0.0)) * std::sin(a));
        ring.push_back({apogee_mean.x() + p.x(), apogee_mean.y() + p.y()});
      }
      m.ellipses.push_back(std::move(ring));
    }
  }
  // Histograms, with the requirement limits that apply to each output.
  for (int k = 0; k < kMcOutputCount; ++k) {
    Histogram& h = m.histograms[static_cast<std::size_t>(k)];
    h = outputs[static_cast<std::size_t>(k)].histogram();
    h.failed = m.failed;
    h.no_value = no_value[static_cast<std::size_t>(k)];
    if (k == kApogee)
      h.band = {req.apogee - req.apogee_tolerance, req.apogee + req.apogee_tolerance};
    if (k == kMarginRailExit || k == kMarginMin || k == kMarginMax) {
      h.band = {req.static_margin_min};
      if (req.static_margin_max) h.band.push_back(*req.static_margin_max);
    }
    if (k == kRailExitSpeed && req.min_rail_exit_speed) h.band = {*req.min_rail_exit_speed};
    if (k == kMaxMach) h.band = {req.max_mach};
    if (k == kMaxAcceleration && req.max_acceleration) h.band = {*req.max_acceleration};
    if (k == kThrustToWeight && req.min_thrust_to_weight) h.band = {*req.min_thrust_to_weight};
  }
  return m;
}

McSummary summarise_monte_carlo(const Config& design, const MonteCarloConfig& study,
                                const std::vector<std::string>& input_names,
                                const std::vector<McSample>& samples) {
  return summarise_monte_carlo(design, study, input_names,
                               [&](const std::function<void(const McSample&)>& visit) {
                                 for (const McSample& s : samples) visit(s);
                               });
}

std::string mc_histogram_csv(const Histogram& h) {
  CsvWriter csv;
  csv.header({"bin_low", "bin_high", "bin_centre", "count"});
  for (std::size_t i = 0; i < h.counts.size(); ++i) {
    const double a = h.low + static_cast<double>(i) * h.width;
    csv.number(a).number(a + h.width).number(a + 0.5 * h.width).integer(h.counts[i]).end_row();
  }
  return csv.take();
}

std::string histogram_caption(const Histogram& h) {
  std::string c = std::to_string(h.binned) + " samples";
  if (h.failed > 0) c += "; " + std::to_string(h.failed) + " failed samples excluded";
  if (h.no_value > 0) c += "; " + std::to_string(h.no_value) + " without a value excluded";
  return c;
}

Quantity mc_output_quantity(const McOutputInfo& info) {
  const std::string_view u = info.unit;
  if (u == "m") return Quantity::length;
  if (u == "m/s") return Quantity::speed;
  if (u == "m/s^2") return Quantity::acceleration;
  return Quantity::dimensionless;  // s, cal, deg: the same in both systems
}

std::string mc_output_unit(const McOutputInfo& info, const Display& display) {
  const Quantity q = mc_output_quantity(info);
  return q == Quantity::dimensionless ? info.unit : std::string(display.unit(q));
}

std::string landing_requirement_name(double radius, const Display& display) {
  return "landing within " + display.given(radius, Quantity::length) + " " +
         std::string(display.unit(Quantity::length)) + " of the site";
}

std::string shown_name(const RequirementProbability& p, const Display& display) {
  return p.landing_radius ? landing_requirement_name(*p.landing_radius, display) : p.name;
}

std::string format_mc_text(const McSummary& m, const Display& display) {
  const MonteCarloConfig& study = m.study;
  std::ostringstream out;
  out << "caliber mc: " << m.design << ", study " << study.name << ", " << m.samples << " samples ("
      << (study.model == FlightModel::rigid_body_6dof ? "6DOF" : "2DOF") << "), seed " << study.seed
      << "\n"
      << "  " << m.flown << " flown in " << fixed("%.2f", m.seconds) << " s ("
      << fixed("%.0f", static_cast<double>(m.flown) / std::max(m.seconds, 1e-9)) << " samples/s)"
      << (m.resumed == 0 ? "" : ", " + std::to_string(m.resumed) + " resumed from samples.csv")
      << "\n";
  // A study that fails most of its samples says so first: its statistics describe the few
  // that flew (issue 16: absolute spreads of another rocket made every sample tumble).
  if (m.samples > 0 && 2 * m.failed > m.samples) {
    out << "  WARNING: " << m.failed << " of " << m.samples
        << " samples failed: the statistics below describe the others only; check that the "
           "study's spreads fit this rocket (the reasons are listed below)\n";
  }
  out << "  varied:";
  for (const UncertainParameter& p : study.parameters) {
    // The study's unit in SI, the display's otherwise (angles stay degrees in both).
    const std::string unit =
        display.si() || p.unit.empty() ? p.unit : std::string(display.unit(p.quantity));
    const double k = unit.empty() ? 1.0 : unit_factor(unit, p.quantity);
    out << " " << p.path << " " << (p.distribution.mean_is_nominal ? "nominal +- " : "");
    if (p.distribution.sd_is_relative) {
      // b is a fraction of the mean, not an sd in the unit (resolved when a sample is drawn).
      out << "N(0, " << format_number(100.0 * p.distribution.b) << " % of "
          << (p.distribution.mean_is_nominal ? "nominal" : "the mean") << ");";
    } else {
      out << p.distribution.describe(k, unit) << ";";
    }
  }
  if (study.aero_error)
    out << " aerodynamic error " << study.aero_error->describe(1.0, "") << " on each of C_X..C_n;";
  out << "\n  " << m.failed << " of " << m.samples << " samples failed";
  for (const auto& [why, count] : m.failures) out << "; " << count << ": " << why;
  out << "\n\n  output                          mean        sd       min        1%        5%       "
         "50%       95%       99%       max   mean-3sd  mean+3sd   std.err\n";
  for (int k = 0; k < kMcOutputCount; ++k) {
    const McOutputInfo& info = mc_outputs()[k];
    // The landing's rows only for studies flown to landing.
    if (k >= kFirstLandingOutput && m.statistics[static_cast<std::size_t>(k)].count == 0) continue;
    const std::string unit = mc_output_unit(info, display);
    std::string label = std::string(info.label) + (unit.empty() ? "" : " [" + unit + "]");
    label.resize(std::max<std::size_t>(label.size(), 30), ' ');
    out << "  " << label;
    for (double v : statistic_values(m.statistics[static_cast<std::size_t>(k)])) {
      v = display.value(v, mc_output_quantity(info));
      out << fixed(std::abs(v) >= 1000 ? "%10.1f" : "%10.3f", v);
    }
    out << "\n";
  }
  out << "\n  probability of meeting the requirements (failed samples count as not met; 95 % "
         "Wilson interval)\n";
  for (const RequirementProbability& p : m.probabilities) {
    std::string name = shown_name(p, display);
    name.resize(48, ' ');
    const Probability& w = p.probability;
    out << "  " << name << fixed("%7.2f %%", 100 * w.estimate) << "  ["
        << fixed("%.2f", 100 * w.low) << ", " << fixed("%.2f", 100 * w.high) << "] %\n";
  }
  if (m.landing) {
    const LandingDispersion& d = *m.landing;
    const auto len = [&](double x) { return display.with_unit("%.1f", x, Quantity::length); };
    out << "\n  landing dispersion (" << d.count << " samples): mean point " << len(d.mean.x())
        << " downrange, " << len(d.mean.y()) << " cross-range\n";
    for (const DispersionEllipse& e : d.ellipses) {
      out << "  " << fixed("%2.0f", 100 * e.probability) << " % ellipse: semi-axes "
          << len(e.semi_major) << " x " << len(e.semi_minor) << ", major axis "
          << fixed("%+.1f", rad_to_deg(e.orientation)) << " deg from downrange toward the right\n";
    }
  }
  out << "\n  what drives the spread (standardised rank regression coefficients; R^2 of the rank "
         "fit"
      << (m.sensitivity_of_all
              ? std::string()
              : "; on the " + std::to_string(m.sensitivity_samples) +
                    " successful samples among the first " + std::to_string(kKeptSamples))
      << ")\n";
  for (const OutputDrivers& d : m.drivers) {
    if (d.sensitivity.srrc.empty()) continue;
    std::string label = mc_outputs()[d.output].label;
    label.resize(28, ' ');
    out << "  " << label;
    for (std::size_t r = 0; r < std::min<std::size_t>(3, d.order.size()); ++r) {
      out << "  " << m.input_names[d.order[r]] << " "
          << fixed("%+.2f", d.sensitivity.srrc[d.order[r]]);
    }
    out << "   (R^2 " << fixed("%.2f", d.sensitivity.r2) << ")\n";
  }
  return out.str();
}

std::string mc_summary_csv(const McSummary& m) {
  CsvWriter csv;
  csv.header({"output", "unit", "count", "mean", "sd", "min", "p1", "p5", "p50", "p95", "p99",
              "max", "minus_3sd", "plus_3sd", "standard_error"});
  for (int k = 0; k < kMcOutputCount; ++k) {
    const McOutputInfo& info = mc_outputs()[k];
    const OutputStatistics& s = m.statistics[static_cast<std::size_t>(k)];
    csv.text(info.column).text(info.unit).integer(s.count);
    for (double v : statistic_values(s)) csv.number(v);
    csv.end_row();
  }
  return csv.take();
}

std::string mc_summary_json(const McSummary& m) {
  JsonObject j = JsonObject::object();
  j["study"] = m.study.name;
  j["samples"] = m.samples;
  j["failed"] = m.failed;
  j["seed"] = m.study.seed;
  JsonObject outputs = JsonObject::object();
  for (int k = 0; k < kMcOutputCount; ++k) {
    const McOutputInfo& info = mc_outputs()[k];
    JsonObject o = JsonObject::object();
    const auto values = statistic_values(m.statistics[static_cast<std::size_t>(k)]);
    for (std::size_t i = 0; i < values.size(); ++i) {
      o[kStatisticNames[i]] = json_number(values[i]);
    }
    outputs[info.column] = std::move(o);
  }
  j["outputs"] = std::move(outputs);
  JsonObject probabilities = JsonObject::object();
  for (const RequirementProbability& p : m.probabilities) {
    probabilities[p.name] = {{"estimate", json_number(p.probability.estimate)},
                             {"low", json_number(p.probability.low)},
                             {"high", json_number(p.probability.high)}};
  }
  j["probabilities"] = std::move(probabilities);
  if (m.landing) {
    JsonObject landing = JsonObject::object();
    landing["count"] = m.landing->count;
    landing["mean_downrange_m"] = json_number(m.landing->mean.x());
    landing["mean_crossrange_m"] = json_number(m.landing->mean.y());
    JsonObject ellipses = JsonObject::array();
    for (const DispersionEllipse& e : m.landing->ellipses) {
      ellipses.push_back(JsonObject{{"probability", json_number(e.probability)},
                                    {"semi_major_m", json_number(e.semi_major)},
                                    {"semi_minor_m", json_number(e.semi_minor)},
                                    {"orientation_deg", json_number(rad_to_deg(e.orientation))}});
    }
    landing["ellipses"] = std::move(ellipses);
    j["landing"] = std::move(landing);
  }
  JsonObject sensitivity = JsonObject::object();
  for (const OutputDrivers& d : m.drivers) {
    JsonObject s = JsonObject::object();
    if (!d.sensitivity.srrc.empty()) {
      for (std::size_t i = 0; i < d.sensitivity.srrc.size(); ++i) {
        s[m.input_names[i]] = json_number(d.sensitivity.srrc[i]);
      }
      s["r2"] = json_number(d.sensitivity.r2);
    }
    sensitivity[mc_outputs()[d.output].column] = std::move(s);
  }
  j["sensitivity"] = std::move(sensitivity);
  j["sensitivity_samples"] = m.sensitivity_samples;  // the successful ones ranked
  return json_text(j);
}

std::string mc_ellipses_csv(const McSummary& m) {
  CsvWriter csv;
  csv.header({"sigma", "downrange_m", "crossrange_m"});
  for (std::size_t s = 0; s < m.ellipses.size(); ++s) {
    for (const auto& p : m.ellipses[s]) {
      csv.integer(static_cast<long long>(s + 1)).number(p[0]).number(p[1]).end_row();
    }
    csv.blank_line();
  }
  return csv.take();
}

std::string mc_gnuplot_script(const McSummary& m, std::size_t first) {
  std::ostringstream gp;
  gp << "# Monte Carlo plots written by caliber from samples.csv; rerun with: gnuplot mc.gp\n"
        "set datafile separator ','\nset terminal pngcairo size 900,650 font ',10' "
        "noenhanced\nset grid\n"
        "set style fill solid 0.6\nset key off\n";
  for (int k = 0; k < kMcOutputCount; ++k) {
    const Histogram& h = m.histograms[static_cast<std::size_t>(k)];
    if (h.counts.empty()) continue;
    const McOutputInfo& info = mc_outputs()[k];
    const std::string name = std::string("hist_") + info.column;
    gp << "set output " << gnuplot_string(name + ".png") << "\nset title "
       << gnuplot_string(std::string(info.label) + " (" + histogram_caption(h) + ")")
       << "\nset xlabel "
       << gnuplot_string(std::string(info.label) +
                         (*info.unit ? std::string(" [") + info.unit + "]" : std::string()))
       << "\nset ylabel 'samples'\nunset arrow\nset yrange [0:*]\n";
    // The band as vertical lines; the x range widened to show them.
    double lo = h.low, hi = h.low + h.width * static_cast<double>(h.counts.size());
    for (double b : h.band) {
      gp << "set arrow from " << format_number(b) << ", graph 0 to " << format_number(b)
         << ", graph 1 nohead lw 2 lc 'red' front\n";
      lo = std::min(lo, b);
      hi = std::max(hi, b);
    }
    const double pad = 0.03 * (hi - lo);
    gp << "set xrange [" << format_number(lo - pad) << ":" << format_number(hi + pad) << "]\n"
       << (h.band.empty() ? "set key off\n" : "set key on\n") << "plot "
       << gnuplot_string(name + ".csv") << " skip 1 using 3:4:($2-$1) with boxes"
       << (h.band.empty() ? "" : " title 'samples', NaN with lines lw 2 lc 'red' title 'required'")
       << "\n";
  }
  gp << "unset arrow\nset xrange [*:*]\nset yrange [*:*]\nset key off\n";
  if (!m.ellipses.empty()) {
    gp << "set output 'dispersion.png'\nset title 'apogee position with 1, 2 and 3 sigma "
          "ellipses'\n"
          "set xlabel 'downrange [m]'\nset ylabel 'cross-range [m]'\nset size ratio -1\n"
          "plot 'samples.csv' skip 1 using (strcol(2) eq 'ok' ? $"
       << first + kApogeeDownrange << " : NaN):" << first + kApogeeCrossrange
       << " with dots lc 'blue', 'ellipses.csv' skip 1 using 2:3 with lines lw 2 lc 'red'\n";
  }
  return gp.str();
}

std::vector<std::string> mc_samples_header(const MonteCarloRunner& runner) {
  std::vector<std::string> h{"index", "status", "reason"};
  for (std::size_t i = 0; i < runner.input_names().size(); ++i) {
    std::string unit = runner.input_units()[i];
    for (char& c : unit) {
      if (c == ' ' || c == '/' || c == '^') c = '_';
    }
    h.push_back(runner.input_names()[i] + (unit.empty() ? "" : "_" + unit));
  }
  for (const McOutputInfo& o : mc_outputs()) h.emplace_back(o.column);
  return h;
}

std::string mc_sample_row(const MonteCarloRunner& runner, const McSample& s) {
  CsvWriter row;
  row.integer(static_cast<long long>(s.index)).text(s.ok ? "ok" : "failed").quoted(s.reason);
  for (std::size_t i = 0; i < runner.input_names().size(); ++i) {
    row.number(i < s.inputs.size() ? s.inputs[i] * runner.input_factors()[i] : NAN);
  }
  for (int k = 0; k < kMcOutputCount; ++k) row.number(s.outputs[k] * mc_outputs()[k].factor);
  return row.str();
}

void for_each_mc_sample(const std::filesystem::path& file, const MonteCarloRunner& runner,
                        const std::function<void(const McSample&)>& visit) {
  CsvReadOptions options;
  options.allow_cut_last_record = true;
  CsvFileReader reader(file, options);
  CsvRecord rec;
  if (!reader.next(rec)) return;
  const std::vector<std::string> header = mc_samples_header(runner);
  std::vector<std::string> found;
  for (const CsvField& f : rec.fields) found.push_back(f.text);
  if (found != header || !rec.terminated) {
    throw InputError(
        file.string() +
        ": its columns differ from this study's; --resume continues the same study only");
  }
  const std::size_t ni = runner.input_names().size();
  std::vector<bool> seen;  // one bit per sample index
  McSample s;
  while (reader.next(rec)) {
    // A last row without its line end was cut by the interruption: it is flown again.
    if (!rec.terminated) break;
    require_field_count(rec, header.size(), "the columns of the header");
    s.index = static_cast<std::size_t>(
        parse_integer(rec.fields[0].text, rec.fields[0].where, 0, 100000000, "a sample index"));
    const std::string& status = rec.fields[1].text;
    if (status != "ok" && status != "failed") {
      throw InputError(rec.fields[1].where.describe() + ": expected ok or failed, got '" + status +
                       "'");
    }
    s.ok = status == "ok";
    s.reason = rec.fields[2].text;
    // A successful sample has every value; a failed one may lack some (written as nan).
    auto value = [&](const CsvField& f, const std::string& column) {
      return s.ok ? csv_number(f, "a number (" + column + ")")
                  : csv_number_or_nan(f, "a number or nan (" + column + ")");
    };
    s.inputs.clear();
    for (std::size_t i = 0; i < ni; ++i) {
      s.inputs.push_back(
          si_value(value(rec.fields[3 + i], header[3 + i]), runner.input_factors()[i]));
    }
    for (int k = 0; k < kMcOutputCount; ++k) {
      const std::size_t at = 3 + ni + static_cast<std::size_t>(k);
      // The landing's values exist only for flights to landing: nan in a successful one too.
      const double v =
          k >= kFirstLandingOutput
              ? csv_number_or_nan(rec.fields[at], "a number or nan (" + header[at] + ")")
              : value(rec.fields[at], header[at]);
      s.outputs[k] = si_value(v, mc_outputs()[k].factor);
    }
    if (s.index >= seen.size()) seen.resize(std::max(2 * seen.size(), s.index + 1), false);
    if (seen[s.index]) {
      throw InputError(rec.fields[0].where.describe() + ": sample " + std::to_string(s.index) +
                       " appears twice");
    }
    seen[s.index] = true;
    visit(s);
  }
}

std::string run_monte_carlo_study(
    const ConfigSource& source, const std::vector<Override>& overrides,
    const std::optional<std::string>& study_file, const McRunSettings& settings,
    const std::filesystem::path& dir,
    const std::function<std::vector<McSample>(std::vector<McSample>)>& gather) {
  const LoadedStudy ls = load_study(source, overrides, study_file, settings);
  return run_monte_carlo(ls.design, ls.study, settings, dir, gather);
}

std::string run_monte_carlo(
    const Config& design, const MonteCarloConfig& study, const McRunSettings& settings,
    const std::filesystem::path& dir,
    const std::function<std::vector<McSample>(std::vector<McSample>)>& gather) {
  return run_monte_carlo_run(design, study, settings, dir, gather).text;
}

namespace {

// The statistics of the samples in dir/samples.csv, flown and resumed alike, exactly as
// written, with the run's counts and time.
McSummary summarise_samples_file(const MonteCarloRunner& runner, const std::filesystem::path& dir,
                                 const FlownSamples& flown) {
  McSummary summary =
      summarise_monte_carlo(runner.design(), runner.study(), runner.input_names(),
                            [&](const std::function<void(const McSample&)>& visit) {
                              for_each_mc_sample(dir / "samples.csv", runner, visit);
                            });
  summary.flown = flown.flown;
  summary.resumed = flown.resumed;
  summary.seconds = flown.seconds;
  return summary;
}

}  // namespace

McSummary fly_and_summarise(const MonteCarloRunner& runner, int threads,
                            const std::filesystem::path& dir) {
  McRunSettings settings;
  settings.threads = threads;
  settings.progress = false;
  return summarise_samples_file(runner, dir, fly_samples(runner, settings, dir, {}));
}

McRun run_monte_carlo_run(
    const Config& design, const MonteCarloConfig& study, const McRunSettings& settings,
    const std::filesystem::path& dir,
    const std::function<std::vector<McSample>(std::vector<McSample>)>& gather) {
  const MonteCarloRunner runner(design, study);
  const FlownSamples flown = fly_samples(runner, settings, dir, gather);
  if (settings.rank != 0) return {};
  McSummary summary = summarise_samples_file(runner, dir, flown);
  write_text_file(dir / "summary.csv", mc_summary_csv(summary));
  write_text_file(dir / "summary.json", mc_summary_json(summary));
  write_text_file(dir / "config.resolved.yaml", resolved_config_yaml(design));
  write_text_file(dir / "ellipses.csv", mc_ellipses_csv(summary));
  std::string written = "/samples.csv, summary.csv, summary.json";
  if (summary.landing && design.site.latitude) {
    write_text_file(dir / "landing.kml", kml_document(dispersion_kml_scene(
                                             design, summary.landing_points, *summary.landing)));
    written += ", landing.kml";
  }
  bool histograms = false;
  for (int k = 0; k < kMcOutputCount; ++k) {
    const Histogram& h = summary.histograms[static_cast<std::size_t>(k)];
    if (h.counts.empty()) continue;
    write_text_file(dir / (std::string("hist_") + mc_outputs()[k].column + ".csv"),
                    mc_histogram_csv(h));
    histograms = true;
  }
  if (histograms) written += ", hist_*.csv";
  bool plotted = false;
  if (gnuplot_available()) {
    write_text_file(dir / "mc.gp", mc_gnuplot_script(summary, 4 + runner.input_names().size()));
    plotted = run_gnuplot(dir / "mc.gp");
  }
  std::string text =
      format_mc_text(summary, Display(design.units)) + "\nwrote " + dir.string() + written +
      (plotted && !summary.ellipses.empty() ? ", histograms and dispersion.png" : "") + "\n";
  return {std::move(summary), std::move(text)};
}

std::string replay_monte_carlo_sample(const ConfigSource& source,
                                      const std::vector<Override>& overrides,
                                      const std::optional<std::string>& study_file,
                                      const McRunSettings& settings, std::size_t index,
                                      const std::filesystem::path& dir) {
  const LoadedStudy ls = load_study(source, overrides, study_file, settings);
  const MonteCarloRunner runner(ls.design, ls.study);
  std::vector<double> inputs;
  std::array<double, 6> aero;
  const Config c = runner.sample_config(index, inputs, aero);
  const Display display(ls.design.units);
  std::ostringstream out;
  out << "caliber mc --replay " << index << ": study " << ls.study.name << ", seed "
      << ls.study.seed << "\n  inputs:";
  for (std::size_t i = 0; i < inputs.size(); ++i) {
    // The study's units in SI; in imperial the SI value shown in the display's unit.
    const std::string& unit = runner.input_units()[i];
    const double x = inputs[i] * runner.input_factors()[i];
    out << " " << runner.input_names()[i] << " = "
        << (display.si() || unit.empty() || runner.input_factors()[i] != 1.0
                ? format_number(x) + (unit.empty() ? "" : " " + unit)
                : format_number(display.value_for(x, unit)) + " " + display.unit_for(unit))
        << ";";
  }
  out << "\n";
  make_output_dir(dir);
  const std::string name = "replay_" + std::to_string(index);
  if (ls.study.model == FlightModel::rigid_body_6dof) {
    Flight6DOptions o = runner.options_6dof();
    o.record_trajectory = true;
    const Flight6DOutput f = fly_6dof(runner.vehicle_6dof(c, aero, index), o);
    out << format_table("6DOF flight of the sample", flight6d_rows(f.result), display);
    write_trajectory6d_csv(dir / (name + ".csv"), f.trajectory);
  } else {
    Flight2DOptions o = runner.options_2dof();
    o.record_trajectory = true;
    const Flight2DOutput f = fly_2dof(runner.vehicle_2dof(c, aero, index), o);
    out << format_table("2DOF flight of the sample", flight_rows(f.result), display);
    write_trajectory_csv(dir / (name + ".csv"), f.trajectory);
  }
  write_text_file(dir / (name + ".yaml"), resolved_config_yaml(c));
  out << "wrote " << (dir / (name + ".csv")).string() << " and the sample's configuration\n";
  return out.str();
}

}  // namespace caliber
