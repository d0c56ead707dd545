#include "studies/design_study.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <functional>
#include <numeric>
#include <sstream>
#include <stdexcept>

#include "lib/core/errors.hpp"
#include "lib/core/units.hpp"
#include "lib/io/csv.hpp"
#include "lib/io/output_file.hpp"
#include "studies/catalog_study.hpp"
#include "studies/design_report.hpp"
#include "studies/json_output.hpp"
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

DeriveStudy compute_derive_study(const Config& c, int ni, int nm, const ProgressFn& progress) {
  const DesignProblem problem(c);
  DeriveStudy s;
  s.design = c.name;
  s.requirements = c.requirements;
  s.fin_size = problem.point(problem.start()).fin_size;
  s.constant_thrust = c.motor.is_constant_thrust();
  s.motor_name = c.motor.name();
  s.burn_time = c.motor.burn_time();
  s.map = derive_requirements(problem, ni, nm, true, progress);
  for (const MassInterval& iv : s.map.intervals) {
    s.impulses.push_back({iv.impulse, iv.thrust, iv.burn_time, iv.propellant_mass, iv});
  }
  return s;
}

std::string format_derive_text(const DeriveStudy& s, const Display& d) {
  using Q = Quantity;
  const auto v = [&](const char* format, double si, Q q) { return d.number(format, si, q); };
  // A column's unit in brackets, padded to its width.
  const auto col = [&](Q q, std::size_t width) {
    // Appended piece by piece: GCC 12 warns falsely (-Wrestrict) on "[" + std::string.
    std::string c("[");
    return pad(c.append(d.unit(q)).append("]"), width);
  };
  const RequirementsConfig& r = s.requirements;
  std::ostringstream out;
  out << "caliber derive: " << s.design << ", apogee " << d.given(r.apogee, Q::length) << " +- "
      << d.given(r.apogee_tolerance, Q::length) << " " << d.unit(Q::length)
      << " above the site, fin size " << d.with_unit("%.4f", s.fin_size, Q::length) << ", "
      << (s.constant_thrust ? "constant thrust for " + f("%.2f", s.burn_time) + " s"
                            : "the curve " + s.motor_name + " scaled")
      << " (2DOF)\n"
      << "  total impulse   thrust      burn time   propellant   empty mass keeping the apogee "
         "in the band\n"
      << "  " << col(Q::impulse, 16) << col(Q::force, 12) << "[s]         " << col(Q::mass, 13)
      << col(Q::mass, 7) << "(* the bound, not the band)\n";
  for (const ImpulseRequirement& q : s.impulses) {
    const MassInterval& iv = q.interval;
    out << "  " << v("%-15.0f", q.impulse, Q::impulse) << v("%-12.1f", q.thrust, Q::force)
        << f("%-12.3f", q.burn_time) << v("%-13.3f", q.propellant, Q::mass);
    if (std::isnan(iv.mass_min)) {
      out << "none: " << iv.note << "\n";
    } else {
      out << v("%.3f", iv.mass_min, Q::mass) << (iv.min_clipped ? "*" : "") << " to "
          << v("%.3f", iv.mass_max, Q::mass) << (iv.max_clipped ? "*" : "") << "\n";
    }
  }
  // The fin window over the grid (fins re-sized per point).
  std::size_t windows = 0;
  for (const MapPoint& p : s.map.grid) windows += p.error.empty() && !p.fins.empty;
  out << "  fin sizes meeting the margin requirements (requirement_map.csv, fins re-sized per "
         "point): "
      << windows << " of " << s.map.grid.size() << " grid points have a window\n";
  return out.str();
}

