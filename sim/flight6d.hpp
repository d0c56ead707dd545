#pragma once
// The 6DOF rigid-body flight model (docs/models.md, "6DOF rigid-body model"): the
// high-fidelity check of candidate designs and the model inside Monte Carlo.
#include <array>
#include <memory>
#include <optional>
#include <vector>

#include "lib/aero/aero_model.hpp"
#include "lib/aero/aero_tables.hpp"
#include "lib/environment/atmosphere.hpp"
#include "lib/environment/wind.hpp"
#include "lib/io/config.hpp"
#include "lib/mass/mass_properties.hpp"
#include "lib/propulsion/motor.hpp"
#include "sim/descent.hpp"
#include "sim/flight_driver.hpp"
#include "sim/flight_result.hpp"
#include "sim/frames.hpp"
#include "sim/launch.hpp"

namespace caliber {

/// Everything the 6DOF needs, SI. Copies are cheap (tables and wind are shared, immutable),
/// so a Monte Carlo sample is a copy with perturbed values.
struct RigidBodyVehicle {
  Motor motor = Motor::constant(1.0, 1.0, 1.0);
  /// Mass, CG and inertia along the burn.
  MassModel mass =
      MassModel::linear({{1.0, 0.0, Eigen::Vector3d::Ones()}, {1.0, 0.0, Eigen::Vector3d::Ones()}});
  std::shared_ptr<const AeroTables> tables;  ///< the 17 coefficient tables
  StaticMarginModel stability;               ///< for the static-margin outputs
  double diameter = 0.0;                     ///< [m] caliber of the static margin
  std::shared_ptr<const WindModel> wind;     ///< null: calm
  LaunchConditions launch;                   ///< air, gravity, rail
  /// Parachutes and body drag of the descent (Flight6DOptions::to_landing); null: none.
  std::shared_ptr<const RecoverySystem> recovery;
  bool damping = true;  ///< false: every rate and alpha-dot derivative is dropped
  /// The 17-table convention has alpha-dot derivatives but no sideslip-rate terms. With this
  /// on (default), the sideslip plane gets the mirrored alpha-dot terms of the axisymmetric
  /// rocket, CY_betadot = -CN_alphadot and CLN_betadot = -CLM_alphadot (in the convention
  /// C_Y = ... - CN_alphadot beta-dot c/2V, C_n = ... - CLM_alphadot beta-dot c/2V), so an
  /// alpha and the same beta disturbance get the same answer. Off: docs/models.md as written.
  bool betadot_by_symmetry = true;
  /// Multipliers (1 + e) of the body-axis coefficients C_X, C_Y, C_Z, C_l, C_m, C_n (the
  /// framework's aerodynamic uncertainty); all 1 for the nominal model.
  std::array<double, 6> aero_factor{1, 1, 1, 1, 1, 1};
  /// [rad] fin misalignment: an extra cant of every fin on top of the tables' own, which adds
  /// CLL_delta(Mach) * cant_offset to the rolling moment (the tables' per-Mach roll forcing;
  /// a Monte Carlo parameter).
  double cant_offset = 0.0;

  /// The configured design: tables from aerodynamics.tables or computed from the geometry.
  static RigidBodyVehicle from_config(const Config& config);
};

/// Initial condition of a free flight (response studies): gravity off, no thrust, level
/// attitude, speed V with the given angle of attack and sideslip of the body velocity.
struct FreeFlightStart {
  double speed = 100.0;                             ///< [m/s]
  double alpha = 0.0;                               ///< [rad]
  double beta = 0.0;                                ///< [rad]
  double altitude = 0.0;                            ///< [m] above the site
  Eigen::Vector3d rates = Eigen::Vector3d::Zero();  ///< [rad/s] initial p, q, r
};

/// What a flight does where it leaves the tables' grid (|alpha| or |beta| beyond the axes'
/// ends, or Mach beyond the last point; Mach below the first point is low-speed flow and
/// held): `clamp` holds the edge values and counts the evaluations (Flight6DResult), `fail`
/// stops the flight with a SimulationError. Never silent.
enum class TableRangePolicy { clamp, fail };

struct Flight6DOptions {
  IntegratorSettings integrator;
  TableRangePolicy table_range = TableRangePolicy::clamp;
  bool record_trajectory = false;
  /// Flights whose total angle of attack exceeds this at more than 15 m/s of airspeed after
  /// rail exit are reported as tumbling (a statically unstable design).
  double tumble_alpha = 1.0472;  ///< [rad] (60 deg)
  /// Fly on after apogee: the descent (sim/descent.hpp) under the vehicle's recovery system
  /// in its wind, to landing, with the integrator's tolerance.
  bool to_landing = false;

  static Flight6DOptions from_config(const SimulationConfig& sim);
};

/// The 6DOF summary: the 2DOF's FlightResult plus what only the rigid body knows.
struct Flight6DResult {
  FlightResult flight;
  double apogee_crossrange = 0.0;        ///< [m] Y at apogee (right of the rail direction)
  double apogee_horizontal_speed = 0.0;  ///< [m/s]
  double max_alpha = 0.0;                ///< [rad] largest total angle of attack after rail exit
  double max_mach_beyond_tables = 0.0;  ///< the Mach the flight reached beyond the tables (0: none)
  /// [rad] largest excess of |alpha| (or |beta|) beyond the tables' axes after rail exit (0: none)
  double max_alpha_beyond_tables = 0.0;
  double max_beta_beyond_tables = 0.0;  ///< [rad]
  /// Right-hand-side evaluations after rail exit that fell outside the grid (held at its edge).
  long table_range_evaluations = 0;
  /// Largest |norm(q) - 1| the integrator produced in one step before renormalisation.
  double quaternion_drift = 0.0;
  Eigen::Vector3d apogee_position = Eigen::Vector3d::Zero();  ///< [m] launch frame (Z down)
  Eigen::Vector3d apogee_velocity = Eigen::Vector3d::Zero();  ///< [m/s] launch frame
  /// [m] how far the apogee lies above the top of the measured atmosphere (0: inside it, or
  /// ISA) and above a tabulated wind's top (its last value was held there).
  double above_atmosphere_data = 0.0;
  double above_wind_data = 0.0;
  std::optional<DescentResult> descent;  ///< the descent to landing (Flight6DOptions::to_landing)
};

/// One row of a 6DOF trajectory.
struct Trajectory6DSample {
  double time;
  Eigen::Vector3d position;  ///< [m] launch frame (Z down)
  Eigen::Vector3d velocity;  ///< [m/s] launch frame
  double psi, theta, phi;    ///< [rad] 3-2-1 Euler angles
  Eigen::Vector3d rates;     ///< [rad/s] p, q, r
  double alpha, beta;        ///< [rad] air-relative
  double mach, dynamic_pressure, static_margin;
  bool on_rail;
};

struct Flight6DOutput {
  Flight6DResult result;
  std::vector<Trajectory6DSample> trajectory;
  std::vector<DescentSample> descent_track;  ///< with record_trajectory and to_landing
};

/// Flies the rigid body from the rail to apogee, and on to landing with options.to_landing
/// (or, with a free-flight start, for integrator.max_time). Throws SimulationError in words for
/// a flight that tumbles, never leaves the rail, leaves the atmosphere model or becomes
/// non-finite, or a descent that does not land in time.
Flight6DOutput fly_6dof(const RigidBodyVehicle& vehicle, const Flight6DOptions& options);
Flight6DOutput fly_6dof_free(const RigidBodyVehicle& vehicle, const Flight6DOptions& options,
                             const FreeFlightStart& start);

}  // namespace caliber
