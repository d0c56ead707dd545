#include "sim/monte_carlo.hpp"

#include <omp.h>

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

bool is_motor_path(const std::string& path) {
  return path == "motor.thrust" || path == "motor.total_impulse" || path == "motor.burn_time" ||
         path == "motor.propellant_mass";
}

// The design's value of a sampled path, the mean of a distribution given without one. A value
// the file leaves to the models (a CG or inertia of a component breakdown, the motor's thrust
// of a curve) is the model's.
double nominal_value(const Config& design, const std::string& path) {
  const Motor& m = design.motor;
  if (path == "motor.thrust") return m.average_thrust();
  if (path == "motor.total_impulse") return m.total_impulse();
  if (path == "motor.burn_time") return m.burn_time();
  if (path == "motor.propellant_mass") return m.propellant_mass();
  if (path == "aerodynamics.cd") return design.aero.drag.cd(0.3, false);
  Config copy = design;
  for (const SchemaField& f : config_numbers(copy)) {
    if (f.path != path) continue;
    if (f.value) return *f.value;
    if (f.optional->has_value()) return **f.optional;
  }
  const MassModel mass = design.mass_model();
  const MassState l = mass.loaded(), e = mass.empty();
  if (path == "rocket.mass.cg.loaded") return l.cg;
  if (path == "rocket.mass.cg.empty") return e.cg;
  const char* axes[3] = {"roll", "pitch", "yaw"};
  for (int k = 0; k < 3; ++k) {
    if (path == std::string("rocket.mass.inertia.loaded.") + axes[k]) return l.inertia[k];
    if (path == std::string("rocket.mass.inertia.empty.") + axes[k]) return e.inertia[k];
  }
  throw InputError("Monte Carlo: '" + path + "' has no value in the design to vary");
}

}  // namespace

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
      {"landing_downrange_m", "landing point along the rail direction", "m", 1.0},
      {"landing_crossrange_m", "landing point right of the rail direction", "m", 1.0},
      {"landing_time_s", "time of landing", "s", 1.0},
      {"landing_descent_rate_mps", "descent rate at landing", "m/s", 1.0},
  }};
  return outputs;
}

MonteCarloRunner::MonteCarloRunner(const Config& design, const MonteCarloConfig& study)
    : design_(design), study_(study) {
  Config sim = design;
  sim.simulation.integrator = study.integrator;
  sim.simulation.tolerance = study.tolerance;
  options6_ = Flight6DOptions::from_config(sim.simulation);
  options2_ = Flight2DOptions::from_config(sim.simulation);
  if (study.model == FlightModel::rigid_body_6dof) {
    nominal6_ = RigidBodyVehicle::from_config(design);
  } else {
    nominal2_ = PointMassVehicle::from_config(design);
  }
  if (design.wind.turbulence) {
    turbulence_ = std::make_shared<const TurbulenceModel>(
        design.wind.turbulence->settings(design.site.altitude));
  }
  for (const UncertainParameter& p : study.parameters) {
    nominal_.push_back(nominal_value(design, p.path));
    input_names_.push_back(p.path);
    input_units_.push_back(p.unit);
    input_factors_.push_back(p.unit.empty() ? 1.0 : 1.0 / unit_factor(p.unit, p.quantity));
  }
  if (study.aero_error) {
    for (const char* n : kAeroNames) {
      input_names_.push_back(std::string("aero_error.") + n);
      input_units_.push_back("");
      input_factors_.push_back(1.0);
    }
  }
}

Config MonteCarloRunner::sample_config(std::size_t index, std::vector<double>& inputs,
                                       std::array<double, 6>& aero) const {
  SampleRandom rng(study_.seed, index);
  Config c = design_;
  inputs.clear();
  // Motor values are collected and the motor rebuilt once: thrust and impulse sampled give
  // the burn time; impulse alone keeps the burn time (the framework's rule); thrust alone
  // keeps the impulse. Propellant follows the impulse at the design's specific impulse.
  std::optional<double> thrust, impulse, burn, propellant;
  std::vector<SchemaField> fields = config_numbers(c);  // bound to c
  for (std::size_t i = 0; i < study_.parameters.size(); ++i) {
    const UncertainParameter& p = study_.parameters[i];
    Distribution d = p.distribution;
    if (d.mean_is_nominal) d.a = nominal_[i];
    if (d.sd_is_relative) d.b *= std::abs(d.a);
    const double v = d.sample(rng);
    inputs.push_back(v);
    if (is_motor_path(p.path)) {
      (p.path == "motor.thrust"          ? thrust
       : p.path == "motor.total_impulse" ? impulse
       : p.path == "motor.burn_time"     ? burn
                                         : propellant) = v;
    } else if (p.path == "aerodynamics.cd") {
      c.aero.cd = v;
      c.aero.drag = DragCurve::constant(v);
    } else {
      for (SchemaField& f : fields) {
        if (f.path != p.path) continue;
        if (f.value)
          *f.value = v;
        else
          *f.optional = v;
      }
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
  return c;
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
  return v;
}

PointMassVehicle MonteCarloRunner::vehicle_2dof(const Config& c,
                                                std::optional<std::size_t> index) const {
  PointMassVehicle v = nominal2_;
  v.motor = c.motor;
  v.mass = c.mass_model();
  if (c.aero.drag_source != DragSource::build_up) v.drag = c.aero.drag;
  v.stability.set_mass(v.mass);
  v.wind = sample_wind(c, index);
  v.crosswind = rail_crosswind(v.wind.get(), c.rail_top_height());
  v.launch = LaunchConditions::from_config(c);
  v.recovery = sample_recovery(c, nominal2_.recovery.get());
  return v;
}

McSample MonteCarloRunner::run_sample(std::size_t index) const {
  McSample s;
  s.index = index;
  s.outputs.fill(NAN);
  try {
    std::array<double, 6> aero;
    const Config c = sample_config(index, s.inputs, aero);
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
                   r.max_alpha};
      if (r.max_mach_beyond_tables > 0.0) {
        std::ostringstream msg;
        msg << "left the aerodynamic tables (Mach " << r.max_mach_beyond_tables
            << " beyond their last Mach " << nominal6_.tables->mach().back() << ")";
        s.reason = msg.str();
        return s;
      }
    } else {
      const Flight2DOutput out = fly_2dof(vehicle_2dof(c, index), options2_);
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
                   f.rail_exit_alpha};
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
  std::mutex done_mutex;
  const long n = static_cast<long>(indices.size());
  const int nthreads = threads > 0 ? threads : omp_get_max_threads();
#pragma omp parallel for schedule(dynamic, 16) num_threads(nthreads)
  for (long k = 0; k < n; ++k) {
    results[static_cast<std::size_t>(k)] = run_sample(indices[static_cast<std::size_t>(k)]);
    if (on_done) {
      std::lock_guard<std::mutex> lock(done_mutex);
      on_done(results[static_cast<std::size_t>(k)]);
    }
  }
  return results;
}

}  // namespace caliber
