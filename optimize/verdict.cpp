#include "optimize/verdict.hpp"

#include <cmath>
#include <cstdio>

#include "lib/core/units.hpp"
#include "optimize/diagnosis.hpp"

namespace caliber {
namespace {

using Kind = Requirement::Kind;

std::string fixed(double x, int digits) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, x);
  return buf;
}

// Where a margin sample lies in the flight, in words.
std::string where(const MarginSample& m, const FlightResult& f) {
  const std::string at = "t " + fixed(m.time, 2) + " s, Mach " + fixed(m.mach, 3);
  auto near = [&](double t) { return std::abs(m.time - t) <= 1e-6 * std::max(1.0, t); };
  if (near(f.rail_exit_time)) return "at rail exit (" + at + ")";
  if (near(f.burnout_time)) return "at burnout (" + at + ")";
  if (near(f.apogee_time)) return "at apogee (" + at + ")";
  return "at " + at;
}

}  // namespace

AscentMargins six_dof_margins(const RigidBodyVehicle& v,
                              const std::vector<Trajectory6DSample>& trajectory) {
  AscentMargins out;
  if (v.stability.empty()) return out;
  bool first = true;
  for (const Trajectory6DSample& s : trajectory) {
    if (s.on_rail) continue;
    MarginSample m;
    m.time = s.time;
    m.mach = s.mach;
    m.x_cg = v.mass.at(v.motor.burned_fraction(s.time)).cg;
    m.x_cp = v.stability.x_cp(0.0, s.mach);
    m.margin = (m.x_cp - m.x_cg) / v.diameter;
    if (first) out.rail_exit = out.min = out.max = m;
    first = false;
    if (m.margin < out.min.margin) out.min = m;
    if (m.margin > out.max.margin) out.max = m;
  }
  return out;
}

std::vector<std::string> Verdict::failures() const {
  std::vector<std::string> out;
  for (const VerdictCheck& c : checks) {
    if (!c.counted || c.pass) continue;
    std::string line = c.stage + ": " + c.requirement;
    if (std::isfinite(c.value)) {
      line += ": " + fixed(c.value, 3) + (c.unit.empty() ? "" : " " + c.unit);
    }
    if (!c.where.empty()) line += " " + c.where;
    out.push_back(line);
  }
  return out;
}

namespace {

// The verdict and its sentence from the checks: every counted check passes and the 6DOF was
// flown.
void conclude(Verdict& v) {
  bool all = true;
  for (const VerdictCheck& c : v.checks) all &= !c.counted || c.pass;
  v.meets_every_requirement = all && v.six_dof_checked;
  const std::vector<std::string> failed = v.failures();
  if (v.meets_every_requirement) {
    v.summary = "The design meets every requirement in the 2DOF optimum and its 6DOF check" +
                std::string(v.monte_carlo_checked
                                ? ", and in the Monte Carlo check."
                                : " (the Monte Carlo check is not part of this verdict).");
  } else if (failed.empty()) {
    v.summary = "The 2DOF optimum meets every requirement; it has not been checked in 6DOF.";
  } else {
    v.summary = "The design does not meet every requirement: " + std::to_string(failed.size()) +
                " check" + (failed.size() > 1 ? "s fail" : " fails") + " (" + failed.front() +
                (failed.size() > 1 ? "; ..." : "") + ").";
  }
}

}  // namespace

void Verdict::add(VerdictCheck check) {
  checks.push_back(std::move(check));
  conclude(*this);
}

