#include "sim/monte_carlo.hpp"

#include <omp.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <exception>
#include <mutex>
#include <sstream>

#include "lib/core/errors.hpp"
#include "lib/core/units.hpp"
#include "lib/io/config_schema.hpp"

namespace caliber {
namespace {

constexpr const char* kAeroNames[6] = {"C_X", "C_Y", "C_Z", "C_l", "C_m", "C_n"};

// A drag curve times a factor (the aerodynamic error's C_X on a point mass). The monotone
// Hermite interpolant is linear in the values, so this is the curve scaled exactly.
DragCurve scaled(const DragCurve& d, double factor) {
  if (factor == 1.0) return d;
  std::vector<double> on = d.power_on(), off = d.power_off();
  for (double& x : on) x *= factor;
  for (double& x : off) x *= factor;
  return DragCurve(d.mach(), std::move(on), std::move(off));
}

// The mass model's value of a given-value path the design leaves to the components (the
// loaded or empty CG, or a moment of inertia).
double mass_model_value(const Config& design, const std::string& path) {
  const MassModel mass = design.mass_model();
  const MassState l = mass.loaded(), e = mass.empty();
  if (path == "rocket.mass.cg.loaded") return l.cg;
  if (path == "rocket.mass.cg.empty") return e.cg;
  const char* axes[3] = {"roll", "pitch", "yaw"};
  for (int k = 0; k < 3; ++k) {
    if (path == std::string("rocket.mass.inertia.loaded.") + axes[k]) return l.inertia[k];
    if (path == std::string("rocket.mass.inertia.empty.") + axes[k]) return e.inertia[k];
  }
  throw InputError("monte_carlo.parameters." + path + ": the design gives no value to vary");
}

}  // namespace

struct MonteCarloRunner::Scratch {
  Scratch(const Config& design, const std::vector<Sampled>& sampled) : config(design) {
    std::vector<SchemaField> fields = config_numbers(config);
    for (const Sampled& s : sampled) {
      targets.push_back(s.target == Target::number ? fields[s.field].value : nullptr);
      optional_targets.push_back(s.target == Target::optional_number ? fields[s.field].optional
                                                                     : nullptr);
    }
  }
  // The addresses point into `config`: never copied or moved.
  Scratch(const Scratch&) = delete;
  Scratch& operator=(const Scratch&) = delete;

