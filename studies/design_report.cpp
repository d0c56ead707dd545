#include "studies/design_report.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "lib/aero/aero_model.hpp"
#include "lib/aero/geometry.hpp"
#include "lib/core/errors.hpp"
#include "lib/core/units.hpp"
#include "lib/io/config_schema.hpp"
#include "sim/flight2d.hpp"
#include "sim/flight6d.hpp"
#include "studies/aero_study.hpp"
#include "studies/catalog_study.hpp"
#include "studies/design_study.hpp"
#include "studies/mc_study.hpp"
#include "studies/output.hpp"
#include "studies/plot.hpp"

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

std::string html_escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '<')
      out += "&lt;";
    else if (c == '>')
      out += "&gt;";
    else if (c == '&')
      out += "&amp;";
    else
      out += c;
  }
  return out;
}

UncertainParameter parameter(const std::string& path, Distribution d) {
  return uncertain_parameter(path, d);
}

// A report built twice in step: Markdown with files beside it, HTML with everything inline.
class Report {
 public:
  explicit Report(fs::path dir) : dir_(std::move(dir)) {}
  void heading(const std::string& h) {
    md_ << "\n## " << h << "\n\n";
    html_ << "<h2>" << html_escape(h) << "</h2>\n";
  }
  void paragraph(const std::string& p) {
    md_ << p << "\n\n";
    html_ << "<p>" << html_escape(p) << "</p>\n";
  }
  void preformatted(const std::string& text) {
    md_ << "```text\n" << text << (text.empty() || text.back() == '\n' ? "" : "\n") << "```\n\n";
    html_ << "<pre>" << html_escape(text) << "</pre>\n";
  }
  void image(const fs::path& relative, const std::string& caption) {
    if (!fs::exists(dir_ / relative)) return;
    md_ << "![" << caption << "](" << relative.generic_string() << ")\n\n";
    html_ << "<figure><img alt=\"" << html_escape(caption) << "\" src=\"data:image/png;base64,"
          << base64(read_file(dir_ / relative)) << "\"><figcaption>" << html_escape(caption)
          << "</figcaption></figure>\n";
  }
  void svg(const std::string& svg, const fs::path& relative, const std::string& caption) {
    write_text_file(dir_ / relative, svg);
    md_ << "![" << caption << "](" << relative.generic_string() << ")\n\n";
    html_ << "<figure>" << svg << "<figcaption>" << html_escape(caption)
          << "</figcaption></figure>\n";
  }
  void write(const std::string& title) {
    write_text_file(dir_ / "report.md", "# " + title + "\n" + md_.str());
    write_text_file(
        dir_ / "report.html",
        "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>" +
            html_escape(title) +
            "</title><style>body{font-family:sans-serif;max-width:1100px;margin:2em auto;padding:0 "
            "1em;}"
            "pre{background:#f4f4f4;padding:0.8em;overflow-x:auto;font-size:12px;}"
            "img{max-width:100%;}figure{margin:1em 0;}figcaption{color:#555;font-size:13px;}"
            "</style></head><body>\n<h1>" +
            html_escape(title) + "</h1>\n" + html_.str() + "</body></html>\n");
  }

 private:
  fs::path dir_;
  std::ostringstream md_, html_;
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
  // U(-18 %, +17 %) (1400-2000 N about 1706 N), inertias 10 %.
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
  mc.parameters.push_back(parameter("motor.total_impulse", normal(0.05 * c.motor.total_impulse())));
  const double t = c.motor.average_thrust();
  mc.parameters.push_back(parameter("motor.thrust", {DistributionKind::uniform, t * 1400.0 / 1706.0,
                                                     t * 2000.0 / 1706.0, 0.0, 0.0}));
  mc.aero_error = Distribution{DistributionKind::uniform, -0.3, 0.3, 0.0, 0.0};
  return mc;
}

