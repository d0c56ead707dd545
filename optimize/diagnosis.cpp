#include "optimize/diagnosis.hpp"

#include <algorithm>
#include <cmath>
#include <map>

#include "lib/aero/aero_model.hpp"
#include "lib/core/errors.hpp"
#include "lib/core/numbers.hpp"
#include "lib/core/units.hpp"
#include "sim/integrators.hpp"

namespace caliber {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
using Kind = Requirement::Kind;
using Sense = Requirement::Sense;

std::string fixed(double x, int digits) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, x);
  return buf;
}

// A root of g on [a, b] (g(a), g(b) of opposite signs) to `tol` in g: find_root's bracketing
// iteration, ended as soon as |g| < tol (each evaluation here is a flight, and the margins are
// smooth only to ~1e-10 cal).
template <class G>
double root(const G& g, double a, double b, double ga, double gb, double tol) {
  return find_root(
      [&](double x) {
        const double v = g(x);
        return std::abs(v) < tol ? 0.0 : v;
      },
      a, b, ga, gb);
}

}  // namespace

LaunchWindLimit launch_wind_limit(const DesignProblem& p, const DesignEvaluation& e) {
  const Config c = p.design_config(e.point);
  const SemiEmpiricalAero aero = aero_model(c);
  const MarginSample& x = e.margins.rail_exit;
  // A cross wind w = V tan(alpha) at rail exit: airspeed V / cos(alpha).
  auto margin = [&](double alpha) {
    return (aero.x_cp(alpha, x.mach / std::cos(alpha)) - x.x_cg) / aero.diameter();
  };
  LaunchWindLimit out;
  out.margin_required = p.config().requirements.launch_wind_margin;
  const double need = out.margin_required;
  const double speed = e.flight.rail_exit_speed;
  if (margin(0.0) < need) {
    out.kind = LaunchWindLimit::Kind::none;
    return out;
  }
  // Scan in steps of 0.25 deg to 30 deg (the range the margin model is built for), then the
  // root of the first crossing.
  const double step = deg_to_rad(0.25);
  double a0 = 0.0, g0 = margin(0.0) - need;
  for (int k = 1; k <= 120; ++k) {
    const double a1 = k * step, g1 = margin(a1) - need;
    if (g1 < 0.0) {
      out.alpha = root([&](double a) { return margin(a) - need; }, a0, a1, g0, g1, 1e-12);
      out.wind = speed * std::tan(out.alpha);
      return out;
    }
    a0 = a1;
    g0 = g1;
  }
  out.kind = LaunchWindLimit::Kind::beyond_range;
  out.alpha = a0;
  out.wind = speed * std::tan(a0);
  return out;
}

MarginBudget margin_budget(const DesignProblem& p, const DesignEvaluation& e) {
  const RequirementsConfig& r = p.config().requirements;
  const double d = p.config().rocket.diameter;
  MarginBudget b;
  b.band_min = r.static_margin_min;
  if (r.static_margin_max) b.band_max = *r.static_margin_max;
  b.spread = e.margins.max.margin - e.margins.min.margin;
  b.cg_part = (e.margins.min.x_cg - e.margins.max.x_cg) / d;
  b.mach_part = (e.margins.max.x_cp - e.margins.min.x_cp) / d;
  b.cg_travel_length = e.cg_loaded - e.cg_empty;
  b.cg_travel = b.cg_travel_length / d;
  b.design_wind = p.config().optimization.design_wind;
  b.alpha_design_wind = e.alpha_design_wind;
  b.wind_part = e.margins.rail_exit.margin - e.sm_design_wind;
  b.launch_wind = launch_wind_limit(p, e);
  return b;
}