Verdict make_verdict(const DesignProblem& p, const DesignEvaluation& two,
                     const std::optional<SixDofCheck>& six,
                     const std::optional<MonteCarloOutcome>& mc, const Display& display) {
  Verdict v;
  const Display& d = display;
  // A requirement's check in the display's units.
  const auto check = [&](const std::string& stage, const Requirement& q, double value,
                         const std::string& at) {
    return VerdictCheck{stage,
                        q.text(d),
                        d.value(value, q.quantity),
                        d.value(q.limit, q.quantity),
                        q.shown_unit(d),
                        q.met(value),
                        true,
                        at};
  };
  const std::string speed_unit(d.unit(Quantity::speed));
  const RequirementsConfig& r = p.config().requirements;
  const std::string s2 = "2DOF optimum", s6 = "6DOF check", smc = "Monte Carlo";
  // The 2DOF optimum: every requirement of the design problem.
  for (const Requirement& q : p.requirements()) {
    VerdictCheck c = check(s2, q, q.value(two), "");
    if (q.kind == Kind::margin_min) c.where = where(two.margins.min, two.flight);
    if (q.kind == Kind::margin_max) c.where = where(two.margins.max, two.flight);
    if (q.kind == Kind::launch_wind) {
      c.where = "at rail exit, alpha " +
                fixed(rad_to_deg(std::atan2(*r.min_launch_wind, two.flight.rail_exit_speed)), 1) +
                " deg";
    }
    v.checks.push_back(c);
  }
  // The wind case at the design wind: always reported, required only as min_launch_wind.
  const LaunchWindLimit lw = launch_wind_limit(p, two);
  const double design_wind = p.config().optimization.design_wind;
  VerdictCheck wind{
      s2,
      "launch-wind limit (margin at rail exit >= " + fixed(lw.margin_required, 3) + " cal)",
      d.value(lw.wind, Quantity::speed),
      d.value(design_wind, Quantity::speed),
      speed_unit,
      lw.wind >= design_wind,
      false,
      "design wind " + fixed(d.value(design_wind, Quantity::speed), 1) + " " + speed_unit +
          ": margin at rail exit " + fixed(two.sm_design_wind, 3) + " cal at alpha " +
          fixed(rad_to_deg(two.alpha_design_wind), 1) + " deg"};
  if (lw.kind == LaunchWindLimit::Kind::beyond_range) wind.where += "; the limit is beyond 30 deg";
  v.checks.push_back(wind);
  // The 6DOF check of the same design.
  if (six) {
    v.six_dof_checked = true;
    if (!six->error.empty()) {
      v.checks.push_back(
          {s6, "6DOF flight to apogee", NAN, NAN, "", false, true, "failed: " + six->error});
    } else {
      const FlightResult& f = six->result.flight;
      for (const Requirement& q : p.requirements()) {
        double value = NAN;
        std::string at;
        switch (q.kind) {
          case Kind::apogee:
            value = f.apogee;
            break;
          case Kind::margin_min:
            value = six->margins.min.margin;
            at = where(six->margins.min, f);
            break;
          case Kind::margin_max:
            value = six->margins.max.margin;
            at = where(six->margins.max, f);
            break;
          case Kind::max_mach:
            value = f.max_mach;
            break;
          case Kind::min_rail_exit_speed:
            value = f.rail_exit_speed;
            break;
          case Kind::max_acceleration:
            value = f.max_acceleration;
            break;
          default:
            continue;  // not a flight output (thrust-to-weight, structure) or judged below
        }
        v.checks.push_back(check(s6, q, value, at));
      }
      // The wind the 6DOF flew: a requirement when it is within the required launch wind.
      const bool required = r.min_launch_wind && six->crosswind <= *r.min_launch_wind + 1e-9;
      v.checks.push_back(
          {s6,
           "static margin at rail exit in the flown wind >= " + fixed(r.launch_wind_margin, 3) +
               " cal",
           f.static_margin_rail_exit, r.launch_wind_margin, "cal",
           f.static_margin_rail_exit >= r.launch_wind_margin - 1e-6, required,
           "cross wind " + fixed(d.value(six->crosswind, Quantity::speed), 1) + " " + speed_unit +
               ", alpha " + fixed(rad_to_deg(f.rail_exit_alpha), 1) + " deg"});
      if (six->result.max_mach_beyond_tables > 0.0 || six->result.table_range_evaluations > 0) {
        v.checks.push_back({s6, "stays within its aerodynamic tables", NAN, NAN, "", false, false,
                            std::to_string(six->result.table_range_evaluations) +
                                " evaluations held at the tables' edge"});
      }
    }
  }
  if (mc) {
    v.monte_carlo_checked = true;
    const double pr = mc->samples > 0 ? static_cast<double>(mc->met) / mc->samples : 0.0;
    v.checks.push_back(
        {smc,
         "probability of meeting every requirement >= " + fixed(100 * r.min_probability, 1) + " %",
         100 * pr, 100 * r.min_probability, "%", pr >= r.min_probability, true,
         "of " + std::to_string(mc->samples) + " samples (95 % interval " +
             fixed(100 * mc->low, 2) + " to " + fixed(100 * mc->high, 2) + " %)"});
  }
  conclude(v);
  return v;
}

}  // namespace caliber
