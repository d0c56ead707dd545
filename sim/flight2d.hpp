#pragma once
// The 2DOF point-mass flight model (docs/models.md, "2DOF point-mass model"): preliminary
// design and the optimizer's inner model.
#include <memory>
#include <optional>
#include <vector>

#include "lib/aero/aero_model.hpp"
#include "lib/aero/drag.hpp"
#include "lib/environment/atmosphere.hpp"
#include "lib/io/config.hpp"
#include "lib/mass/mass_properties.hpp"
#include "lib/propulsion/motor.hpp"
#include "sim/descent.hpp"
#include "sim/flight_driver.hpp"
#include "sim/flight_result.hpp"
#include "sim/launch.hpp"

namespace caliber {

/// Everything the point-mass model needs, in SI. Built from a Config, or changed by hand
/// (the optimizer varies motor, empty mass and drag).
struct PointMassVehicle {
  Motor motor = Motor::constant(1.0, 1.0, 1.0);
  /// Mass along the burn (only its mass and CG matter to a point mass); its propellant is the
  /// motor's.
  MassModel mass =
      MassModel::linear({{1.0, 0.0, Eigen::Vector3d::Ones()}, {1.0, 0.0, Eigen::Vector3d::Ones()}});
  double reference_area = 0.0;  ///< [m^2]
  DragCurve drag = DragCurve::constant(0.0);
  LaunchConditions launch;      ///< air, gravity, rail
  StaticMarginModel stability;  ///< empty: no static-margin outputs
  double crosswind = 0.0;       ///< [m/s] wind across the rail, for the rail-exit angle of attack
  /// The wind of the descent (the ascent feels only `crosswind`); null: calm.
  std::shared_ptr<const WindModel> wind;
  /// Parachutes and body drag of the descent (Flight2DOptions::to_landing); null: none.
  std::shared_ptr<const RecoverySystem> recovery;

  static PointMassVehicle from_config(const Config& config);
  /// The same with an aerodynamic model already built; without stability, no static-margin
  /// outputs (the optimizer computes the margins it needs itself).
  static PointMassVehicle from_config(const Config& config, const SemiEmpiricalAero& aero,
                                      bool with_stability);
};

/// Options of one 2DOF flight.
struct Flight2DOptions {
  IntegratorSettings integrator;
  bool record_trajectory = false;  ///< samples at integrator.output_interval
  /// Fly on after apogee to landing (sim/descent.hpp) under the vehicle's recovery system.
  bool to_landing = false;

  static Flight2DOptions from_config(const SimulationConfig& sim);
};

/// A flown 2DOF trajectory.
struct Flight2DOutput {
  FlightResult result;
  std::vector<TrajectorySample> trajectory;  ///< empty unless requested
  /// [m] how far the apogee lies above the top of the measured atmosphere (0: inside, or ISA).
  double above_atmosphere_data = 0.0;
  std::optional<DescentResult> descent;      ///< with Flight2DOptions::to_landing
  std::vector<DescentSample> descent_track;  ///< with to_landing and record_trajectory
};

/// [m/s] the wind across the rail at the rail's top [m above the site]: what the point mass's
/// rail-exit angle of attack takes.
double rail_crosswind(const WindModel* wind, double rail_top_height);

/// Flies the point mass from lift-off to apogee, and on to landing with options.to_landing
/// (the descent in the vehicle's wind from the apogee downrange). Throws SimulationError (in words)
/// when the flight cannot be completed: the rocket never leaves the rail, apogee is not reached
/// within the time limit, it leaves the atmosphere model, or the state stops being finite.
Flight2DOutput fly_2dof(const PointMassVehicle& vehicle, const Flight2DOptions& options);

/// Convenience: the configured design with the configured integrator.
Flight2DOutput fly_2dof(const Config& config, bool record_trajectory = false);

}  // namespace caliber
