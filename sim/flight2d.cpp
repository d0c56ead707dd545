#include "sim/flight2d.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <sstream>

#include "lib/core/errors.hpp"
#include "lib/core/numbers.hpp"

namespace caliber {
namespace {

using State2 = Eigen::Vector4d;  // x [m] downrange, y [m] up, vx, vy [m/s]

struct Air2D {
  double density;
  double speed_of_sound;
};

// Equations of motion of docs/models.md, "2DOF point-mass model", with the physically
// correct drag along -V (not the framework's per-component V_x^2, V_y^2 form).
class PointMass2D {
 public:
  using State = State2;

  PointMass2D(const PointMassVehicle& v)
      : v_(v),
        atmosphere_(v.launch.atmosphere),
        cos_el_(std::cos(v.launch.rail_elevation)),
        sin_el_(std::sin(v.launch.rail_elevation)) {
    const auto& pts = v.motor.points();
    // Land on every corner of a measured curve (RK4 stays fourth order); for constant
    // thrust only burnout is a corner.
    if (v.motor.is_constant_thrust()) {
      breakpoints_.push_back(v.motor.burn_time());
    } else {
      for (const ThrustPoint& p : pts) {
        if (p.time > 0.0) breakpoints_.push_back(p.time);
      }
    }
  }

  double mass(double t) const { return v_.mass.at(v_.motor.burned_fraction(t)).mass; }
  double thrust(double t, const Phase& phase) const {
    return phase.burning ? v_.motor.thrust(t) : 0.0;
  }

  struct Forces {
    double speed, mach, drag, thrust, mass, dynamic_pressure;
  };

  Forces forces(double t, const State& y, const Phase& phase) const {
    const AirState air = atmosphere_.at(v_.launch.site_altitude + y[1]);
    Forces f{};
    f.speed = std::hypot(y[2], y[3]);
    f.mach = f.speed / air.speed_of_sound;
    f.dynamic_pressure = 0.5 * air.density * f.speed * f.speed;
    f.drag = f.dynamic_pressure * v_.reference_area * v_.drag.cd(f.mach, phase.burning);
    f.thrust = thrust(t, phase);
    f.mass = mass(t);
    return f;
  }

  State derivative(double t, const State& y, Phase phase) const {
    ++evaluations_;
    const Forces f = forces(t, y, phase);
    const double g = v_.launch.gravity;
    State dy;
    if (phase.on_rail) {
      // Along-rail motion; friction opposes sliding, and the rocket does not slide back
      // while the thrust is below its weight along the rail.
      double a = (f.thrust - f.drag) / f.mass - g * sin_el_ - v_.launch.rail_friction * g * cos_el_;
      if (f.speed <= 0.0 && a < 0.0) a = 0.0;
      dy << f.speed * cos_el_, f.speed * sin_el_, a * cos_el_, a * sin_el_;
      return dy;
    }
    // Thrust along the velocity, drag against it: only gravity turns the path.
    const double along = (f.thrust - f.drag) / (f.mass * f.speed);
    dy << y[2], y[3], along * y[2], along * y[3] - g;
    return dy;
  }

  double rail_travel(const State& y) const { return y[0] * cos_el_ + y[1] * sin_el_; }
  double rail_length() const { return v_.launch.rail_length; }
  double climb_rate(const State& y) const { return y[3]; }
  double speed_rate(const State& y, const State& dy) const { return y[2] * dy[2] + y[3] * dy[3]; }
  std::span<const double> breakpoints() const { return breakpoints_; }
  void normalise(State&) const {}

  void check(double t, const State& y) const {
    if (!y.allFinite()) {
      throw SimulationError("the point-mass state became non-finite (NaN or infinity)", t);
    }
    const double h = v_.launch.site_altitude + y[1];
    if (h > Atmosphere::kMaxAltitude) {
      std::ostringstream msg;
      msg << "the rocket climbed above " << Atmosphere::kMaxAltitude / 1000.0
          << " km, the top of the standard atmosphere model";
      throw SimulationError(msg.str(), t);
    }
  }

  int evaluations() const { return evaluations_; }

 private:
  const PointMassVehicle& v_;
  Atmosphere atmosphere_;
  double cos_el_, sin_el_;
  std::vector<double> breakpoints_;
  mutable int evaluations_ = 0;
};

class Recorder2D {
 public:
  Recorder2D(const PointMass2D& sys, const PointMassVehicle& v, bool record,
             std::vector<TrajectorySample>& out)
      : sys_(sys),
        stability_(v.stability),
        crosswind_(v.crosswind),
        record_(record),
        out_(out),
        burned_([&v](double t) { return v.motor.burned_fraction(t); }) {}

  void step(double t, const State2& y, const State2& dy, const Phase& phase) {
    const double accel = std::hypot(dy[2], dy[3]);
    r.max_acceleration = std::max(r.max_acceleration, accel);
    const PointMass2D::Forces f = sys_.forces(t, y, phase);
    r.max_mach = std::max(r.max_mach, f.mach);
    if (!phase.on_rail && !stability_.empty()) {
      const double sm = stability_.at(0.0, f.mach, burned_(t));
      r.static_margin_min = std::min(r.static_margin_min, sm);
      r.static_margin_max = std::max(r.static_margin_max, sm);
    }
    if (f.speed > r.max_speed) {
      r.max_speed = f.speed;
      r.max_speed_time = t;
    }
  }

