#include "optimize/design_problem.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "lib/aero/aero_model.hpp"
#include "lib/core/errors.hpp"
#include "lib/core/numbers.hpp"
#include "lib/mass/mass_model.hpp"
#include "sim/flight2d.hpp"

namespace caliber {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kPhysicalWeight = 1e4;  // phase one's weight of a physical row

std::string fmt(double x) { return format_number(x); }

using Kind = Requirement::Kind;
using Sense = Requirement::Sense;

// The requirements whose margins the robust objective maximises; the others stay hard limits.
bool in_robust_set(Kind k) {
  return k == Kind::apogee || k == Kind::margin_min || k == Kind::margin_max ||
         k == Kind::launch_wind;
}

}  // namespace

double Requirement::value(const DesignEvaluation& e) const {
  switch (kind) {
    case Kind::apogee:
      return e.flight.apogee;
    case Kind::margin_min:
      return e.margins.min.margin;
    case Kind::margin_max:
      return e.margins.max.margin;
    case Kind::launch_wind:
      return e.sm_required_wind;
    case Kind::max_mach:
      return e.flight.max_mach;
    case Kind::min_rail_exit_speed:
      return e.flight.rail_exit_speed;
    case Kind::max_acceleration:
      return e.flight.max_acceleration;
    case Kind::min_thrust_to_weight:
      return e.thrust_to_weight;
    case Kind::structure_mass:
      return e.structure_slack;
  }
  return kNaN;
}

double Requirement::scaled(const DesignEvaluation& e) const {
  const double v = value(e);
  switch (sense) {
    case Sense::target:
    case Sense::at_most:
      return (v - limit) / scale;
    case Sense::at_least:
      return (limit - v) / scale;
  }
  return kNaN;
}

bool Requirement::met(double v, double slack) const {
  switch (sense) {
    case Sense::target:
      return std::abs(v - limit) <= scale * (1.0 + slack);
    case Sense::at_least:
      return v >= limit - slack * scale;
    case Sense::at_most:
      return v <= limit + slack * scale;
  }
  return false;
}

std::string Requirement::shown_unit(const Display& display) const {
  return quantity == Quantity::dimensionless ? unit : std::string(display.unit(quantity));
}

std::string Requirement::text(const Display& display) const {
  const std::string su = shown_unit(display);
  const std::string u = su.empty() ? "" : " " + su;
  const std::string n = kind == Kind::launch_wind
                            ? "static margin at rail exit in a " +
                                  display.given(wind, Quantity::speed) + " " +
                                  std::string(display.unit(Quantity::speed)) + " cross wind"
                            : name;
  const auto shown = [&](double x) { return display.given(x, quantity); };
  switch (sense) {
    case Sense::target:
      return n + " " + shown(limit) + " +- " + shown(scale) + u;
    case Sense::at_least:
      return n + " >= " + shown(limit) + u;
    case Sense::at_most:
      return n + " <= " + shown(limit) + u;
  }
  return n;
}

// What the empty mass leaves for the parts that scale with it (DesignEvaluation), and the
// mass of those parts at the nominal scale; NaN when the masses are given values.
struct StructureSlack {
  double slack = kNaN;     // [kg]
  double scalable = kNaN;  // [kg] structure (adjust: structure) or every part (ballast)
};

StructureSlack structure_slack(const MassModelParameters& p) {
  StructureSlack out;
  if (!p.empty_mass || (p.empty.all() && p.empty_mass)) return out;
  MassModelParameters parts_only = p;
  parts_only.empty_mass.reset();
  double total = 0.0, structure = 0.0;
  for (const MassComponent& c : dry_parts(parts_only)) {
    total += c.mass;
    if (c.role == MassRole::structure) structure += c.mass;
  }
  const double target =
      *p.empty_mass + (p.scope == EmptyMassScope::without_motor_case ? p.motor.case_mass : 0.0);
  if (p.adjust == EmptyMassAdjust::structure) {
    out.slack = target - (total - structure);
    out.scalable = structure;
  } else {
    out.slack = target - total;
    out.scalable = total;
  }
  return out;
}