FinWindow fin_window(const DesignProblem& p, const DesignPoint& at) {
  FinWindow w;
  const double lo = p.lower_bound(2), hi = p.upper_bound(2);
  std::map<double, DesignEvaluation> cache;
  auto eval = [&](double size) -> const DesignEvaluation& {
    auto it = cache.find(size);
    if (it != cache.end()) return it->second;
    DesignPoint q = at;
    q.fin_size = size;
    return cache.emplace(size, p.evaluate(q)).first->second;
  };
  // g(D) = value - limit for each margin requirement; every one grows with the fins (their
  // lift moves the centre of pressure aft faster than their mass moves the CG).
  struct Edge {
    const Requirement* q;
    bool lower;  // sets a smallest D
  };
  std::vector<Edge> edges;
  for (const Requirement& q : p.requirements()) {
    if (q.kind == Kind::margin_min || q.kind == Kind::launch_wind) edges.push_back({&q, true});
    if (q.kind == Kind::margin_max) edges.push_back({&q, false});
  }
  double lower = lo, upper = hi;
  bool found_lower = true, found_upper = true;
  std::string notes;
  // The notes are for people: in the design's units.
  const Display disp(p.config().units);
  const auto len = [&](double x) { return disp.with_unit("%.4f", x, Quantity::length); };
  const auto at_size = [&](const Requirement& q, double size, double value) {
    return " (D " + len(size) + ": " + fixed(disp.value(value, q.quantity), 3) + " " +
           q.shown_unit(disp) + "); ";
  };
  try {
    for (const Edge& edge : edges) {
      auto g = [&](double size) { return edge.q->value(eval(size)) - edge.q->limit; };
      const double g_lo = g(lo), g_hi = g(hi);
      if (edge.lower) {
        if (g_lo >= 0.0) continue;  // met already by the smallest fins
        if (g_hi < 0.0) {
          found_lower = false;
          notes += edge.q->text(disp) + " is not met even by the largest fins" +
                   at_size(*edge.q, hi, edge.q->value(eval(hi)));
          continue;
        }
        lower = std::max(lower, root(g, lo, hi, g_lo, g_hi, 1e-9));
      } else {
        if (g_hi <= 0.0) continue;  // met still by the largest fins
        if (g_lo > 0.0) {
          found_upper = false;
          notes += edge.q->text(disp) + " is exceeded even by the smallest fins" +
                   at_size(*edge.q, lo, edge.q->value(eval(lo)));
          continue;
        }
        upper = std::min(upper, root(g, lo, hi, g_lo, g_hi, 1e-9));
      }
    }
  } catch (const SimulationError& err) {
    w.note = std::string("the fin window could not be computed: ") + err.what();
    return w;
  }
  w.lower_clipped = found_lower && lower == lo;
  w.upper_clipped = found_upper && upper == hi;
  w.needs_at_least = found_lower ? lower : kNaN;
  w.allows_at_most = found_upper ? upper : kNaN;
  w.empty = !(found_lower && found_upper && lower <= upper);
  if (!w.empty) {
    w.lower = lower;
    w.upper = upper;
    if (w.lower_clipped) notes += "the lower edge is the fin-size bound " + len(lo) + "; ";
    if (w.upper_clipped) notes += "the upper edge is the fin-size bound " + len(hi) + "; ";
  } else if (found_lower && found_upper) {
    notes += "the lower margin limits need D >= " + len(lower) +
             ", the upper one allows D <= " + len(upper) + ": no fin size meets both; ";
  }
  if (!notes.empty()) notes.resize(notes.size() - 2);
  w.note = notes;
  return w;
}

