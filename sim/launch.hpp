#pragma once
#include <cmath>
#include <sstream>

#include "lib/core/errors.hpp"
#include "lib/environment/atmosphere.hpp"
#include "lib/environment/rail.hpp"
#include "lib/io/config.hpp"

namespace caliber {

/// Where and how the rocket is launched: the air, gravity and the rail. Shared by the flight
/// models (and perturbed per Monte Carlo sample). SI.
struct LaunchConditions {
  Atmosphere atmosphere;
  double site_altitude = 0.0;         ///< [m] above sea level
  double gravity = kStandardGravity;  ///< [m/s^2]
  double rail_length = 0.0;           ///< [m]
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

  static LaunchConditions from_config(const Config& c) {
    LaunchConditions l;
    l.atmosphere = Atmosphere(c.site.temperature_offset);
    l.site_altitude = c.site.altitude;
    l.gravity = c.site.gravity;
    l.rail_length = c.rail.length;
    l.rail_elevation = c.rail.elevation;
    l.rail_friction = c.rail.friction;
    return l;
  }
};

}  // namespace caliber