  Config config;
  std::vector<double*> targets;  ///< per sampled parameter; null for the motor's values
  std::vector<std::optional<double>*> optional_targets;  ///< for optional numbers
};

const std::array<McOutputInfo, kMcOutputCount>& mc_outputs() {
  static const std::array<McOutputInfo, kMcOutputCount> outputs{{
      {"apogee_m", "apogee above the site", "m", 1.0},
      {"apogee_time_s", "time to apogee", "s", 1.0},
      {"max_speed_mps", "maximum speed", "m/s", 1.0},
      {"max_acceleration_mps2", "maximum acceleration", "m/s^2", 1.0},
      {"rail_exit_speed_mps", "rail-exit speed", "m/s", 1.0},
      {"apogee_speed_mps", "speed at apogee", "m/s", 1.0},
      {"apogee_horizontal_speed_mps", "horizontal speed at apogee", "m/s", 1.0},
      {"apogee_downrange_m", "downrange at apogee", "m", 1.0},
      {"apogee_crossrange_m", "cross-range at apogee", "m", 1.0},
      {"static_margin_rail_exit_cal", "static margin at rail exit", "cal", 1.0},
      {"static_margin_min_cal", "static margin, minimum", "cal", 1.0},
      {"static_margin_max_cal", "static margin, maximum", "cal", 1.0},
      {"max_alpha_deg", "max angle of attack", "deg", 180.0 / kPi},
      {"max_mach", "maximum Mach number", "", 1.0},
      {"thrust_to_weight", "thrust-to-weight at lift-off", "", 1.0},
      {"landing_downrange_m", "landing point along the rail direction", "m", 1.0},
      {"landing_crossrange_m", "landing point right of the rail direction", "m", 1.0},
      {"landing_time_s", "time of landing", "s", 1.0},
      {"landing_descent_rate_mps", "descent rate at landing", "m/s", 1.0},
  }};
  return outputs;
}

McRequirements::McRequirements(const RequirementsConfig& r) : r_(r) {
  const auto add = [&](Kind kind, const char* name, int margins) {
    for (int k = 0; k < margins; ++k) owner_.push_back(names_.size());
    names_.push_back(name);
    kinds_.push_back(kind);
  };
  add(Kind::apogee, "apogee within the band", 2);
  add(Kind::static_margin, "static margin within the band over the ascent",
      r.static_margin_max ? 2 : 1);
  if (r.min_rail_exit_speed) add(Kind::rail_exit_speed, "rail-exit speed above the minimum", 1);
  add(Kind::max_mach, "max Mach below the limit", 1);
  if (r.max_acceleration) add(Kind::max_acceleration, "max acceleration below the limit", 1);
  if (r.min_thrust_to_weight) add(Kind::thrust_to_weight, "thrust-to-weight above the minimum", 1);
}

std::optional<std::size_t> McRequirements::index(Kind kind) const {
  for (std::size_t i = 0; i < kinds_.size(); ++i) {
    if (kinds_[i] == kind) return i;
  }
  return std::nullopt;
}

void McRequirements::margins(const std::array<double, kMcOutputCount>& o, double* out) const {
  // The apogee's two edges: (tol - (t - a)) >= 0 and (tol - (a - t)) >= 0 together are exactly
  // |a - t| <= tol (a - t and t - a are exact negatives of each other in IEEE arithmetic).
  const double tol = r_.apogee_tolerance, a = o[kApogee], t = r_.apogee;
  // A limit's margin relative to the limit (a zero limit: in its own units).
  const auto relative = [](double excess, double limit) {
    return excess / (limit > 0.0 ? limit : 1.0);
  };
  std::size_t k = 0;
  out[k++] = (tol - (t - a)) / tol;
  out[k++] = (tol - (a - t)) / tol;
  out[k++] = o[kMarginMin] - r_.static_margin_min;  // [cal]
  if (r_.static_margin_max) out[k++] = *r_.static_margin_max - o[kMarginMax];
  if (r_.min_rail_exit_speed) {
    const double v = *r_.min_rail_exit_speed;
    out[k++] = relative(o[kRailExitSpeed] - v, v);
  }
  out[k++] = relative(r_.max_mach - o[kMaxMach], r_.max_mach);
  if (r_.max_acceleration) {
    out[k++] = relative(*r_.max_acceleration - o[kMaxAcceleration], *r_.max_acceleration);
  }
  if (r_.min_thrust_to_weight) {
    out[k++] = relative(o[kThrustToWeight] - *r_.min_thrust_to_weight, *r_.min_thrust_to_weight);
  }
}

bool McRequirements::met(std::size_t i, const double* margins) const {
  for (std::size_t k = 0; k < owner_.size(); ++k) {
    if (owner_[k] == i && !(margins[k] >= 0.0)) return false;
  }
  return true;
}

MonteCarloRunner::MonteCarloRunner(const Config& design, const MonteCarloConfig& study)
    : design_(design), study_(study) {
  // A study that varies wind.heading (toward, from the rail's direction) on a design that
  // gives its wind's direction as `from` (true north): the design's direction becomes the
  // same heading, which the samples then vary (the framework's studies fit either form).
  const bool heading_sampled =
      std::any_of(study.parameters.begin(), study.parameters.end(),
                  [](const UncertainParameter& p) { return p.path == "wind.heading"; });
  if (heading_sampled && design_.wind.from && design_.wind.model != WindModelKind::profile) {
    design_.wind.heading = design_.wind.launch_heading(design_.rail.azimuth);
    design_.wind.from.reset();
  }
  Config sim = design;
  sim.simulation.integrator = study.integrator;
  sim.simulation.tolerance = study.tolerance;
  options6_ = Flight6DOptions::from_config(sim.simulation);
  options2_ = Flight2DOptions::from_config(sim.simulation);
  const bool six = study.model == FlightModel::rigid_body_6dof;
  if (design.wind.turbulence) {
    turbulence_ = std::make_shared<const TurbulenceModel>(
        design.wind.turbulence->settings(design.site.altitude));
  }
  // The sampled paths, found once in the schema: a plain number is set through its address in
  // each sample's configuration; the motor's values rebuild the motor (see draw()).
  Config probe = design_;
  const std::vector<SchemaField> fields = config_numbers(probe);
  for (const UncertainParameter& p : study.parameters) {
    const std::string where = "monte_carlo.parameters." + p.path + ": ";
    Sampled s;
    if (p.path == "motor.thrust") {
      s = {Target::motor_thrust, 0, design_.motor.average_thrust()};
    } else if (p.path == "motor.total_impulse") {
      s = {Target::motor_impulse, 0, design_.motor.total_impulse()};
    } else if (p.path == "motor.burn_time") {
      s = {Target::motor_burn_time, 0, design_.motor.burn_time()};
    } else if (p.path == "motor.propellant_mass") {
      s = {Target::motor_propellant, 0, design_.motor.propellant_mass()};
    } else {
      const auto it = std::find_if(fields.begin(), fields.end(),
                                   [&](const SchemaField& f) { return f.path == p.path; });
      const bool cd = p.path == "aerodynamics.cd";
      if (cd && design_.aero.drag_source != DragSource::constant) {
        throw InputError(where + "the design's drag is " +
                         (design_.aero.drag_source == DragSource::file
                              ? "the C_D(Mach) file " + design_.aero.cd_file
                              : std::string("caliber's build-up")) +
                         ", not a constant C_D to vary; vary the aerodynamic error's C_X "
                         "(aero_error) instead");
      }
      if (it == fields.end()) throw InputError(where + "not a number of the design file");
      if (!it->info.sampleable) {
        throw InputError(where + "cannot be varied by a study (it would change the geometry)");
      }
      if (!it->active) throw InputError(where + "not in use in this design");
      if (cd && six && !design_.aero.tables_file.empty()) {
        throw InputError(where + "the 6DOF takes its axial force from the table file " +
                         design_.aero.tables_file + ", not from aerodynamics.cd");
      }
      const std::size_t field = static_cast<std::size_t>(it - fields.begin());
      if (it->value) {
        s = {Target::number, field, *it->value};
      } else {
        // A given value of the mass model (a CG or an inertia): absent, its nominal is the
        // model's, and each sample gives it.
        s = {Target::optional_number, field,
             it->optional->has_value() ? **it->optional : mass_model_value(design_, p.path)};
      }
      cd_sampled_ = cd_sampled_ || cd;
    }
    sampled_.push_back(s);
    input_names_.push_back(p.path);
    input_units_.push_back(p.unit);
    input_factors_.push_back(p.unit.empty() ? 1.0 : 1.0 / unit_factor(p.unit, p.quantity));
  }
  if (six) {
    nominal6_ = RigidBodyVehicle::from_config(design);
  } else {
    nominal2_ = PointMassVehicle::from_config(design);
  }
  if (study.aero_error) {
    for (const char* n : kAeroNames) {
      input_names_.push_back(std::string("aero_error.") + n);
      input_units_.push_back("");
      input_factors_.push_back(1.0);
    }
  }
}

void MonteCarloRunner::draw(std::size_t index, Scratch& scratch, std::vector<double>& inputs,
                            std::array<double, 6>& aero) const {
  SampleRandom rng(study_.seed, index);
  Config& c = scratch.config;
  inputs.clear();
  // Motor values are collected and the motor rebuilt once: thrust and impulse sampled give
  // the burn time; impulse alone keeps the burn time (the framework's rule); thrust alone
  // keeps the impulse. Propellant follows the impulse at the design's specific impulse.
  std::optional<double> thrust, impulse, burn, propellant;
  for (std::size_t k = 0; k < sampled_.size(); ++k) {
    const Sampled& s = sampled_[k];
    Distribution d = study_.parameters[k].distribution;
    if (d.mean_is_nominal) d.a = s.nominal;
    if (d.sd_is_relative) d.b *= std::abs(d.a);
    if (d.bounds_are_relative) {
      const double lo = s.nominal * (1.0 + d.a), hi = s.nominal * (1.0 + d.b);
      d.a = std::min(lo, hi);
      d.b = std::max(lo, hi);
    }
    const double v = d.sample(rng);
    inputs.push_back(v);
    switch (s.target) {
      case Target::number:
        *scratch.targets[k] = v;
        break;
      case Target::optional_number:
        *scratch.optional_targets[k] = v;
        break;
      case Target::motor_thrust:
        thrust = v;
        break;
      case Target::motor_impulse:
        impulse = v;
        break;
      case Target::motor_burn_time:
        burn = v;
        break;
      case Target::motor_propellant:
        propellant = v;
        break;
    }
  }
  if (cd_sampled_) c.aero.drag = DragCurve::constant(c.aero.cd);
  // The framework's wind speed N(0, 2.3 m/s) draws negative speeds: the same wind blowing the
  // other way (every law scales with its speed), so that a law that wants a speed >= 0 (the
  // power law's and the logarithmic law's reference) flies it too. The input keeps the draw.
  if (c.wind.speed < 0.0 && c.wind.model != WindModelKind::profile) {
    c.wind.speed = -c.wind.speed;
    if (c.wind.from) {
      c.wind.from = std::fmod(*c.wind.from + kPi, 2 * kPi);
    } else {
      c.wind.heading += kPi;
    }
  }
  aero = {1, 1, 1, 1, 1, 1};
  if (study_.aero_error) {
    for (double& f : aero) {
      f = 1.0 + study_.aero_error->sample(rng);
      inputs.push_back(f - 1.0);
    }
  }
  if (thrust || impulse || burn || propellant) {
    const Motor& m = design_.motor;
    const double isp_ratio = m.propellant_mass() / m.total_impulse();
    double i = impulse.value_or(m.total_impulse());
    if (m.is_constant_thrust()) {
      double t = thrust.value_or(m.average_thrust()), b = burn.value_or(m.burn_time());
      if (thrust && impulse)
        b = i / t;
      else if (thrust && burn)
        i = t * b;
      else if (impulse)
        t = i / b;
      else if (thrust)
        b = i / t;
      else if (burn)
        t = i / b;
      if (!(t > 0.0 && b > 0.0 && i > 0.0)) {
        throw SimulationError("the sampled motor has no positive thrust, burn time and impulse",
                              0.0);
      }
      c.motor = Motor::constant(t, b, propellant.value_or(i * isp_ratio), m.name());
    } else {
      if (!(i > 0.0)) throw SimulationError("the sampled total impulse is not positive", 0.0);
      c.motor = m.scaled_to_impulse(i, thrust ? ImpulseScaling::time : ImpulseScaling::thrust);
    }
  }
}

Config MonteCarloRunner::sample_config(std::size_t index, std::vector<double>& inputs,
                                       std::array<double, 6>& aero) const {
  Scratch scratch(design_, sampled_);
  draw(index, scratch, inputs, aero);
  return scratch.config;
}

std::shared_ptr<const WindModel> MonteCarloRunner::sample_wind(
    const Config& c, std::optional<std::size_t> index) const {
  std::shared_ptr<const WindModel> w = c.wind_model();
  if (turbulence_ && index) w = turbulence_->realize(std::move(w), study_.seed, *index);
  return w;
}

namespace {

// The sample's recovery: the body's drag follows a sampled C_D (the build-up's stays).
std::shared_ptr<const RecoverySystem> sample_recovery(const Config& c,
                                                      const RecoverySystem* nominal) {
  std::shared_ptr<const DragCurve> body = c.aero.drag_source == DragSource::build_up && nominal
                                              ? nominal->body.curve
                                              : std::make_shared<const DragCurve>(c.aero.drag);
  return recovery_from_config(c, std::move(body));
}

}  // namespace

RigidBodyVehicle MonteCarloRunner::vehicle_6dof(const Config& c, const std::array<double, 6>& aero,
                                                std::optional<std::size_t> index) const {
  RigidBodyVehicle v = nominal6_;
  v.motor = c.motor;
  v.mass = c.mass_model();
  v.stability.set_mass(v.mass);
  v.wind = sample_wind(c, index);
  v.launch = LaunchConditions::from_config(c);
  v.recovery = sample_recovery(c, nominal6_.recovery.get());
  v.aero_factor = aero;
  // The computed tables carry the design's constant C_D as C_A at every point, with no power-on
  // reduction and no C_A_q (SemiEmpiricalAero::tables): the ratio on C_X is the sampled C_D.
  if (cd_sampled_) v.aero_factor[0] *= c.aero.cd / design_.aero.cd;
  return v;
}

PointMassVehicle MonteCarloRunner::vehicle_2dof(const Config& c, const std::array<double, 6>& aero,
                                                std::optional<std::size_t> index) const {
  PointMassVehicle v = nominal2_;
  v.motor = c.motor;
  v.mass = c.mass_model();
  v.drag = scaled(cd_sampled_ ? c.aero.drag : nominal2_.drag, aero[0]);
  v.stability.set_mass(v.mass);
  v.wind = sample_wind(c, index);
  v.crosswind = rail_crosswind(v.wind.get(), c.rail_top_height());
  v.launch = LaunchConditions::from_config(c);
  v.recovery = sample_recovery(c, nominal2_.recovery.get());
  return v;
}

McSample MonteCarloRunner::run_sample(std::size_t index) const {
  Scratch scratch(design_, sampled_);
  return fly(index, scratch);
}

McSample MonteCarloRunner::fly(std::size_t index, Scratch& scratch) const {
  McSample s;
  s.index = index;
  s.outputs.fill(NAN);
  try {
    std::array<double, 6> aero;
    draw(index, scratch, s.inputs, aero);
    const Config& c = scratch.config;
    std::optional<DescentResult> descent;
    if (study_.model == FlightModel::rigid_body_6dof) {
      const Flight6DResult r = fly_6dof(vehicle_6dof(c, aero, index), options6_).result;
      descent = r.descent;
      const FlightResult& f = r.flight;
      s.outputs = {f.apogee,
                   f.apogee_time,
                   f.max_speed,
                   f.max_acceleration,
                   f.rail_exit_speed,
                   f.apogee_speed,
                   r.apogee_horizontal_speed,
                   f.apogee_downrange,
                   r.apogee_crossrange,
                   f.static_margin_rail_exit,
                   f.static_margin_min,
                   f.static_margin_max,
                   r.max_alpha,
                   f.max_mach,
                   thrust_to_weight(c.motor.average_thrust(), f.liftoff_mass, c.site.gravity)};
      if (r.max_mach_beyond_tables > 0.0) {
        std::ostringstream msg;
        msg << "left the aerodynamic tables (Mach " << r.max_mach_beyond_tables
            << " beyond their last Mach " << nominal6_.tables->mach().back() << ")";
        s.reason = msg.str();
        return s;
      }
    } else {
      const Flight2DOutput out = fly_2dof(vehicle_2dof(c, aero, index), options2_);
      const FlightResult& f = out.result;
      descent = out.descent;
      s.outputs = {f.apogee,
                   f.apogee_time,
                   f.max_speed,
                   f.max_acceleration,
                   f.rail_exit_speed,
                   f.apogee_speed,
                   f.apogee_speed,
                   f.apogee_downrange,
                   0.0,
                   f.static_margin_rail_exit,
                   f.static_margin_min,
                   f.static_margin_max,
                   f.rail_exit_alpha,
                   f.max_mach,
                   thrust_to_weight(c.motor.average_thrust(), f.liftoff_mass, c.site.gravity)};
    }
    for (int k = kFirstLandingOutput; k < kMcOutputCount; ++k) s.outputs[k] = NAN;
    if (descent) {
      s.outputs[kLandingDownrange] = descent->landing_point.x();
      s.outputs[kLandingCrossrange] = descent->landing_point.y();
      s.outputs[kLandingTime] = descent->landing_time;
      s.outputs[kLandingDescentRate] = descent->landing_descent_rate;
    }
    for (int k = 0; k < kMcOutputCount; ++k) {
      if (k >= kFirstLandingOutput && !descent) continue;  // not flown to landing
      if (!std::isfinite(s.outputs[k])) {
        s.reason = "the flight produced a non-finite result";
        return s;
      }
    }
    s.ok = true;
  } catch (const SimulationError& e) {
    std::ostringstream msg;
    msg << e.what() << " (t = " << e.time() << " s)";
    s.reason = msg.str();
  } catch (const std::exception& e) {
    s.reason = e.what();
  }
  return s;
}

std::vector<McSample> MonteCarloRunner::run(
    const std::vector<std::size_t>& indices, int threads,
    const std::function<void(const McSample&)>& on_done) const {
  std::vector<McSample> results(indices.size());
  run_samples(indices, threads, on_done, &results);
  return results;
}

void MonteCarloRunner::run_each(const std::vector<std::size_t>& indices, int threads,
                                const std::function<void(const McSample&)>& on_done) const {
  run_samples(indices, threads, on_done, nullptr);
}

void MonteCarloRunner::run_samples(const std::vector<std::size_t>& indices, int threads,
                                   const std::function<void(const McSample&)>& on_done,
                                   std::vector<McSample>* keep) const {
  std::mutex done_mutex;
  std::exception_ptr failure;
  std::atomic<bool> stop{false};
  const long n = static_cast<long>(indices.size());
  const int nthreads = threads > 0 ? threads : omp_get_max_threads();
#pragma omp parallel num_threads(nthreads)
  {
    Scratch scratch(design_, sampled_);
#pragma omp for schedule(dynamic, 16)
    for (long k = 0; k < n; ++k) {
      if (stop.load(std::memory_order_relaxed)) continue;
      const std::size_t at = static_cast<std::size_t>(k);
      McSample sample = fly(indices[at], scratch);
      if (on_done) {
        std::lock_guard<std::mutex> lock(done_mutex);
        if (stop.load(std::memory_order_relaxed)) continue;
        try {
          on_done(sample);
        } catch (...) {
          // No exception may leave an OpenMP region: it is carried out after the loop.
          failure = std::current_exception();
          stop = true;
        }
      }
      if (keep) (*keep)[at] = std::move(sample);
    }
  }
  if (failure) std::rethrow_exception(failure);
}

}  // namespace caliber
