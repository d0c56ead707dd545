#include "studies/sweep.hpp"

#include <cmath>
#include <sstream>

#include "lib/core/errors.hpp"
#include "lib/core/progress.hpp"
#include "lib/io/csv.hpp"
#include "sim/flight2d.hpp"
#include "studies/output.hpp"
#include "studies/plot.hpp"

namespace caliber {
namespace {

struct NumberWithUnit {
  double value;
  std::string unit;
};

// "80 deg", "80deg", "0.3": the longest leading part that is a number (read by the one number
// parser), the rest the unit, which the configuration checks when the value is set.
NumberWithUnit split_number(const std::string& text, const std::string& what) {
  const std::string_view s = trim_blanks(text);
  for (std::size_t n = s.size(); n > 0; --n) {
    if (const auto v = try_parse_number(s.substr(0, n))) {
      return {*v, std::string(trim_blanks(s.substr(n)))};
    }
  }
  throw InputError(what + ": expected a number with an optional unit, got '" + text + "'");
}

std::string column_name(const SweepResult& s) {
  std::string unit = s.unit;
  for (char& c : unit) {
    if (c == ' ' || c == '/' || c == '^') c = '_';
  }
  return unit.empty() ? s.path : s.path + "_" + unit;
}

}  // namespace

SweepResult run_sweep(const ConfigSource& source, const std::vector<Override>& overrides,
                      const SweepSpec& spec) {
  if (spec.steps < 2) throw InputError("--steps: a sweep needs at least 2 values");
  const NumberWithUnit a = split_number(spec.from, "--from");
  const NumberWithUnit b = split_number(spec.to, "--to");
  if (a.unit != b.unit) {
    throw InputError("--from and --to must use the same unit (got '" + a.unit + "' and '" + b.unit +
                     "')");
  }
  SweepResult sweep;
  sweep.path = spec.path;
  sweep.unit = a.unit;
  ProgressLine progress("caliber sweep", "flights", spec.steps);
  for (int i = 0; i < spec.steps; ++i) {
    SweepPoint point;
    point.value = a.value + (b.value - a.value) * i / (spec.steps - 1);
    std::vector<Override> all = overrides;
    all.push_back({spec.path, format_number(point.value) + (a.unit.empty() ? "" : " " + a.unit)});
    const Config config = source.load(all);
    try {
      point.result = fly_2dof(config).result;
    } catch (const SimulationError& e) {
      point.error = e.what();
    }
    sweep.points.push_back(point);
    progress.advance();
  }
  progress.finish();
  return sweep;
}

std::string format_sweep_text(const SweepResult& sweep, const SweepSpec& spec,
                              const std::string& design, const Display& d) {
  using Q = Quantity;
  const std::string m(d.unit(Q::length)), v(d.unit(Q::speed));
  std::ostringstream out;
  out << "caliber sweep: " << design << ", " << spec.path << " from " << spec.from << " to "
      << spec.to << " in " << spec.steps << " values (2DOF)\n";
  out << "  " << spec.path << (sweep.unit.empty() ? "" : " [" + sweep.unit + "]") << "   apogee ["
      << m << "]   max speed [" << v << "]   max Mach   rail exit [" << v << "]\n";
  for (const SweepPoint& p : sweep.points) {
    if (!p.error.empty()) {
      out << "  " << format_number(p.value) << "   failed: " << p.error << "\n";
      continue;
    }
    // The swept value in the unit of --from; the flight's outputs in the display's units.
    out << "  " << format_fixed("%-12.6g", p.value)
        << d.number(" %12.1f", p.result.apogee, Q::length)
        << d.number(" %17.2f", p.result.max_speed, Q::speed)
        << format_fixed(" %10.3f", p.result.max_mach)
        << d.number(" %17.2f", p.result.rail_exit_speed, Q::speed) << "\n";
  }
  return out.str();
}

std::string sweep_csv(const SweepResult& sweep) {
  CsvWriter csv;
  csv.header({column_name(sweep), "apogee_m", "max_speed_mps", "max_mach", "rail_exit_speed_mps",
              "apogee_time_s", "max_acceleration_mps2", "apogee_speed_mps", "status"});
  for (const SweepPoint& p : sweep.points) {
    const FlightResult& r = p.result;
    csv.number(p.value);
    if (p.error.empty()) {
      csv.numbers({r.apogee, r.max_speed, r.max_mach, r.rail_exit_speed, r.apogee_time,
                   r.max_acceleration, r.apogee_speed})
          .text("ok");
    } else {
      for (int k = 0; k < 7; ++k) csv.empty();
      csv.quoted("failed: " + p.error);
    }
    csv.end_row();
  }
  return csv.take();
}

std::string sweep_gnuplot_script(const SweepResult& sweep) {
  const std::string label = sweep.path + (sweep.unit.empty() ? "" : " [" + sweep.unit + "]");
  std::ostringstream gp;
  gp << "# Sensitivity sweep written by caliber; edit and rerun with: gnuplot sweep.gp\n"
        "set terminal pngcairo size 1200,900 font ',10'\n"
        "set output 'sweep.png'\n"
        "set datafile separator ','\n"
        "set key off\nset grid\n"
        "set multiplot layout 2,2 title "
     << gnuplot_string("caliber sweep of " + sweep.path) << "\nset xlabel " << gnuplot_string(label)
     << "\n"
        "set ylabel 'apogee above site [m]'\nplot 'sweep.csv' every ::1 using 1:2 with "
        "linespoints pt 7\n"
        "set ylabel 'max speed [m/s]'\nplot 'sweep.csv' every ::1 using 1:3 with linespoints pt "
        "7\n"
        "set ylabel 'max Mach'\nplot 'sweep.csv' every ::1 using 1:4 with linespoints pt 7\n"
        "set ylabel 'rail-exit speed [m/s]'\nplot 'sweep.csv' every ::1 using 1:5 with "
        "linespoints pt 7\n"
        "unset multiplot\n";
  return gp.str();
}

std::vector<std::filesystem::path> write_sweep(const SweepResult& sweep,
                                               const std::filesystem::path& dir) {
  make_output_dir(dir);
  std::vector<std::filesystem::path> written{dir / "sweep.csv"};
  write_text_file(written.back(), sweep_csv(sweep));
  if (gnuplot_available()) {
    written.push_back(dir / "sweep.gp");
    write_text_file(written.back(), sweep_gnuplot_script(sweep));
    if (run_gnuplot(written.back())) written.push_back(dir / "sweep.png");
  }
  return written;
}

}  // namespace caliber
