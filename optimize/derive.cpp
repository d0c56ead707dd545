#include "optimize/derive.hpp"

#include <cmath>

#include "lib/core/errors.hpp"
#include "sim/flight6d.hpp"
#include "sim/integrators.hpp"

namespace caliber {
namespace {

using Kind = Requirement::Kind;

// The fins of one map point re-sized: the smallest meeting the margin requirements, or where
// none does, the size at which the band's two violations are equal (phase one's choice for a
// band narrower than the margin's spread: SM_min + SM_max = min + max).
void resize_fins(const DesignProblem& p, MapPoint& pt, double d0) {
  const DesignPoint at{pt.impulse, pt.empty_mass, d0, 1.0};
  pt.fins = fin_window(p, at);
  const RequirementsConfig& r = p.config().requirements;
  const double lo = p.lower_bound(2), hi = p.upper_bound(2);
  double size = pt.fins.lower;
  if (pt.fins.empty) {
    if (r.static_margin_max && std::isfinite(pt.fins.needs_at_least) &&
        std::isfinite(pt.fins.allows_at_most)) {
      const double mid = r.static_margin_min + *r.static_margin_max;
      auto g = [&](double s) {
        DesignPoint q = at;
        q.fin_size = s;
        const DesignEvaluation e = p.evaluate(q);
        return e.margins.min.margin + e.margins.max.margin - mid;
      };
      const double a = pt.fins.allows_at_most, b = pt.fins.needs_at_least;
      size = find_root(g, a, b, g(a), g(b));
    } else if (std::isfinite(pt.fins.needs_at_least)) {
      size = pt.fins.needs_at_least;
    } else {
      size = std::isfinite(pt.fins.allows_at_most) ? pt.fins.allows_at_most : hi;
    }
  }
  if (!std::isfinite(size)) size = lo;
  pt.resized_fin_size = size;
  const DesignEvaluation e = p.evaluate({pt.impulse, pt.empty_mass, size, 1.0});
  pt.resized_margin_min = e.margins.min.margin;
  pt.resized_margin_max = e.margins.max.margin;
  pt.resized_apogee = e.flight.apogee;
}

}  // namespace

RequirementMap derive_requirements(const DesignProblem& p, int ni, int nm, bool fins,
                                   const ProgressFn& progress) {
  const OptimizationConfig& o = p.config().optimization;
  const RequirementsConfig& r = p.config().requirements;
  const double d0 = p.point(p.start()).fin_size;
  RequirementMap map;
  for (int i = 0; i < ni; ++i)
    map.impulses.push_back(o.impulse.min + (o.impulse.max - o.impulse.min) * i / (ni - 1));
  for (int j = 0; j < nm; ++j)
    map.masses.push_back(o.empty_mass.min + (o.empty_mass.max - o.empty_mass.min) * j / (nm - 1));
  const long steps = static_cast<long>(ni) * (nm + 1);
  long done = 0;
  auto step = [&] {
    if (progress) progress(++done, steps);
  };
  auto fly = [&](double impulse, double mass) {
    MapPoint pt;
    pt.impulse = impulse;
    pt.empty_mass = mass;
    try {
      const DesignEvaluation e = p.evaluate({impulse, mass, d0, 1.0});
      pt.apogee = e.flight.apogee;
      pt.max_mach = e.flight.max_mach;
      pt.rail_exit_speed = e.flight.rail_exit_speed;
      pt.margin_min = e.margins.min.margin;
      pt.margin_max = e.margins.max.margin;
    } catch (const SimulationError& err) {
      pt.error = err.what();
    }
    return pt;
  };
  for (double impulse : map.impulses) {
    for (double mass : map.masses) {
      MapPoint pt = fly(impulse, mass);
      if (fins && pt.error.empty()) {
        try {
          resize_fins(p, pt, d0);
        } catch (const SimulationError& err) {
          pt.fins.note = std::string("the fins could not be re-sized: ") + err.what();
        }
      }
      map.grid.push_back(pt);
      step();
    }
  }
  const double low = r.apogee - r.apogee_tolerance, high = r.apogee + r.apogee_tolerance;
  for (double impulse : map.impulses) {
    MassInterval iv;
    iv.impulse = impulse;
    // The motor of this impulse as the design scales it (a curve with scaling: time keeps its
    // thrust and stretches its burn; thrust or constant thrust keep the burn time).
    const Config motor = p.design_config({impulse, p.config().rocket.mass.empty, d0, 1.0});
    iv.thrust = motor.motor.average_thrust();
    iv.burn_time = motor.motor.burn_time();
    iv.propellant_mass = motor.motor.propellant_mass();
    auto apogee = [&](double m) {
      const MapPoint pt = fly(impulse, m);
      return pt.error.empty() ? pt.apogee : -1e9;  // a failed flight counts as too heavy
    };
    const double m0 = o.empty_mass.min, m1 = o.empty_mass.max;
    const double a0 = apogee(m0), a1 = apogee(m1);
    if (a0 < low) {
      iv.note = "below the band even at the lightest mass";
    } else if (a1 > high) {
      iv.note = "above the band even at the heaviest mass";
    } else {
      // Apogee falls with mass: the band edges are single roots, found by bracketing.
      iv.min_clipped = a0 <= high;
      iv.max_clipped = a1 >= low;
      iv.mass_min = iv.min_clipped ? m0
                                   : find_root([&](double m) { return apogee(m) - high; }, m0, m1,
                                               a0 - high, a1 - high);
      iv.mass_max = iv.max_clipped ? m1
                                   : find_root([&](double m) { return apogee(m) - low; }, m0, m1,
                                               a0 - low, a1 - low);
      if (iv.min_clipped) iv.note = "lower edge is the empty-mass bound";
      if (iv.max_clipped) {
        iv.note += std::string(iv.note.empty() ? "" : "; ") + "upper edge is the empty-mass bound";
      }
    }
    map.intervals.push_back(iv);
    step();
  }
  return map;
}

SixDofCheck check_with_6dof(const Config& design) {
  SixDofCheck out;
  out.crosswind = std::abs(design.wind.speed * std::sin(design.wind.heading));
  try {
    const RigidBodyVehicle vehicle = RigidBodyVehicle::from_config(design);
    Flight6DOptions o = Flight6DOptions::from_config(design.simulation);
    o.integrator.method = Integrator::dopri;
    o.integrator.tolerance = 1e-7;
    o.integrator.output_interval = 0.05;
    o.record_trajectory = true;
    const Flight6DOutput f = fly_6dof(vehicle, o);
    out.result = f.result;
    out.margins = six_dof_margins(vehicle, f.trajectory);
  } catch (const SimulationError& e) {
    out.error = e.what();
  }
  return out;
}

Verification verify_with_6dof(const Config& config, SolverKind solver, double tolerance,
                              int max_iterations) {
  Verification v;
  Config c = config;
  const RequirementsConfig& want = config.requirements;
  for (int k = 1; k <= max_iterations; ++k) {
    VerificationStep s;
    s.iteration = k;
    s.target_2dof = c.requirements.apogee;
    s.margin_min_2dof = c.requirements.static_margin_min;
    s.margin_max_2dof = c.requirements.static_margin_max;
    s.max_mach_2dof = c.requirements.max_mach;
    s.solution = solve_requirements(c, solver);
    const DesignProblem problem(c);
    const DesignEvaluation e = problem.evaluate(s.solution.result.point);
    s.apogee_2dof = e.flight.apogee;
    v.six = check_with_6dof(problem.design_config(s.solution.result.point));
    v.steps.push_back(s);
    if (!v.six.error.empty()) break;
    VerificationStep& last = v.steps.back();
    last.apogee_6dof = v.six.result.flight.apogee;
    // The 6DOF's differences from the 2DOF at the same design, applied to the 2DOF's target
    // and band: the next design lands the 6DOF on the apogee target and inside the band (by
    // kBandInset, so that the difference's own change between the passes does not put it a
    // hair outside a band the design spans edge to edge).
    const double miss = last.apogee_6dof - want.apogee;
    const double d_min = v.six.margins.min.margin - e.margins.min.margin;
    const double d_max = v.six.margins.max.margin - e.margins.max.margin;
    const bool min_ok = v.six.margins.min.margin >= want.static_margin_min;
    const bool max_ok =
        !want.static_margin_max || v.six.margins.max.margin <= *want.static_margin_max;
    // The Mach limit likewise: a design the 2DOF holds at the limit flies a hair faster in the
    // 6DOF (its drag at angle of attack, its wind); the 2DOF limit is lowered by the excess.
    const double d_mach = v.six.result.flight.max_mach - e.flight.max_mach;
    const bool mach_ok = v.six.result.flight.max_mach <= want.max_mach;
    // A least-violation design violates the band in the 2DOF already: only its apogee is
    // corrected.
    const bool correct_band = s.solution.feasible;
    if (std::abs(miss) <= tolerance && ((min_ok && max_ok && mach_ok) || !correct_band)) break;
    c.requirements.apogee -= miss;  // aim the 2DOF where the 6DOF lands on target
    if (correct_band && !mach_ok) c.requirements.max_mach = want.max_mach - d_mach - kMachInset;
    if (correct_band && !min_ok) {
      c.requirements.static_margin_min = want.static_margin_min - d_min + kBandInset;
    }
    if (correct_band && !max_ok) {
      c.requirements.static_margin_max = *want.static_margin_max - d_max - kBandInset;
    }
    if (c.requirements.static_margin_max &&
        *c.requirements.static_margin_max <= c.requirements.static_margin_min) {
      break;  // the 6DOF's margin spreads wider than the band: no correction helps
    }
  }
  return v;
}

}  // namespace caliber