std::vector<Requirement> design_requirements(const Config& config) {
  const RequirementsConfig& r = config.requirements;
  std::vector<Requirement> out;
  out.push_back({Kind::apogee, Sense::target, "apogee", r.apogee, r.apogee_tolerance, "m"});
  out.back().quantity = Quantity::length;
  out.push_back({Kind::margin_min, Sense::at_least, "static margin over the ascent",
                 r.static_margin_min, 1.0, "cal"});
  if (r.static_margin_max) {
    out.push_back({Kind::margin_max, Sense::at_most, "static margin over the ascent",
                   *r.static_margin_max, 1.0, "cal"});
  }
  if (r.min_launch_wind) {
    out.push_back({Kind::launch_wind, Sense::at_least,
                   "static margin at rail exit in a " + fmt(*r.min_launch_wind) + " m/s cross wind",
                   r.launch_wind_margin, 1.0, "cal"});
    out.back().wind = *r.min_launch_wind;
  }
  out.push_back({Kind::max_mach, Sense::at_most, "max Mach", r.max_mach, r.max_mach, ""});
  if (r.min_rail_exit_speed) {
    out.push_back({Kind::min_rail_exit_speed, Sense::at_least, "rail-exit speed",
                   *r.min_rail_exit_speed, *r.min_rail_exit_speed, "m/s"});
    out.back().quantity = Quantity::speed;
  }
  if (r.max_acceleration) {
    out.push_back({Kind::max_acceleration, Sense::at_most, "max acceleration", *r.max_acceleration,
                   *r.max_acceleration, "m/s^2"});
    out.back().quantity = Quantity::acceleration;
  }
  if (r.min_thrust_to_weight) {
    out.push_back({Kind::min_thrust_to_weight, Sense::at_least, "thrust-to-weight",
                   *r.min_thrust_to_weight, *r.min_thrust_to_weight, ""});
  }
  const StructureSlack s = structure_slack(config.mass_parameters());
  if (!std::isnan(s.slack)) {
    const bool ballast = config.rocket.mass.adjust == EmptyMassAdjust::ballast;
    Requirement q{
        Kind::structure_mass,
        Sense::at_least,
        ballast ? "ballast (empty mass - the parts)" : "structure (empty mass - the fixed parts)",
        0.0,
        std::max(s.scalable, 1e-3),
        "kg"};
    q.physical = true;
    q.quantity = Quantity::mass;
    out.push_back(q);
  }
  return out;
}

