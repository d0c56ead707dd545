#include "studies/design_report.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <tuple>

#include "lib/aero/aero_model.hpp"
#include "lib/aero/geometry.hpp"
#include "lib/core/errors.hpp"
#include "lib/core/progress.hpp"
#include "lib/core/units.hpp"
#include "lib/io/config_schema.hpp"
#include "sim/flight2d.hpp"
#include "sim/flight6d.hpp"
#include "studies/aero_study.hpp"
#include "studies/catalog_study.hpp"
#include "studies/design_study.hpp"
#include "studies/html_report.hpp"
#include "studies/mc_study.hpp"
#include "studies/output.hpp"
#include "studies/plot.hpp"
#include "studies/report_plots.hpp"

namespace caliber {
namespace {

namespace fs = std::filesystem;

const auto fixed = format_fixed;

std::string read_file(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

UncertainParameter parameter(const std::string& path, Distribution d) {
  return uncertain_parameter(path, d);
}

// A report built twice in step: Markdown with files beside it, HTML with everything inline.
class Report {
 public:
  Report(fs::path dir, std::string title)
      : dir_(std::move(dir)), title_(std::move(title)), html_(title_) {}
  void verdict(bool pass, const std::string& headline, const std::vector<std::string>& reasons) {
    md_ << "**" << (pass ? "PASS" : "FAIL") << ": " << headline << "**\n\n";
    for (const std::string& r : reasons) md_ << "- " << r << "\n";
    md_ << "\n";
    html_.verdict(pass, headline, reasons);
  }
  void heading(const std::string& h) {
    md_ << "\n## " << h << "\n\n";
    html_.heading(h);
  }
  void paragraph(const std::string& p) {
    md_ << p << "\n\n";
    html_.paragraph(p);
  }
  void table(const ReportTable& t) {
    md_ << markdown_table(t);
    html_.table(t);
  }
  void preformatted(const std::string& text, const std::string& summary) {
    md_ << "```text\n" << text << (text.empty() || text.back() == '\n' ? "" : "\n") << "```\n\n";
    html_.preformatted(text, summary);
  }
  void image(const fs::path& relative, const std::string& caption) {
    if (!fs::exists(dir_ / relative)) return;
    md_ << "![" << caption << "](" << relative.generic_string() << ")\n\n";
    html_.image(read_file(dir_ / relative), "image/png", caption);
  }
  void svg(const std::string& svg, const fs::path& relative, const std::string& caption) {
    write_text_file(dir_ / relative, svg);
    md_ << "![" << caption << "](" << relative.generic_string() << ")\n\n";
    html_.image(svg, "image/svg+xml", caption);
  }
  void write() {
    write_text_file(dir_ / "report.md", "# " + title_ + "\n" + md_.str());
    write_text_file(dir_ / "report.html", html_.str());
  }

 private:
  fs::path dir_;
  std::string title_;
  HtmlDocument html_;
  std::ostringstream md_;
};

}  // namespace

std::string base64(const std::string& bytes) {
  static const char* table = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  std::size_t i = 0;
  for (; i + 2 < bytes.size(); i += 3) {
    const unsigned v = (static_cast<unsigned char>(bytes[i]) << 16) |
                       (static_cast<unsigned char>(bytes[i + 1]) << 8) |
                       static_cast<unsigned char>(bytes[i + 2]);
    out += table[(v >> 18) & 63];
    out += table[(v >> 12) & 63];
    out += table[(v >> 6) & 63];
    out += table[v & 63];
  }
  if (i + 1 == bytes.size()) {
    const unsigned v = static_cast<unsigned char>(bytes[i]) << 16;
    out += table[(v >> 18) & 63];
    out += table[(v >> 12) & 63];
    out += "==";
  } else if (i + 2 == bytes.size()) {
    const unsigned v = (static_cast<unsigned char>(bytes[i]) << 16) |
                       (static_cast<unsigned char>(bytes[i + 1]) << 8);
    out += table[(v >> 18) & 63];
    out += table[(v >> 12) & 63];
    out += table[(v >> 6) & 63];
    out += '=';
  }
  return out;
}

MonteCarloConfig default_robustness_study(const Config& c) {
  // docs/models.md, Monte Carlo group 4, with the spreads taken relative to the framework's
  // nominal values so that they carry over to another design: impulse sd 5 %, thrust
  // U(-18 %, +17 %) (1400-2000 N about 1706 N), inertias 10 %. studies/mc_everything.yaml
  // is the same study as a file (test_monte_carlo holds them equal).
  MonteCarloConfig mc;
  mc.name = "everything";
  mc.samples = c.monte_carlo ? c.monte_carlo->samples : 20000;
  mc.seed = c.monte_carlo ? c.monte_carlo->seed : 4;
  const auto normal = [](double sd) {
    Distribution d{DistributionKind::normal, 0.0, sd, 0.0, 0.0};
    d.mean_is_nominal = true;
    return d;
  };
  mc.parameters.push_back(parameter("wind.speed", {DistributionKind::normal, 0.0, 2.3, 0.0, 0.0}));
  mc.parameters.push_back(
      parameter("wind.heading", {DistributionKind::uniform, 0.0, 2 * kPi, 0.0, 0.0}));
  mc.parameters.push_back(parameter("rocket.mass.empty", normal(0.11)));
  mc.parameters.push_back(parameter("rail.elevation", normal(deg_to_rad(0.66))));
  mc.parameters.push_back(parameter("rail.friction", normal(0.1)));
  const auto relative = [](double fraction) {
    Distribution d{DistributionKind::normal, 0.0, fraction, 0.0, 0.0};
    d.mean_is_nominal = true;
    d.sd_is_relative = true;
    return d;
  };
  const char* axes[3] = {"roll", "pitch", "yaw"};
  for (const char* state : {"loaded", "empty"}) {
    for (int k = 0; k < 3; ++k) {
      mc.parameters.push_back(
          parameter(std::string("rocket.mass.inertia.") + state + "." + axes[k], relative(0.1)));
    }
  }
  mc.parameters.push_back(parameter("rocket.mass.cg.loaded", normal(0.021)));
  mc.parameters.push_back(parameter("rocket.mass.cg.empty", normal(0.021)));
  mc.parameters.push_back(parameter("motor.total_impulse", relative(0.05)));
  Distribution thrust{DistributionKind::uniform, 1400.0 / 1706.0 - 1.0, 2000.0 / 1706.0 - 1.0, 0.0,
                      0.0};
  thrust.bounds_are_relative = true;
  mc.parameters.push_back(parameter("motor.thrust", thrust));
  mc.aero_error = Distribution{DistributionKind::uniform, -0.3, 0.3, 0.0, 0.0};
  return mc;
}

namespace {

// One point marked on the drawing: a circle with a cross, its label in a row above (row < 0)
// or below (row > 0) the body.
struct ProfileMark {
  double x = 0.0;  ///< [m] aft of the nose tip
  const char* color = "#000";
  std::string label;
  int row = 1;
};

std::string profile_svg(const Config& c, const SemiEmpiricalAero& aero,
                        const std::vector<ProfileMark>& marks) {
  const BodyGeometry& b = aero.body();
  const FinGeometry& f = aero.fins();
  double reach = b.radius;  // the farthest fin tip from the axis
  for (const FinGeometry& g : aero.fin_sets()) {
    reach = std::max(reach, b.radius_at(g.root_leading_edge + 0.5 * g.root_chord) + g.span);
  }
  const double w = 900, scale = (w - 60) / c.rocket.length;
  const double h = 2 * reach * scale + 110, y0 = h / 2;  // room for two label rows a side
  auto X = [&](double x) { return 30 + x * scale; };
  auto Y = [&](double r) { return y0 - r * scale; };
  std::ostringstream s;
  s << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << w << "\" height=\"" << h
    << "\" viewBox=\"0 0 " << w << " " << h
    << "\" font-family=\"sans-serif\" font-size=\"12\">\n<path fill=\"#dde6f0\" stroke=\"#234\" "
       "d=\"M";
  for (std::size_t i = 0; i < b.nose.x.size(); i += 20)
    s << " " << X(b.nose.x[i]) << "," << Y(b.nose.r[i]);
  // Upper outline along the sections, back along the lower one.
  std::vector<std::pair<double, double>> outline;
  for (std::size_t i = 0; i < b.sections.size(); ++i) {
    outline.push_back({b.section_start[i], 0.5 * b.sections[i].fore_diameter});
    outline.push_back(
        {b.section_start[i] + b.sections[i].length, 0.5 * b.sections[i].aft_diameter});
  }
  for (const auto& [x, r] : outline) s << " " << X(x) << "," << Y(r);
  for (auto it = outline.rbegin(); it != outline.rend(); ++it) {
    s << " " << X(it->first) << "," << Y(-it->second);
  }
  for (std::size_t i = b.nose.x.size(); i-- > 0;) {
    if (i % 20 == 0) s << " " << X(b.nose.x[i]) << "," << Y(-b.nose.r[i]);
  }
  s << " Z\"/>\n";
  // Every fin set, its planform traced along the span (trapezoids and ellipses alike).
  for (const FinGeometry& g : aero.fin_sets()) {
    const double x0 = g.root_leading_edge, r = b.radius_at(x0 + 0.5 * g.root_chord);
    for (double side : {1.0, -1.0}) {
      s << "<polygon fill=\"#9fb8d0\" stroke=\"#234\" points=\"";
      constexpr int kStations = 24;
      for (int k = 0; k <= kStations; ++k) {
        const double y = g.span * k / kStations;
        s << X(x0 + g.leading_edge(y)) << "," << Y(side * (r + y)) << " ";
      }
      for (int k = kStations; k >= 0; --k) {
        const double y = g.span * k / kStations;
        s << X(x0 + g.leading_edge(y) + g.chord(y)) << "," << Y(side * (r + y)) << " ";
      }
      s << "\"/>\n";
    }
  }
  // The rail guides on the top of the body.
  if (const RailGuidesConfig* g = c.rocket.guides()) {
    const double stand = std::max(
        0.004, c.rocket.launch_lug ? 0.5 * g->diameter.value_or(0.0) : g->height.value_or(0.0));
    for (double x : c.rocket.rail_buttons ? std::vector<double>{g->fore, g->aft}
                                          : std::vector<double>{g->fore}) {
      const double len = c.rocket.launch_lug ? g->aft - g->fore : 0.01;
      s << "<rect fill=\"#456\" x=\"" << X(x) << "\" y=\"" << Y(b.radius_at(x) + stand)
        << "\" width=\"" << len * scale << "\" height=\"" << stand * scale << "\"/>\n";
    }
  }
  for (const ProfileMark& m : marks) {
    const double x = X(m.x);
    // Labels centred on their mark, kept inside the drawing (about 6 px per character).
    const double half = 3.2 * static_cast<double>(m.label.size());
    const double tx = std::clamp(x, half + 4, w - half - 4);
    const double ty = m.row < 0 ? y0 - b.radius * scale - 8 - 15 * (-m.row - 1)
                                : y0 + b.radius * scale + 18 + 15 * (m.row - 1);
    s << "<circle cx=\"" << x << "\" cy=\"" << y0 << "\" r=\"7\" fill=\"none\" stroke=\"" << m.color
      << "\" stroke-width=\"2\"/><line x1=\"" << x << "\" y1=\"" << y0 - 7 << "\" x2=\"" << x
      << "\" y2=\"" << y0 + 7 << "\" stroke=\"" << m.color << "\"/><line x1=\"" << x - 7
      << "\" y1=\"" << y0 << "\" x2=\"" << x + 7 << "\" y2=\"" << y0 << "\" stroke=\"" << m.color
      << "\"/><text x=\"" << tx << "\" y=\"" << ty << "\" text-anchor=\"middle\" fill=\"" << m.color
      << "\">" << m.label << "</text>\n";
  }
  const Display d(c.units);
  const auto len = [&](double x) { return d.number("%.3f", x, Quantity::length); };
  const std::string u(d.unit(Quantity::length));
  // SI keeps the lengths as given (the shortest exact text).
  s << "<text x=\"30\" y=\"" << h - 8 << "\">length " << d.given(c.rocket.length, Quantity::length)
    << " " << u << ", diameter " << d.given(c.rocket.diameter, Quantity::length) << " " << u << ", "
    << f.count << " fins: root " << len(f.root_chord) << ", tip " << len(f.tip_chord) << ", span "
    << len(f.span) << " " << u << "</text>\n</svg>\n";
  return s.str();
}

}  // namespace

std::string rocket_profile_svg(const Config& c) {
  const SemiEmpiricalAero aero = aero_model(c);
  const double loaded = c.mass_model().loaded().cg, empty = c.mass_model().empty().cg;
  const double xcp = aero.x_cp(0.0, 0.3);
  const Display disp(c.units);
  const auto at = [&](double x) { return disp.with_unit("%.3f", x, Quantity::length); };
  return profile_svg(c, aero,
                     {{loaded, "#c00", "CG loaded " + at(loaded), -2},
                      {empty, "#e70", "CG empty " + at(empty), -1},
                      {xcp, "#06a", "CP " + at(xcp) + " (Mach 0.3)", 1}});
}

std::string rocket_profile_svg(const Config& c, double liftoff_mach, double burnout_mach) {
  const SemiEmpiricalAero aero = aero_model(c);
  const double loaded = c.mass_model().loaded().cg, empty = c.mass_model().empty().cg;
  const double cp0 = aero.x_cp(0.0, liftoff_mach), cp1 = aero.x_cp(0.0, burnout_mach);
  const double d = c.rocket.diameter;
  const Display disp(c.units);
  const auto at = [&](double x) { return disp.with_unit("%.3f", x, Quantity::length); };
  return profile_svg(c, aero,
                     {{loaded, "#c00", "CG lift-off " + at(loaded), -2},
                      {empty, "#e70", "CG burnout " + at(empty), -1},
                      {cp0, "#06a",
                       "CP lift-off " + at(cp0) + " (Mach " + fixed("%.2f", liftoff_mach) +
                           "): margin " + fixed("%.2f", (cp0 - loaded) / d) + " cal",
                       1},
                      {cp1, "#609",
                       "CP burnout " + at(cp1) + " (Mach " + fixed("%.2f", burnout_mach) +
                           "): margin " + fixed("%.2f", (cp1 - empty) / d) + " cal",
                       2}});
}

namespace {

// The 6DOF flight of the design and the 2DOF beside it.
struct DesignFlights {
  Flight6DOutput six;
  Flight2DOutput two;
  std::string error;  ///< why the 6DOF (or 2DOF) flight failed; empty when both flew
};

DesignFlights fly_design(const Config& design) {
  DesignFlights fl;
  try {
    Flight6DOptions o = Flight6DOptions::from_config(design.simulation);
    o.integrator.method = Integrator::dopri;
    o.integrator.tolerance = 1e-7;
    o.integrator.output_interval = 0.05;
    o.record_trajectory = true;
    fl.six = fly_6dof(RigidBodyVehicle::from_config(design), o);
    fl.two = fly_2dof(design, true);
  } catch (const SimulationError& e) {
    fl.error = e.what();
  }
  return fl;
}

// The flight plots: the requirement bands drawn where a plot shows a required quantity (the
// apogee band on the trajectory, the static-margin band over time).
std::string flight_script(const RequirementsConfig& r) {
  // No upper limit (requirements.static_margin_max absent): gnuplot draws no line for NaN.
  const std::string sm0 = format_number(r.static_margin_min),
                    sm1 = r.static_margin_max ? format_number(*r.static_margin_max) : "NaN";
  const std::string a0 = format_number(r.apogee - r.apogee_tolerance),
                    a1 = format_number(r.apogee + r.apogee_tolerance);
  const std::string band =
      gnuplot_string(r.static_margin_max ? "required " + sm0 + " to " + sm1 + " cal"
                                         : "required at least " + sm0 + " cal");
  const std::string margin = "'trajectory_6dof.csv' skip 1 using 1:($20 == 1 ? NaN : $19)";
  return "# 6DOF flight plots written by caliber; rerun with: gnuplot flight.gp\n"
         "set datafile separator ','\nset terminal pngcairo size 1100,800 font ',10' "
         "noenhanced\nset grid\n"
         "set output 'flight.png'\nset multiplot layout 2,2 title '6DOF flight of the design'\n"
         "set xlabel 'downrange [m]'\nset ylabel 'altitude [m]'\n"
         "plot 'trajectory_6dof.csv' skip 1 using 2:4 with lines title '6DOF', "
         "'trajectory_2dof.csv' skip 1 using 2:3 with lines dt 2 title '2DOF', " +
         a0 + " with lines lc 'red' dt 3 title 'apogee band', " + a1 +
         " with lines lc 'red' dt 3 notitle\n"
         "set xlabel 'time [s]'\nset ylabel 'static margin after rail exit [cal]'\n"
         "plot " +
         margin + " with lines notitle, " + sm0 + " with lines lc 'red' dt 2 title " + band + ", " +
         sm1 +
         " with lines lc 'red' dt 2 notitle\n"
         "set ylabel 'alpha, beta after rail exit [deg]'\nplot 'trajectory_6dof.csv' skip 1 "
         "using 1:($20 == 1 ? NaN : $15) with lines "
         "title 'alpha', '' skip 1 using 1:($20 == 1 ? NaN : $16) with lines title 'beta'\n"
         "set ylabel 'Mach'\nplot 'trajectory_6dof.csv' skip 1 using 1:17 with lines "
         "notitle\nunset multiplot\n"
         "set terminal pngcairo size 900,450 font ',10' noenhanced\n"
         "set output 'static_margin.png'\n"
         "set title 'static margin of the 6DOF flight after rail exit, the required band shaded'\n"
         "set xlabel 'time [s]'\nset ylabel 'static margin [cal]'\n"
         "plot 'trajectory_6dof.csv' skip 1 using 1:(" +
         sm0 + "):(" + sm1 + ") with filledcurves fc 'web-green' fs transparent solid 0.2 title " +
         band + ", " + margin + " with lines lw 2 lc 'blue' title 'static margin'\n";
}

// Writes the trajectories and, with gnuplot, the flight plots.
void write_design_flights(const DesignFlights& fl, const RequirementsConfig& r,
                          const fs::path& dir) {
  if (!fl.error.empty()) return;
  write_trajectory6d_csv(dir / "trajectory_6dof.csv", fl.six.trajectory);
  write_trajectory_csv(dir / "trajectory_2dof.csv", fl.two.trajectory);
  if (gnuplot_available()) {
    write_text_file(dir / "flight.gp", flight_script(r));
    run_gnuplot(dir / "flight.gp");
  }
}

// The 6DOF flight's Mach at rail exit and at burnout (0 when the trajectory is empty).
std::pair<double, double> liftoff_burnout_mach(const Flight6DOutput& six) {
  double liftoff = 0.0, burnout = 0.0, nearest = INFINITY;
  bool off_rail = false;
  for (const Trajectory6DSample& p : six.trajectory) {
    if (!off_rail && !p.on_rail) {
      liftoff = p.mach;
      off_rail = true;
    }
    const double dt = std::abs(p.time - six.result.flight.burnout_time);
    if (dt < nearest) {
      nearest = dt;
      burnout = p.mach;
    }
  }
  return {liftoff, burnout};
}

}  // namespace

MonteCarloConfig design_job_study(const Config& loaded, const Config& design) {
  // The team's own uncertainty model when the file has one (what the max-probability
  // objective optimizes against, and what `caliber mc` flies); else the framework's.
  if (loaded.monte_carlo &&
      (!loaded.monte_carlo->parameters.empty() || loaded.monte_carlo->aero_error)) {
    return *loaded.monte_carlo;
  }
  MonteCarloConfig study = default_robustness_study(design);
  if (loaded.monte_carlo) {
    study.samples = loaded.monte_carlo->samples;
    study.seed = loaded.monte_carlo->seed;
  }
  return study;
}

ReportTable robust_comparison_table(const RobustComparison& r, const Display& d) {
  ReportTable t;
  t.id = "robust-comparison";
  const std::string name = r.chance ? "chance-constrained design" : "robust design";
  t.header = {"", "nominal optimum", name};
  if (r.chance) t.header.push_back("required (optimization.chance_constraints)");
  const auto percent = [](const Probability& p) {
    return fixed("%.1f %%", 100 * p.estimate) + " [" + fixed("%.1f", 100 * p.low) + ", " +
           fixed("%.1f", 100 * p.high) + "]";
  };
  const auto row = [&](std::vector<std::string> cells) {
    cells.resize(t.header.size());
    t.rows.push_back(std::move(cells));
  };
  const auto variable = [&](const std::string& what, Quantity q, const char* format, double nominal,
                            double robust) {
    row({what + " [" + std::string(d.unit(q)) + "]", d.number(format, nominal, q),
         d.number(format, robust, q)});
  };
  variable("total impulse", Quantity::impulse, "%.1f", r.nominal.point.impulse,
           r.robust.point.impulse);
  variable("empty mass", Quantity::mass, "%.3f", r.nominal.point.empty_mass,
           r.robust.point.empty_mass);
  variable("fin size D", Quantity::length, d.si() ? "%.4f" : "%.3f", r.nominal.point.fin_size,
           r.robust.point.fin_size);
  if (r.elevation_free()) {
    variable("rail elevation", Quantity::angle, "%.2f", r.nominal.point.elevation,
             r.robust.point.elevation);
  }
  variable("nominal apogee (2DOF)", Quantity::length, "%.1f", r.nominal.nominal_apogee,
           r.robust.nominal_apogee);
  const std::size_t nr = r.requirement_names.size();
  const auto level = [&](std::size_t i) -> std::string {
    for (const ChanceConstraint& k : r.levels) {
      if (k.index == i) return ">= " + fixed("%.1f %%", 100 * k.level);
    }
    return r.chance && i < nr && !r.all_bounded() ? "at the nominal point" : "";
  };
  for (std::size_t i = 0; i <= nr; ++i) {
    const std::string req = i < nr ? r.requirement_names[i] : "all requirements together";
    row({"P(" + req + "), in the loop (2DOF, " + std::to_string(r.loop_study.samples) +
             " common samples)",
         percent(i < nr ? r.nominal.in_loop.of(i) : r.nominal.in_loop.all()),
         percent(i < nr ? r.robust.in_loop.of(i) : r.robust.in_loop.all()), level(i)});
  }
  for (std::size_t i = 0; i <= nr && i < r.robust.fresh.probabilities.size(); ++i) {
    const std::string req = i < nr ? r.requirement_names[i] : "all requirements together";
    row({"P(" + req + "), fresh 6DOF Monte Carlo (" + std::to_string(r.fresh_study.samples) +
             " samples, seed " + std::to_string(r.fresh_study.seed) + ")",
         percent(r.nominal.fresh.probabilities[i].probability),
         percent(r.robust.fresh.probabilities[i].probability), level(i)});
  }
  if (r.refinement) {
    row({"P(all requirements together), 6DOF in the loop (" +
             std::to_string(r.refine_study.samples) + " common samples, optimization.refine)",
         "", percent(r.refinement->estimate.all())});
  }
  t.caption =
      "95 % Wilson intervals; failed samples count as not met. In the loop: the common samples "
      "the search used (optimistic by its selection on them); fresh: another seed, the 6DOF.";
  if (r.chance) {
    for (const ChanceVerdict& v : chance_verdicts(r))
      t.caption += " " + v.name + ": " + v.text() + ".";
  }
  return t;
}

std::string design_verdict(const DesignJob& job) {
  std::string text = job.verdict.summary;
  if (!job.feasible) {
    text +=
        " No design within the bounds meets every requirement: the report shows the design "
        "that violates them least, and what would make one feasible.";
  }
  for (const std::string& line : job.verdict.failures()) text += "\n  FAIL " + line;
  return text;
}

std::string design_checks_table(const Verdict& verdict) {
  std::ostringstream checks;
  checks << "stage          check                                              value     "
            "  limit  result  where\n";
  for (const VerdictCheck& k : verdict.checks) {
    std::string stage = k.stage, name = k.requirement;
    stage.resize(std::max<std::size_t>(stage.size(), 14), ' ');
    name.resize(std::max<std::size_t>(name.size(), 50), ' ');
    checks << stage << " " << name << fixed("%10.3f", k.value) << fixed("%10.3f", k.limit) << "  "
           << (k.pass ? "pass  " : "FAIL  ") << (k.counted ? "" : "(info) ") << k.where << "\n";
  }
  return checks.str();
}

std::string design_timing_text(const DesignJob& job) {
  std::ostringstream timing;
  double total = 0.0;
  for (const auto& [name, t] : job.stages) total += t;
  for (const auto& [name, t] : job.stages) {
    std::string n = name;
    n.resize(40, ' ');
    timing << n << fixed("%8.2f s", t) << fixed("  %5.1f %%", 100 * t / total) << "\n";
  }
  timing << "total                                   " << fixed("%8.2f s", total) << "\n";
  return timing.str();
}

void write_design_report(const DesignJob& job, const fs::path& dir) {
  Report report(dir, "caliber design report: " + job.name);
  // The verdict box: every check must agree (optimize/verdict.hpp), with each failed check and
  // the report's own reasons (failed requirements, bounds reached, the Monte Carlo) below it.
  std::vector<std::string> reasons = job.verdict.failures();
  for (std::string& r : design_verdict_reasons(job)) reasons.push_back(std::move(r));
  report.verdict(job.verdict.meets_every_requirement,
                 job.verdict.summary +
                     (job.feasible ? std::string()
                                   : " No design within the bounds meets every requirement: the "
                                     "report shows the design that violates them least, and "
                                     "what would make one feasible."),
                 reasons);
  report.heading("Requirements");
  report.table(requirements_table(job));
  if (job.mc.samples > 0) report.table(mc_probability_table(job.mc, Display(job.design.units)));
  report.heading("Design");
  if (job.liftoff_mach > 0.0) {
    report.svg(rocket_profile_svg(job.design, job.liftoff_mach, job.burnout_mach), "profile.svg",
               "side view with the CG loaded (at ignition) and empty (at burnout) and the CP "
               "(alpha 0) at the 6DOF flight's rail-exit and burnout Mach; the margins drawn take "
               "those CGs, the requirement table's take the CG of each instant (at rail exit "
               "the motor has already burned a little)");
  } else {
    report.svg(rocket_profile_svg(job.design), "profile.svg",
               "side view with the CG (loaded, empty) and the CP at Mach 0.3");
  }
  report.table(design_variables_table(job));
  report.preformatted(job.optimize_text, "optimizer output");
  if (!job.catalog_text.empty()) {
    report.heading("Motor selection from the catalog");
    report.preformatted(job.catalog_text, "the ranked catalog motors");
  }
  report.heading("Requirement map");
  report.image("derive/requirement_map.png",
               "apogee over total impulse x empty mass, the band in red");
  report.preformatted(job.derive_text, "requirement derivation output");
  report.heading("6DOF flight and the 2DOF beside it");
  if (!job.flight_error.empty()) {
    report.paragraph("The 6DOF flight of the design failed: " + job.flight_error);
  } else {
    report.table(
        flight_comparison_table(job.flight_2dof, job.flight_6dof, Display(job.design.units)));
    report.image("flight/static_margin.png",
                 "static margin over the 6DOF flight after rail exit, the required band shaded");
    report.image("flight/flight.png",
                 "6DOF trajectory (apogee band dotted), static margin (band dashed), angles of "
                 "attack and Mach over the flight");
    if (!job.trajectory_6dof.empty()) {
      report.svg(trajectory_svg(job.trajectory_6dof), "trajectory.svg",
                 "6DOF trajectory of the ascent: altitude over downrange and the ground track "
                 "(cross-range over downrange, same scale on both axes), the launch point and the "
                 "apogee marked");
    }
  }
  report.heading("Static margin and fin sizing");
  report.image("fins/margin_alpha_mach.png",
               "static margin over angle of attack and Mach, loaded and empty CG");
  report.image("fins/margin_wind_rail_exit.png",
               "static margin at rail exit over cross wind and rail-exit speed");
  report.image("fins/margin_fin_size.png", "static margin over the ascent against fin size");
  report.preformatted(job.fins_text, "fin-sizing study output");
  report.heading("Monte Carlo robustness check");
  if (job.mc.samples > 0) {
    std::string failed =
        std::to_string(job.mc.failed) + " of " + std::to_string(job.mc.samples) + " samples failed";
    for (const auto& [why, count] : job.mc.failures)
      failed += "; " + std::to_string(count) + ": " + why;
    report.paragraph(failed + ".");
    report.table(mc_statistics_table(job.mc, Display(job.design.units)));
  }
  report.image("mc/dispersion.png", "apogee positions with 1, 2 and 3 sigma ellipses");
  if (job.mc.landing) {
    const std::optional<double> radius = job.design.requirements.landing_radius;
    report.svg(landing_svg(job.mc.landing_points, *job.mc.landing, radius), "landing.svg",
               "Monte Carlo landing points with the 1, 2 and 3 sigma ellipses of their fitted "
               "normal distribution (39.3, 86.5 and 98.9 % of it), the launch site and the mean "
               "landing point" +
                   (radius ? std::string(", and the required landing radius about the site")
                           : std::string()));
  }
  for (int k = 0; k < kMcOutputCount; ++k) {
    const McOutputInfo& o = mc_outputs()[k];
    const Histogram& h = job.mc.histograms[static_cast<std::size_t>(k)];
    report.image(fs::path("mc") / (std::string("hist_") + o.column + ".png"),
                 std::string(o.label) + " histogram: " + histogram_caption(h) +
                     (h.band.empty() ? "" : "; the requirement in red"));
  }
  report.preformatted(job.mc_text, "Monte Carlo output");
  if (job.robust) {
    const RobustComparison& r = *job.robust;
    report.heading(r.chance ? "Chance-constrained design against the nominal optimum"
                            : "Robust design against the nominal optimum");
    report.paragraph(
        std::string(r.chance ? "The chance-constrained design minimises the objective subject to "
                               "optimization.chance_constraints"
                             : "The robust design maximises P(every requirement)") +
        " under " + r.study_source + "; the report's other sections are of it.");
    report.table(robust_comparison_table(r, Display(job.design.units)));
    report.svg(robust_apogee_histogram_svg(r, job.design.requirements), "robust_apogee.svg",
               "apogee in the two fresh 6DOF Monte Carlos (common bins, failed samples "
               "excluded), the requirement band in red");
  }
  report.heading("Run");
  report.paragraph(
      "Every table above is also in the CSV files beside this report, with the gnuplot scripts "
      "that drew the plots; the resolved configuration is config.resolved.yaml and the design "
      "design.yaml." +
      std::string(job.design.units == UnitSystem::si
                      ? ""
                      : " The tables and texts of this report are in imperial units; the CSV "
                        "files, design.yaml and the plots' axes are in SI, each with its unit."));
  report.table(timing_table(job));
  report.write();
}

DesignJobResult run_design_job(const ConfigSource& source, const std::vector<Override>& overrides,
                               const fs::path& dir, int threads) {
  using clock = std::chrono::steady_clock;
  make_output_dir(dir);
  Config c = source.load(overrides);
  DesignJob job;
  job.name = c.name;
  // Progress on a terminal (stderr, quiet when piped): one line per stage, with the stage's
  // steps and ETA where it counts them, ended with the time it took.
  const int stages = c.motor_spec.catalog ? 6 : 5;
  auto timed = [&](const std::string& name, const std::string& unit, auto&& f) {
    const int at = static_cast<int>(job.stages.size()) + 1;
    ProgressLine line(
        "caliber design: stage " + std::to_string(at) + "/" + std::to_string(stages) + " " + name,
        unit, 0);
    const auto t0 = clock::now();
    auto r = f(line.fn());
    const double seconds = std::chrono::duration<double>(clock::now() - t0).count();
    job.stages.push_back({name, seconds});
    line.finish();
    return r;
  };
  if (c.motor_spec.catalog) {
    // A commercial motor to choose: the rest of the job runs on the best one, as it is.
    const CatalogStudy catalog =
        timed("motor selection from the catalog", "optimizations", [&](const ProgressFn& progress) {
          return run_catalog_study(c, threads, dir / "catalog", progress);
        });
    job.catalog_text = format_catalog_text(catalog, Display(c.units));
    if (!catalog.best()) {
      DesignJobResult none;
      none.text = "caliber design: " + job.name + "\n" + job.catalog_text;
      return none;
    }
    c = with_catalog_motor(c, catalog.best()->motor);
  }
  const OptimizeOutcome optimized =
      timed("optimization and 6DOF verification", "",
            [&](const ProgressFn&) { return run_optimize_study(c, true, true, dir / "optimize"); });
  job.feasible = optimized.feasible;
  const OptimizeStudy& opt = optimized.study;
  job.optimize_text = optimized.text;
  job.evaluation = optimized.study.evaluation;
  // objective max-probability: the job goes on with the robust design (design.yaml), so its
  // evaluation and the verdict's 2DOF and 6DOF checks are of that design, not of the nominal
  // optimum the search started from.
  std::optional<DesignEvaluation> robust_two;
  std::optional<SixDofCheck> robust_six;
  if (opt.robust) {
    job.robust = opt.robust;
    robust_two = DesignProblem(c).evaluate(opt.robust->robust.point);
    job.evaluation = *robust_two;
    robust_six = check_with_6dof(opt.design);
  }
  // The requirement map, with the chosen design marked on it.
  const DesignPoint& chosen = job.evaluation.point;
  const MapMark mark{chosen.impulse, chosen.empty_mass,
                     "design: " + fixed("%.0f", chosen.impulse) + " N s, " +
                         fixed("%.2f", chosen.empty_mass) + " kg"};
  job.derive_text =
      timed("requirement derivation (2DOF map)", "points", [&](const ProgressFn& progress) {
        return run_derive_study(c, 15, 15, dir / "derive", {mark}, progress);
      });
  job.free_names = optimized.study.free_names;
  job.at_bounds = optimized.study.at_bounds;
  job.design = load_config_file((dir / "optimize" / "design.yaml").string());
  write_text_file(dir / "design.yaml", read_file(dir / "optimize" / "design.yaml"));
  write_text_file(dir / "config.resolved.yaml", resolved_config_yaml(c));
  const DesignFlights flights = timed("6DOF flight of the design", "", [&](const ProgressFn&) {
    DesignFlights fl = fly_design(job.design);
    write_design_flights(fl, job.design.requirements, dir / "flight");
    return fl;
  });
  job.flight_error = flights.error;
  job.flight_2dof = flights.two.result;
  job.flight_6dof = flights.six.result;
  job.trajectory_6dof = flights.six.trajectory;
  if (flights.error.empty())
    std::tie(job.liftoff_mach, job.burnout_mach) = liftoff_burnout_mach(flights.six);
  job.fins_text = timed("fin-sizing study", "", [&](const ProgressFn&) {
    return run_fin_sizing(
               ConfigSource{resolved_config_yaml(job.design), "design.yaml", dir.string()}, {},
               dir / "fins")
        .text;
  });
  const MonteCarloConfig study = design_job_study(c, job.design);
  McRunSettings settings;
  settings.threads = threads;
  // A study's nominal changes (e.g. no wind) apply to the design it flies, as in `caliber mc`.
  Config mc_design = job.design;
  if (!study.nominal.empty()) {
    std::vector<Override> changes;
    for (const auto& [path, value] : study.nominal) changes.push_back({path, value});
    mc_design = ConfigSource::file((dir / "optimize" / "design.yaml").string()).load(changes);
  }
  McRun mc = timed("Monte Carlo robustness check", "samples", [&](const ProgressFn& progress) {
    settings.report = progress;
    return run_monte_carlo_run(mc_design, study, settings, dir / "mc");
  });
  job.mc_text = std::move(mc.text);
  job.mc = std::move(mc.summary);
  // The verdict: the 2DOF optimum, the 6DOF check of the same design and the Monte Carlo's
  // probability of meeting every requirement together (its last row; a failed sample does not).
  MonteCarloOutcome outcome;
  outcome.samples = job.mc.samples;
  for (const RequirementProbability& p : job.mc.probabilities) {
    if (p.name == "all requirements together") {
      outcome.met = p.met;
      outcome.low = p.probability.low;
      outcome.high = p.probability.high;
    }
  }
  const Display display(c.units);
  job.verdict =
      robust_two ? make_verdict(DesignProblem(c), *robust_two, robust_six, outcome, display)
                 : make_verdict(DesignProblem(c), opt.two, opt.verification.six, outcome, display);
  // Chance constraints are requirements the user set on the probability: each must be met in
  // the loop and by the whole fresh 6DOF interval ("not shown" fails the verdict too).
  if (job.robust && job.robust->chance) {
    for (const ChanceVerdict& k : chance_verdicts(*job.robust)) job.verdict.add(k.check());
  }
  write_design_report(job, dir);
  DesignJobResult result;
  result.meets_requirements = job.verdict.meets_every_requirement;
  result.text = "caliber design: " + job.name + "\n" + design_verdict(job) + "\n\n" +
                (job.catalog_text.empty() ? "" : job.catalog_text + "\n") + job.optimize_text +
                "\n" + design_timing_text(job) + "wrote " + (dir / "report.html").string() +
                " and " + (dir / "report.md").string() + "\n";
  return result;
}

}  // namespace caliber
