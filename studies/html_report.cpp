#include "studies/html_report.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "lib/core/numbers.hpp"
#include "lib/core/units.hpp"
#include "studies/output.hpp"

namespace caliber {
namespace {

// Widths: the body is at most 960 px with 16 px padding, so a 1000 px window shows it whole;
// tables and terminal text scroll inside their own boxes instead of widening the page.
const char* const kStyle =
    "*{box-sizing:border-box}"
    "body{font-family:sans-serif;font-size:15px;line-height:1.4;color:#222;max-width:960px;"
    "margin:1em auto;padding:0 16px}"
    "h1{font-size:24px;margin:0.4em 0}h2{font-size:19px;margin-top:1.6em;"
    "border-bottom:1px solid #ccc}"
    ".verdict{border-left:10px solid;border-radius:4px;padding:0.6em 1em;margin:1em 0}"
    ".verdict.pass{border-color:#1a7f37;background:#e6f4ea}"
    ".verdict.fail{border-color:#c62828;background:#fdecea}"
    ".verdict .headline{font-size:18px;font-weight:bold;margin:0.2em 0}"
    ".verdict ul{margin:0.4em 0;padding-left:1.4em}"
    ".scroll{overflow-x:auto;max-width:100%}"
    "table{border-collapse:collapse;margin:0.6em 0;font-size:14px}"
    "th,td{padding:3px 10px;border-bottom:1px solid #ddd;text-align:right;"
    "overflow-wrap:break-word}th{white-space:nowrap}"
    "th:first-child,td:first-child{text-align:left}th{background:#f0f0f0}"
    "tr.pass td:last-child{background:#d7f0dd;color:#0b5a23;font-weight:bold}"
    "tr.fail td{background:#fde0de}tr.fail td:last-child{color:#a01010;font-weight:bold}"
    "caption{caption-side:bottom;text-align:left;color:#555;font-size:13px;padding-top:4px}"
    "pre{background:#f4f4f4;padding:0.8em;overflow-x:auto;max-width:100%;font-size:12px;"
    "white-space:pre}"
    "details{margin:0.6em 0}summary{cursor:pointer;color:#345}"
    "img{max-width:100%;height:auto;display:block}"
    "figure{margin:1em 0}figcaption{color:#555;font-size:13px}";

const auto fixed = format_fixed;

// A value and its unit, joined by a no-break space (U+00A0) so that a narrow column does not
// put the unit on a line of its own.
std::string with_unit(double v, const std::string& unit, const char* format = "%.3f") {
  return fixed(format, v) + (unit.empty() ? "" : "\u00a0" + unit);
}

}  // namespace

std::string html_escape(std::string_view s) {
  std::string out;
  out.reserve(s.size());
  for (char c : s) {
    switch (c) {
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '&':
        out += "&amp;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

std::string html_table(const ReportTable& t) {
  std::string s = "<div class=\"scroll\"><table";
  if (!t.id.empty()) s += " id=\"" + html_escape(t.id) + "\"";
  s += ">";
  if (!t.caption.empty()) s += "<caption>" + html_escape(t.caption) + "</caption>";
  s += "<thead><tr>";
  for (const std::string& h : t.header) s += "<th>" + html_escape(h) + "</th>";
  s += "</tr></thead>\n<tbody>\n";
  for (std::size_t i = 0; i < t.rows.size(); ++i) {
    s += "<tr";
    if (i < t.row_classes.size() && !t.row_classes[i].empty())
      s += " class=\"" + html_escape(t.row_classes[i]) + "\"";
    s += ">";
    for (const std::string& c : t.rows[i]) s += "<td>" + html_escape(c) + "</td>";
    s += "</tr>\n";
  }
  return s + "</tbody></table></div>\n";
}

std::string markdown_table(const ReportTable& t) {
  const auto cell = [](const std::string& c) {
    std::string out;
    for (char ch : c) {
      if (ch == '|') out += '\\';
      out += (ch == '\n') ? ' ' : ch;
    }
    return out;
  };
  std::ostringstream s;
  s << "|";
  for (const std::string& h : t.header) s << " " << cell(h) << " |";
  s << "\n|";
  for (std::size_t i = 0; i < t.header.size(); ++i) s << (i == 0 ? " :--- |" : " ---: |");
  s << "\n";
  for (const auto& row : t.rows) {
    s << "|";
    for (const std::string& c : row) s << " " << cell(c) << " |";
    s << "\n";
  }
  if (!t.caption.empty()) s << "\n*" << cell(t.caption) << "*\n";
  s << "\n";
  return s.str();
}

void HtmlDocument::verdict(bool pass, const std::string& headline,
                           const std::vector<std::string>& reasons) {
  body_ += std::string("<div id=\"verdict\" class=\"verdict ") + (pass ? "pass" : "fail") +
           "\"><p class=\"headline\">" + (pass ? "PASS: " : "FAIL: ") + html_escape(headline) +
           "</p>";
  if (!reasons.empty()) {
    body_ += "<ul>";
    for (const std::string& r : reasons) body_ += "<li>" + html_escape(r) + "</li>";
    body_ += "</ul>";
  }
  body_ += "</div>\n";
}

void HtmlDocument::heading(const std::string& text) {
  body_ += "<h2>" + html_escape(text) + "</h2>\n";
}

void HtmlDocument::paragraph(const std::string& text) {
  body_ += "<p>" + html_escape(text) + "</p>\n";
}

void HtmlDocument::table(const ReportTable& t) { body_ += html_table(t); }

void HtmlDocument::preformatted(const std::string& text, const std::string& summary) {
  body_ += "<details><summary>" + html_escape(summary) + "</summary><pre>" + html_escape(text) +
           "</pre></details>\n";
}

void HtmlDocument::image(const std::string& bytes, const std::string& mime,
                         const std::string& caption) {
  body_ += "<figure><img alt=\"" + html_escape(caption) + "\" src=\"data:" + mime + ";base64," +
           base64(bytes) + "\"><figcaption>" + html_escape(caption) + "</figcaption></figure>\n";
}

std::string HtmlDocument::str() const {
  return "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">"
         "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\"><title>" +
         html_escape(title_) + "</title><style>" + kStyle + "</style></head><body>\n<h1>" +
         html_escape(title_) + "</h1>\n" + body_ + "</body></html>\n";
}

std::vector<std::string> design_verdict_reasons(const DesignJob& job) {
  std::vector<std::string> reasons;
  if (!job.flight_error.empty())
    reasons.push_back("The 6DOF flight of the design failed: " + job.flight_error);
  // The failed checks themselves head the list (Verdict::failures); here what they mean.
  long counted = 0, passed = 0;
  for (const VerdictCheck& k : job.verdict.checks) {
    if (!k.counted) continue;
    ++counted;
    passed += k.pass;
  }
  if (counted > 0 && passed == counted) {
    reasons.push_back("All " + std::to_string(passed) +
                      " checks pass: the 2DOF optimum, the 6DOF flight of the same design and "
                      "the Monte Carlo agree.");
  } else if (counted > 0) {
    reasons.push_back(std::to_string(counted - passed) + " of " + std::to_string(counted) +
                      " checks fail (the table below lists every check by stage).");
  }
  if (job.flight_error.empty() && job.flight_6dof.flight.apogee != 0.0) {
    const RequirementsConfig& r = job.design.requirements;
    const double miss = job.flight_6dof.flight.apogee - r.apogee;
    const Display d(job.design.units);
    const auto len = [&](const char* format, double x) {
      return d.with_unit(format, x, Quantity::length);
    };
    reasons.push_back("6DOF apogee " + len("%.1f", job.flight_6dof.flight.apogee) + ", " +
                      len("%+.1f", miss) + " from the " + len("%.1f", r.apogee) +
                      " target (band +- " + len("%.1f", r.apogee_tolerance) + "): " +
                      (std::abs(miss) <= r.apogee_tolerance ? "inside" : "OUTSIDE") + " the band.");
  }
  if (!job.at_bounds.empty()) {
    std::string b = "The search reached its bounds:";
    for (const std::string& n : job.at_bounds) b += " " + n + ";";
    reasons.push_back(b + " widening them may let the design do better.");
  }
  const auto all_row = std::find_if(
      job.mc.probabilities.begin(), job.mc.probabilities.end(),
      [](const RequirementProbability& p) { return p.name == "all requirements together"; });
  if (job.mc.samples > 0 && all_row != job.mc.probabilities.end()) {
    // (a landing row, when a landing radius is required, follows "all requirements together")
    const RequirementProbability& all = *all_row;
    reasons.push_back("Monte Carlo robustness check: " + all.name + " in " +
                      fixed("%.1f", 100 * all.probability.estimate) + " % of " +
                      std::to_string(job.mc.samples) + " samples (95 % interval " +
                      fixed("%.1f", 100 * all.probability.low) + " to " +
                      fixed("%.1f", 100 * all.probability.high) + " %); " +
                      std::to_string(job.mc.failed) + " samples failed.");
  }
  return reasons;
}

ReportTable requirements_table(const DesignJob& job) {
  ReportTable t;
  t.id = "requirements";
  t.header = {"check", "requirement", "value", "where", "result"};
  t.caption =
      "every check that ran (optimize/verdict.hpp): the 2DOF optimum, the 6DOF flight of the same "
      "design, the Monte Carlo; the design meets the requirements only if all pass";
  for (const VerdictCheck& k : job.verdict.checks) {
    if (!k.counted) continue;  // information, not a requirement
    t.rows.push_back(
        {k.stage, k.requirement, with_unit(k.value, k.unit), k.where, k.pass ? "pass" : "FAIL"});
    t.row_classes.push_back(k.pass ? "pass" : "fail");
  }
  return t;
}

ReportTable design_variables_table(const DesignJob& job) {
  const DesignEvaluation& e = job.evaluation;
  const FinConfig& fins = job.design.rocket.fins;
  const auto note = [&](const std::string& name) {
    if (std::find(job.free_names.begin(), job.free_names.end(), name) == job.free_names.end())
      return std::string("fixed");
    for (const std::string& b : job.at_bounds) {
      if (b.rfind(name + " ", 0) == 0) return "free, " + b.substr(name.size() + 1);
    }
    return std::string("free");
  };
  const Display d(job.design.units);
  using Q = Quantity;
  const auto row = [&](const char* name, const char* format, double x, Q q, std::string how) {
    return std::vector<std::string>{name, d.number(format, x, q), std::string(d.unit(q)),
                                    std::move(how)};
  };
  ReportTable t;
  t.id = "design-variables";
  t.header = {"quantity", "value", "unit", "optimizer"};
  t.rows = {row("total impulse", "%.1f", e.point.impulse, Q::impulse, note("impulse")),
            row("average thrust", "%.1f", e.thrust, Q::force, "from the motor"),
            row("burn time", "%.3f", e.burn_time, Q::time, "from the motor"),
            row("propellant mass", "%.3f", e.propellant_mass, Q::mass, "from the motor"),
            row("empty mass", "%.3f", e.point.empty_mass, Q::mass, note("empty_mass")),
            row("lift-off mass", "%.3f", e.liftoff_mass, Q::mass, "empty + propellant"),
            row("fin size D", "%.4f", e.point.fin_size, Q::length, note("fin_size")),
            row("fin root chord", "%.4f", fins.root_chord, Q::length, "from D"),
            row("fin tip chord", "%.4f", fins.tip_chord, Q::length, "from D"),
            row("fin span", "%.4f", fins.span, Q::length, "from D"),
            row("fin sweep length", "%.4f", fins.sweep_length, Q::length, "from D"),
            {"fin count", std::to_string(fins.count), "", "fixed"}};
  if (job.design.optimization.elevation) {
    t.rows.push_back(row("rail elevation", "%.2f",
                         e.point.elevation > 0.0 ? e.point.elevation : job.design.rail.elevation,
                         Q::angle, note("elevation")));
  }
  return t;
}

ReportTable flight_comparison_table(const FlightResult& a, const Flight6DResult& six,
                                    const Display& d) {
  const FlightResult& b = six.flight;
  ReportTable t;
  t.id = "flight-comparison";
  t.header = {"quantity", "2DOF", "6DOF", "6DOF - 2DOF"};
  using Q = Quantity;
  const struct {
    const char* name;
    Q q;
    double x, y;
  } rows[] = {{"apogee", Q::length, a.apogee, b.apogee},
              {"time to apogee", Q::time, a.apogee_time, b.apogee_time},
              {"downrange at apogee", Q::length, a.apogee_downrange, b.apogee_downrange},
              {"max speed", Q::speed, a.max_speed, b.max_speed},
              {"max Mach", Q::dimensionless, a.max_mach, b.max_mach},
              {"max acceleration", Q::acceleration, a.max_acceleration, b.max_acceleration},
              {"rail-exit speed", Q::speed, a.rail_exit_speed, b.rail_exit_speed},
              {"speed at apogee", Q::speed, a.apogee_speed, b.apogee_speed},
              {"static margin at rail exit [cal]", Q::dimensionless, a.static_margin_rail_exit,
               b.static_margin_rail_exit},
              {"static margin at burnout [cal]", Q::dimensionless, a.static_margin_burnout,
               b.static_margin_burnout}};
  // "apogee [ft]": the unit in the row's name.
  const auto name = [&](const char* n, Q q) {
    std::string s(n);
    return d.unit(q).empty() ? s : s.append(" [").append(d.unit(q)).append("]");
  };
  for (const auto& r : rows) {
    const double x = d.value(r.x, r.q), y = d.value(r.y, r.q);
    t.rows.push_back(
        {name(r.name, r.q), fixed("%.3f", x), fixed("%.3f", y), fixed("%+.3f", y - x)});
  }
  t.rows.push_back({name("cross-range at apogee", Q::length), "-",
                    d.number("%.3f", six.apogee_crossrange, Q::length), "-"});
  t.rows.push_back(
      {"max angle of attack [deg]", "-", fixed("%.3f", rad_to_deg(six.max_alpha)), "-"});
  return t;
}

ReportTable mc_probability_table(const McSummary& m, const Display& display) {
  ReportTable t;
  t.id = "mc-probabilities";
  t.header = {"requirement", "met in", "probability", "95 % Wilson interval"};
  t.caption = "Monte Carlo robustness check, " + std::to_string(m.samples) +
              " samples: failed samples count as not met";
  for (const RequirementProbability& p : m.probabilities) {
    t.rows.push_back({shown_name(p, display),
                      std::to_string(p.met) + " of " + std::to_string(m.samples),
                      fixed("%.2f %%", 100 * p.probability.estimate),
                      fixed("%.2f", 100 * p.probability.low) + " to " +
                          fixed("%.2f %%", 100 * p.probability.high)});
  }
  return t;
}

ReportTable mc_statistics_table(const McSummary& m, const Display& display) {
  ReportTable t;
  t.id = "mc-statistics";
  t.header = {"output", "unit", "mean", "sd", "min", "1 %", "50 %", "99 %", "max"};
  t.caption = "over the " + std::to_string(m.samples - m.failed) + " successful samples";
  for (int k = 0; k < kMcOutputCount; ++k) {
    const McOutputInfo& info = mc_outputs()[k];
    const OutputStatistics& s = m.statistics[static_cast<std::size_t>(k)];
    std::vector<std::string> row{info.label, mc_output_unit(info, display)};
    for (double v : {s.mean, s.sd, s.min, s.p1, s.p50, s.p99, s.max}) {
      v = display.value(v, mc_output_quantity(info));
      row.push_back(fixed(std::abs(v) >= 1000 ? "%.1f" : "%.3f", v));
    }
    t.rows.push_back(std::move(row));
  }
  return t;
}

ReportTable timing_table(const DesignJob& job) {
  ReportTable t;
  t.id = "timings";
  t.header = {"stage", "time [s]", "share"};
  double total = 0.0;
  for (const auto& [name, s] : job.stages) total += s;
  for (const auto& [name, s] : job.stages) {
    t.rows.push_back({name, fixed("%.2f", s), fixed("%.1f %%", 100 * s / total)});
  }
  t.rows.push_back({"total", fixed("%.2f", total), "100.0 %"});
  return t;
}

}  // namespace caliber