DesignProblem::DesignProblem(const Config& config, ProblemOptions options)
    : config_(config), options_(std::move(options)), requirements_(design_requirements(config)) {
  const OptimizationConfig& o = config.optimization;
  const FinConfig& f = config.rocket.fins;
  nominal_liftoff_mass_ = config.mass_model().loaded().mass;
  nominal_ = {config.motor.total_impulse(), config.rocket.mass.empty,
              f.shape == FinShape::clipped_delta ? f.size : f.span, 1.0, config.rail.elevation};
  const VariableRange* ranges[3] = {&o.impulse, &o.empty_mass, &o.fin_size};
  for (int i = 0; i < 3; ++i) {
    lo_[i] = ranges[i]->min;
    hi_[i] = ranges[i]->max;
    // The impulse of a motor from a file is the motor's own unless it is to be designed.
    const bool fixed_motor = i == 0 && !config.motor_spec.designable();
    if (!ranges[i]->frozen && !fixed_motor) free_.push_back(i);
  }
  // Fins larger than the body can carry are no design: the fin-size bound stops where the
  // root chord reaches the aft end (fins at a fixed position) or the nose (fins flush aft).
  {
    const RocketConfig& rk = config.rocket;
    const double room = f.flush_aft ? rk.length - rk.boattail_length - rk.nose.length
                                    : rk.length - rk.boattail_length - f.position;
    // (1e-9 short of touching, which the aerodynamic model's own check would reject by a
    // rounding error)
    const double fit =
        (1.0 - 1e-9) *
        (f.shape == FinShape::clipped_delta ? 0.5 * room : room * f.span / f.root_chord);
    if (!(fit > lo_[2])) {
      throw InputError(
          "optimization.fin_size: no fin size in the bounds fits on the body: the "
          "root chord of the smallest (" +
          fmt(lo_[2]) + " m) already reaches " + (f.flush_aft ? "the nose" : "the aft end") +
          " (the largest that fits: " + fmt(fit) + " m)");
    }
    if (fit < hi_[2]) {
      notes_.push_back("the fin-size bound " + fmt(hi_[2]) + " m is lowered to " + fmt(fit) +
                       " m: larger fins' root chords would reach " +
                       (f.flush_aft ? "the nose" : "past the aft end"));
      hi_[2] = fit;
    }
  }
  // The rail elevation, when configured: the 2DOF, its rail exit and the wind cases are flown at
  // the chosen elevation (design_config), so a steeper rail buys apogee at its true price.
  lo_[4] = hi_[4] = nominal_[4];
  if (o.elevation) {
    lo_[4] = o.elevation->min;
    hi_[4] = o.elevation->max;
    free_.push_back(4);
  }
  lo_[3] = 0.0;
  hi_[3] = 1.0;
  if (options_.maximize_cg_travel_factor) free_.push_back(3);
  // The linear centre of pressure is tabulated well past the Mach limit (a design beyond it
  // is infeasible, and the curve goes on along its end slope).
  margin_mach_ = std::clamp(2.0 * config.requirements.max_mach, 1.5, SemiEmpiricalAero::kMaxMach);
  for (const Requirement& q : requirements_) {
    if (q.kind == Kind::structure_mass) structure_floor_ = 1e-9 * q.scale;
  }
  const std::size_t n = requirements_.size();
  if (!options_.relaxation.empty() && options_.relaxation.size() != n) {
    throw InputError("design problem: " + std::to_string(options_.relaxation.size()) +
                     " relaxations for " + std::to_string(n) + " requirements");
  }
  if (options_.relax_requirement >= static_cast<int>(n)) {
    throw InputError("design problem: no requirement " +
                     std::to_string(options_.relax_requirement + 1) + " to relax");
  }
  for (std::size_t i = 0; i < n; ++i) {
    if (in_robust_set(requirements_[i].kind)) robust_rows_.push_back(static_cast<int>(i));
  }
  if (options_.formulation == Formulation::least_violation) return;  // bounds only
  for (std::size_t i = 0; i < n; ++i) {
    const Requirement& q = requirements_[i];
    if (robust() && in_robust_set(q.kind)) {
      if (q.sense == Sense::target) {
        constraint_info_.push_back({"margin: apogee above the band's lower edge", false});
        constraint_info_.push_back({"margin: apogee below the band's upper edge", false});
      } else {
        constraint_info_.push_back({"margin: " + q.text(), false});
      }
      continue;
    }
    const bool relaxed = static_cast<int>(i) == options_.relax_requirement;
    if (q.sense == Sense::target && (relaxed || relaxation(i) > 0.0)) {
      const std::string by = relaxed ? "r" : fmt(relaxation(i));
      constraint_info_.push_back(
          {"apogee above " + fmt(q.limit) + " m - " + by + " x " + fmt(q.scale) + " m", false});
      constraint_info_.push_back(
          {"apogee below " + fmt(q.limit) + " m + " + by + " x " + fmt(q.scale) + " m", false});
    } else if (q.sense == Sense::target) {
      constraint_info_.push_back({"apogee = " + fmt(q.limit) + " m", true});
    } else {
      std::string name = q.text();
      if (relaxed) name += ", relaxed by r";
      if (relaxation(i) > 0.0)
        name += ", relaxed by " + fmt(relaxation(i) * q.scale) + " " + q.unit;
      constraint_info_.push_back({name, false});
    }
  }
}

bool DesignProblem::robust() const {
  return config_.optimization.objective == Objective::robust &&
         options_.formulation == Formulation::optimize && options_.relax_requirement < 0 &&
         !options_.maximize_cg_travel_factor;
}