Diagnosis diagnose(const Config& config, const DesignSolution& s, SolverKind solver) {
  Diagnosis out;
  const DesignProblem p(config);
  const DesignEvaluation e = p.evaluate(s.result.point);
  out.budget = margin_budget(p, e);
  out.fins = fin_window(p, s.result.point);
  if (s.feasible) return out;
  const double d = config.rocket.diameter;
  // The findings are for people: in the design's units.
  const Display disp(config.units);
  const auto speed = [&](const char* format, double x) {
    return disp.with_unit(format, x, Quantity::speed);
  };
  const std::vector<Requirement>& req = p.requirements();
  bool margin_binds = false, apogee_binds = false;
  for (std::size_t i = 0; i < req.size(); ++i) {
    const Requirement& q = req[i];
    if (q.physical || q.met(q.value(e))) continue;
    margin_binds |=
        q.kind == Kind::margin_min || q.kind == Kind::margin_max || q.kind == Kind::launch_wind;
    apogee_binds |= q.kind == Kind::apogee;
    // The nearest relaxation of this requirement alone: min r with its row <= r and every
    // other requirement held.
    ProblemOptions o;
    o.relax_requirement = static_cast<int>(i);
    o.start = s.result.point;
    Relaxation x;
    x.requirement = q.text(disp);
    x.unit = q.unit;
    x.current = q.limit;
    try {
      const DesignProblem relaxed(config, o);
      const SolverResult r = solve_design(relaxed, solver);
      const double by = r.z.back() * q.scale;
      x.design = r.point;
      x.suffices = worst_violation(relaxed, r.constraints) <= 1e-5;
      const DesignEvaluation er = p.evaluate(r.point);
      switch (q.kind) {
        case Kind::apogee:
          x.what = "apogee";
          x.needed = er.flight.apogee;
          x.text = "the apogee nearest the target that meets the other requirements is " +
                   disp.with_unit("%.1f", er.flight.apogee, Quantity::length) + " (band " +
                   disp.number("%.0f", q.limit - q.scale, Quantity::length) + " to " +
                   disp.with_unit("%.0f", q.limit + q.scale, Quantity::length) + ")";
          break;
        case Kind::margin_min:
          x.what = "lower limit of the static margin";
          x.needed = q.limit - by;
          x.text = "the lower static-margin limit would have to be " + fixed(x.needed, 3) +
                   " cal (now " + fixed(q.limit, 3) + ")";
          break;
        case Kind::margin_max:
          x.what = "upper limit of the static margin";
          x.needed = q.limit + by;
          x.text = "the upper static-margin limit would have to be " + fixed(x.needed, 3) +
                   " cal, a band " + fixed(x.needed - config.requirements.static_margin_min, 3) +
                   " cal wide (now " + fixed(q.limit - config.requirements.static_margin_min, 3) +
                   ")";
          break;
        case Kind::launch_wind: {
          x.what = "launch wind";
          const LaunchWindLimit lw = launch_wind_limit(p, er);
          x.current = *config.requirements.min_launch_wind;
          x.needed = lw.wind;
          x.unit = "m/s";
          x.text = "the largest launch wind of a design meeting the other requirements is " +
                   speed("%.2f", lw.wind) + " (required " + speed("%.2f", x.current) +
                   "): its margin at rail exit in " + speed("%.1f", x.current) + " is " +
                   fixed(er.sm_required_wind, 3) + " cal against " + fixed(q.limit, 3);
          break;
        }
        default:
          x.what = q.name;
          x.needed = q.sense == Sense::at_least ? q.limit - by : q.limit + by;
          x.text = "the " + q.name + " limit would have to be " +
                   fixed(disp.value(x.needed, q.quantity), 3) + " " + q.shown_unit(disp) +
                   " (now " + fixed(disp.value(q.limit, q.quantity), 3) + ")";
          break;
      }
      if (!x.suffices) x.text += "; relaxing it alone is not enough";
    } catch (const SimulationError& err) {
      x.what = q.name;
      x.text = "its relaxation could not be computed: " + std::string(err.what());
    }
    out.relaxations.push_back(x);
  }
  if (margin_binds) {
    // The CG travel the structure must not exceed: the largest factor k of the CG's travel
    // about the empty CG with which a design meets every requirement.
    ProblemOptions o;
    o.maximize_cg_travel_factor = true;
    o.start = s.result.point;
    Relaxation x;
    x.what = "CG travel";
    x.unit = "cal";
    x.current = out.budget.cg_travel;
    try {
      const DesignProblem relaxed(config, o);
      const SolverResult r = solve_design(relaxed, solver);
      x.design = r.point;
      x.suffices = worst_violation(relaxed, r.constraints) <= 1e-5;
      const DesignEvaluation er = relaxed.evaluate(r.point);
      x.needed = (er.cg_loaded - er.cg_empty) / d;
      x.requirement = "CG travel from ignition to burnout";
      DesignPoint full = r.point;
      full.cg_travel_factor = 1.0;
      const DesignEvaluation ef = p.evaluate(full);
      const double own = (ef.cg_loaded - ef.cg_empty) / d;
      x.text = x.suffices
                   ? "the CG must travel no more than " + fixed(x.needed, 3) + " cal (" +
                         disp.short_length(disp.si() ? "%.1f" : "%.2f", x.needed * d) +
                         ") from ignition to burnout, " + fixed(100 * r.point.cg_travel_factor, 1) +
                         " % of the " + fixed(own, 3) + " cal this design's propellant gives"
                   : "even a CG that did not travel would not meet every requirement";
    } catch (const SimulationError& err) {
      x.text = "the CG-travel relaxation could not be computed: " + std::string(err.what());
    }
    out.relaxations.push_back(x);
  }
  if (apogee_binds && p.is_free(0) && s.result.point.impulse >= p.upper_bound(0) * (1 - 1e-6)) {
    // The extra impulse: the bound lifted to twice its value.
    Config more = config;
    more.optimization.impulse.max *= 2.0;
    Relaxation x;
    x.what = "total impulse";
    x.unit = "N s";
    x.current = config.optimization.impulse.max;
    x.requirement = "impulse bound " + disp.with_unit("%.0f", x.current, Quantity::impulse);
    try {
      const DesignSolution m = solve_requirements(more, solver);
      x.design = m.result.point;
      x.suffices = m.feasible;
      x.needed = m.result.point.impulse;
      x.text = m.feasible
                   ? "an impulse of " + disp.with_unit("%.0f", x.needed, Quantity::impulse) + " (" +
                         disp.with_unit("%.0f", x.needed - x.current, Quantity::impulse) +
                         " more than the bound) meets every requirement"
                   : "even twice the impulse bound does not meet every requirement";
    } catch (const SimulationError& err) {
      x.text = "the impulse relaxation could not be computed: " + std::string(err.what());
    }
    out.relaxations.push_back(x);
  }
  return out;
}

}  // namespace caliber