std::string rocket_profile_svg(const Config& c) {
  const SemiEmpiricalAero aero = aero_model(c);
  const BodyGeometry& b = aero.body();
  const FinGeometry& f = aero.fins();
  const double w = 900, scale = (w - 60) / c.rocket.length;
  const double h = 2 * (b.radius + f.span) * scale + 90, y0 = h / 2;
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
  for (double side : {1.0, -1.0}) {
    const double x0 = f.root_leading_edge, r = b.radius_at(x0 + 0.5 * f.root_chord);
    s << "<polygon fill=\"#9fb8d0\" stroke=\"#234\" points=\"" << X(x0) << "," << Y(side * r) << " "
      << X(x0 + f.sweep_length) << "," << Y(side * (r + f.span)) << " "
      << X(x0 + f.sweep_length + f.tip_chord) << "," << Y(side * (r + f.span)) << " "
      << X(x0 + f.root_chord) << "," << Y(side * r) << "\"/>\n";
  }
  auto marker = [&](double x, const char* color, const std::string& label, double dy) {
    s << "<circle cx=\"" << X(x) << "\" cy=\"" << y0 << "\" r=\"7\" fill=\"none\" stroke=\""
      << color << "\" stroke-width=\"2\"/><line x1=\"" << X(x) << "\" y1=\"" << y0 - 7 << "\" x2=\""
      << X(x) << "\" y2=\"" << y0 + 7 << "\" stroke=\"" << color << "\"/><line x1=\"" << X(x) - 7
      << "\" y1=\"" << y0 << "\" x2=\"" << X(x) + 7 << "\" y2=\"" << y0 << "\" stroke=\"" << color
      << "\"/><text x=\"" << X(x) - 30 << "\" y=\"" << y0 + dy << "\" fill=\"" << color << "\">"
      << label << "</text>\n";
  };
  marker(c.mass_model().loaded().cg, "#c00",
         "CG loaded " + fixed("%.3f", c.mass_model().loaded().cg) + " m", -b.radius * scale - 22);
  marker(c.mass_model().empty().cg, "#e70",
         "CG empty " + fixed("%.3f", c.mass_model().empty().cg) + " m", -b.radius * scale - 8);
  const double xcp = aero.x_cp(0.0, 0.3);
  marker(xcp, "#06a", "CP " + fixed("%.3f", xcp) + " m (Mach 0.3)", b.radius * scale + 20);
  s << "<text x=\"30\" y=\"" << h - 8 << "\">length " << c.rocket.length << " m, diameter "
    << c.rocket.diameter << " m, " << f.count << " fins: root " << fixed("%.3f", f.root_chord)
    << ", tip " << fixed("%.3f", f.tip_chord) << ", span " << fixed("%.3f", f.span)
    << " m</text>\n</svg>\n";
  return s.str();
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

const char* const kFlightScript =
    "# 6DOF flight plots written by caliber; rerun with: gnuplot flight.gp\n"
    "set datafile separator ','\nset terminal pngcairo size 1100,800 font ',10' "
    "noenhanced\nset grid\n"
    "set output 'flight.png'\nset multiplot layout 2,2 title '6DOF flight of the "
    "design'\n"
    "set xlabel 'downrange [m]'\nset ylabel 'altitude [m]'\n"
    "plot 'trajectory_6dof.csv' skip 1 using 2:4 with lines title '6DOF', "
    "'trajectory_2dof.csv' skip 1 using 2:3 with lines dt 2 title '2DOF'\n"
    "set xlabel 'time [s]'\nset ylabel 'static margin after rail exit [cal]'\n"
    "plot 'trajectory_6dof.csv' skip 1 using 1:($20 == 1 ? NaN : $19) with lines "
    "notitle\n"
    "set ylabel 'alpha, beta after rail exit [deg]'\nplot 'trajectory_6dof.csv' skip 1 "
    "using 1:($20 == 1 ? NaN : $15) with lines "
    "title 'alpha', '' skip 1 using 1:($20 == 1 ? NaN : $16) with lines title 'beta'\n"
    "set ylabel 'Mach'\nplot 'trajectory_6dof.csv' skip 1 using 1:17 with lines "
    "notitle\nunset multiplot\n";

// Writes the trajectories and, with gnuplot, the flight plot.
void write_design_flights(const DesignFlights& fl, const fs::path& dir) {
  if (!fl.error.empty()) return;
  write_trajectory6d_csv(dir / "trajectory_6dof.csv", fl.six.trajectory);
  write_trajectory_csv(dir / "trajectory_2dof.csv", fl.two.trajectory);
  if (gnuplot_available()) {
    write_text_file(dir / "flight.gp", kFlightScript);
    run_gnuplot(dir / "flight.gp");
  }
}

}  // namespace

