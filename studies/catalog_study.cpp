#include "studies/catalog_study.hpp"

#include <omp.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <optional>
#include <sstream>

#include "lib/core/errors.hpp"
#include "lib/core/numbers.hpp"
#include "lib/io/csv.hpp"
#include "lib/io/output_file.hpp"

namespace caliber {

namespace {

const auto f = format_fixed;

MotorFilter filter_of(const MotorCatalogConfig& k) {
  MotorFilter filter;
  if (!k.classes.empty()) filter.classes = parse_class_range(k.classes);
  if (!k.impulse.empty()) filter.impulse = parse_impulse_range(k.impulse);
  return filter;  // the diameter is the mount's: a question of fit, reported per motor
}

std::string filter_text(const MotorCatalogConfig& k) {
  std::vector<std::string> parts;
  if (!k.classes.empty()) parts.push_back("class " + k.classes);
  if (!k.impulse.empty()) parts.push_back("impulse " + k.impulse);
  if (k.diameter) parts.push_back(f("%.0f", *k.diameter * 1e3) + " mm mount");
  if (k.max_length) parts.push_back("at most " + f("%.0f", *k.max_length * 1e3) + " mm long");
  std::string out;
  for (const std::string& p : parts) out += (out.empty() ? "" : ", ") + p;
  return out.empty() ? "every motor" : out;
}

// How far inside a requirement a design is, in the requirement's own scale (the apogee
// tolerance, 1 cal for the margins, the limit for the rest; design_problem.hpp): > 0 inside.
double scaled_margin(const Requirement& k, const DesignEvaluation& e) {
  const double v = k.value(e);
  switch (k.sense) {
    case Requirement::Sense::target:
      return 1.0 - std::abs(v - k.limit) / k.scale;
    case Requirement::Sense::at_least:
      return (v - k.limit) / k.scale;
    case Requirement::Sense::at_most:
      return (k.limit - v) / k.scale;
  }
  return 0.0;
}

// Scores a fitted candidate from its study: the requirements as asked at its 2DOF design.
void score(CatalogCandidate& c) {
  const OptimizeStudy& s = c.study;
  c.failed = 0;
  c.violation = 0.0;
  double smallest = INFINITY;  // the smallest scaled margin (the robust objective)
  for (const Requirement& k : s.checks) {
    const double m = scaled_margin(k, s.two);
    const bool ok = k.met(k.value(s.two));
    c.failed += !ok;
    if (!ok) c.violation += std::max(-m, 0.0);
    smallest = std::min(smallest, m);
  }
  switch (s.optimization.objective) {
    case Objective::min_impulse:
      c.score = s.two.point.impulse;
      break;
    case Objective::min_liftoff_mass:
      c.score = s.two.liftoff_mass;
      break;
    case Objective::robust:
    case Objective::max_probability:  // refused by compute_catalog_study
      c.score = -smallest;
      break;
  }
}

// Every check that ran agrees: the 2DOF design meets every requirement and, for the ones
// verified, the 6DOF flight of the same design does too (optimize/verdict.hpp).
bool meets(const CatalogCandidate& c) {
  if (!c.error.empty() || !c.unreachable.empty() || !c.study.feasible) return false;
  return !c.study.verdict || c.study.verdict->meets_every_requirement;
}

// Feasible first, by the objective; then by how far they miss; ties by name (the same order
// for any thread count).
bool better(const CatalogCandidate& a, const CatalogCandidate& b) {
  const bool ok_a = meets(a), ok_b = meets(b);
  if (ok_a != ok_b) return ok_a;
  if (a.error.empty() != b.error.empty()) return a.error.empty();
  if (a.unreachable.empty() != b.unreachable.empty()) return a.unreachable.empty();
  if (ok_a && a.score != b.score) return a.score < b.score;
  if (!ok_a && a.violation != b.violation) return a.violation < b.violation;
  if (a.motor.designation != b.motor.designation) return a.motor.designation < b.motor.designation;
  return a.motor.file < b.motor.file;
}

// [m] an upper bound of the apogee any design of the search can reach with this motor: the
// lightest empty mass allowed, no drag, no gravity loss, the thrust straight up. The ideal
// speed gain is Tsiolkovsky's dv = (I / m_p) ln(m0 / m1) with m0 = m1 + m_p; the rocket never
// flies faster than dv, so the burn climbs at most dv t_b and the coast dv^2 / 2g.
double apogee_bound(const Config& design, const CatalogMotor& m) {
  const VariableRange& r = design.optimization.empty_mass;
  const double empty = r.frozen ? design.rocket.mass.empty : r.min;
  const double dv =
      m.total_impulse / m.propellant_mass * std::log((empty + m.propellant_mass) / empty);
  return dv * m.burn_time + dv * dv / (2.0 * design.site.gravity);
}

void optimize_candidate(const Config& design, CatalogCandidate& c, bool verify) {
  try {
    c.study = compute_optimize_study(with_catalog_motor(design, c.motor), verify);
    c.verified = verify;
    c.error.clear();
    if (verify) {
      const SixDofCheck& six = c.study.verification.six;
      c.flight_error = six.error;
      if (six.error.empty()) c.apogee_6dof = six.result.flight.apogee;
    }
    score(c);
  } catch (const std::exception& e) {
    c.error = e.what();
  }
}

std::string verdict(const CatalogCandidate& c) {
  if (!c.flight_error.empty()) return "6DOF flight failed: " + c.flight_error;
  if (!c.study.feasible) {
    return "misses " + std::to_string(c.failed) + " (" + f("%.2f", c.violation) + " tolerances)";
  }
  if (!meets(c)) {
    const std::vector<std::string> failures = c.study.verdict->failures();
    return "the 6DOF check fails" + (failures.empty() ? std::string() : ": " + failures.front());
  }
  return c.verified ? "meets every requirement (2DOF and 6DOF)" : "meets every requirement (2DOF)";
}

// objective max-probability: the best motors that meet every requirement (2DOF and 6DOF) each
// get their max-probability design from their nominal optimum, on the same common samples, and
// are ranked among themselves on the count of samples meeting everything (then the smoothed
// estimate, then the name: the same order for any thread count). One motor after the other:
// each search uses every thread.
void rank_by_probability(const Config& design, CatalogStudy& s, int threads,
                         const ProgressFn& progress) {
  std::string source;
  const Config model = with_uncertainty_model(design, source);
  const int top = std::min(design.motor_spec.catalog->top, static_cast<int>(s.ranked.size()));
  int meeting = 0;
  while (meeting < top && meets(s.ranked[static_cast<std::size_t>(meeting)])) ++meeting;
  for (int i = 0; i < meeting; ++i) {
    CatalogCandidate& c = s.ranked[static_cast<std::size_t>(i)];
    const ProbabilityProblem p(with_catalog_motor(model, c.motor));
    const RobustSolution r = solve_max_probability(p, c.study.solution.result.point,
                                                   design.optimization.solver, threads);
    c.probability = r.estimate;
    c.probability_point = r.point;
    progress(i + 1, meeting);
  }
  std::stable_sort(s.ranked.begin(), s.ranked.begin() + meeting,
                   [](const CatalogCandidate& a, const CatalogCandidate& b) {
                     if (a.probability->met_all != b.probability->met_all)
                       return a.probability->met_all > b.probability->met_all;
                     if (a.probability->smooth != b.probability->smooth)
                       return a.probability->smooth > b.probability->smooth;
                     return better(a, b);
                   });
}

}  // namespace

std::string motor_fit_problem(const Config& design, const MotorCatalogConfig& k,
                              const CatalogMotor& m) {
  const RocketConfig& r = design.rocket;
  const MotorFilter mount;  // its tolerance: the same mount written as 75 or 76 mm
  if (k.diameter && std::abs(m.diameter - *k.diameter) > mount.diameter_tolerance) {
    return f("%.1f", m.diameter * 1e3) + " mm wide, the mount takes " +
           f("%.1f", *k.diameter * 1e3) + " mm";
  }
  if (!k.diameter && m.diameter >= r.diameter) {
    return f("%.1f", m.diameter * 1e3) + " mm wide, the body is " + f("%.1f", r.diameter * 1e3) +
           " mm";
  }
  const double room = k.max_length ? *k.max_length : r.length - r.nose.length;
  if (m.length > room) {
    return f("%.0f", m.length * 1e3) + " mm long, " +
           (k.max_length ? "the mount takes " : "the body aft of the nose is ") +
           f("%.0f", room * 1e3) + " mm";
  }
  try {
    with_catalog_motor(design, m);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

CatalogStudy compute_catalog_study(const Config& design, int threads, const ProgressFn& progress) {
  if (!design.motor_spec.catalog) {
    throw InputError(design.name + ": no motor.catalog section: nothing to choose from");
  }
  if (design.optimization.chance_constraints.any()) {
    throw InputError(design.name +
                     ": optimization.chance_constraints are not available in the catalog "
                     "search; choose a motor with the search (max-probability ranks the best "
                     "ones by probability), then give it as motor.file");
  }
  const bool by_probability = design.optimization.objective == Objective::max_probability;
  if (by_probability) {
    // The nominal search ranks and verifies for the lowest impulse; the probability pass below
    // then re-ranks the best ones. The uncertainty model is checked before any flight.
    const auto t0 = std::chrono::steady_clock::now();
    std::string source;
    const ProbabilityProblem check(with_uncertainty_model(design, source));
    Config nominal = design;
    nominal.optimization.objective = Objective::min_impulse;
    // The progress counts the probability searches too (at most `top` of them), after the
    // nominal search's own steps (reported from its threads, hence the atomic).
    const long searches = design.motor_spec.catalog->top;
    std::atomic<long> nominal_steps{0};
    const ProgressFn nominal_progress = [&](long done, long total) {
      nominal_steps = total;
      if (progress) progress(done, total + searches);
    };
    CatalogStudy s = compute_catalog_study(nominal, threads, nominal_progress);
    s.objective = Objective::max_probability;
    s.probability_source = source;
    s.probability_samples = check.study().samples;
    rank_by_probability(design, s, threads, [&](long done, long total) {
      if (progress) progress(nominal_steps + done, nominal_steps + total);
    });
    s.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return s;
  }
  const MotorCatalogConfig& k = *design.motor_spec.catalog;
  const auto t0 = std::chrono::steady_clock::now();
  CatalogStudy s;
  s.design_name = design.name;
  s.folder = k.folder.empty() ? shipped_motor_catalog() : k.folder;
  s.filter_text = filter_text(k);
  s.objective = design.optimization.objective;
  const MotorCatalog catalog = load_motor_catalog({s.folder});
  s.skipped = catalog.skipped;
  s.catalog_size = static_cast<int>(catalog.motors.size());
  const std::vector<CatalogMotor> matching = filter_motors(catalog.motors, filter_of(k));
  s.matching = static_cast<int>(matching.size());
  for (const CatalogMotor& m : matching) {
    CatalogCandidate c(m);
    c.rejected = motor_fit_problem(design, k, m);
    (c.rejected.empty() ? s.ranked : s.unfit).push_back(std::move(c));
  }

  // Each candidate is its own optimization (no state shared between them): a parallel loop
  // whose results land in fixed slots, so the ranking is the same for any thread count.
  const int n = static_cast<int>(s.ranked.size());
  const int top = std::min(k.top, n);
  // The energy bound first (microseconds each): a motor that cannot reach the band is not
  // worth an optimization, and not counted as a step of the progress (its ETA would be off).
  const double lowest = design.requirements.apogee - design.requirements.apogee_tolerance;
  long reachable = 0;
  for (CatalogCandidate& c : s.ranked) {
    const double bound = apogee_bound(design, c.motor);
    if (bound < lowest) {
      c.unreachable = "cannot reach the apogee band: at most " +
                      Display(design.units).with_unit("%.0f", bound, Quantity::length) +
                      " without drag (energy bound at the lightest empty mass)";
      c.violation = (lowest - bound) / design.requirements.apogee_tolerance;
      c.failed = 1;
    } else {
      ++reachable;
    }
  }
  // Steps: the 2DOF optimization of every motor that can reach the band, then the best ones'
  // 6DOF loop (as many as there are such motors among the best, known after the ranking).
  long steps = reachable + std::min<long>(top, reachable);
  std::atomic<long> done{0};
  auto step = [&] {
    const long at = ++done;
    if (progress) progress(at, steps);
  };
#pragma omp parallel for schedule(dynamic) \
    num_threads(threads > 0 ? threads : omp_get_max_threads())
  for (int i = 0; i < n; ++i) {
    CatalogCandidate& c = s.ranked[static_cast<std::size_t>(i)];
    if (!c.unreachable.empty()) continue;
    optimize_candidate(design, c, false);
    step();
  }
  std::sort(s.ranked.begin(), s.ranked.end(), better);
  steps =
      reachable + std::count_if(s.ranked.begin(), s.ranked.begin() + top,
                                [](const CatalogCandidate& c) { return c.unreachable.empty(); });

  // The best ones again with the 6DOF verification loop (the 2DOF target and band corrected by
  // the 6DOF's misses) and the verdict of both, then ranked among themselves on it.
#pragma omp parallel for schedule(dynamic) \
    num_threads(threads > 0 ? threads : omp_get_max_threads())
  for (int i = 0; i < top; ++i) {
    CatalogCandidate& c = s.ranked[static_cast<std::size_t>(i)];
    if (!c.unreachable.empty()) continue;
    if (c.error.empty()) optimize_candidate(design, c, true);
    step();
  }
  std::sort(s.ranked.begin(), s.ranked.begin() + top, better);
  s.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return s;
}

std::string format_catalog_text(const CatalogStudy& s, const Display& d) {
  using Q = Quantity;
  const auto v = [&](const char* format, double x, Q q) { return d.number(format, x, q); };
  std::ostringstream out;
  const long unreachable =
      std::count_if(s.ranked.begin(), s.ranked.end(),
                    [](const CatalogCandidate& c) { return !c.unreachable.empty(); });
  static const char* objectives[] = {"lowest total impulse", "lowest lift-off mass",
                                     "largest smallest margin", "highest probability"};
  out << "motor selection: " << s.design_name << ", catalog " << s.folder << "\n  " << s.matching
      << " of " << s.catalog_size << " motors match (" << s.filter_text << "), " << s.ranked.size()
      << " fit the airframe, " << unreachable
      << " of them too weak for the band by an energy bound; the others flown as they are "
         "(never rescaled) with empty mass and fin size optimized; ranked: requirements met "
         "first, then "
      << (s.objective == Objective::max_probability
              ? std::string("lowest total impulse, the best ones then on their probability "
                            "(below)")
              : std::string(objectives[static_cast<int>(s.objective)]))
      << "; " << f("%.1f", s.seconds) << " s\n";
  if (!s.skipped.empty()) {
    out << "  " << s.skipped.size() << " catalog file(s) skipped:\n";
    for (const SkippedFile& k : s.skipped) out << "    " << k.message << "\n";
  }
  // Motor diameters stay in mm in both systems: the size classes motors are sold by.
  out << (d.si() ? "\n  rank  motor              maker      dia mm  impulse N s  burn s  empty kg  "
                   "fin D m  apogee m   SM min    SM max  liftoff kg  6DOF apogee m  verdict\n"
                 : "\n  rank  motor              maker     dia mm impulse lbf s  burn s  empty lb "
                   "fin D ft apogee ft   SM min    SM max  liftoff lb 6DOF apogee ft  verdict\n");
  int rank = 0;
  for (const CatalogCandidate& c : s.ranked) {
    ++rank;
    out << "  " << f("%4.0f", rank) << "  ";
    std::string name = c.motor.designation;
    name.resize(std::max<std::size_t>(name.size(), 17), ' ');
    std::string maker = c.motor.manufacturer;
    maker.resize(std::max<std::size_t>(maker.size(), 9), ' ');
    out << name << "  " << maker << f("%7.1f", c.motor.diameter * 1e3)
        << v("%13.0f", c.motor.total_impulse, Q::impulse) << f("%8.2f", c.motor.burn_time);
    if (!c.error.empty()) {
      out << "  could not be optimized: " << c.error << "\n";
      continue;
    }
    if (!c.unreachable.empty()) {
      out << "  " << c.unreachable << "\n";
      continue;
    }
    const DesignEvaluation& e = c.study.two;
    out << v("%10.2f", e.point.empty_mass, Q::mass) << v("%9.4f", e.point.fin_size, Q::length)
        << v("%10.1f", e.flight.apogee, Q::length) << f("%9.2f", e.margins.min.margin)
        << f("%10.2f", e.margins.max.margin) << v("%12.2f", e.liftoff_mass, Q::mass)
        << (std::isnan(c.apogee_6dof) ? std::string(15, ' ')
                                      : v("%15.1f", c.apogee_6dof, Q::length))
        << "  " << verdict(c) << "\n";
  }
  if (s.objective == Objective::max_probability) {
    out << "\n  P(every requirement) at each motor's max-probability design (empty mass, fin size"
           " optimized again), "
        << s.probability_samples << " common 2DOF samples of " << s.probability_source
        << "; the best motors meeting every requirement, ranked on it:\n";
    bool any = false;
    for (const CatalogCandidate& c : s.ranked) {
      if (!c.probability) continue;
      any = true;
      const Probability p = c.probability->all();
      std::string name = c.motor.designation;
      name.resize(std::max<std::size_t>(name.size(), 17), ' ');
      out << "    " << name << f("%6.1f", 100 * p.estimate) << " % [" << f("%.1f", 100 * p.low)
          << ", " << f("%.1f", 100 * p.high) << "] (" << c.probability->met_all << " of "
          << c.probability->samples << ")\n";
    }
    if (!any) out << "    none: no motor among the best meets every requirement nominally\n";
  }
  if (!s.unfit.empty()) {
    out << "\n  " << s.unfit.size() << " matching motor(s) do not fit:\n";
    for (const CatalogCandidate& c : s.unfit) {
      out << "    " << c.motor.designation << " (" << c.motor.manufacturer << "): " << c.rejected
          << "\n";
    }
  }
  if (const CatalogCandidate* b = s.best()) {
    out << "\n  chosen: " << b->motor.designation << " (" << b->motor.manufacturer << ", "
        << b->motor.file << ")"
        << (meets(*b) ? "" : ": no catalog motor meets every requirement; this one misses least")
        << "\n";
  } else {
    out << "\n  no catalog motor fits this airframe\n";
  }
  return out.str();
}

std::string catalog_ranking_csv(const CatalogStudy& s) {
  CsvWriter w;
  w.header({"rank",
            "designation",
            "manufacturer",
            "diameter_m",
            "length_m",
            "total_impulse_Ns",
            "average_thrust_N",
            "burn_time_s",
            "propellant_kg",
            "case_kg",
            "empty_mass_kg",
            "fin_size_m",
            "apogee_m",
            "sm_min_cal",
            "sm_max_cal",
            "liftoff_mass_kg",
            "rail_exit_speed_m_s",
            "max_mach",
            "checked_with",
            "meets_requirements",
            "requirements_missed",
            "violation",
            "error",
            "p_all_in_loop",
            "file"});
  int rank = 0;
  for (const CatalogCandidate& c : s.ranked) {
    const CatalogMotor& m = c.motor;
    w.integer(++rank).text(m.designation).text(m.manufacturer);
    w.numbers({m.diameter, m.length, m.total_impulse, m.average_thrust, m.burn_time,
               m.propellant_mass, m.total_mass - m.propellant_mass});
    if (c.error.empty() && c.unreachable.empty()) {
      const DesignEvaluation& e = c.study.two;
      w.numbers({e.point.empty_mass, e.point.fin_size, e.flight.apogee, e.margins.min.margin,
                 e.margins.max.margin, e.liftoff_mass, e.flight.rail_exit_speed,
                 e.flight.max_mach});
      w.number(c.apogee_6dof).text(c.verified ? "true" : "false");
      w.text(meets(c) ? "true" : "false");
      w.integer(c.failed).number(c.violation).text(c.flight_error);
    } else {
      for (int i = 0; i < 8; ++i) w.empty();
      w.empty().empty().text("false").integer(c.failed).number(c.violation);
      w.text(c.error.empty() ? c.unreachable : c.error);
    }
    // objective max-probability: P(every requirement) at the motor's robust design.
    if (c.probability) {
      w.number(c.probability->all().estimate);
    } else {
      w.empty();
    }
    w.text(m.file).end_row();
  }
  return w.str();
}

CatalogStudy run_catalog_study(const Config& design, int threads, const std::filesystem::path& dir,
                               const ProgressFn& progress) {
  make_output_dir(dir);
  std::optional<ProgressLine> own;
  if (!progress) own.emplace("caliber: motor selection", "optimizations", 0);
  CatalogStudy s = compute_catalog_study(design, threads, progress ? progress : own->fn());
  if (own) own->finish();
  write_text_file(dir / "catalog_ranking.csv", catalog_ranking_csv(s));
  return s;
}

std::vector<CatalogMotor> closest_catalog_motors(const std::vector<CatalogMotor>& motors,
                                                 double total_impulse, double burn_time,
                                                 std::size_t count) {
  const auto distance = [&](const CatalogMotor& m) {
    return std::hypot(std::log(m.total_impulse / total_impulse), std::log(m.burn_time / burn_time));
  };
  std::vector<CatalogMotor> out = motors;
  std::stable_sort(out.begin(), out.end(), [&](const CatalogMotor& a, const CatalogMotor& b) {
    return distance(a) < distance(b);
  });
  if (out.size() > count) out.erase(out.begin() + static_cast<std::ptrdiff_t>(count), out.end());
  return out;
}

std::string closest_catalog_motors_text(double total_impulse, double burn_time, const Display& d) {
  try {
    const MotorCatalog catalog = load_motor_catalog({shipped_motor_catalog()});
    std::ostringstream out;
    out << "catalog motors closest to " << d.with_unit("%.0f", total_impulse, Quantity::impulse)
        << " in " << f("%.2f", burn_time)
        << " s (shipped catalog; choose one with motor.catalog):\n";
    for (const CatalogMotor& m :
         closest_catalog_motors(catalog.motors, total_impulse, burn_time, 3)) {
      // Diameters stay in mm in both systems: the size classes motors are sold by (98 mm).
      out << "  " << m.designation << " (" << m.manufacturer << ", " << f("%.0f", m.diameter * 1e3)
          << " mm): " << d.with_unit("%.0f", m.total_impulse, Quantity::impulse) << " in "
          << f("%.2f", m.burn_time) << " s, " << d.with_unit("%.2f", m.total_mass, Quantity::mass)
          << "\n";
    }
    return out.str();
  } catch (const InputError&) {
    return "";  // no shipped catalog beside this binary: nothing to compare with
  }
}

}  // namespace caliber
