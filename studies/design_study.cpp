#include "studies/design_study.hpp"

#include <cmath>
#include <sstream>

#include "lib/core/errors.hpp"
#include "lib/io/csv.hpp"
#include "studies/catalog_study.hpp"
#include "studies/output.hpp"
#include "studies/plot.hpp"

namespace caliber {
namespace {

const auto f = format_fixed;

std::string pad(std::string s, std::size_t width) {
  if (s.size() < width) s.resize(width, ' ');
  return s;
}

}  // namespace

DeriveStudy compute_derive_study(const Config& c, int ni, int nm) {
  const DesignProblem problem(c);
  DeriveStudy s;
  s.design = c.name;
  s.requirements = c.requirements;
  s.fin_size = problem.point(problem.start()).fin_size;
  s.constant_thrust = c.motor.is_constant_thrust();
  s.motor_name = c.motor.name();
  s.burn_time = c.motor.burn_time();
  s.map = derive_requirements(problem, ni, nm);
  for (const MassInterval& iv : s.map.intervals) {
    const Motor m = problem.design_config({iv.impulse, c.rocket.mass.empty, s.fin_size}).motor;
    s.impulses.push_back({iv.impulse, m.average_thrust(), m.propellant_mass(), iv});
  }
  return s;
}

std::string format_derive_text(const DeriveStudy& s) {
  const RequirementsConfig& r = s.requirements;
  std::ostringstream out;
  out << "caliber derive: " << s.design << ", apogee " << r.apogee << " +- " << r.apogee_tolerance
      << " m above the site, fin size " << f("%.4f", s.fin_size) << " m, "
      << (s.constant_thrust ? "constant thrust for " + f("%.2f", s.burn_time) + " s"
                            : "the curve " + s.motor_name + " scaled")
      << " (2DOF)\n"
      << "  total impulse   thrust      propellant   empty mass keeping the apogee in the band\n"
      << "  [N s]           [N]         [kg]         [kg]\n";
  for (const ImpulseRequirement& q : s.impulses) {
    out << "  " << f("%-15.0f", q.impulse) << f("%-12.1f", q.thrust) << f("%-13.3f", q.propellant);
    if (std::isnan(q.interval.mass_min)) {
      out << "none: " << q.interval.note << "\n";
    } else {
      out << f("%.3f", q.interval.mass_min) << " to " << f("%.3f", q.interval.mass_max) << "\n";
    }
  }
  return out.str();
}

std::string requirement_map_csv(const DeriveStudy& s) {
  const RequirementMap& map = s.map;
  CsvWriter csv;
  csv.header(
      {"impulse_Ns", "empty_mass_kg", "apogee_m", "max_mach", "rail_exit_speed_mps", "status"});
  for (std::size_t i = 0; i < map.impulses.size(); ++i) {
    for (std::size_t j = 0; j < map.masses.size(); ++j) {
      const MapPoint& p = map.grid[i * map.masses.size() + j];
      csv.numbers({p.impulse, p.empty_mass, p.apogee, p.max_mach, p.rail_exit_speed});
      if (p.error.empty()) {
        csv.text("ok");
      } else {
        csv.quoted("failed: " + p.error);
      }
      csv.end_row();
    }
    csv.blank_line();
  }
  return csv.take();
}

std::string mass_intervals_csv(const DeriveStudy& s) {
  CsvWriter csv;
  csv.header({"impulse_Ns", "thrust_N", "propellant_kg", "empty_mass_min_kg", "empty_mass_max_kg",
              "note"});
  for (const ImpulseRequirement& q : s.impulses) {
    csv.numbers({q.impulse, q.thrust, q.propellant, q.interval.mass_min, q.interval.mass_max})
        .text(q.interval.note)
        .end_row();
  }
  return csv.take();
}

std::string derive_gnuplot_script(const DeriveStudy& s) {
  const RequirementsConfig& r = s.requirements;
  const std::string low = format_number(r.apogee - r.apogee_tolerance);
  const std::string high = format_number(r.apogee + r.apogee_tolerance);
  std::ostringstream gp;
  gp << "# Requirement map written by caliber; rerun with: gnuplot derive.gp\n"
        "set datafile separator ','\nset terminal pngcairo size 1000,800 font ',10' noenhanced\n"
        "set output 'requirement_map.png'\nset title 'apogee above the site [m]; band "
     << low << " to " << high
     << " m in bold'\n"
        "set xlabel 'total impulse [N s]'\nset ylabel 'empty mass [kg]'\nset view map\nset "
        "contour base\n"
        "unset surface\nset cntrparam levels incremental 0,250,10000\nset table 'contours.dat'\n"
        "splot 'requirement_map.csv' skip 1 using 1:2:3\nunset table\n"
        "set cntrparam levels discrete "
     << low << "," << high
     << "\nset table 'band.dat'\nsplot 'requirement_map.csv' skip 1 using 1:2:3\nunset table\n"
        "set datafile separator whitespace\nunset key\nset grid\n"
        "plot 'contours.dat' using 1:2 with lines lc 'gray', 'band.dat' using 1:2 with lines lw "
        "3 lc 'red'\n";
  return gp.str();
}

std::string run_derive_study(const Config& c, int ni, int nm, const std::filesystem::path& dir) {
  make_output_dir(dir);
  const DeriveStudy s = compute_derive_study(c, ni, nm);
  write_text_file(dir / "requirement_map.csv", requirement_map_csv(s));
  write_text_file(dir / "mass_intervals.csv", mass_intervals_csv(s));
  write_text_file(dir / "config.resolved.yaml", resolved_config_yaml(c));
  bool plotted = false;
  if (gnuplot_available()) {
    write_text_file(dir / "derive.gp", derive_gnuplot_script(s));
    plotted = run_gnuplot(dir / "derive.gp");
  }
  return format_derive_text(s) + "wrote " + dir.string() +
         "/requirement_map.csv, mass_intervals.csv" + (plotted ? ", requirement_map.png" : "") +
         "\n";
}

OptimizeStudy compute_optimize_study(const Config& c, bool verify) {
  const OptimizationConfig& o = c.optimization;
  const RequirementsConfig& r = c.requirements;
  OptimizeStudy s;
  s.design_name = c.name;
  s.optimization = o;
  s.requirements = r;
  s.verify = verify;
  Config base = c;
  // Feasibility first: a solver that cannot meet the constraints returns an arbitrary point, so
  // an infeasible problem is re-solved for the robust centre, the design that violates the
  // requirements least (every margin normalised), and that design is reported.
  SolverResult sol = solve_design(DesignProblem(c), o.solver);
  {
    const DesignProblem first(c);
    std::vector<double> cv;
    first.fitness(sol.z, cv);
    double worst = 0.0;
    for (std::size_t i = 0; i < cv.size(); ++i) {
      worst = std::max(worst, first.constraints()[i].equality ? std::abs(cv[i]) : cv[i]);
    }
    if (worst > 1e-5 && o.objective != Objective::robust) {
      Config robust = c;
      robust.optimization.objective = Objective::robust;
      base = robust;
      sol = solve_design(DesignProblem(robust), o.solver);
      s.least_violation = true;
    }
  }
  if (verify && !s.least_violation) {
    s.history = verify_with_6dof(c, o.solver);
    sol = s.history.back().solution;
    base.requirements.apogee = s.history.back().target_2dof;
  }
  const DesignProblem problem(base);
  s.solution = sol;
  s.free_names = problem.free_names();
  s.evaluation = problem.evaluate(sol.point);
  // The design as a complete configuration, requirements as asked (not the corrected target).
  s.design = problem.design_config(sol.point);
  s.design.requirements = c.requirements;
  const DesignEvaluation& e = s.evaluation;
  const auto check = [](std::string requirement, double value, double limit, std::string unit,
                        bool upper, double tolerance, bool equality = false) {
    RequirementCheck k;
    k.requirement = std::move(requirement);
    k.value = value;
    k.limit = limit;
    k.unit = std::move(unit);
    k.upper = upper;
    k.tolerance = tolerance;
    k.equality = equality;
    return k;
  };
  std::vector<RequirementCheck> checks{
      check("apogee in the band", e.flight.apogee, r.apogee, "m", false, r.apogee_tolerance, true),
      check("static margin at rail exit", e.sm_rail_exit, r.static_margin_min, "cal", false, 1e-4),
      check("static margin over the coast", e.sm_coast_max, r.static_margin_max, "cal", true, 1e-4),
      check("max Mach", e.flight.max_mach, o.max_mach, "", true, 1e-4)};
  if (o.min_rail_exit_speed)
    checks.push_back(check("rail-exit speed", e.flight.rail_exit_speed, *o.min_rail_exit_speed,
                           "m/s", false, 1e-3));
  if (o.max_acceleration)
    checks.push_back(check("max acceleration", e.flight.max_acceleration, *o.max_acceleration,
                           "m/s^2", true, 1e-3));
  s.feasible = true;
  for (RequirementCheck& k : checks) {
    if (k.equality) {
      k.margin = k.tolerance - std::abs(k.value - k.limit);
      k.limit_text = f("%.1f", k.limit) + " +- " + f("%.1f", k.tolerance);
    } else {
      k.margin = k.upper ? k.limit - k.value : k.value - k.limit;
      k.limit_text = (k.upper ? "<= " : ">= ") + f("%.3f", k.limit);
    }
    k.ok = k.margin >= -1e-6 * std::max(1.0, std::abs(k.limit));
    k.active = !k.equality && std::abs(k.margin) <= 1e-3 * std::max(1.0, std::abs(k.limit));
    s.feasible = s.feasible && k.ok;
  }
  s.checks = std::move(checks);
  const std::vector<double> lo = problem.lower(), hi = problem.upper();
  for (std::size_t k = 0; k < s.free_names.size(); ++k) {
    if (sol.z[k] <= lo[k] + 1e-6) s.at_bounds.push_back(s.free_names[k] + " at its lower bound");
    if (sol.z[k] >= hi[k] - 1e-6) s.at_bounds.push_back(s.free_names[k] + " at its upper bound");
  }
  return s;
}

std::string format_optimize_text(const OptimizeStudy& s, bool stats) {
  const OptimizationConfig& o = s.optimization;
  const RequirementsConfig& r = s.requirements;
  const SolverResult& sol = s.solution;
  const DesignEvaluation& e = s.evaluation;
  const FinConfig& fins = s.design.rocket.fins;
  static const char* objectives[] = {"minimum total impulse", "minimum lift-off mass",
                                     "robust centre"};
  std::ostringstream out;
  out << "caliber optimize: " << s.design_name << ", objective "
      << objectives[static_cast<int>(o.objective)] << ", " << sol.solver
      << "\n  solver status: " << sol.status << "; " << sol.evaluations << " 2DOF flights, "
      << f("%.3f", sol.seconds) << " s\n";
  out << "  free variables:";
  for (const auto& n : s.free_names) out << " " << n;
  const MotorConfig& motor = s.design.motor_spec;
  const std::string motor_file = std::filesystem::path(motor.file).filename().string();
  out << "\n\ndesign\n  motor                " << [&]() -> std::string {
    if (motor.file.empty()) return "constant thrust, to be designed (impulse a variable)";
    if (motor.scaling == MotorScaling::fixed) {
      return motor_file + " as it is (a motor from a file is never rescaled; scaling: fixed)";
    }
    return "the curve of " + motor_file + ", to be designed: scaled in " +
           (motor.scaling == MotorScaling::time ? "time" : "thrust");
  }() << "\n"
      << "  total impulse        " << f("%10.1f", e.point.impulse) << " N s\n"
      << "  average thrust       " << f("%10.1f", e.thrust) << " N\n"
      << "  burn time            " << f("%10.3f", e.burn_time) << " s\n"
      << "  propellant mass      " << f("%10.3f", e.propellant_mass) << " kg\n"
      << "  empty mass           " << f("%10.3f", e.point.empty_mass) << " kg\n"
      << "  lift-off mass        " << f("%10.3f", e.liftoff_mass) << " kg\n"
      << "  fin size D           " << f("%10.4f", e.point.fin_size) << " m (root "
      << f("%.4f", fins.root_chord) << ", tip " << f("%.4f", fins.tip_chord) << ", span "
      << f("%.4f", fins.span) << ", sweep length " << f("%.4f", fins.sweep_length) << " m, "
      << fins.count << " fins)\n\n2DOF flight at the design\n"
      << "  apogee " << f("%.1f", e.flight.apogee) << " m, max speed "
      << f("%.1f", e.flight.max_speed) << " m/s, max Mach " << f("%.3f", e.flight.max_mach)
      << ", max acceleration " << f("%.1f", e.flight.max_acceleration) << " m/s^2, rail exit "
      << f("%.2f", e.flight.rail_exit_speed) << " m/s\n  static margin: rail exit "
      << f("%.3f", e.sm_rail_exit) << " cal (loaded CG, " << f("%.1f", o.design_wind)
      << " m/s design cross wind), coast maximum (burnout) " << f("%.3f", e.sm_coast_max)
      << " cal\n\nrequirements\n";
  std::string violations;
  for (const RequirementCheck& k : s.checks) {
    out << "  " << pad(k.requirement, 30) << f("%12.3f", k.value) << " " << pad(k.unit, 5)
        << " required " << pad(k.limit_text, 16) << " margin " << f("%9.3f", k.margin) << "  "
        << (k.ok ? "pass" : "FAIL") << (k.active ? ", active" : "") << "\n";
    if (!k.ok) {
      violations += "  " + k.requirement + ": " + f("%.3f", k.value) + " " + k.unit + " against " +
                    k.limit_text + " " + k.unit + ", violated by " + f("%.3f", -k.margin) + " " +
                    k.unit + "\n";
    }
  }
  if (!s.at_bounds.empty()) {
    out << "  active bounds:";
    for (const std::string& b : s.at_bounds) out << " " << b << ";";
    out << "\n";
  }
  if (s.feasible) {
    out << "\nresult: FEASIBLE design (" << sol.status << ")\n";
  } else {
    out << "\nresult: INFEASIBLE - no design within the bounds meets every requirement"
        << (s.least_violation
                ? " (" + sol.solver +
                      " found no feasible point; shown is the robust centre, the design "
                      "that violates the requirements least)"
                : "")
        << "; it violates:\n"
        << violations;
    if (s.verify) out << "(no 6DOF verification of an infeasible design)\n";
  }
  if (!s.history.empty()) {
    out << "\n6DOF verification (2DOF target corrected by the 6DOF's miss until within 5 m)\n"
        << "  iteration  2DOF target [m]  2DOF apogee [m]  6DOF apogee [m]  miss [m]\n";
    for (const VerificationStep& v : s.history) {
      out << "  " << f("%-9.0f", v.iteration) << f("%17.1f", v.target_2dof)
          << f("%17.1f", v.apogee_2dof) << f("%17.1f", v.apogee_6dof)
          << f("%10.2f", v.apogee_6dof - r.apogee) << "\n";
    }
  }
  if (stats) {
    out << "\nstatistics: " << sol.evaluations << " 2DOF flights, " << sol.iterations
        << " solver evaluations, " << f("%.1f", sol.seconds * 1e3) << " ms"
        << (!s.history.empty() ? " (last verification pass)" : "") << "\n";
  }
  return out.str();
}

OptimizeOutcome run_optimize_study(const Config& c, bool verify, bool stats,
                                   const std::filesystem::path& dir) {
  make_output_dir(dir);
  const OptimizeStudy s = compute_optimize_study(c, verify);
  write_text_file(dir / "design.yaml", resolved_config_yaml(s.design));
  write_text_file(dir / "config.resolved.yaml", resolved_config_yaml(c));
  // A motor to be designed: what a team could buy instead.
  const std::string closest =
      c.motor_spec.designable()
          ? closest_catalog_motors_text(s.evaluation.point.impulse, s.evaluation.burn_time) + "\n"
          : "";
  return {s.feasible, format_optimize_text(s, stats) + closest + "wrote " +
                          (dir / "design.yaml").string() + " (takes caliber sim and caliber mc)\n"};
}

}  // namespace caliber