int DesignProblem::extras() const {
  return (robust() ? 1 : 0) + (options_.relax_requirement >= 0 ? 1 : 0);
}

double DesignProblem::relaxation(std::size_t i) const {
  return options_.relaxation.empty() ? 0.0 : std::max(options_.relaxation[i], 0.0);
}

bool DesignProblem::is_free(int i) const {
  return std::find(free_.begin(), free_.end(), i) != free_.end();
}

std::vector<std::string> DesignProblem::free_names() const {
  static const char* names[5] = {"impulse", "empty_mass", "fin_size", "cg_travel_factor",
                                 "elevation"};
  std::vector<std::string> out;
  for (int i : free_) out.push_back(names[i]);
  return out;
}

std::vector<double> DesignProblem::lower() const {
  std::vector<double> l(static_cast<std::size_t>(dimension()), 0.0);
  std::size_t k = free_.size();
  if (robust()) l[k++] = -10.0;  // t: margins below -10 band units are not worth resolving
  return l;
}

std::vector<double> DesignProblem::upper() const {
  std::vector<double> u(static_cast<std::size_t>(dimension()), 1.0);
  std::size_t k = free_.size();
  if (robust()) u[k++] = 2.0;
  if (options_.relax_requirement >= 0) u[k++] = 100.0;  // r, in scaled units
  return u;
}

std::vector<double> DesignProblem::scaled(const DesignPoint& p) const {
  const std::array<double, 5> v{p.impulse, p.empty_mass, p.fin_size, p.cg_travel_factor,
                                p.elevation > 0.0 ? p.elevation : nominal_[4]};
  std::vector<double> z;
  for (int i : free_) {
    z.push_back(
        std::clamp((v[static_cast<std::size_t>(i)] - lo_[static_cast<std::size_t>(i)]) /
                       (hi_[static_cast<std::size_t>(i)] - lo_[static_cast<std::size_t>(i)]),
                   0.0, 1.0));
  }
  return z;
}

std::vector<double> DesignProblem::start() const {
  DesignPoint p{nominal_[0], nominal_[1], nominal_[2], 1.0, nominal_[4]};
  if (options_.start) p = *options_.start;
  std::vector<double> z = scaled(p);
  if (extras() == 0) return z;
  // Extra variables where the start's own constraints hold: t at its smallest margin, r at
  // its violation.
  const std::size_t nf = z.size();
  z.resize(static_cast<std::size_t>(dimension()), 0.0);
  const std::vector<double> rows = this->rows(evaluate(point(z)));
  std::size_t k = nf;
  if (robust()) {
    double t = 2.0;
    for (int i : robust_rows_) {
      const std::size_t row = static_cast<std::size_t>(i);
      if (requirements_[row].sense == Sense::target) {
        t = std::min({t, 1.0 + rows[row], 1.0 - rows[row]});
      } else {
        t = std::min(t, -(rows[row] - relaxation(row)));
      }
    }
    z[k++] = std::clamp(t, -10.0, 2.0);
  }
  if (options_.relax_requirement >= 0) {
    const std::size_t row = static_cast<std::size_t>(options_.relax_requirement);
    const double b = requirements_[row].sense == Sense::target ? std::abs(rows[row]) : rows[row];
    z[k++] = std::clamp(b, 0.0, 100.0);
  }
  return z;
}

DesignPoint DesignProblem::point(const std::vector<double>& z) const {
  std::array<double, 5> v = nominal_;
  if (options_.start) {
    // Variables the problem does not free stay where the start put them.
    const DesignPoint& s = *options_.start;
    v = {s.impulse, s.empty_mass, s.fin_size, s.cg_travel_factor,
         s.elevation > 0.0 ? s.elevation : nominal_[4]};
  }
  for (std::size_t k = 0; k < free_.size(); ++k) {
    const std::size_t i = static_cast<std::size_t>(free_[k]);
    // Variables scaled to [0, 1]; a solver's point a rounding beyond a bound (Ipopt relaxes
    // its bounds by 1e-8) is taken at the bound.
    v[i] = lo_[i] + std::clamp(z[k], 0.0, 1.0) * (hi_[i] - lo_[i]);
  }
  if (!config_.motor_spec.designable()) v[0] = nominal_[0];
  return {v[0], v[1], v[2], v[3], v[4]};
}