std::string format_flight_comparison(const FlightResult& a, const Flight6DResult& six) {
  const FlightResult& b = six.flight;
  std::ostringstream cmp;
  cmp << "quantity                    2DOF        6DOF\n";
  const struct {
    const char* name;
    double x, y;
  } rows[] = {{"apogee [m]", a.apogee, b.apogee},
              {"time to apogee [s]", a.apogee_time, b.apogee_time},
              {"downrange at apogee [m]", a.apogee_downrange, b.apogee_downrange},
              {"max speed [m/s]", a.max_speed, b.max_speed},
              {"max Mach", a.max_mach, b.max_mach},
              {"max acceleration [m/s^2]", a.max_acceleration, b.max_acceleration},
              {"rail-exit speed [m/s]", a.rail_exit_speed, b.rail_exit_speed},
              {"speed at apogee [m/s]", a.apogee_speed, b.apogee_speed},
              {"SM at rail exit [cal]", a.static_margin_rail_exit, b.static_margin_rail_exit},
              {"SM at burnout [cal]", a.static_margin_burnout, b.static_margin_burnout}};
  for (const auto& r : rows) {
    std::string n = r.name;
    n.resize(26, ' ');
    cmp << n << fixed("%10.3f", r.x) << "  " << fixed("%10.3f", r.y) << "\n";
  }
  cmp << "cross-range at apogee [m]       -      " << fixed("%10.3f", six.apogee_crossrange) << "\n"
      << "max angle of attack [deg]       -      " << fixed("%10.3f", rad_to_deg(six.max_alpha))
      << "\n";
  return cmp.str();
}

MonteCarloConfig design_job_study(const Config& loaded, const Config& design) {
  MonteCarloConfig study = default_robustness_study(design);
  if (loaded.monte_carlo) {
    study.samples = loaded.monte_carlo->samples;
    study.seed = loaded.monte_carlo->seed;
  }
  return study;
}

std::string design_verdict(const DesignJob& job) {
  return job.feasible
             ? "The design meets every requirement in the nominal 2DOF and 6DOF checks."
             : "No design within the bounds meets every requirement: the report shows the design "
               "that violates them least, and by how much.";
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
  Report report(dir);
  report.paragraph(design_verdict(job));
  report.heading("Design");
  report.svg(rocket_profile_svg(job.design), "profile.svg",
             "side view with the CG (loaded, empty) and the CP at Mach 0.3");
  report.preformatted(job.optimize_text);
  if (!job.catalog_text.empty()) {
    report.heading("Motor selection from the catalog");
    report.preformatted(job.catalog_text);
  }
  report.heading("Requirement map");
  report.image("derive/requirement_map.png",
               "apogee over total impulse x empty mass, the band in red");
  report.preformatted(job.derive_text);
  report.heading("6DOF flight and the 2DOF beside it");
  if (!job.flight_error.empty()) {
    report.paragraph("The 6DOF flight of the design failed: " + job.flight_error);
  } else {
    report.preformatted(format_flight_comparison(job.flight_2dof, job.flight_6dof));
    report.image("flight/flight.png",
                 "6DOF trajectory, static margin, angles of attack and Mach over the flight");
  }
  report.heading("Static margin and fin sizing");
  report.image("fins/margin_alpha_mach.png",
               "static margin over angle of attack and Mach, loaded and empty CG");
  report.image("fins/margin_wind_rail_exit.png",
               "static margin at rail exit over cross wind and rail-exit speed");
  report.image("fins/margin_fin_size.png", "static margin over the ascent against fin size");
  report.preformatted(job.fins_text);
  report.heading("Monte Carlo robustness check");
  report.preformatted(job.mc_text);
  report.image("mc/dispersion.png", "apogee positions with 1, 2 and 3 sigma ellipses");
  for (const McOutputInfo& o : mc_outputs()) {
    report.image(fs::path("mc") / (std::string("hist_") + o.column + ".png"),
                 std::string(o.label) + " histogram");
  }
  report.heading("Run");
  report.paragraph(
      "Every table above is also in the CSV files beside this report, with the gnuplot scripts "
      "that drew the "
      "plots; the resolved configuration is config.resolved.yaml and the design design.yaml.");
  report.preformatted(design_timing_text(job));
  report.write("caliber design report: " + job.name);
}

