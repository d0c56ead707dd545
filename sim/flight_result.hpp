#pragma once
#include <vector>

namespace caliber {

/// The requirement's thrust-to-weight: a motor's average thrust [N] over the lift-off weight
/// (mass [kg] times the site's gravity [m/s^2]). The design problem and the Monte Carlo's
/// samples both take it from here.
inline double thrust_to_weight(double average_thrust, double liftoff_mass, double gravity) {
  return average_thrust / (liftoff_mass * gravity);
}

/// Summary of one flight from lift-off to apogee. Altitudes are above the launch site.
struct FlightResult {
  double apogee = 0.0;            ///< [m] above the site
  double apogee_time = 0.0;       ///< [s] since ignition
  double apogee_speed = 0.0;      ///< [m/s] speed at apogee (sizes the recovery system)
  double apogee_downrange = 0.0;  ///< [m] horizontal distance along the rail direction
  double max_speed = 0.0;         ///< [m/s]
  double max_speed_time = 0.0;    ///< [s]
  double max_mach = 0.0;
  double max_acceleration = 0.0;  ///< [m/s^2] largest |dV/dt| (kinematic, gravity included)
  double rail_exit_speed = 0.0;   ///< [m/s]
  double rail_exit_time = 0.0;    ///< [s]
  double burnout_time = 0.0;      ///< [s]
  double burnout_altitude = 0.0;  ///< [m] above the site
  double burnout_speed = 0.0;     ///< [m/s]
  double liftoff_mass = 0.0;      ///< [kg]
  /// Static margin [calibers] at rail exit (loaded CG, the angle of attack the configured
  /// cross wind gives at the rail-exit speed: the wind case), at burnout (at apogee when the
  /// motor burns past it), and its extremes over
  /// the ascent from rail exit to apogee. The 2DOF gives the band's margin there, linear
  /// (alpha -> 0) centre of pressure at the Mach flown (sim/ascent_margin.hpp); the 6DOF the
  /// margin at the angle of attack it flies.
  double static_margin_rail_exit = 0.0;
  double static_margin_burnout = 0.0;
  double static_margin_min = 0.0;
  double static_margin_max = 0.0;
  double rail_exit_alpha = 0.0;  ///< [rad] atan(cross wind / rail-exit speed)
  int steps = 0;                 ///< accepted integration steps
  int evaluations = 0;           ///< right-hand-side evaluations
};

/// One row of a point-mass trajectory.
struct TrajectorySample {
  double time;         ///< [s]
  double downrange;    ///< [m] along the rail direction
  double altitude;     ///< [m] above the site
  double velocity_x;   ///< [m/s] horizontal
  double velocity_up;  ///< [m/s] vertical
  double speed;        ///< [m/s]
  double mach;
  double acceleration;       ///< [m/s^2] |dV/dt|
  double thrust;             ///< [N]
  double drag;               ///< [N]
  double mass;               ///< [kg]
  double dynamic_pressure;   ///< [Pa]
  double flight_path_angle;  ///< [rad] above the horizon
  bool on_rail;
};

}  // namespace caliber