Config DesignProblem::design_config(const DesignPoint& p) const {
  Config c = config_;
  // Motor for the new impulse: constant thrust keeps its burn time (thrust = I / t_b) and its
  // specific impulse (m_p = I / (Isp g0)); a measured curve is scaled keeping its shape.
  // A motor from a file that is not to be designed (scaling: fixed) is never rescaled: its
  // impulse is not a variable of the problem (see the constructor).
  if (config_.motor_spec.designable() && p.impulse != config_.motor.total_impulse()) {
    c.motor = config_.motor.scaled_to_impulse(
        p.impulse, config_.motor_spec.scaling == MotorScaling::time ? ImpulseScaling::time
                                                                    : ImpulseScaling::thrust);
    // The specification follows, so that the design file written from this configuration
    // reads back to the same motor: a curve is rescaled to the impulse; a constant-thrust
    // motor keeps which two of thrust, burn time and impulse it gives (and its Isp or its
    // propellant mass, scaled).
    MotorConfig& spec = c.motor_spec;
    if (!spec.file.empty()) {
      spec.total_impulse = p.impulse;
    } else {
      if (spec.thrust) spec.thrust = c.motor.average_thrust();
      if (spec.burn_time) spec.burn_time = c.motor.burn_time();
      if (spec.total_impulse) spec.total_impulse = p.impulse;
    }
    if (spec.propellant_mass) spec.propellant_mass = c.motor.propellant_mass();
    // A grain of the motor to be designed keeps its cross-section and aft face and grows
    // forward with the propellant; its case grows with it (lib/mass/mass_design.hpp).
    if (c.motor_spec.grain) {
      const double k = c.motor.propellant_mass() / config_.motor.propellant_mass();
      const double grown = c.motor_spec.grain->length * (k - 1.0);
      c.motor_spec.grain->length *= k;
      if (c.motor_spec.case_length) *c.motor_spec.case_length += grown;
    }
  }
  c.rocket.mass.empty = p.empty_mass;
  if (p.elevation > 0.0) c.rail.elevation = p.elevation;
  FinConfig& f = c.rocket.fins;
  if (f.shape == FinShape::clipped_delta) {
    f.size = p.fin_size;
    f.root_chord = 2.0 * p.fin_size;
    f.tip_chord = p.fin_size;
    f.span = p.fin_size;
    f.sweep_length = p.fin_size;
  } else {
    const double s = p.fin_size / f.span;
    f.root_chord *= s;
    f.tip_chord *= s;
    f.span *= s;
    f.sweep_length *= s;
  }
  if (f.flush_aft) f.position = c.rocket.length - c.rocket.boattail_length - f.root_chord;
  // An optimum on the structure_mass row (no ballast left) lands a rounding below it: the
  // solvers hold the row to 1e-8 of its scale, a sum of the parts rounds at 1e-16 of it. Such
  // a design is the parts' mass exactly (a design file written from it reads back, the mass
  // model takes it); 1e-6 of the empty mass (9 mg of 9 kg) is far below anything a scale
  // would see, and a design clearly below stays below.
  try {
    StructureSlack slack = structure_slack(c.mass_parameters());
    if (slack.slack < 0.0 && slack.slack > -1e-6 * std::max(1.0, c.rocket.mass.empty)) {
      c.rocket.mass.empty -= slack.slack;
      // target - (target - parts) may round a unit below the parts: step up until it is not.
      for (int k = 0; k < 4 && (slack = structure_slack(c.mass_parameters())).slack < 0.0; ++k)
        c.rocket.mass.empty = std::nextafter(c.rocket.mass.empty, INFINITY);
    }
  } catch (const InputError&) {
    // The mass model cannot be built from this point: evaluate() says why.
  }
  return c;
}