DesignJobResult run_design_job(const ConfigSource& source, const std::vector<Override>& overrides,
                               const fs::path& dir, int threads) {
  using clock = std::chrono::steady_clock;
  make_output_dir(dir);
  Config c = source.load(overrides);
  DesignJob job;
  job.name = c.name;
  auto timed = [&](const std::string& name, auto&& f) {
    const auto t0 = clock::now();
    auto r = f();
    job.stages.push_back({name, std::chrono::duration<double>(clock::now() - t0).count()});
    return r;
  };
  if (c.motor_spec.catalog) {
    // A commercial motor to choose: the rest of the job runs on the best one, as it is.
    const CatalogStudy catalog = timed("motor selection from the catalog", [&] {
      return run_catalog_study(c, threads, dir / "catalog");
    });
    job.catalog_text = format_catalog_text(catalog);
    if (!catalog.best()) {
      DesignJobResult none;
      none.text = "caliber design: " + job.name + "\n" + job.catalog_text;
      return none;
    }
    c = with_catalog_motor(c, catalog.best()->motor);
  }
  job.derive_text = timed("requirement derivation (2DOF map)",
                          [&] { return run_derive_study(c, 15, 15, dir / "derive"); });
  const OptimizeOutcome optimized = timed("optimization and 6DOF verification", [&] {
    return run_optimize_study(c, true, true, dir / "optimize");
  });
  job.feasible = optimized.feasible;
  job.optimize_text = optimized.text;
  job.design = load_config_file((dir / "optimize" / "design.yaml").string());
  write_text_file(dir / "design.yaml", read_file(dir / "optimize" / "design.yaml"));
  write_text_file(dir / "config.resolved.yaml", resolved_config_yaml(c));
  const DesignFlights flights = timed("6DOF flight of the design", [&] {
    DesignFlights fl = fly_design(job.design);
    write_design_flights(fl, dir / "flight");
    return fl;
  });
  job.flight_error = flights.error;
  job.flight_2dof = flights.two.result;
  job.flight_6dof = flights.six.result;
  job.fins_text = timed("fin-sizing study", [&] {
    return run_fin_sizing(
               ConfigSource{resolved_config_yaml(job.design), "design.yaml", dir.string()}, {},
               dir / "fins")
        .text;
  });
  const MonteCarloConfig study = design_job_study(c, job.design);
  McRunSettings settings;
  settings.threads = threads;
  job.mc_text = timed("Monte Carlo robustness check",
                      [&] { return run_monte_carlo(job.design, study, settings, dir / "mc"); });
  write_design_report(job, dir);
  DesignJobResult result;
  result.meets_requirements = job.feasible;
  result.text = "caliber design: " + job.name + "\n" + design_verdict(job) + "\n\n" +
                (job.catalog_text.empty() ? "" : job.catalog_text + "\n") + job.optimize_text +
                "\n" + design_timing_text(job) + "wrote " + (dir / "report.html").string() +
                " and " + (dir / "report.md").string() + "\n";
  return result;
}

}  // namespace caliber
