#include "sim/flight2d.hpp"

#include <algorithm>
#include <cmath>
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
      // Along-rail motion at the signed along-rail speed: a rocket that slows on the rail
      // slows along it, and the driver holds it at rest (Phase::held) while the thrust is
      // below the weight along the rail and the friction. Drag and friction oppose the
      // sliding, which is up the rail whenever the rocket moves.
      const double v = rail_speed(y);
      const double a =
          (f.thrust - f.drag) / f.mass - g * sin_el_ - v_.launch.rail_friction * g * cos_el_;
      dy << v * cos_el_, v * sin_el_, a * cos_el_, a * sin_el_;
      return dy;
    }
    // Thrust along the velocity, drag against it: only gravity turns the path.
    const double along = (f.thrust - f.drag) / (f.mass * f.speed);
    dy << y[2], y[3], along * y[2], along * y[3] - g;
    return dy;
  }

  double rail_travel(const State& y) const { return y[0] * cos_el_ + y[1] * sin_el_; }
  double rail_speed(const State& y) const { return y[2] * cos_el_ + y[3] * sin_el_; }
  double rail_length() const { return v_.launch.rail_length; }
  std::string_view model_name() const { return "2DOF"; }
  std::string_view quantity_name(int i) const {
    static constexpr const char* kNames[] = {"the downrange position", "the altitude",
                                             "the horizontal velocity", "the vertical velocity"};
    return kNames[i];
  }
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

// The flight's summary, and the margin bookkeeping of sim/ascent_margin.hpp: the linear margin
// at every accepted step and event from rail exit to apogee, its extremes taken over those
// samples. The samples lie on the fixed grid t = n h or on events located on the dense output,
// so each extreme is a continuous function of the design (a sample only enters or leaves the
// set at rail exit or apogee, where it coincides with the event's own).
class Recorder2D {
 public:
  Recorder2D(const PointMass2D& sys, const PointMassVehicle& v, bool record,
             std::vector<TrajectorySample>& out)
      : sys_(sys),
        v_(v),
        record_(record),
        out_(out),
        cg_empty_(v.margins.empty() ? 0.0 : v.mass.empty().cg) {}

  MarginSample margin(double t, double mach) const {
    MarginSample m;
    m.time = t;
    m.mach = mach;
    const double cg = v_.mass.at(v_.motor.burned_fraction(t)).cg;
    m.x_cg = cg_empty_ + v_.margins.cg_travel_factor * (cg - cg_empty_);
    m.x_cp = v_.margins.linear_cp.x_cp(mach);
    m.margin = (m.x_cp - m.x_cg) / v_.margins.diameter;
    return m;
  }

  void track(const MarginSample& m) {
    if (!(m.margin >= margins.min.margin)) margins.min = m;
    if (!(m.margin <= margins.max.margin)) margins.max = m;
  }

  void step(double t, const State2& y, const State2& dy, const Phase& phase) {
    const double accel = std::hypot(dy[2], dy[3]);
    r.max_acceleration = std::max(r.max_acceleration, accel);
    const PointMass2D::Forces f = sys_.forces(t, y, phase);
    r.max_mach = std::max(r.max_mach, f.mach);
    if (!phase.on_rail && !v_.margins.empty()) track(margin(t, f.mach));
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
        if (!v_.margins.empty()) {
          margins.rail_exit = margin(t, sys_.forces(t, y, phase).mach);
          margins.min = margins.max = margins.rail_exit;
        }
        if (!v_.stability.empty()) {
          // The wind case (docs/models.md): the loaded rocket at the cross wind's angle of
          // attack, alpha = atan(V_wind / V_rail exit).
          const double mach = sys_.forces(t, y, phase).mach;
          r.rail_exit_alpha = std::atan2(v_.crosswind, speed);
          r.static_margin_rail_exit =
              v_.stability.at(r.rail_exit_alpha, mach, v_.motor.burned_fraction(t));
        }
        break;
      case FlightEvent::burnout:
        r.burnout_time = t;
        r.burnout_altitude = y[1];
        r.burnout_speed = speed;
        if (!v_.margins.empty()) margins.burnout = margin(t, sys_.forces(t, y, phase).mach);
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
        // A motor still burning at apogee (a thrust barely above the weight): the burnout
        // margin is the one at the end of the ascent, the propellant left then.
        if (!v_.margins.empty() && !(r.burnout_time > 0.0)) {
          margins.burnout = margin(t, sys_.forces(t, y, phase).mach);
        }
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
  AscentMargins margins;

 private:
  const PointMass2D& sys_;
  const PointMassVehicle& v_;
  bool record_;
  std::vector<TrajectorySample>& out_;
  double cg_empty_;  // [m] the fixed point of the CG-travel factor
};

}  // namespace

PointMassVehicle PointMassVehicle::from_config(const Config& c) {
  return from_config(c, aero_model(c), true);
}

PointMassVehicle PointMassVehicle::from_config(const Config& c, const SemiEmpiricalAero& aero,
                                               bool with_stability, double margin_max_mach) {
  return from_config(c, aero, c.mass_model(), with_stability, margin_max_mach);
}

PointMassVehicle PointMassVehicle::from_config(const Config& c, const SemiEmpiricalAero& aero,
                                               const MassModel& mass, bool with_stability,
                                               double margin_max_mach) {
  PointMassVehicle v;
  v.motor = c.motor;
  v.mass = mass;
  v.reference_area = c.rocket.reference_area();
  v.drag = c.aero.drag_source == DragSource::build_up ? aero.drag_curve() : c.aero.drag;
  if (with_stability) v.stability = StaticMarginModel(aero, v.mass);
  v.margins.linear_cp = LinearCpCurve(aero, margin_max_mach);
  v.margins.diameter = aero.diameter();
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
  out.margins = recorder.margins;
  if (out.margins.valid()) {
    out.result.static_margin_min = out.margins.min.margin;
    out.result.static_margin_max = out.margins.max.margin;
    out.result.static_margin_burnout = out.margins.burnout.margin;
  }
  out.result.liftoff_mass = liftoff;
  out.result.steps = stats.steps;
  out.result.evaluations = system.evaluations();
  require_finite_result(out.result, "2DOF");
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
