#pragma once
// The launch rail's hold on the rocket before it moves: the one lift-off check of caliber,
// called by the configuration's resolution (a design that cannot leave the rail is bad input)
// and by both flight models (a Monte Carlo sample whose motor cannot lift it fails).
#include <cmath>
#include <optional>
#include <string>

#include "lib/core/numbers.hpp"

namespace caliber {

/// [N] The force along the rail that the thrust must exceed for the rocket to start moving:
/// the weight's component along the rail plus the dynamic (Coulomb) friction of its normal
/// component, m g (sin e + mu cos e), the block pushed up an inclined plane (Halliday, Resnick
/// and Walker, "Fundamentals of Physics", ch. 6). The rail phase of the 2DOF and the 6DOF
/// uses the same forces. mass [kg], gravity [m/s^2], elevation [rad] above the horizon.
inline double rail_holding_force(double mass, double gravity, double elevation, double friction) {
  return mass * gravity * (std::sin(elevation) + friction * std::cos(elevation));
}

/// Why the rocket cannot leave the rail, in words, or nullopt when its peak thrust [N]
/// exceeds the holding force for the lift-off mass [kg].
inline std::optional<std::string> liftoff_problem(double max_thrust, double liftoff_mass,
                                                  double gravity, double elevation,
                                                  double friction) {
  const double holding = rail_holding_force(liftoff_mass, gravity, elevation, friction);
  if (max_thrust > holding) return std::nullopt;
  return "the motor's peak thrust (" + format_fixed("%.1f", max_thrust) +
         " N) does not exceed the rocket's weight and the rail friction along the rail (" +
         format_fixed("%.1f", holding) + " N for " + format_fixed("%.3f", liftoff_mass) +
         " kg at lift-off, friction coefficient " + format_number(friction) +
         "): the rocket cannot leave the rail";
}

}  // namespace caliber