std::string requirement_map_csv(const DeriveStudy& s) {
  const RequirementMap& map = s.map;
  CsvWriter csv;
  csv.header({"impulse_Ns", "empty_mass_kg", "apogee_m", "max_mach", "rail_exit_speed_mps",
              "margin_min_cal", "margin_max_cal", "fin_size_min_m", "fin_size_max_m",
              "fin_window_note", "resized_fin_size_m", "resized_margin_min_cal",
              "resized_margin_max_cal", "resized_apogee_m", "status"});
  for (std::size_t i = 0; i < map.impulses.size(); ++i) {
    for (std::size_t j = 0; j < map.masses.size(); ++j) {
      const MapPoint& p = map.grid[i * map.masses.size() + j];
      csv.numbers({p.impulse, p.empty_mass, p.apogee, p.max_mach, p.rail_exit_speed, p.margin_min,
                   p.margin_max, p.fins.lower, p.fins.upper});
      csv.text(p.fins.note);
      csv.numbers(
          {p.resized_fin_size, p.resized_margin_min, p.resized_margin_max, p.resized_apogee});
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
  csv.header({"impulse_Ns", "thrust_N", "burn_time_s", "propellant_kg", "empty_mass_min_kg",
              "empty_mass_max_kg", "min_is_bound", "max_is_bound", "note"});
  for (const ImpulseRequirement& q : s.impulses) {
    csv.numbers({q.impulse, q.thrust, q.burn_time, q.propellant, q.interval.mass_min,
                 q.interval.mass_max})
        .integer(q.interval.min_clipped ? 1 : 0)
        .integer(q.interval.max_clipped ? 1 : 0)
        .text(q.interval.note)
        .end_row();
  }
  return csv.take();
}

std::string derive_gnuplot_script(const DeriveStudy& s, const std::vector<MapMark>& marks) {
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
        "set style textbox opaque noborder\n";
  // Each contour labelled with its level at every 12th of its points (the table's third
  // column is the level); the marks as points, their labels beside them.
  for (const MapMark& m : marks) {
    std::string label = m.label;
    for (char& ch : label) {
      if (ch == '\'' || ch == '\n') ch = ' ';
    }
    gp << "set label '" << label << "' at " << format_number(m.impulse) << ","
       << format_number(m.empty_mass) << " offset 1.2,0.6 front tc 'blue'\n";
  }
  gp << "plot 'contours.dat' using 1:2 with lines lc 'gray', 'band.dat' using 1:2 with lines lw "
        "3 lc 'red', 'contours.dat' every 12 using 1:2:(sprintf('%.0f', $3)) with labels boxed "
        "font ',8' tc 'gray30'";
  if (!marks.empty()) gp << ", '-' using 1:2 with points pt 7 ps 2 lc 'blue'";
  gp << "\n";
  if (!marks.empty()) {
    for (const MapMark& m : marks)
      gp << format_number(m.impulse) << " " << format_number(m.empty_mass) << "\n";
    gp << "e\n";
  }
  return gp.str();
}

std::string run_derive_study(const Config& c, int ni, int nm, const std::filesystem::path& dir,
                             const std::vector<MapMark>& marks, const ProgressFn& progress) {
  make_output_dir(dir);
  std::optional<ProgressLine> own;
  if (!progress) own.emplace("caliber derive", "points", 0);
  const DeriveStudy s = compute_derive_study(c, ni, nm, progress ? progress : own->fn());
  if (own) own->finish();
  write_text_file(dir / "requirement_map.csv", requirement_map_csv(s));
  write_text_file(dir / "mass_intervals.csv", mass_intervals_csv(s));
  write_text_file(dir / "config.resolved.yaml", resolved_config_yaml(c));
  bool plotted = false;
  if (gnuplot_available()) {
    write_text_file(dir / "derive.gp", derive_gnuplot_script(s, marks));
    plotted = run_gnuplot(dir / "derive.gp");
  }
  return format_derive_text(s, Display(c.units)) + "wrote " + dir.string() +
         "/requirement_map.csv, mass_intervals.csv" + (plotted ? ", requirement_map.png" : "") +
         "\n";
}

namespace {

// Calls `visit` with the apogee of every successful sample of the run in `dir` (as
// fly_and_summarise wrote it).
void for_each_fresh_apogee(const MonteCarloRunner& runner, const std::filesystem::path& dir,
                           const std::function<void(double)>& visit) {
  for_each_mc_sample(dir / "samples.csv", runner, [&](const McSample& m) {
    if (m.ok && std::isfinite(m.outputs[kApogee])) visit(m.outputs[kApogee]);
  });
}

// P(all requirements together) of a summary (a landing row may follow it).
const Probability& all_together(const McSummary& m) {
  for (const RequirementProbability& p : m.probabilities) {
    if (p.name == "all requirements together") return p.probability;
  }
  throw SimulationError("the Monte Carlo summary has no probability of every requirement", 0.0);
}

// One side of the comparison: its in-loop estimate, its nominal apogee, and the fresh Monte
// Carlo of `fresh` (a runner of the design at x), streamed to samples.csv in `dir` and
// summarised from there, as `caliber mc` is, so that memory does not grow with the samples.
RobustDesignSide robust_side(const ProbabilityProblem& p, const DesignPoint& x,
                             const MonteCarloRunner& fresh, double width, int threads,
                             const std::filesystem::path& dir) {
  RobustDesignSide side;
  side.point = x;
  side.in_loop = p.estimate(x, width, threads);
  try {
    side.nominal_apogee = p.design().evaluate(x).flight.apogee;
  } catch (const SimulationError&) {
    // No nominal flight: the apogee stays NaN and is printed so.
  }
  side.fresh = fly_and_summarise(fresh, threads, dir);
  const Probability& f = all_together(side.fresh);
  const double loop = side.in_loop.all().estimate;
  side.disagrees = loop < f.low || loop > f.high;
  return side;
}

std::string percent(const Probability& p) {
  return format_fixed("%5.1f", 100 * p.estimate) + " % [" + format_fixed("%.1f", 100 * p.low) +
         ", " + format_fixed("%.1f", 100 * p.high) + "]";
}

}  // namespace

RobustComparison compute_robust_comparison(const Config& c, const DesignPoint& nominal,
                                           int threads) {
  const auto t0 = std::chrono::steady_clock::now();
  const ProbabilityProblem p(c);
  RobustComparison r;
  r.loop_study = p.study();
  r.fresh_study = *c.monte_carlo;
  r.fresh_study.model = FlightModel::rigid_body_6dof;
  r.fresh_study.seed = c.monte_carlo->seed + 1;
  for (std::size_t i = 0; i < p.graded().size(); ++i)
    r.requirement_names.push_back(p.graded().name(i));
  r.free_names = p.design().free_names();
  r.apogee_target = c.requirements.apogee;
  r.apogee_tolerance = c.requirements.apogee_tolerance;
  r.objective = c.optimization.objective;
  r.levels = p.chance();
  r.chance = !r.levels.empty();
  DesignPoint chosen;
  double width = 0.0;
  if (r.chance) {
    r.chance_solution = solve_chance_constrained(p, nominal, threads);
    chosen = r.chance_solution.point;
    width = r.chance_solution.estimate.width;
  } else {
    r.solution = solve_max_probability(p, nominal, c.optimization.solver, threads);
    chosen = r.solution.point;
    width = r.solution.estimate.width;
  }
  if (c.optimization.refine == Refinement::six_dof) {
    const ProbabilityProblem six(c, FlightModel::rigid_body_6dof, c.optimization.refine_samples);
    r.refine_study = six.study();
    r.refinement = refine_with_6dof(six, chosen, threads);
    chosen = r.refinement->point;
  }
  // Both fresh runs stream to files of their own and are read back, for the summaries and
  // then once more for the counts in the histograms' common bins.
  const TemporaryFolder scratch("caliber-fresh");
  const std::filesystem::path dirs[2] = {scratch.path() / "nominal", scratch.path() / "robust"};
  const MonteCarloRunner fresh[2] = {MonteCarloRunner(p.sample_design(nominal), r.fresh_study),
                                     MonteCarloRunner(p.sample_design(chosen), r.fresh_study)};
  r.nominal = robust_side(p, nominal, fresh[0], width, threads, dirs[0]);
  r.robust = robust_side(p, chosen, fresh[1], width, threads, dirs[1]);
  RobustDesignSide* sides[2] = {&r.nominal, &r.robust};
  r.apogee_lo = c.requirements.apogee - c.requirements.apogee_tolerance;
  r.apogee_hi = c.requirements.apogee + c.requirements.apogee_tolerance;
  for (int k = 0; k < 2; ++k) {
    // The summary's range is over the same samples: those that flew, with an apogee.
    const OutputStatistics& a = sides[k]->fresh.statistics[kApogee];
    if (std::isfinite(a.min)) r.apogee_lo = std::min(r.apogee_lo, a.min);
    if (std::isfinite(a.max)) r.apogee_hi = std::max(r.apogee_hi, a.max);
  }
  const int bins = RobustComparison::kApogeeBins;
  const double bin_width = (r.apogee_hi - r.apogee_lo) / bins;
  for (int k = 0; k < 2; ++k) {
    // Bin b is [lo + b width, lo + (b + 1) width), the highest apogee in the last.
    std::vector<long>& n = sides[k]->apogee_bins;
    n.assign(static_cast<std::size_t>(bins), 0);
    for_each_fresh_apogee(fresh[k], dirs[k], [&](double a) {
      const int b = std::min(bins - 1, static_cast<int>((a - r.apogee_lo) / bin_width));
      ++n[static_cast<std::size_t>(std::max(0, b))];
      ++sides[k]->binned;
    });
  }
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

std::string ChanceVerdict::text() const {
  const std::string lvl = f("%.1f", 100 * level) + " %";
  if (!loop_met) {
    return "MISSED in the loop: " + std::to_string(met) + " of " + std::to_string(samples) +
           " samples, below " + lvl;
  }
  if (fresh_missed) return "MISSED by the fresh 6DOF check: its estimate is below " + lvl;
  if (!fresh_met) {
    return "not shown: the fresh estimate reaches " + lvl +
           " but its interval reaches below (more samples, or a level with a margin)";
  }
  return "met: the in-loop count and the whole fresh interval reach " + lvl;
}

VerdictCheck ChanceVerdict::check() const {
  return {"chance constraint",
          "P(" + name + ") >= " + f("%.1f", 100 * level) + " %",
          100 * fresh.estimate,
          100 * level,
          "%",
          loop_met && fresh_met,
          true,
          "(" + text() + ")"};
}

std::vector<ChanceVerdict> chance_verdicts(const RobustComparison& r) {
  std::vector<ChanceVerdict> out;
  const std::size_t nr = r.requirement_names.size();
  for (const ChanceConstraint& k : r.levels) {
    ChanceVerdict v;
    v.name = k.index < nr ? r.requirement_names[k.index] : "all requirements together";
    v.level = k.level;
    // The samples the design was chosen on: the 6DOF refinement's when it ran.
    const ProbabilityEstimate& e = r.refinement ? r.refinement->estimate : r.robust.in_loop;
    v.samples = e.samples;
    v.met = e.met_of(k.index);
    v.fresh = k.index < nr ? r.robust.fresh.probabilities[k.index].probability
                           : all_together(r.robust.fresh);
    v.loop_met = static_cast<double>(v.met) >= k.level * static_cast<double>(v.samples);
    v.fresh_met = v.fresh.low >= k.level;
    v.fresh_missed = v.fresh.estimate < k.level;
    out.push_back(v);
  }
  return out;
}

std::string format_robust_text(const RobustComparison& r, const Display& d) {
  std::ostringstream out;
  const RobustSolution& s = r.solution;
  const std::string name = r.chance ? "chance-constrained design" : "robust design";
  if (r.chance) {
    const ChanceSolution& c = r.chance_solution;
    out << "\nchance-constrained design (objective "
        << (r.objective == Objective::min_liftoff_mass ? "min-liftoff-mass" : "min-impulse")
        << " subject to optimization.chance_constraints under " << r.study_source
        << ")\n  search: " << c.search.solver << " (" << c.search.status
        << (c.search.feasible ? "" : "; the last stage ended with a level unmet") << "); "
        << c.search.evaluations << " candidates x " << r.loop_study.samples
        << " common 2DOF samples (seed " << r.loop_study.seed << "), " << f("%.1f", c.seconds)
        << " s\n";
    if (c.repairs_tried > 0) {
      out << "  a level's count fell short where its smoothed probability met it: the search ran "
          << (c.repairs_tried == 1 ? "once more" : std::to_string(c.repairs_tried) + " more times")
          << " with the level raised by the shortfall; "
          << (c.repairs == 0 ? "no repair met every level better, the first design is kept"
                             : "this design is the repaired one")
          << "\n";
    }
  } else {
    out << "\nrobust design (objective max-probability): P(every requirement) under "
        << r.study_source << "\n  search: " << s.search.solver << " (" << s.search.status << "); "
        << s.search.evaluations << " candidates x " << r.loop_study.samples
        << " common 2DOF samples (seed " << r.loop_study.seed << "), " << f("%.1f", s.seconds)
        << " s\n";
  }
  if (r.refinement) {
    const Refinement6dof& x = *r.refinement;
    out << "  6DOF refinement (optimization.refine: 6dof): the narrowest stage again from the "
           "2DOF optimum, "
        << x.evaluations << " candidates x " << r.refine_study.samples
        << " common 6DOF samples (seed " << r.refine_study.seed << "; " << x.status << "), "
        << f("%.1f", x.seconds) << " s; 6DOF in-loop P(all) " << percent(x.at_start.all())
        << " at the 2DOF optimum, " << percent(x.estimate.all()) << " at the refined design\n";
  }
  out << "  the requirements the samples do not grade (the launch-wind case, the structure's "
         "mass)"
      << (r.chance && !r.all_bounded() ? " and the graded ones without a level" : "")
      << " hold at the " << name << " as nominal constraints\n"
      << "                                          nominal optimum        " << name << "\n";
  using Q = Quantity;
  const auto variable = [&](const std::string& what, Q q, const char* format, double nominal,
                            double robust) {
    out << "  " << pad(what + " [" + std::string(d.unit(q)) + "]", 40)
        << pad(d.number(format, nominal, q), 23) << d.number(format, robust, q) << "\n";
  };
  variable("total impulse", Q::impulse, "%.1f", r.nominal.point.impulse, r.robust.point.impulse);
  variable("empty mass", Q::mass, "%.3f", r.nominal.point.empty_mass, r.robust.point.empty_mass);
  variable("fin size D", Q::length, d.si() ? "%.4f" : "%.3f", r.nominal.point.fin_size,
           r.robust.point.fin_size);
  if (r.elevation_free()) {
    variable("rail elevation", Q::angle, "%.2f", r.nominal.point.elevation,
             r.robust.point.elevation);
  }
  variable("nominal apogee (2DOF)", Q::length, "%.1f", r.nominal.nominal_apogee,
           r.robust.nominal_apogee);
  {
    const double off = r.aim_offset();
    out << "  the " << name << " aims " << (off >= 0.0 ? "+" : "")
        << d.with_unit("%.1f", std::abs(off), Q::length) << (off >= 0.0 ? " above" : " below")
        << " the apogee band's centre (" << d.with_unit("%.1f", r.apogee_target, Q::length)
        << " +- " << d.with_unit("%.1f", r.apogee_tolerance, Q::length)
        << "): its nominal 2DOF flight, no uncertainty\n";
  }
  const auto block = [&](const std::string& title, auto&& of) {
    out << "  " << title << "\n";
    for (std::size_t i = 0; i <= r.requirement_names.size(); ++i) {
      const std::string name =
          i < r.requirement_names.size() ? r.requirement_names[i] : "all requirements together";
      out << "    " << pad(name, 50) << pad(of(r.nominal, i), 24) << of(r.robust, i) << "\n";
    }
  };
  block("in the loop (2DOF, " + std::to_string(r.loop_study.samples) + " common samples, seed " +
            std::to_string(r.loop_study.seed) + "; 95 % Wilson intervals):",
        [&](const RobustDesignSide& d, std::size_t i) {
          return percent(i < r.requirement_names.size() ? d.in_loop.of(i) : d.in_loop.all());
        });
  block("fresh Monte Carlo (6DOF, " + std::to_string(r.fresh_study.samples) + " samples, seed " +
            std::to_string(r.fresh_study.seed) + "):",
        [&](const RobustDesignSide& d, std::size_t i) {
          return percent(d.fresh.probabilities[i].probability);
        });
  if (r.chance) {
    out << "  chance constraints (in the loop: the count at the narrowest width on the "
        << (r.refinement ? "6DOF refinement's" : "2DOF") << " common samples; fresh: 6DOF, 95 % "
        << "Wilson interval)\n";
    bool all_met = true;
    for (const ChanceVerdict& v : chance_verdicts(r)) {
      out << "    " << pad(v.name, 46) << ">= " << f("%.1f", 100 * v.level) << " %: loop " << v.met
          << "/" << v.samples << " = "
          << f("%.1f", 100.0 * static_cast<double>(v.met) / static_cast<double>(v.samples))
          << " %, fresh " << percent(v.fresh) << "\n      " << v.text() << "\n";
      all_met = all_met && v.loop_met && v.fresh_met;
    }
    out << "  chance constraints: "
        << (all_met ? "every level met in the loop and by the whole fresh interval"
                    : "NOT every level shown met by every check (above)")
        << "\n";
  }
  for (const auto* d : {&r.nominal, &r.robust}) {
    const Probability& fresh = all_together(d->fresh);
    const std::string which = d == &r.nominal ? "nominal optimum" : name;
    if (d->disagrees) {
      out << "  FIDELITY: the " << which << "'s 2DOF in-loop P(all) "
          << f("%.1f", 100 * d->in_loop.all().estimate)
          << " % lies outside the fresh 6DOF interval [" << f("%.1f", 100 * fresh.low) << ", "
          << f("%.1f", 100 * fresh.high)
          << "] %: the 2DOF misses what the 6DOF flies (weathercocking, angle of attack); "
             "trust the 6DOF numbers"
          << (d == &r.robust && !r.refinement
                  ? "; optimization.refine: 6dof re-runs the narrowest stage on "
                    "optimization.refine_samples common 6DOF samples from this design"
                  : "")
          << "\n";
    } else {
      out << "  fidelity: the " << which
          << "'s 2DOF in-loop P(all) lies within the fresh 6DOF "
             "interval\n";
    }
    if (d->fresh.failed > 0) {
      out << "  (" << d->fresh.failed << " of the " << which
          << "'s fresh samples failed and count as not met:";
      // The three most frequent kinds (a mass-model failure names its own masses: each is a
      // kind of its own).
      std::vector<std::pair<int, std::string>> kinds;
      for (const auto& [kind, count] : d->fresh.failures) kinds.emplace_back(count, kind);
      std::stable_sort(kinds.begin(), kinds.end(),
                       [](const auto& a, const auto& b) { return a.first > b.first; });
      for (std::size_t k = 0; k < kinds.size() && k < 3; ++k) {
        out << " " << kinds[k].first << " x " << kinds[k].second << ";";
      }
      if (kinds.size() > 3) out << " and " << kinds.size() - 3 << " other kinds";
      out << ")\n";
    }
  }
  out << "  design.yaml is the " << name << "; nominal_design.yaml the nominal optimum\n";
  return out.str();
}

std::string robust_json(const RobustComparison& r) {
  const auto interval = [](const Probability& p) {
    return JsonObject{{"estimate", json_number(p.estimate)},
                      {"low", json_number(p.low)},
                      {"high", json_number(p.high)}};
  };
  const auto side = [&](const RobustDesignSide& d) {
    JsonObject loop = JsonObject::object(), fresh = JsonObject::object();
    for (std::size_t i = 0; i < r.requirement_names.size(); ++i) {
      loop[r.requirement_names[i]] = interval(d.in_loop.of(i));
    }
    loop["all requirements together"] = interval(d.in_loop.all());
    for (const RequirementProbability& p : d.fresh.probabilities) {
      fresh[p.name] = interval(p.probability);
    }
    JsonObject out{{"total_impulse_Ns", json_number(d.point.impulse)},
                   {"empty_mass_kg", json_number(d.point.empty_mass)},
                   {"fin_size_m", json_number(d.point.fin_size)},
                   {"in_loop", std::move(loop)},
                   {"fresh", std::move(fresh)},
                   {"fresh_failed", d.fresh.failed},
                   {"in_loop_outside_fresh_interval", d.disagrees}};
    if (r.elevation_free()) out["rail_elevation_deg"] = json_number(rad_to_deg(d.point.elevation));
    out["nominal_apogee_m"] = json_number(d.nominal_apogee);
    return out;
  };
  JsonObject search{
      {"solver", r.chance ? r.chance_solution.search.solver : r.solution.search.solver},
      {"status", r.chance ? r.chance_solution.search.status : r.solution.search.status},
      {"candidates",
       r.chance ? r.chance_solution.search.evaluations : r.solution.search.evaluations}};
  JsonObject j{
      {"objective", r.chance ? (r.objective == Objective::min_liftoff_mass
                                    ? "min-liftoff-mass with chance_constraints"
                                    : "min-impulse with chance_constraints")
                             : "max-probability"},
      {"in_loop",
       {{"model", "2dof"}, {"samples", r.loop_study.samples}, {"seed", r.loop_study.seed}}},
      {"fresh",
       {{"model", "6dof"}, {"samples", r.fresh_study.samples}, {"seed", r.fresh_study.seed}}},
      {"solver", search["solver"]},
      {"status", search["status"]},
      {"candidates", search["candidates"]},
      {"seconds", json_number(r.seconds)},
      {"nominal", side(r.nominal)},
      {"robust", side(r.robust)},
      {"apogee_band_m",
       {{"centre", json_number(r.apogee_target)}, {"half_width", json_number(r.apogee_tolerance)}}},
      {"aim_offset_m", json_number(r.aim_offset())}};
  if (r.chance) {
    JsonObject levels = JsonObject::object();
    for (const ChanceVerdict& v : chance_verdicts(r)) {
      levels[v.name] = JsonObject{{"level", json_number(v.level)},
                                  {"in_loop_met", v.met},
                                  {"in_loop_samples", v.samples},
                                  {"fresh", interval(v.fresh)},
                                  {"met_in_loop", v.loop_met},
                                  {"met_by_fresh_interval", v.fresh_met},
                                  {"verdict", v.text()}};
    }
    j["chance_constraints"] = std::move(levels);
  }
  if (r.refinement) {
    const Refinement6dof& x = *r.refinement;
    j["refinement"] = JsonObject{{"model", "6dof"},
                                 {"samples", r.refine_study.samples},
                                 {"seed", r.refine_study.seed},
                                 {"candidates", x.evaluations},
                                 {"status", x.status},
                                 {"seconds", json_number(x.seconds)},
                                 {"at_2dof_optimum", interval(x.at_start.all())},
                                 {"at_refined_design", interval(x.estimate.all())}};
  }
  return json_text(j);
}

std::string robust_apogee_histogram_svg(const RobustComparison& r, const RequirementsConfig& q) {
  const double band_lo = q.apogee - q.apogee_tolerance, band_hi = q.apogee + q.apogee_tolerance;
  const int bins = RobustComparison::kApogeeBins;
  const double lo = r.apogee_lo, hi = r.apogee_hi, width = (hi - lo) / bins;
  const std::vector<long>& cn = r.nominal.apogee_bins;
  const std::vector<long>& cr = r.robust.apogee_bins;
  if (cn.size() != static_cast<std::size_t>(bins) || cr.size() != cn.size())
    throw std::logic_error("robust_apogee_histogram_svg: the comparison has no binned apogees");
  long top = 1;
  for (int k = 0; k < bins; ++k) top = std::max({top, cn[k], cr[k]});
  const double w = 760, h = 340, left = 60, right = 20, up = 50, down = 45;
  const double pw = w - left - right, ph = h - up - down;
  const auto X = [&](double a) { return left + (a - lo) / (hi - lo) * pw; };
  const auto Y = [&](double n) { return up + ph - n / static_cast<double>(top) * ph; };
  std::ostringstream s;
  s << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << w << "\" height=\"" << h
    << "\" viewBox=\"0 0 " << w << " " << h << "\" font-family=\"sans-serif\" font-size=\"12\">\n"
    << "<rect x=\"" << left << "\" y=\"" << up << "\" width=\"" << pw << "\" height=\"" << ph
    << "\" fill=\"none\" stroke=\"#888\"/>\n";
  const std::string name = r.chance ? "chance-constrained design" : "robust design";
  const auto bars = [&](const std::vector<long>& n, const char* fill) {
    for (int k = 0; k < bins; ++k) {
      if (n[k] == 0) continue;
      const double x0 = X(lo + k * width), x1 = X(lo + (k + 1) * width);
      s << "<rect x=\"" << f("%.2f", x0) << "\" y=\"" << f("%.2f", Y(n[k])) << "\" width=\""
        << f("%.2f", x1 - x0) << "\" height=\"" << f("%.2f", up + ph - Y(n[k])) << "\" fill=\""
        << fill << "\" fill-opacity=\"0.5\" stroke=\"" << fill << "\"/>\n";
    }
  };
  bars(cn, "#888888");
  bars(cr, "#1f5fbf");
  for (double b : {band_lo, band_hi}) {
    s << "<line x1=\"" << f("%.2f", X(b)) << "\" y1=\"" << up << "\" x2=\"" << f("%.2f", X(b))
      << "\" y2=\"" << up + ph << "\" stroke=\"#c00\" stroke-width=\"2\"/>\n";
  }
  for (int t = 0; t <= 5; ++t) {
    const double a = lo + t * (hi - lo) / 5;
    s << "<text x=\"" << f("%.1f", X(a)) << "\" y=\"" << up + ph + 16
      << "\" text-anchor=\"middle\">" << f("%.0f", a) << "</text>\n";
    const double n = t * static_cast<double>(top) / 5;
    s << "<text x=\"" << left - 6 << "\" y=\"" << f("%.1f", Y(n) + 4) << "\" text-anchor=\"end\">"
      << f("%.0f", n) << "</text>\n";
  }
  s << "<text x=\"" << left + pw / 2 << "\" y=\"" << h - 8
    << "\" text-anchor=\"middle\">apogee above the site [m] (6DOF, " << r.fresh_study.samples
    << " fresh samples each, seed " << r.fresh_study.seed << "; " << f("%.0f", width)
    << " m bins; the band in red)</text>\n"
    << "<text x=\"14\" y=\"" << up + ph / 2 << "\" transform=\"rotate(-90 14 " << up + ph / 2
    << ")\" text-anchor=\"middle\">samples per bin</text>\n";
  const auto legend = [&](double y, const char* fill, const std::string& label,
                          const RobustDesignSide& d) {
    s << "<rect x=\"" << left + 10 << "\" y=\"" << y - 10 << "\" width=\"14\" height=\"10\" fill=\""
      << fill << "\" fill-opacity=\"0.5\" stroke=\"" << fill << "\"/><text x=\"" << left + 30
      << "\" y=\"" << y << "\">" << label << ": " << d.binned << " binned, " << d.fresh.failed
      << " failed (excluded)</text>\n";
  };
  legend(20, "#888888", "nominal optimum", r.nominal);
  legend(38, "#1f5fbf", name, r.robust);
  s << "</svg>\n";
  return s.str();
}

Config with_uncertainty_model(const Config& c, std::string& source) {
  if (c.monte_carlo && (!c.monte_carlo->parameters.empty() || c.monte_carlo->aero_error)) {
    source = "the monte_carlo section";
    return c;
  }
  // Its samples and seed from the file's monte_carlo section when there is one.
  Config with = c;
  with.monte_carlo = default_robustness_study(c);
  source = "the framework's \"" + with.monte_carlo->name +
           "\" study (the design file has no monte_carlo parameters)";
  return with;
}

OptimizeStudy compute_optimize_study(const Config& c, bool verify, int threads) {
  if (c.optimization.objective == Objective::max_probability ||
      c.optimization.chance_constraints.any()) {
    if (!c.monte_carlo || (c.monte_carlo->parameters.empty() && !c.monte_carlo->aero_error)) {
      // No uncertainty model of its own: the framework's, as `caliber mc` and `caliber design`
      // fly then. The designs written keep the file's own section.
      std::string source;
      const Config with = with_uncertainty_model(c, source);
      OptimizeStudy s = compute_optimize_study(with, verify, threads);
      s.robust->study_source = source;
      s.design.monte_carlo = c.monte_carlo;
      s.nominal_design.monte_carlo = c.monte_carlo;
      return s;
    }
    // The uncertainty model is checked before any flight (a clear error without one).
    { const ProbabilityProblem check(c); }
    Config nominal = c;
    // max-probability starts from the min-impulse optimum; chance constraints from the nominal
    // optimum of their own objective.
    if (c.optimization.objective == Objective::max_probability)
      nominal.optimization.objective = Objective::min_impulse;
    nominal.optimization.chance_constraints = {};
    OptimizeStudy s = compute_optimize_study(nominal, verify, threads);
    s.robust = compute_robust_comparison(c, s.solution.result.point, threads);
    // Both as their samples flew them (a ballast a rounding below zero at zero), so that the
    // files read back.
    const ProbabilityProblem p(c);
    s.nominal_design = p.sample_design(s.solution.result.point);
    s.nominal_design.requirements = c.requirements;
    s.design = p.sample_design(s.robust->robust.point);
    s.design.requirements = c.requirements;
    return s;
  }
  const OptimizationConfig& o = c.optimization;
  OptimizeStudy s;
  s.design_name = c.name;
  s.optimization = o;
  s.requirements = c.requirements;
  s.verify = verify;
  Config base = c;  // the problem the last pass solved (target and band corrected by the 6DOF)
  if (verify) {
    s.verification = verify_with_6dof(c, o.solver);
    const VerificationStep& last = s.verification.steps.back();
    s.solution = last.solution;
    base.requirements.apogee = last.target_2dof;
    base.requirements.static_margin_min = last.margin_min_2dof;
    base.requirements.static_margin_max = last.margin_max_2dof;
    base.requirements.max_mach = last.max_mach_2dof;
  } else {
    s.solution = solve_requirements(c, o.solver);
  }
  const DesignPoint& x = s.solution.result.point;
  const DesignProblem problem(base), asked(c);
  s.checks = asked.requirements();
  s.free_names = problem.free_names();
  s.evaluation = problem.evaluate(x);
  s.two = asked.evaluate(x);
  // The design as a complete configuration, requirements as asked (not the corrected target).
  s.design = problem.design_config(x);
  s.design.requirements = c.requirements;
  s.diagnosis = diagnose(c, s.solution, o.solver);
  if (verify)
    s.verdict = make_verdict(asked, s.two, s.verification.six, std::nullopt, Display(c.units));
  s.feasible = true;
  for (const Requirement& q : s.checks) s.feasible = s.feasible && q.met(q.value(s.two));
  const std::vector<double> lo = problem.lower(), hi = problem.upper(), z = problem.scaled(x);
  for (std::size_t k = 0; k < s.free_names.size() && k < z.size(); ++k) {
    if (z[k] <= lo[k] + 1e-6) s.at_bounds.push_back(s.free_names[k] + " at its lower bound");
    if (z[k] >= hi[k] - 1e-6) s.at_bounds.push_back(s.free_names[k] + " at its upper bound");
  }
  return s;
}

std::string format_optimize_text(const OptimizeStudy& s, bool stats, const Display& d) {
  using Q = Quantity;
  // A value in the display's units, and a unit with its leading space.
  const auto v = [&](const char* format, double si, Q q) { return d.number(format, si, q); };
  const auto u = [&](Q q) { return std::string(" ").append(d.unit(q)); };
  const OptimizationConfig& o = s.optimization;
  const SolverResult& sol = s.solution.result;
  const DesignEvaluation& e = s.evaluation;
  // This section is the nominal optimum's; with a robust or chance-constrained design,
  // s.design is that design (compared at the end) and its fins are not these.
  const Config& shown = s.robust ? s.nominal_design : s.design;
  const FinConfig& fins = shown.rocket.fins;
  static const char* objectives[] = {"minimum total impulse", "minimum lift-off mass",
                                     "robust centre",
                                     "highest probability of meeting every requirement"};
  std::ostringstream out;
  out << "caliber optimize: " << s.design_name << ", objective "
      << objectives[static_cast<int>(o.objective)] << ", " << sol.solver
      << "\n  solver status: " << sol.status << "; " << s.solution.evaluations << " 2DOF flights, "
      << f("%.3f", s.solution.seconds) << " s\n";
  if (s.robust && s.robust->chance) {
    out << "  chance constraints (optimization.chance_constraints): this is the nominal optimum "
           "the "
           "search starts from; the chance-constrained design, written to design.yaml, is "
           "compared with it at the end\n";
  } else if (s.robust) {
    out << "  objective max-probability: this is the nominal optimum (min-impulse) the search "
           "starts from; the robust design, written to design.yaml, is compared with it at the "
           "end\n";
  }
  out << "  free variables:";
  for (const auto& n : s.free_names) out << " " << n;
  const MotorConfig& motor = shown.motor_spec;
  const std::string motor_file = std::filesystem::path(motor.file).filename().string();
  out << "\n\ndesign\n  motor                " << [&]() -> std::string {
    if (motor.file.empty()) return "constant thrust, to be designed (impulse a variable)";
    if (motor.scaling == MotorScaling::fixed) {
      return motor_file + " as it is (a motor from a file is never rescaled; scaling: fixed)";
    }
    return "the curve of " + motor_file + ", to be designed: scaled in " +
           (motor.scaling == MotorScaling::time ? "time" : "thrust");
  }() << "\n"
      << "  total impulse        " << v("%10.1f", e.point.impulse, Q::impulse) << u(Q::impulse)
      << "\n"
      << "  average thrust       " << v("%10.1f", e.thrust, Q::force) << u(Q::force) << "\n"
      << "  burn time            " << f("%10.3f", e.burn_time) << " s\n"
      << "  propellant mass      " << v("%10.3f", e.propellant_mass, Q::mass) << u(Q::mass) << "\n"
      << "  empty mass           " << v("%10.3f", e.point.empty_mass, Q::mass) << u(Q::mass) << "\n"
      << "  lift-off mass        " << v("%10.3f", e.liftoff_mass, Q::mass) << u(Q::mass) << "\n"
      << "  CG loaded -> empty   " << v("%10.4f", e.cg_loaded, Q::length) << " -> "
      << v("%.4f", e.cg_empty, Q::length) << u(Q::length) << "\n"
      << "  fin size D           " << v("%10.4f", e.point.fin_size, Q::length) << u(Q::length)
      << " (root " << v("%.4f", fins.root_chord, Q::length) << ", tip "
      << v("%.4f", fins.tip_chord, Q::length) << ", span " << v("%.4f", fins.span, Q::length)
      << ", sweep length " << v("%.4f", fins.sweep_length, Q::length) << u(Q::length) << ", "
      << fins.count << " fins"
      << (e.fin_mass > 0 ? ", " + d.with_unit("%.3f", e.fin_mass, Q::mass) : "") << ")\n"
      << (o.elevation ? "  rail elevation       " + f("%10.2f", rad_to_deg(e.point.elevation)) +
                            " deg (optimization.elevation)\n"
                      : std::string())
      << "\n2DOF flight at the design\n"
      << "  apogee " << d.with_unit("%.1f", e.flight.apogee, Q::length) << ", max speed "
      << d.with_unit("%.1f", e.flight.max_speed, Q::speed) << ", max Mach "
      << f("%.3f", e.flight.max_mach) << ", max acceleration "
      << d.with_unit("%.1f", e.flight.max_acceleration, Q::acceleration) << ", rail exit "
      << d.with_unit("%.2f", e.flight.rail_exit_speed, Q::speed) << ", thrust-to-weight "
      << f("%.2f", e.thrust_to_weight) << "\n";
  // The margin and what it is made of.
  const MarginBudget& b = s.diagnosis.budget;
  const LaunchWindLimit& lw = b.launch_wind;
  out << "  static margin over the ascent (alpha -> 0, Mach flown): "
      << f("%.3f", e.margins.min.margin) << " to " << f("%.3f", e.margins.max.margin)
      << " cal\n\nmargin budget [cal]\n"
      << "  band " << f("%.3f", b.band_min) << " to "
      << (std::isnan(b.band_max) ? std::string("(none)") : f("%.3f", b.band_max))
      << "; the ascent spans " << f("%.3f", b.spread) << " = CG travel " << f("%.3f", b.cg_part)
      << " + Mach shift " << f("%.3f", b.mach_part) << " (whole burn: CG travels "
      << f("%.3f", b.cg_travel) << " cal, "
      << d.short_length(d.si() ? "%.1f" : "%.2f", b.cg_travel_length) << ")\n"
      << "  wind case: a " << d.with_unit("%.1f", b.design_wind, Q::speed)
      << " cross wind at rail exit (alpha " << f("%.1f", rad_to_deg(b.alpha_design_wind))
      << " deg) costs " << f("%.3f", b.wind_part) << " cal: margin " << f("%.3f", e.sm_design_wind)
      << " cal\n"
      << "  launch-wind limit (margin at rail exit >= " << f("%.3f", lw.margin_required)
      << " cal): "
      << (lw.kind == LaunchWindLimit::Kind::none
              ? std::string("none, the margin is below it without wind")
              : (lw.kind == LaunchWindLimit::Kind::beyond_range ? "above " : "") +
                    d.with_unit("%.2f", lw.wind, Q::speed) + " (alpha " +
                    f("%.1f", rad_to_deg(lw.alpha)) + " deg)")
      << (s.requirements.min_launch_wind
              ? ", required " + d.with_unit("%.2f", *s.requirements.min_launch_wind, Q::speed)
              : std::string(", not required (requirements.min_launch_wind)"))
      << "\n";
  const FinWindow& w = s.diagnosis.fins;
  out << "  fin window at this impulse and empty mass: ";
  if (!w.empty) {
    out << "D " << v("%.4f", w.lower, Q::length) << (w.lower_clipped ? " (the bound)" : "")
        << " to " << v("%.4f", w.upper, Q::length) << (w.upper_clipped ? " (the bound)" : "")
        << u(Q::length);
  } else {
    out << "none";
  }
  out << (w.note.empty() ? "" : " (" + w.note + ")") << "\n\nrequirements\n";
  for (const Requirement& q : s.checks) {
    const double x = q.value(s.two);
    const bool ok = q.met(x);
    const double margin =
        q.sense == Requirement::Sense::target
            ? q.scale - std::abs(x - q.limit)
            : (q.sense == Requirement::Sense::at_least ? x - q.limit : q.limit - x);
    const bool active =
        q.sense != Requirement::Sense::target && std::abs(margin) <= 1e-3 * std::max(1.0, q.scale);
    out << "  " << pad(q.text(d), 52) << f("%12.3f", d.value(x, q.quantity)) << " "
        << pad(q.shown_unit(d), 5) << " margin " << f("%9.3f", d.value(margin, q.quantity)) << "  "
        << (ok ? "pass" : "FAIL") << (active ? ", active" : "") << "\n";
  }
  if (!s.at_bounds.empty()) {
    out << "  active bounds:";
    for (const std::string& a : s.at_bounds) out << " " << a << ";";
    out << "\n";
  }
  if (s.feasible) {
    out << "\nresult: FEASIBLE design (" << sol.status << ")\n";
  } else {
    out << "\nresult: INFEASIBLE - no design within the bounds meets every requirement; shown is "
           "the least-violation design (phase one: smallest sum of squared violations, "
        << f("%.4g", s.solution.violation) << "; phase two: the objective among those designs)\n"
        << "what would make it feasible, one requirement at a time:\n";
    for (const Relaxation& r : s.diagnosis.relaxations) out << "  " << r.text << "\n";
  }
  if (!s.verification.steps.empty()) {
    const std::string m = std::string("[").append(d.unit(Q::length)).append("]");
    out << "\n6DOF verification (2DOF target and band corrected by the 6DOF's differences)\n"
        << "  iteration  2DOF target " << m << "  2DOF band [cal]  2DOF apogee " << m
        << "  6DOF apogee " << m << "\n";
    for (const VerificationStep& step : s.verification.steps) {
      out << "  " << f("%-9.0f", step.iteration) << v("%17.1f", step.target_2dof, Q::length) << "  "
          << f("%6.4f", step.margin_min_2dof) << "-"
          << (step.margin_max_2dof ? f("%6.4f", *step.margin_max_2dof) : std::string("none  "))
          << v("%17.1f", step.apogee_2dof, Q::length) << v("%17.1f", step.apogee_6dof, Q::length)
          << "\n";
    }
  }
  if (s.verdict) {
    out << "\nverdict (2DOF and 6DOF): " << s.verdict->summary << "\n";
    for (const std::string& line : s.verdict->failures()) out << "  FAIL " << line << "\n";
  }
  if (stats) {
    out << "\nstatistics: " << s.solution.evaluations << " 2DOF flights, " << sol.iterations
        << " solver evaluations, " << f("%.1f", s.solution.seconds * 1e3) << " ms"
        << (!s.verification.steps.empty() ? " (last verification pass)" : "") << "\n";
  }
  if (s.robust) out << format_robust_text(*s.robust, d);
  return out.str();
}

OptimizeOutcome run_optimize_study(const Config& c, bool verify, bool stats,
                                   const std::filesystem::path& dir, int threads) {
  make_output_dir(dir);
  OptimizeOutcome outcome;
  outcome.study = compute_optimize_study(c, verify, threads);
  write_text_file(dir / "design.yaml", resolved_config_yaml(outcome.study.design));
  if (outcome.study.robust) {
    write_text_file(dir / "nominal_design.yaml",
                    resolved_config_yaml(outcome.study.nominal_design));
    write_text_file(dir / "robust.json", robust_json(*outcome.study.robust));
  }
  write_text_file(dir / "config.resolved.yaml", resolved_config_yaml(c));
  outcome.feasible = outcome.study.feasible;
  // A motor to be designed: what a team could buy instead.
  const std::string closest =
      c.motor_spec.designable()
          ? closest_catalog_motors_text(outcome.study.two.point.impulse,
                                        outcome.study.two.burn_time, Display(c.units)) +
                "\n"
          : "";
  outcome.text = format_optimize_text(outcome.study, stats, Display(c.units)) + closest + "wrote " +
                 (dir / "design.yaml").string() + " (takes caliber sim and caliber mc)" +
                 (outcome.study.robust ? ", nominal_design.yaml and robust.json" : "") + "\n";
  return outcome;
}

}  // namespace caliber
