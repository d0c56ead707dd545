#include "studies/mc_study.hpp"

#include <unistd.h>

#include <Eigen/Dense>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <map>
#include <numeric>
#include <set>
#include <sstream>

#include "lib/core/errors.hpp"
#include "lib/core/units.hpp"
#include "studies/output.hpp"

namespace caliber {
namespace {

const auto fixed = format_fixed;

double percentile(const std::vector<double>& sorted, double p) {
  // Linear interpolation between closest ranks (Hyndman & Fan 1996, definition 7).
  const double h = (static_cast<double>(sorted.size()) - 1.0) * p;
  const std::size_t i = static_cast<std::size_t>(std::floor(h));
  const std::size_t j = std::min(i + 1, sorted.size() - 1);
  return sorted[i] + (h - static_cast<double>(i)) * (sorted[j] - sorted[i]);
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

std::string csv_quote(std::string s) {
  for (char& c : s) {
    if (c == '"' || c == '\n') c = '\'';
  }
  return "\"" + s + "\"";
}

std::string header(const MonteCarloRunner& runner) {
  std::string h = "index,status,reason";
  for (std::size_t i = 0; i < runner.input_names().size(); ++i) {
    std::string name = runner.input_names()[i];
    std::string unit = runner.input_units()[i];
    for (char& c : unit) {
      if (c == ' ' || c == '/' || c == '^') c = '_';
    }
    h += "," + name + (unit.empty() ? "" : "_" + unit);
  }
  for (const McOutputInfo& o : mc_outputs()) h += std::string(",") + o.column;
  return h;
}

std::string row(const MonteCarloRunner& runner, const McSample& s) {
  std::ostringstream out;
  out << s.index << ',' << (s.ok ? "ok" : "failed") << ',' << csv_quote(s.reason);
  for (std::size_t i = 0; i < runner.input_names().size(); ++i) {
    out << ','
        << (i < s.inputs.size() ? format_number(s.inputs[i] * runner.input_factors()[i]) : "nan");
  }
  for (int k = 0; k < kMcOutputCount; ++k)
    out << ',' << format_number(s.outputs[k] * mc_outputs()[k].factor);
  return out.str();
}

// Reads the complete rows of an earlier (interrupted) run back: values were written in the
// shortest form that reads back exactly, so a resumed run ends with the same numbers.
std::map<std::size_t, McSample> read_samples(const std::filesystem::path& file,
                                             const MonteCarloRunner& runner) {
  std::map<std::size_t, McSample> done;
  std::ifstream in(file);
  if (!in) return done;
  std::string line;
  if (!std::getline(in, line)) return done;
  if (line != header(runner)) {
    throw InputError(
        file.string() +
        ": its columns differ from this study's; --resume continues the same study only");
  }
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::size_t pos = 0;
  while (true) {
    const std::size_t end = text.find('\n', pos);
    if (end == std::string::npos) break;  // an unterminated last line was cut by the interruption
    const std::string r = text.substr(pos, end - pos);
    pos = end + 1;
    McSample s;
    std::size_t q1 = r.find('"'), q2 = r.find('"', q1 + 1);
    if (q1 == std::string::npos || q2 == std::string::npos) continue;
    std::stringstream head(r.substr(0, q1));
    std::string idx, status;
    std::getline(head, idx, ',');
    std::getline(head, status, ',');
    s.index = std::stoul(idx);
    s.ok = status == "ok";
    s.reason = r.substr(q1 + 1, q2 - q1 - 1);
    std::stringstream rest(r.substr(q2 + 2));
    std::string cell;
    std::vector<double> values;
    while (std::getline(rest, cell, ',')) values.push_back(cell == "nan" ? NAN : std::stod(cell));
    const std::size_t ni = runner.input_names().size();
    if (values.size() != ni + kMcOutputCount) continue;
    for (std::size_t i = 0; i < ni; ++i) s.inputs.push_back(values[i] / runner.input_factors()[i]);
    for (int k = 0; k < kMcOutputCount; ++k)
      s.outputs[k] = values[ni + static_cast<std::size_t>(k)] / mc_outputs()[k].factor;
    done[s.index] = s;
  }
  return done;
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
    const Config plain = source.load(overrides);
    if (!plain.monte_carlo) {
      throw InputError(
          "no Monte Carlo study: give --study FILE (see studies/mc_*.yaml) or a monte_carlo "
          "section in the design file");
    }
    ls.study = *plain.monte_carlo;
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

}  // namespace

OutputStatistics output_statistics(std::vector<double> v) {
  OutputStatistics s;
  s.count = static_cast<int>(v.size());
  if (v.empty()) return s;
  double sum = 0.0;
  for (double x : v) sum += x;  // fixed order: sample index order
  s.mean = sum / static_cast<double>(v.size());
  double ss = 0.0;
  for (double x : v) ss += (x - s.mean) * (x - s.mean);
  s.sd = v.size() > 1 ? std::sqrt(ss / static_cast<double>(v.size() - 1)) : 0.0;
  s.standard_error = s.sd / std::sqrt(static_cast<double>(v.size()));
  std::sort(v.begin(), v.end());
  s.min = v.front();
  s.max = v.back();
  s.p1 = percentile(v, 0.01);
  s.p5 = percentile(v, 0.05);
  s.p50 = percentile(v, 0.50);
  s.p95 = percentile(v, 0.95);
  s.p99 = percentile(v, 0.99);
  return s;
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
    const std::function<std::vector<McSample>(std::vector<McSample>)>& gather,
    McRequirementCounts* counts) {
  const MonteCarloRunner runner(design, study);
  const bool writer = settings.rank == 0;
  if (writer) make_output_dir(dir);
  const std::filesystem::path samples_file = dir / "samples.csv";
  std::map<std::size_t, McSample> earlier;
  if (settings.resume) {
    if (settings.ranks > 1) throw InputError("--resume runs in one process (not under mpirun)");
    earlier = read_samples(samples_file, runner);
  }
  std::vector<std::size_t> indices;
  for (std::size_t i = 0; i < static_cast<std::size_t>(study.samples); ++i) {
    if (i % static_cast<std::size_t>(settings.ranks) != static_cast<std::size_t>(settings.rank))
      continue;
    if (earlier.count(i)) continue;
    indices.push_back(i);
  }
  std::ofstream stream;
  if (writer) {
    const bool fresh = !settings.resume || earlier.empty();
    stream.open(samples_file, fresh ? std::ios::trunc : std::ios::app);
    if (!stream) throw InputError(samples_file.string() + ": cannot write the samples");
    if (fresh) stream << header(runner) << '\n';
    if (!fresh) {
      // Rewrite so that a cut-off last line from the interruption does not remain.
      stream.close();
      stream.open(samples_file, std::ios::trunc);
      stream << header(runner) << '\n';
      for (const auto& [i, s] : earlier) stream << row(runner, s) << '\n';
    }
  }
  const bool show = settings.progress && writer && isatty(STDERR_FILENO);
  const auto t0 = std::chrono::steady_clock::now();
  auto last = t0;
  long finished = 0;
  const long total = static_cast<long>(indices.size());
  const auto on_done = [&](const McSample& s) {
    ++finished;
    if (writer) {
      stream << row(runner, s) << '\n';
      if (finished % 256 == 0) stream.flush();
    }
    const auto now = std::chrono::steady_clock::now();
    if (show && (std::chrono::duration<double>(now - last).count() > 0.25 || finished == total)) {
      last = now;
      const double el = std::chrono::duration<double>(now - t0).count();
      const double rate = finished / std::max(el, 1e-9);
      std::fprintf(stderr, "\rcaliber mc: %ld/%ld samples, %.0f/s, ETA %.0f s   ", finished, total,
                   rate, (total - finished) / std::max(rate, 1e-9));
      if (finished == total) std::fprintf(stderr, "\n");
    }
  };
  std::vector<McSample> fresh = runner.run(indices, settings.threads, on_done);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (gather) {
    fresh = gather(std::move(fresh));
    if (!writer) return "";
    for (const McSample& s : fresh) {
      if (static_cast<int>(s.index % static_cast<std::size_t>(settings.ranks)) != 0)
        stream << row(runner, s) << '\n';
    }
  }
  stream.flush();
  std::vector<McSample> all;
  for (auto& [i, s] : earlier) all.push_back(s);
  all.insert(all.end(), fresh.begin(), fresh.end());
  std::sort(all.begin(), all.end(),
            [](const McSample& a, const McSample& b) { return a.index < b.index; });

  // Statistics over the successful samples, in index order.
  const RequirementsConfig& req = design.requirements;
  long ok = 0, apogee_ok = 0, margin_ok = 0, rail_ok = 0, all_ok = 0;
  std::map<std::string, int> failures;
  std::vector<std::vector<double>> out_values(kMcOutputCount),
      in_values(runner.input_names().size());
  for (const McSample& s : all) {
    if (!s.ok) {
      std::string why = s.reason.substr(0, s.reason.find(" (t ="));
      const auto colon = why.find(':');
      if (why.rfind("the rocket tumbles", 0) == 0 && colon != std::string::npos)
        why = why.substr(0, colon);
      if (why.rfind("left the aerodynamic tables", 0) == 0) why = "left the aerodynamic tables";
      ++failures[why];
      continue;
    }
    ++ok;
    for (int k = 0; k < kMcOutputCount; ++k)
      out_values[static_cast<std::size_t>(k)].push_back(s.outputs[k]);
    for (std::size_t j = 0; j < s.inputs.size(); ++j) in_values[j].push_back(s.inputs[j]);
    const bool a = std::abs(s.outputs[kApogee] - req.apogee) <= req.apogee_tolerance;
    const bool m = s.outputs[kMarginMin] >= req.static_margin_min &&
                   s.outputs[kMarginMax] <= req.static_margin_max.value_or(INFINITY);
    const bool r = !req.min_rail_exit_speed || s.outputs[kRailExitSpeed] >= *req.min_rail_exit_speed;
    apogee_ok += a;
    margin_ok += m;
    rail_ok += r;
    all_ok += a && m && r;
  }
  const long n = static_cast<long>(all.size());
  if (counts) *counts = {n, apogee_ok, margin_ok, rail_ok, all_ok};
  std::ostringstream out, summary_csv, json;
  out << "caliber mc: " << design.name << ", study " << study.name << ", " << n << " samples ("
      << (study.model == FlightModel::rigid_body_6dof ? "6DOF" : "2DOF") << "), seed " << study.seed
      << "\n"
      << "  " << indices.size() << " flown in " << fixed("%.2f", seconds) << " s ("
      << fixed("%.0f", static_cast<double>(indices.size()) / std::max(seconds, 1e-9))
      << " samples/s)"
      << (earlier.empty() ? ""
                          : ", " + std::to_string(earlier.size()) + " resumed from samples.csv")
      << "\n";
  out << "  varied:";
  for (const UncertainParameter& p : study.parameters) {
    const double k = p.unit.empty() ? 1.0 : unit_factor(p.unit, p.quantity);
    out << " " << p.path << " " << (p.distribution.mean_is_nominal ? "nominal +- " : "")
        << p.distribution.describe(k, p.unit) << ";";
  }
  if (study.aero_error)
    out << " aerodynamic error " << study.aero_error->describe(1.0, "") << " on each of C_X..C_n;";
  out << "\n  " << n - ok << " of " << n << " samples failed";
  for (const auto& [why, count] : failures) out << "; " << count << ": " << why;
  out << "\n\n  output                          mean        sd       min        1%        5%       "
         "50%       95%       99%       max   mean-3sd  mean+3sd   std.err\n";
  summary_csv
      << "output,unit,count,mean,sd,min,p1,p5,p50,p95,p99,max,minus_3sd,plus_3sd,standard_error\n";
  json << "{\n  \"study\": \"" << study.name << "\",\n  \"samples\": " << n
       << ",\n  \"failed\": " << n - ok << ",\n  \"seed\": " << study.seed
       << ",\n  \"outputs\": {\n";
  for (int k = 0; k < kMcOutputCount; ++k) {
    const McOutputInfo& info = mc_outputs()[k];
    const OutputStatistics s = output_statistics(out_values[static_cast<std::size_t>(k)]);
    const double f = info.factor;
    std::string label = std::string(info.label) + " [" + info.unit + "]";
    label.resize(std::max<std::size_t>(label.size(), 30), ' ');
    out << "  " << label;
    for (double v : {s.mean, s.sd, s.min, s.p1, s.p5, s.p50, s.p95, s.p99, s.max, s.mean - 3 * s.sd,
                     s.mean + 3 * s.sd, s.standard_error}) {
      out << fixed(std::abs(v * f) >= 1000 ? "%10.1f" : "%10.3f", v * f);
    }
    out << "\n";
    summary_csv << info.column << ',' << info.unit << ',' << s.count;
    json << "    \"" << info.column << "\": {";
    const char* names[] = {"mean", "sd",  "min", "p1",        "p5",       "p50",
                           "p95",  "p99", "max", "minus_3sd", "plus_3sd", "standard_error"};
    int i = 0;
    for (double v : {s.mean, s.sd, s.min, s.p1, s.p5, s.p50, s.p95, s.p99, s.max, s.mean - 3 * s.sd,
                     s.mean + 3 * s.sd, s.standard_error}) {
      summary_csv << ',' << format_number(v * f);
      json << (i ? ", " : "") << "\"" << names[i]
           << "\": " << (std::isfinite(v) ? format_number(v * f) : "null");
      ++i;
    }
    summary_csv << '\n';
    json << "}" << (k + 1 < kMcOutputCount ? "," : "") << "\n";
  }
  json << "  },\n  \"probabilities\": {\n";
  out << "\n  probability of meeting the requirements (failed samples count as not met; 95 % "
         "Wilson interval)\n";
  const struct {
    const char* name;
    long k;
  } probs[] = {{"apogee within the band", apogee_ok},
               {"static margin within the band over the ascent", margin_ok},
               {"rail-exit speed above the minimum", rail_ok},
               {"all requirements together", all_ok}};
  int pi = 0;
  const bool has_rail_minimum = req.min_rail_exit_speed.has_value();
  for (const auto& p : probs) {
    if (!has_rail_minimum && std::string(p.name).rfind("rail-exit", 0) == 0) {
      ++pi;
      continue;  // no minimum rail-exit speed configured (requirements.min_rail_exit_speed)
    }
    const Probability w = wilson_interval(p.k, n);
    std::string name = p.name;
    name.resize(48, ' ');
    out << "  " << name << fixed("%7.2f %%", 100 * w.estimate) << "  ["
        << fixed("%.2f", 100 * w.low) << ", " << fixed("%.2f", 100 * w.high) << "] %\n";
    json << "    \"" << p.name << "\": {\"estimate\": " << format_number(w.estimate)
         << ", \"low\": " << format_number(w.low) << ", \"high\": " << format_number(w.high) << "}"
         << (++pi < 4 ? "," : "") << "\n";
  }
  json << "  },\n  \"sensitivity\": {\n";
  out << "\n  what drives the spread (standardised rank regression coefficients; R^2 of the rank "
         "fit)\n";
  const int ranked[] = {kApogee,        kMaxSpeed,    kMaxAcceleration,
                        kRailExitSpeed, kApogeeSpeed, kMarginRailExit};
  int si = 0;
  for (int k : ranked) {
    const Sensitivity sens = rank_regression(in_values, out_values[static_cast<std::size_t>(k)]);
    json << "    \"" << mc_outputs()[k].column << "\": {";
    if (sens.srrc.empty()) {
      json << "}" << (++si < 6 ? "," : "") << "\n";
      continue;
    }
    std::vector<std::size_t> order(sens.srrc.size());
    std::iota(order.begin(), order.end(), 0);
    std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
      return std::abs(sens.srrc[a]) > std::abs(sens.srrc[b]);
    });
    std::string label = mc_outputs()[k].label;
    label.resize(28, ' ');
    out << "  " << label;
    for (std::size_t r = 0; r < std::min<std::size_t>(3, order.size()); ++r) {
      out << "  " << runner.input_names()[order[r]] << " " << fixed("%+.2f", sens.srrc[order[r]]);
    }
    out << "   (R^2 " << fixed("%.2f", sens.r2) << ")\n";
    for (std::size_t j = 0; j < order.size(); ++j) {
      json << (j ? ", " : "") << "\"" << runner.input_names()[j]
           << "\": " << format_number(sens.srrc[j]);
    }
    json << ", \"r2\": " << format_number(sens.r2) << "}" << (++si < 6 ? "," : "") << "\n";
  }
  json << "  }\n}\n";
  write_text_file(dir / "summary.csv", summary_csv.str());
  write_text_file(dir / "summary.json", json.str());
  write_text_file(dir / "config.resolved.yaml", resolved_config_yaml(design));
  // Dispersion ellipses of the apogee position: 1, 2, 3 sigma of the sample covariance.
  {
    const auto& x = out_values[kApogeeDownrange];
    const auto& y = out_values[kApogeeCrossrange];
    std::ostringstream e;
    e << "sigma,downrange_m,crossrange_m\n";
    if (x.size() > 2) {
      const double mx = std::accumulate(x.begin(), x.end(), 0.0) / static_cast<double>(x.size());
      const double my = std::accumulate(y.begin(), y.end(), 0.0) / static_cast<double>(y.size());
      Eigen::Matrix2d cov = Eigen::Matrix2d::Zero();
      for (std::size_t i = 0; i < x.size(); ++i) {
        const Eigen::Vector2d d(x[i] - mx, y[i] - my);
        cov += d * d.transpose();
      }
      cov /= static_cast<double>(x.size() - 1);
      Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> es(cov);
      for (int s = 1; s <= 3; ++s) {
        for (int i = 0; i <= 100; ++i) {
          const double a = 2 * kPi * i / 100.0;
          const Eigen::Vector2d p =
              es.eigenvectors() *
              Eigen::Vector2d(s * std::sqrt(std::max(es.eigenvalues()[0], 0.0)) * std::cos(a),
                              s * std::sqrt(std::max(es.eigenvalues()[1], 0.0)) * std::sin(a));
          e << s << ',' << format_number(mx + p.x()) << ',' << format_number(my + p.y()) << '\n';
        }
        e << '\n';
      }
    }
    write_text_file(dir / "ellipses.csv", e.str());
  }
  if (gnuplot_available()) {
    std::ostringstream gp;
    gp << "# Monte Carlo plots written by caliber from samples.csv; rerun with: gnuplot mc.gp\n"
          "set datafile separator ','\nset terminal pngcairo size 900,650 font ',10' "
          "noenhanced\nset grid\n"
          "set style fill solid 0.6\nset key off\n";
    const std::size_t first = 4 + runner.input_names().size();
    for (int k = 0; k < kMcOutputCount; ++k) {
      const OutputStatistics s = output_statistics(out_values[static_cast<std::size_t>(k)]);
      if (!(s.max > s.min)) continue;
      const double f = mc_outputs()[k].factor;
      const double width = (s.max - s.min) * f / 40.0;
      const std::size_t col = first + static_cast<std::size_t>(k);
      gp << "set output 'hist_" << mc_outputs()[k].column << ".png'\nset title '"
         << mc_outputs()[k].label << " (" << s.count << " samples)'\nset xlabel '"
         << mc_outputs()[k].label << " [" << mc_outputs()[k].unit
         << "]'\nset ylabel 'samples'\nbw = " << format_number(width)
         << "\nbin(x) = bw*floor(x/bw) + bw/2\n"
         << "plot 'samples.csv' skip 1 using (strcol(2) eq 'ok' ? bin($" << col
         << ") : NaN):(1.0) smooth frequency with boxes\n";
    }
    gp << "set output 'dispersion.png'\nset title 'apogee position with 1, 2 and 3 sigma "
          "ellipses'\n"
          "set xlabel 'downrange [m]'\nset ylabel 'cross-range [m]'\nset size ratio -1\n"
          "plot 'samples.csv' skip 1 using (strcol(2) eq 'ok' ? $"
       << first + kApogeeDownrange << " : NaN):" << first + kApogeeCrossrange
       << " with dots lc 'blue', 'ellipses.csv' skip 1 using 2:3 with lines lw 2 lc 'red'\n";
    write_text_file(dir / "mc.gp", gp.str());
    run_gnuplot(dir / "mc.gp");
  }
  out << "\nwrote " << dir.string() << "/samples.csv, summary.csv, summary.json"
      << (gnuplot_available() ? ", histograms and dispersion.png" : "") << "\n";
  return out.str();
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
  std::ostringstream out;
  out << "caliber mc --replay " << index << ": study " << ls.study.name << ", seed "
      << ls.study.seed << "\n  inputs:";
  for (std::size_t i = 0; i < inputs.size(); ++i) {
    out << " " << runner.input_names()[i] << " = "
        << format_number(inputs[i] * runner.input_factors()[i])
        << (runner.input_units()[i].empty() ? "" : " " + runner.input_units()[i]) << ";";
  }
  out << "\n";
  make_output_dir(dir);
  if (ls.study.model == FlightModel::rigid_body_6dof) {
    Flight6DOptions o = runner.options_6dof();
    o.record_trajectory = true;
    const Flight6DOutput f = fly_6dof(runner.vehicle_6dof(c, aero), o);
    out << format_table("6DOF flight of the sample", flight6d_rows(f.result));
    write_trajectory6d_csv(dir / ("replay_" + std::to_string(index) + ".csv"), f.trajectory);
  } else {
    Flight2DOptions o = runner.options_2dof();
    o.record_trajectory = true;
    const Flight2DOutput f = fly_2dof(runner.vehicle_2dof(c), o);
    out << format_table("2DOF flight of the sample", flight_rows(f.result));
    write_trajectory_csv(dir / ("replay_" + std::to_string(index) + ".csv"), f.trajectory);
  }
  write_text_file(dir / ("replay_" + std::to_string(index) + ".yaml"), resolved_config_yaml(c));
  out << "wrote " << (dir / ("replay_" + std::to_string(index) + ".csv")).string()
      << " and the sample's configuration\n";
  return out.str();
}

}  // namespace caliber
