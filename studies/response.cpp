#include "studies/response.hpp"

#include <cmath>
#include <cstdio>
#include <sstream>

#include "lib/core/units.hpp"
#include "lib/environment/wind.hpp"
#include "lib/io/csv.hpp"
#include "studies/output.hpp"
#include "studies/plot.hpp"

namespace caliber {

ResponseMetrics response_metrics(const std::vector<double>& t, const std::vector<double>& x) {
  ResponseMetrics m;
  const std::size_t n = x.size();
  if (n < 4) return m;
  const std::size_t tail = std::max<std::size_t>(1, n / 20);
  double final_value = 0.0;
  for (std::size_t i = n - tail; i < n; ++i) final_value += x[i];
  final_value /= static_cast<double>(tail);
  double deviation = 0.0;
  for (double v : x) deviation = std::max(deviation, std::abs(v - final_value));
  m.amplitude = deviation;
  const double band = 0.05 * deviation;
  std::size_t last_out = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (std::abs(x[i] - final_value) > band) last_out = i;
  }
  m.settling_time = last_out >= n - tail ? NAN : t[std::min(last_out + 1, n - 1)];
  std::vector<double> crossings;
  // Zero crossings while the response is still outside the settling band (after it, the
  // residue is too small to time reliably).
  for (std::size_t i = 1; i <= last_out && i < n; ++i) {
    const double a = x[i - 1] - final_value, b = x[i] - final_value;
    if ((a < 0.0) != (b < 0.0)) crossings.push_back(t[i - 1] + (t[i] - t[i - 1]) * a / (a - b));
  }
  if (crossings.size() < 2) {
    m.damped_frequency = NAN;
  } else {
    const double half_period =
        (crossings.back() - crossings.front()) / static_cast<double>(crossings.size() - 1);
    m.damped_frequency = kPi / half_period;
  }
  return m;
}

std::string ResponseRun::file() const {
  return case_name + (damping ? "_damped" : "_undamped") + ".csv";
}

ResponseStudy compute_response_study(const Config& c) {
  struct Case {
    const char* name;
    double alpha_deg, beta_deg, wind;
  };
  const Case cases[] = {
      {"case1_alpha8", 8, 0, 0}, {"case2_alpha8_beta8", 8, 8, 0}, {"case3_wind10", 0, 0, 10}};
  RigidBodyVehicle base = RigidBodyVehicle::from_config(c);
  base.launch.gravity = 0.0;
  const MassState burnout = base.mass.empty();
  base.mass = MassModel::linear({burnout, burnout});  // burnout state, constant
  Flight6DOptions o = Flight6DOptions::from_config(c.simulation);
  o.integrator.max_time = 20.0;
  o.integrator.output_interval = 0.01;
  o.record_trajectory = true;
  o.tumble_alpha = kPi;  // a free-flight study reports what happens
  ResponseStudy study;
  study.design = c.name;
  study.altitude = c.site.altitude;
  study.mass = burnout.mass;
  study.cg = burnout.cg;
  study.pitch_inertia = burnout.inertia.y();
  for (const Case& cs : cases) {
    study.cases.push_back(cs.name);
    for (bool damping : {true, false}) {
      RigidBodyVehicle v = base;
      v.damping = damping;
      v.wind = cs.wind > 0.0 ? std::make_shared<const ConstantWind>(cs.wind, kPi / 2) : nullptr;
      FreeFlightStart start;
      start.speed = 100.0;
      start.alpha = deg_to_rad(cs.alpha_deg);
      start.beta = deg_to_rad(cs.beta_deg);
      ResponseRun run;
      run.case_name = cs.name;
      run.damping = damping;
      run.trajectory = fly_6dof_free(v, o, start).trajectory;
      std::vector<double> t, a, b;
      for (const auto& s : run.trajectory) {
        t.push_back(s.time);
        a.push_back(s.alpha);
        b.push_back(s.beta);
      }
      const ResponseMetrics ma = response_metrics(t, a), mb = response_metrics(t, b);
      run.metrics = ma.amplitude >= mb.amplitude ? ma : mb;
      run.metrics.signal = ma.amplitude >= mb.amplitude ? "alpha" : "beta";
      study.runs.push_back(std::move(run));
    }
  }
  return study;
}