DesignEvaluation DesignProblem::evaluate(const DesignPoint& p) const {
  ++evaluations_;
  const Config c = design_config(p);
  if (c.rocket.fins.position < c.rocket.nose.length) {
    throw SimulationError("the fins (root chord " + fmt(c.rocket.fins.root_chord) +
                              " m) no longer fit on the body aft of the nose",
                          0.0);
  }
  const SemiEmpiricalAero aero = aero_model(c);
  MassModelParameters mass = c.mass_parameters();
  const StructureSlack slack = structure_slack(mass);
  // A design whose empty mass cannot hold its fixed parts is flown with the structure at the
  // floor (continuous there); the structure_mass row keeps the solvers away from it.
  if (!std::isnan(slack.slack) && slack.slack < structure_floor_) {
    *mass.empty_mass += structure_floor_ - slack.slack;
  }
  PointMassVehicle v = PointMassVehicle::from_config(c, aero, MassModel::build(mass),
                                                     /*with_stability=*/false, margin_mach_);
  v.margins.cg_travel_factor = p.cg_travel_factor;
  Flight2DOptions options = Flight2DOptions::from_config(c.simulation);
  // Fixed-step RK4: its outputs are smooth in the design (an adaptive step sequence is not),
  // which the finite-difference gradients need.
  options.integrator.method = Integrator::rk4;
  const Flight2DOutput out = fly_2dof(v, options);
  DesignEvaluation e;
  e.point = p;
  e.flight = out.result;
  e.margins = out.margins;
  e.cg_empty = v.mass.empty().cg;
  e.cg_loaded = e.cg_empty + p.cg_travel_factor * (v.mass.loaded().cg - e.cg_empty);
  // The wind case (docs/models.md): at rail exit the loaded rocket meets a cross wind w at
  // alpha = atan(w / V_rail exit), the airspeed sqrt(V^2 + w^2) setting the Mach number.
  const MarginSample& x = e.margins.rail_exit;
  const double speed = e.flight.rail_exit_speed;
  auto wind_margin = [&](double w, double* alpha) {
    const double a = std::atan2(w, speed);
    if (alpha) *alpha = a;
    return (aero.x_cp(a, x.mach * std::hypot(speed, w) / speed) - x.x_cg) / aero.diameter();
  };
  e.sm_design_wind = wind_margin(config_.optimization.design_wind, &e.alpha_design_wind);
  const RequirementsConfig& r = config_.requirements;
  e.sm_required_wind = r.min_launch_wind ? wind_margin(*r.min_launch_wind, nullptr) : kNaN;
  e.liftoff_mass = e.flight.liftoff_mass;
  e.thrust = c.motor.average_thrust();
  e.burn_time = c.motor.burn_time();
  e.propellant_mass = c.motor.propellant_mass();
  e.thrust_to_weight = thrust_to_weight(e.thrust, e.liftoff_mass, c.site.gravity);
  e.structure_slack = slack.slack;
  if (c.rocket.mass.fin_density) {
    const FinConfig& f = c.rocket.fins;
    e.fin_mass = f.count * 0.5 * (f.root_chord + f.tip_chord) * f.span * f.thickness *
                 *c.rocket.mass.fin_density;
  }
  return e;
}

std::vector<double> DesignProblem::rows(const DesignEvaluation& e) const {
  std::vector<double> b;
  b.reserve(requirements_.size());
  for (const Requirement& q : requirements_) b.push_back(q.scaled(e));
  return b;
}

DesignProblem::Base DesignProblem::base(const std::vector<double>& z) const {
  const DesignEvaluation e = evaluate(point(z));
  Base b;
  b.rows = rows(e);
  switch (config_.optimization.objective) {
    case Objective::min_impulse:
      b.objective = e.point.impulse / nominal_[0];
      break;
    case Objective::min_liftoff_mass:
    case Objective::robust:  // phase two of an infeasible robust problem: the lightest
    // The max-probability objective's nominal problem (optimize/robust.hpp) never gets here:
    // compute_optimize_study solves the nominal design with min-impulse.
    case Objective::max_probability:
      b.objective = e.liftoff_mass / nominal_liftoff_mass_;
      break;
  }
  for (std::size_t k = 0; k < free_.size(); ++k) {
    if (free_[k] == 2) b.objective += kFinTieBreak * z[k];
  }
  return b;
}