  void event(FlightEvent e, double t, const State2& y, const State2& dy, const Phase& phase) {
    const double speed = std::hypot(y[2], y[3]);
    switch (e) {
      case FlightEvent::rail_exit:
        r.rail_exit_time = t;
        r.rail_exit_speed = speed;
        if (!stability_.empty()) {
          const double mach = sys_.forces(t, y, phase).mach;
          r.rail_exit_alpha = std::atan2(crosswind_, speed);
          r.static_margin_rail_exit = stability_.at(r.rail_exit_alpha, mach, burned_(t));
          r.static_margin_min = r.static_margin_max = r.static_margin_rail_exit;
        }
        break;
      case FlightEvent::burnout:
        r.burnout_time = t;
        r.burnout_altitude = y[1];
        r.burnout_speed = speed;
        if (!stability_.empty()) {
          r.static_margin_burnout = stability_.at(0.0, sys_.forces(t, y, phase).mach, 1.0);
        }
        break;
      case FlightEvent::max_speed:
        step(t, y, dy, phase);
        break;
      case FlightEvent::apogee:
        step(t, y, dy, phase);
        r.apogee = y[1];
        r.apogee_time = t;
        r.apogee_speed = speed;
        r.apogee_downrange = y[0];
        break;
    }
  }

  void sample(double t, const State2& y, const State2& dy, const Phase& phase) {
    if (!record_) return;
    const PointMass2D::Forces f = sys_.forces(t, y, phase);
    out_.push_back({t, y[0], y[1], y[2], y[3], f.speed, f.mach, std::hypot(dy[2], dy[3]), f.thrust,
                    f.drag, f.mass, f.dynamic_pressure, std::atan2(y[3], y[2]), phase.on_rail});
  }

  FlightResult r;

 private:
  const PointMass2D& sys_;
  const StaticMarginModel& stability_;
  double crosswind_;
  bool record_;
  std::vector<TrajectorySample>& out_;
  std::function<double(double)> burned_;
};

}  // namespace

PointMassVehicle PointMassVehicle::from_config(const Config& c) {
  return from_config(c, aero_model(c), true);
}

PointMassVehicle PointMassVehicle::from_config(const Config& c, const SemiEmpiricalAero& aero,
                                               bool with_stability) {
  PointMassVehicle v;
  v.motor = c.motor;
  v.mass = c.mass_model();
  v.reference_area = c.rocket.reference_area();
  v.drag = c.aero.drag_source == DragSource::build_up ? aero.drag_curve() : c.aero.drag;
  if (with_stability) v.stability = StaticMarginModel(aero, v.mass);
  v.wind = c.wind_model();
  v.crosswind = rail_crosswind(v.wind.get(), c.rail_top_height());
  v.launch = LaunchConditions::from_config(c);
  v.recovery = recovery_from_config(c, std::make_shared<const DragCurve>(v.drag));
  return v;
}

double rail_crosswind(const WindModel* wind, double rail_top_height) {
  return wind ? std::abs(wind->velocity(rail_top_height).y()) : 0.0;
}

Flight2DOptions Flight2DOptions::from_config(const SimulationConfig& sim) {
  Flight2DOptions o;
  o.integrator = sim.integrator_settings();
  o.to_landing = sim.to_landing;
  return o;
}

Flight2DOutput fly_2dof(const PointMassVehicle& vehicle, const Flight2DOptions& options) {
  const double empty = vehicle.mass.empty().mass;
  if (!(empty > 0.0)) {
    throw SimulationError("the empty mass must be positive (got " + format_number(empty) + " kg)",
                          0.0);
  }
  const double liftoff = vehicle.mass.loaded().mass;
  vehicle.launch.require_liftoff(vehicle.motor.max_thrust(), liftoff);
  Flight2DOutput out;
  PointMass2D system(vehicle);
  IntegratorSettings settings = options.integrator;
  if (!options.record_trajectory) settings.output_interval = 0.0;
  Recorder2D recorder(system, vehicle, options.record_trajectory, out.trajectory);
  IntegrationStats stats;
  integrate_flight(system, State2::Zero(), settings, recorder, &stats);
  out.result = recorder.r;
  out.result.liftoff_mass = liftoff;
  out.result.steps = stats.steps;
  out.result.evaluations = system.evaluations();
  if (out.result.rail_exit_time == 0.0) {
    throw SimulationError("apogee was reached before the rocket left the rail",
                          out.result.apogee_time);
  }
  const FlightResult& r = out.result;
  out.above_atmosphere_data = height_above_atmosphere_data(vehicle.launch, r.apogee);
  if (options.to_landing) {
    if (!vehicle.recovery) {
      throw SimulationError("the flight to landing needs the vehicle's recovery system",
                            r.apogee_time);
    }
    // The point mass flies in the X-Z plane without wind and with drag along -V, so the
    // horizontal velocity keeps its sign: at apogee it is the whole speed, downrange.
    DescentStart start;
    start.time = r.apogee_time;
    start.position = {r.apogee_downrange, 0.0, -r.apogee};
    start.velocity = {r.apogee_speed, 0.0, 0.0};
    start.mass = vehicle.mass.at(vehicle.motor.burned_fraction(r.apogee_time)).mass;
    DescentOutput d = fly_to_landing(*vehicle.recovery, vehicle.launch, vehicle.wind, start,
                                     options.integrator, options.record_trajectory);
    out.descent = d.result;
    out.descent_track = std::move(d.track);
  }
  return out;
}

Flight2DOutput fly_2dof(const Config& config, bool record_trajectory) {
  Flight2DOptions options = Flight2DOptions::from_config(config.simulation);
  options.record_trajectory = record_trajectory;
  return fly_2dof(PointMassVehicle::from_config(config), options);
}

}  // namespace caliber
