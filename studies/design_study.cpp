#include "studies/design_study.hpp"

#include <cmath>
#include <cstdio>
#include <sstream>

#include "lib/core/errors.hpp"
#include "lib/core/units.hpp"
#include "optimize/derive.hpp"
#include "optimize/design_problem.hpp"
#include "optimize/solvers.hpp"
#include "studies/output.hpp"

namespace caliber {
namespace {

const auto f = format_fixed;

std::string pad(std::string s, std::size_t width) {
  if (s.size() < width) s.resize(width, ' ');
  return s;
}

std::string csv_text(const std::string& s) { return s.empty() ? "" : "\"" + s + "\""; }

}  // namespace

std::string run_derive_study(const Config& c, int ni, int nm, const std::filesystem::path& dir) {
  make_output_dir(dir);
  const DesignProblem problem(c);
  const RequirementMap map = derive_requirements(problem, ni, nm);
  const RequirementsConfig& r = c.requirements;
  std::ostringstream grid, intervals, out;
  grid << "impulse_Ns,empty_mass_kg,apogee_m,max_mach,rail_exit_speed_mps,margin_min_cal,"
          "margin_max_cal,fin_size_min_m,fin_size_max_m,fin_window_note,resized_fin_size_m,"
          "resized_margin_min_cal,resized_margin_max_cal,resized_apogee_m,status\n";
  for (std::size_t i = 0; i < map.impulses.size(); ++i) {
    for (std::size_t j = 0; j < map.masses.size(); ++j) {
      const MapPoint& p = map.grid[i * map.masses.size() + j];
      grid << format_number(p.impulse) << ',' << format_number(p.empty_mass) << ','
           << format_number(p.apogee) << ',' << format_number(p.max_mach) << ','
           << format_number(p.rail_exit_speed) << ',' << format_number(p.margin_min) << ','
           << format_number(p.margin_max) << ',' << format_number(p.fins.lower) << ','
           << format_number(p.fins.upper) << ',' << csv_text(p.fins.note) << ','
           << format_number(p.resized_fin_size) << ',' << format_number(p.resized_margin_min)
           << ',' << format_number(p.resized_margin_max) << ','
           << format_number(p.resized_apogee) << ','
           << (p.error.empty() ? "ok" : "\"failed: " + p.error + "\"") << '\n';
    }
    grid << '\n';
  }
  write_text_file(dir / "requirement_map.csv", grid.str());
  const bool constant = c.motor.is_constant_thrust();
  out << "caliber derive: " << c.name << ", apogee " << r.apogee << " +- " << r.apogee_tolerance
      << " m above the site, fin size " << f("%.4f", problem.point(problem.start()).fin_size)
      << " m, "
      << (constant ? "constant thrust for " + f("%.2f", c.motor.burn_time()) + " s"
                   : "the curve " + c.motor.name() + " scaled")
      << " (2DOF)\n"
      << "  total impulse   thrust      burn time   propellant   empty mass keeping the apogee "
         "in the band\n"
      << "  [N s]           [N]         [s]         [kg]         [kg]   (* the bound, not the "
         "band)\n";
  intervals << "impulse_Ns,thrust_N,burn_time_s,propellant_kg,empty_mass_min_kg,empty_mass_max_kg,"
               "min_is_bound,max_is_bound,note\n";
  for (const MassInterval& iv : map.intervals) {
    out << "  " << f("%-15.0f", iv.impulse) << f("%-12.1f", iv.thrust)
        << f("%-12.3f", iv.burn_time) << f("%-13.3f", iv.propellant_mass);
    if (std::isnan(iv.mass_min)) {
      out << "none: " << iv.note << "\n";
    } else {
      out << f("%.3f", iv.mass_min) << (iv.min_clipped ? "*" : "") << " to "
          << f("%.3f", iv.mass_max) << (iv.max_clipped ? "*" : "") << "\n";
    }
    intervals << format_number(iv.impulse) << ',' << format_number(iv.thrust) << ','
              << format_number(iv.burn_time) << ',' << format_number(iv.propellant_mass) << ','
              << format_number(iv.mass_min) << ',' << format_number(iv.mass_max) << ','
              << (iv.min_clipped ? 1 : 0) << ',' << (iv.max_clipped ? 1 : 0) << ','
              << csv_text(iv.note) << '\n';
  }
  write_text_file(dir / "mass_intervals.csv", intervals.str());
  // The fin window over the grid, in words for the points where it is empty.
  int empty = 0;
  for (const MapPoint& p : map.grid) empty += p.error.empty() && p.fins.empty;
  out << "  fin sizes meeting the margin requirements (requirement_map.csv, fins re-sized per "
         "point): "
      << map.grid.size() - static_cast<std::size_t>(empty) << " of " << map.grid.size()
      << " grid points have a window\n";
  write_text_file(dir / "config.resolved.yaml", resolved_config_yaml(c));
  if (gnuplot_available()) {
    std::ostringstream gp;
    gp << "# Requirement map written by caliber; rerun with: gnuplot derive.gp\n"
          "set datafile separator ','\nset terminal pngcairo size 1000,800 font ',10' noenhanced\n"
          "set output 'requirement_map.png'\nset title 'apogee above the site [m]; band "
       << r.apogee - r.apogee_tolerance << " to " << r.apogee + r.apogee_tolerance
       << " m in bold'\n"
          "set xlabel 'total impulse [N s]'\nset ylabel 'empty mass [kg]'\nset view map\nset "
          "contour base\n"
          "unset surface\nset cntrparam levels incremental 0,250,10000\nset table 'contours.dat'\n"
          "splot 'requirement_map.csv' skip 1 using 1:2:3\nunset table\n"
          "set cntrparam levels discrete "
       << r.apogee - r.apogee_tolerance << "," << r.apogee + r.apogee_tolerance
       << "\nset table 'band.dat'\nsplot 'requirement_map.csv' skip 1 using 1:2:3\nunset table\n"
          "set datafile separator whitespace\nunset key\nset grid\n"
          "plot 'contours.dat' using 1:2 with lines lc 'gray', 'band.dat' using 1:2 with lines lw "
          "3 lc 'red'\n";
    write_text_file(dir / "derive.gp", gp.str());
    run_gnuplot(dir / "derive.gp");
  }
  out << "wrote " << dir.string() << "/requirement_map.csv, mass_intervals.csv"
      << (gnuplot_available() ? ", requirement_map.png" : "") << "\n";
  return out.str();
}

OptimizeOutcome run_optimize_study(const Config& c, bool verify, bool stats,
                                   const std::filesystem::path& dir) {
  make_output_dir(dir);
  const OptimizationConfig& o = c.optimization;
  std::ostringstream out;
  OptimizeOutcome result;
  Verification verification;
  Config base = c;  // the problem the last pass solved (target and band corrected by the 6DOF)
  if (verify) {
    verification = verify_with_6dof(c, o.solver);
    const VerificationStep& last = verification.steps.back();
    result.solution = last.solution;
    base.requirements.apogee = last.target_2dof;
    base.requirements.static_margin_min = last.margin_min_2dof;
    base.requirements.static_margin_max = last.margin_max_2dof;
    result.six = verification.six;
  } else {
    result.solution = solve_requirements(c, o.solver);
  }
  const SolverResult& sol = result.solution.result;
  const DesignProblem problem(base), asked(c);
  const DesignEvaluation e = problem.evaluate(sol.point);
  result.two = asked.evaluate(sol.point);
  const Config design = problem.design_config(sol.point);
  result.diagnosis = diagnose(c, result.solution, o.solver);
  if (result.six) result.verdict = make_verdict(asked, result.two, result.six, std::nullopt);
  // Feasible: the design meets every requirement as asked (the 2DOF optimum).
  result.feasible = true;
  for (const Requirement& q : asked.requirements()) result.feasible &= q.met(q.value(result.two));
  static const char* objectives[] = {"minimum total impulse", "minimum lift-off mass",
                                     "robust centre"};
  out << "caliber optimize: " << c.name << ", objective "
      << objectives[static_cast<int>(o.objective)] << ", " << sol.solver
      << "\n  solver status: " << sol.status << "; " << result.solution.evaluations
      << " 2DOF flights, " << f("%.3f", result.solution.seconds) << " s\n";
  out << "  free variables:";
  for (const auto& n : problem.free_names()) out << " " << n;
  out << "\n\ndesign\n"
      << "  total impulse        " << f("%10.1f", e.point.impulse) << " N s\n"
      << "  average thrust       " << f("%10.1f", e.thrust) << " N\n"
      << "  burn time            " << f("%10.3f", e.burn_time) << " s\n"
      << "  propellant mass      " << f("%10.3f", e.propellant_mass) << " kg\n"
      << "  empty mass           " << f("%10.3f", e.point.empty_mass) << " kg\n"
      << "  lift-off mass        " << f("%10.3f", e.liftoff_mass) << " kg\n"
      << "  CG loaded -> empty   " << f("%10.4f", e.cg_loaded) << " -> " << f("%.4f", e.cg_empty)
      << " m\n"
      << "  fin size D           " << f("%10.4f", e.point.fin_size) << " m (root "
      << f("%.4f", design.rocket.fins.root_chord) << ", tip "
      << f("%.4f", design.rocket.fins.tip_chord) << ", span " << f("%.4f", design.rocket.fins.span)
      << ", sweep length " << f("%.4f", design.rocket.fins.sweep_length) << " m, "
      << design.rocket.fins.count << " fins" << (e.fin_mass > 0 ? ", " + f("%.3f", e.fin_mass) + " kg" : "")
      << ")\n\n2DOF flight at the design\n"
      << "  apogee " << f("%.1f", e.flight.apogee) << " m, max speed "
      << f("%.1f", e.flight.max_speed) << " m/s, max Mach " << f("%.3f", e.flight.max_mach)
      << ", max acceleration " << f("%.1f", e.flight.max_acceleration) << " m/s^2, rail exit "
      << f("%.2f", e.flight.rail_exit_speed) << " m/s, thrust-to-weight "
      << f("%.2f", e.thrust_to_weight) << "\n";
  // The margin and what it is made of.
  const MarginBudget& b = result.diagnosis.budget;
  const LaunchWindLimit& lw = b.launch_wind;
  out << "  static margin over the ascent (alpha -> 0, Mach flown): "
      << f("%.3f", e.margins.min.margin) << " to " << f("%.3f", e.margins.max.margin)
      << " cal\n\nmargin budget [cal]\n"
      << "  band " << f("%.3f", b.band_min) << " to "
      << (std::isnan(b.band_max) ? std::string("(none)") : f("%.3f", b.band_max))
      << "; the ascent spans " << f("%.3f", b.spread) << " = CG travel " << f("%.3f", b.cg_part)
      << " + Mach shift " << f("%.3f", b.mach_part) << " (whole burn: CG travels "
      << f("%.3f", b.cg_travel) << " cal, " << f("%.1f", 1e3 * b.cg_travel_length) << " mm)\n"
      << "  wind case: a " << f("%.1f", b.design_wind) << " m/s cross wind at rail exit (alpha "
      << f("%.1f", rad_to_deg(b.alpha_design_wind)) << " deg) costs " << f("%.3f", b.wind_part)
      << " cal: margin " << f("%.3f", e.sm_design_wind) << " cal\n"
      << "  launch-wind limit (margin at rail exit >= " << f("%.3f", lw.margin_required)
      << " cal): "
      << (lw.kind == LaunchWindLimit::Kind::none
              ? std::string("none, the margin is below it without wind")
              : (lw.kind == LaunchWindLimit::Kind::beyond_range ? "above " : "") +
                    f("%.2f", lw.wind) + " m/s (alpha " + f("%.1f", rad_to_deg(lw.alpha)) +
                    " deg)")
      << (c.requirements.min_launch_wind
              ? ", required " + f("%.2f", *c.requirements.min_launch_wind) + " m/s"
              : std::string(", not required (requirements.min_launch_wind)"))
      << "\n";
  const FinWindow& w = result.diagnosis.fins;
  out << "  fin window at this impulse and empty mass: ";
  if (!w.empty) {
    out << "D " << f("%.4f", w.lower) << " to " << f("%.4f", w.upper) << " m";
  } else {
    out << "none";
  }
  out << (w.note.empty() ? "" : " (" + w.note + ")") << "\n\nrequirements\n";
  for (const Requirement& q : asked.requirements()) {
    const double v = q.value(result.two);
    const bool ok = q.met(v);
    const double margin = q.sense == Requirement::Sense::target
                              ? q.scale - std::abs(v - q.limit)
                              : (q.sense == Requirement::Sense::at_least ? v - q.limit : q.limit - v);
    const bool active =
        q.sense != Requirement::Sense::target && std::abs(margin) <= 1e-3 * std::max(1.0, q.scale);
    out << "  " << pad(q.text(), 52) << f("%12.3f", v) << " " << pad(q.unit, 5) << " margin "
        << f("%9.3f", margin) << "  " << (ok ? "pass" : "FAIL") << (active ? ", active" : "")
        << "\n";
  }
  const std::vector<double> lo = problem.lower(), hi = problem.upper();
  std::string at_bounds;
  for (std::size_t k = 0; k < problem.free_names().size(); ++k) {
    const std::vector<double> z = problem.scaled(sol.point);
    if (z[k] <= lo[k] + 1e-6) at_bounds += " " + problem.free_names()[k] + " at its lower bound;";
    if (z[k] >= hi[k] - 1e-6) at_bounds += " " + problem.free_names()[k] + " at its upper bound;";
  }
  if (!at_bounds.empty()) out << "  active bounds:" << at_bounds << "\n";
  if (result.feasible) {
    out << "\nresult: FEASIBLE design (" << sol.status << ")\n";
  } else {
    out << "\nresult: INFEASIBLE - no design within the bounds meets every requirement; shown is "
           "the least-violation design (phase one: smallest sum of squared violations, "
        << f("%.4g", result.solution.violation)
        << "; phase two: the objective among those designs)\n"
        << "what would make it feasible, one requirement at a time:\n";
    for (const Relaxation& x : result.diagnosis.relaxations) out << "  " << x.text << "\n";
  }
  if (!verification.steps.empty()) {
    out << "\n6DOF verification (2DOF target and band corrected by the 6DOF's differences)\n"
        << "  iteration  2DOF target [m]  2DOF band [cal]  2DOF apogee [m]  6DOF apogee [m]\n";
    for (const VerificationStep& s : verification.steps) {
      out << "  " << f("%-9.0f", s.iteration) << f("%17.1f", s.target_2dof) << "  "
          << f("%6.4f", s.margin_min_2dof) << "-"
          << (s.margin_max_2dof ? f("%6.4f", *s.margin_max_2dof) : std::string("none  "))
          << f("%17.1f", s.apogee_2dof) << f("%17.1f", s.apogee_6dof) << "\n";
    }
  }
  if (result.verdict) {
    out << "\nverdict: " << result.verdict->summary << "\n";
    for (const std::string& line : result.verdict->failures()) out << "  FAIL " << line << "\n";
  }
  if (stats) {
    out << "\nstatistics: " << result.solution.evaluations << " 2DOF flights, " << sol.iterations
        << " solver evaluations, " << f("%.1f", result.solution.seconds * 1e3) << " ms"
        << (!verification.steps.empty() ? " (last verification pass)" : "") << "\n";
  }
  // The design as a complete configuration, requirements as asked (not the corrected target).
  Config written = design;
  written.requirements = c.requirements;
  write_text_file(dir / "design.yaml", resolved_config_yaml(written));
  write_text_file(dir / "config.resolved.yaml", resolved_config_yaml(c));
  out << "wrote " << (dir / "design.yaml").string() << " (takes caliber sim and caliber mc)\n";
  result.text = out.str();
  return result;
}

}  // namespace caliber