double DesignProblem::assemble(const std::vector<double>& z, const Base& b,
                               std::vector<double>& c) const {
  c.clear();
  const std::size_t n = requirements_.size();
  if (options_.formulation == Formulation::least_violation) {
    // Phase one: the sum of the squared scaled violations (the apogee's miss of its target
    // counts, as the optimizer aims there). Squares rather than the plain sum: where two
    // violations trade one for one (both edges of a band too narrow for the margin's spread)
    // the plain sum has a whole segment of minimisers and solvers would disagree; the squares
    // split them equally, at one point.
    // A physical limit (the structure's mass) is no rule to trade: it enters as a penalty of
    // weight 1e4, which keeps its violation below ~1e-4 of its scale (phase two then holds it
    // exactly), so that phase one keeps bounds alone and every solver solves the same problem.
    double v = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
      const double s =
          requirements_[i].sense == Sense::target ? b.rows[i] : std::max(b.rows[i], 0.0);
      v += (requirements_[i].physical ? kPhysicalWeight : 1.0) * s * s;
    }
    return v;
  }
  std::size_t k = free_.size();
  const double t = robust() ? z[k++] : 0.0;
  const double r = options_.relax_requirement >= 0 ? z[k++] : 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const Requirement& q = requirements_[i];
    const double row = b.rows[i];
    if (robust() && in_robust_set(q.kind)) {
      if (q.sense == Sense::target) {
        c.push_back(t - (1.0 + row));  // margin to the band's lower edge, in tolerances
        c.push_back(t - (1.0 - row));
      } else {
        c.push_back(t + (row - relaxation(i)));
      }
      continue;
    }
    const bool relaxed = static_cast<int>(i) == options_.relax_requirement;
    const double by = relaxed ? r : relaxation(i);
    if (q.sense == Sense::target && (relaxed || relaxation(i) > 0.0)) {
      c.push_back(row - by);
      c.push_back(-row - by);
    } else if (q.sense == Sense::target) {
      c.push_back(row);
    } else {
      c.push_back(row - by);
    }
  }
  if (robust()) return -t;
  if (options_.relax_requirement >= 0) return r;
  if (options_.maximize_cg_travel_factor) {
    return -point(z).cg_travel_factor;
  }
  return b.objective;
}

double DesignProblem::fitness(const std::vector<double>& z, std::vector<double>& c) const {
  return assemble(z, base(z), c);
}

double DesignProblem::fitness_gradient(const std::vector<double>& z, std::vector<double>& c,
                                       std::vector<double>& grad, std::vector<double>& jac) const {
  const Base b0 = base(z);
  const double f = assemble(z, b0, c);
  const std::size_t n = z.size(), m = c.size();
  grad.assign(n, 0.0);
  jac.assign(m * n, 0.0);
  constexpr double h = 1e-6;
  std::vector<double> zp, zm, cp, cm;
  for (std::size_t k = 0; k < n; ++k) {
    zp = z;
    zm = z;
    double step = h;
    double fp, fm;
    if (k < free_.size()) {
      // Within the bounds (a flight beyond them may not exist: fins past the aft end): at a
      // bound the difference is taken one step inside, centred h from it.
      const double centre = std::clamp(z[k], h, 1.0 - h);
      zp[k] = centre + h;
      zm[k] = centre - h;
      fp = assemble(zp, base(zp), cp);
      fm = assemble(zm, base(zm), cm);
    } else {
      // Extra variables do not change the flight and enter linearly: exact differences.
      step = 1.0;
      zp[k] += step;
      zm[k] -= step;
      fp = assemble(zp, b0, cp);
      fm = assemble(zm, b0, cm);
    }
    grad[k] = (fp - fm) / (2 * step);
    for (std::size_t i = 0; i < m; ++i) jac[i * n + k] = (cp[i] - cm[i]) / (2 * step);
  }
  return f;
}

}  // namespace caliber