std::string format_response_text(const ResponseStudy& s, const Display& d) {
  // In SI as the stream prints the numbers (%g), in another system to 5 digits.
  const auto v = [&](double x, Quantity q) { return d.with_unit(d.si() ? "%g" : "%.5g", x, q); };
  std::ostringstream out;
  out << "caliber response: " << s.design << ", free flight at " << v(100.0, Quantity::speed)
      << ", no gravity, " << v(s.altitude, Quantity::length) << ", mass "
      << v(s.mass, Quantity::mass) << ", CG " << v(s.cg, Quantity::length) << ", Iy "
      << v(s.pitch_inertia, Quantity::inertia) << ", 20 s\n"
      << "  case                  damping  signal  amplitude [deg]  settling [s]  omega_d [rad/s]  "
         "f_d [Hz]\n";
  for (const ResponseRun& r : s.runs) {
    const ResponseMetrics& m = r.metrics;
    char line[200];
    std::snprintf(line, sizeof line, "  %-21s %-8s %-7s %15.3f  %12s  %15.3f  %8.3f\n",
                  r.case_name.c_str(), r.damping ? "on" : "off", m.signal.c_str(),
                  rad_to_deg(m.amplitude),
                  std::isnan(m.settling_time)
                      ? "> 20"
                      : format_number(std::round(m.settling_time * 100) / 100).c_str(),
                  m.damped_frequency, m.damped_frequency / (2 * kPi));
    out << line;
  }
  return out.str();
}

std::string response_run_csv(const ResponseRun& r) {
  CsvWriter csv;
  csv.header({"time_s", "alpha_deg", "beta_deg", "theta_deg", "psi_deg", "phi_deg", "p_degps",
              "q_degps", "r_degps"});
  for (const auto& s : r.trajectory) {
    csv.numbers({s.time, rad_to_deg(s.alpha), rad_to_deg(s.beta), rad_to_deg(s.theta),
                 rad_to_deg(s.psi), rad_to_deg(s.phi), rad_to_deg(s.rates.x()),
                 rad_to_deg(s.rates.y()), rad_to_deg(s.rates.z())})
        .end_row();
  }
  return csv.take();
}

std::string response_summary_csv(const ResponseStudy& s) {
  CsvWriter csv;
  csv.header({"case", "damping", "signal", "amplitude_deg", "settling_time_s",
              "damped_frequency_radps", "damped_frequency_hz"});
  for (const ResponseRun& r : s.runs) {
    const ResponseMetrics& m = r.metrics;
    csv.text(r.case_name)
        .text(r.damping ? "on" : "off")
        .text(m.signal)
        .numbers({rad_to_deg(m.amplitude), m.settling_time, m.damped_frequency,
                  m.damped_frequency / (2 * kPi)})
        .end_row();
  }
  return csv.take();
}

std::string response_gnuplot_script(const ResponseStudy& s) {
  std::ostringstream gp;
  gp << "# Aerodynamic response plots written by caliber; rerun with: gnuplot response.gp\n"
        "set datafile separator ','\nset terminal pngcairo size 1400,1000 font ',9' "
        "noenhanced\nset grid\n";
  const char* labels[] = {"alpha [deg]", "beta [deg]", "theta [deg]", "psi [deg]",
                          "phi [deg]",   "p [deg/s]",  "q [deg/s]",   "r [deg/s]"};
  for (const std::string& name : s.cases) {
    gp << "set output " << gnuplot_string(name + ".png") << "\nset multiplot layout 4,2 title "
       << gnuplot_string(name + ": damping on (solid) and off (dashed)") << "\n";
    for (int k = 0; k < 8; ++k) {
      gp << "set ylabel '" << labels[k] << "'\nset xlabel 'time [s]'\nplot "
         << gnuplot_string(name + "_damped.csv") << " skip 1 using 1:" << k + 2
         << " with lines lw 1.5 notitle, " << gnuplot_string(name + "_undamped.csv")
         << " skip 1 using 1:" << k + 2 << " with lines dt 2 notitle\n";
    }
    gp << "unset multiplot\n";
  }
  return gp.str();
}

std::string run_response_study(const Config& c, const std::filesystem::path& dir) {
  make_output_dir(dir);
  const ResponseStudy study = compute_response_study(c);
  for (const ResponseRun& r : study.runs) write_text_file(dir / r.file(), response_run_csv(r));
  write_text_file(dir / "response_summary.csv", response_summary_csv(study));
  write_text_file(dir / "config.resolved.yaml", resolved_config_yaml(c));
  bool plotted = false;
  if (gnuplot_available()) {
    write_text_file(dir / "response.gp", response_gnuplot_script(study));
    plotted = run_gnuplot(dir / "response.gp");
  }
  return format_response_text(study, Display(c.units)) + "wrote " + dir.string() +
         "/response_summary.csv, one CSV per run" + (plotted ? " and a PNG per case" : "") + "\n";
}

}  // namespace caliber
