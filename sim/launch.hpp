#pragma once
#include <cmath>
#include <memory>
#include <sstream>

#include "lib/core/errors.hpp"
#include "lib/core/integration.hpp"
#include "lib/environment/atmosphere.hpp"
#include "lib/environment/rail.hpp"
#include "lib/io/config.hpp"
#include "sim/descent.hpp"

namespace caliber {

/// Where and how the rocket is launched: the air, gravity and the rail. Shared by the flight
/// models (and perturbed per Monte Carlo sample). SI.
struct LaunchConditions {
  Atmosphere atmosphere;
  double site_altitude = 0.0;         ///< [m] above sea level
  double gravity = kStandardGravity;  ///< [m/s^2]
  double rail_length = 0.0;           ///< [m] travel along the rail until the rocket is free
  double rail_elevation = 0.0;        ///< [rad] above the horizon
  double rail_heading = 0.0;   ///< [rad] azimuth of the rail from the launch frame's X (6DOF)
  double rail_friction = 0.0;  ///< dynamic friction coefficient

  /// Throws SimulationError, in words, when the peak thrust [N] never exceeds the weight and
  /// the rail friction along the rail for a lift-off mass [kg]: the rocket cannot leave it
  /// (lib/environment/rail.hpp, the check the configuration makes too).
  void require_liftoff(double max_thrust, double liftoff_mass) const {
    if (const auto why =
            liftoff_problem(max_thrust, liftoff_mass, gravity, rail_elevation, rail_friction)) {
      throw SimulationError(*why, 0.0);
    }
  }

  /// The configured air (ISA + offset or the measured profile), gravity and rail; the rail
  /// length is the travel (Config::rail_travel: the rail less the aft guide's place).
  static LaunchConditions from_config(const Config& c) {
    LaunchConditions l;
    l.atmosphere = c.atmosphere();
    l.site_altitude = c.site.altitude;
    l.gravity = c.site.gravity;
    l.rail_length = c.rail_travel();
    l.rail_elevation = c.rail.elevation;
    l.rail_friction = c.rail.friction;
    return l;
  }
};

/// [m] how far above the top of its data a flight whose highest point is `apogee` [m above
/// the site] went: of the measured atmosphere (Atmosphere::top) and of a tabulated wind
/// (TabulatedWind::top); 0 inside the data or without measured data. Above the top the air
/// continues with the ISA lapse rates and the wind holds its last value.
inline double height_above_atmosphere_data(const LaunchConditions& l, double apogee) {
  if (!l.atmosphere.profile()) return 0.0;
  return std::max(0.0, l.site_altitude + apogee - l.atmosphere.top());
}
inline double height_above_wind_data(const WindModel* wind, double apogee) {
  const auto* table = dynamic_cast<const TabulatedWind*>(wind);
  return table ? std::max(0.0, apogee - table->top()) : 0.0;
}

/// The configured recovery (sim/descent.hpp): the recovery section's parachutes, and the
/// body's drag from the design's power-off zero-lift drag on its reference area. Without a
/// recovery section the rocket comes down on its body's drag alone (ballistic).
inline std::shared_ptr<const RecoverySystem> recovery_from_config(
    const Config& c, std::shared_ptr<const DragCurve> body_drag) {
  auto r = std::make_shared<RecoverySystem>();
  r->body.curve = std::move(body_drag);
  r->body.reference_area = c.rocket.reference_area();
  if (c.recovery) {
    r->body.attitude_factor = c.recovery->attitude_factor;
    for (const ParachuteConfig& p : c.recovery->parachutes) {
      Parachute q;
      q.name = p.name;
      q.cd_area = p.cd_area;
      q.trigger = p.deploy == DeployEvent::apogee  ? DeploymentTrigger::apogee
                  : p.deploy == DeployEvent::delay ? DeploymentTrigger::delay
                                                   : DeploymentTrigger::altitude;
      q.delay = p.delay;
      q.altitude = p.altitude;
      q.opening_time = p.opening_time;
      q.inflation_exponent = p.inflation_exponent;
      q.released_by = p.released_by;
      r->parachutes.push_back(q);
    }
  }
  r->validate();
  return r;
}

/// The descent from an apogee `start` to landing under `recovery` in the launch's air and the
/// wind (null: calm), with the integrator's tolerance (and output interval for the track).
inline DescentOutput fly_to_landing(const RecoverySystem& recovery, const LaunchConditions& launch,
                                    std::shared_ptr<const WindModel> wind,
                                    const DescentStart& start, const IntegratorSettings& integrator,
                                    bool record_track) {
  DescentEnvironment env;
  env.atmosphere = launch.atmosphere;
  env.site_altitude = launch.site_altitude;
  env.gravity = launch.gravity;
  env.wind = std::move(wind);
  DescentSettings s;
  s.tolerance = integrator.tolerance;
  s.record_track = record_track;
  s.output_interval = integrator.output_interval;
  return fly_descent(recovery, env, start, s);
}

}  // namespace caliber
