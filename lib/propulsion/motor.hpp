#pragma once
#include <string>
#include <vector>

namespace caliber {

/// One point of a thrust curve.
struct ThrustPoint {
  double time;    ///< [s] since ignition
  double thrust;  ///< [N]
  bool operator==(const ThrustPoint&) const = default;
};

/// How a thrust curve is stretched to a new total impulse while keeping its shape.
enum class ImpulseScaling {
  thrust,  ///< multiply the thrust, keep the burn time
  time,    ///< stretch the time axis, keep the thrust level
};

/// A rocket motor: thrust along the body axis as a function of time since ignition and the
/// propellant it burns (docs/models.md, "Propulsion and mass"). The thrust is piecewise
/// linear between curve points (the RASP convention) and zero after the last point; a
/// constant-thrust motor is the two-point curve (0, T), (t_b, T). Propellant is consumed in
/// proportion to the impulse delivered, which for constant thrust is linear in time.
/// A value type: all queries are const and thread-safe.
class Motor {
 public:
  /// Constant thrust [N] for burn_time [s], carrying propellant_mass [kg].
  /// Throws InputError unless all three are positive and finite.
  static Motor constant(double thrust, double burn_time, double propellant_mass,
                        std::string name = "constant thrust");

  /// A measured curve. A curve that does not start at t = 0 starts from (0, 0) (the RASP
  /// convention). Throws InputError for fewer than two points, times that do not increase,
  /// negative or non-finite values, zero impulse or a propellant mass that is not positive.
  static Motor from_curve(std::vector<ThrustPoint> points, double propellant_mass,
                          std::string name);

  /// [N] thrust at time t [s] since ignition; zero before 0 and after burnout; NaN for NaN.
  double thrust(double t) const;
  /// [N s] impulse delivered from ignition up to time t [s]; NaN for NaN.
  double impulse_delivered(double t) const;
  /// Fraction of the propellant burned at time t: impulse_delivered(t) / total_impulse(),
  /// in [0, 1].
  double burned_fraction(double t) const { return impulse_delivered(t) / total_impulse_; }

  double total_impulse() const { return total_impulse_; }      ///< [N s]
  double burn_time() const { return points_.back().time; }     ///< [s] time of the last point
  double propellant_mass() const { return propellant_mass_; }  ///< [kg]
  double average_thrust() const { return total_impulse_ / burn_time(); }  ///< [N]
  double max_thrust() const;                                              ///< [N]
  /// [s] specific impulse implied by total impulse and propellant mass (g0 = 9.80665).
  double specific_impulse() const;
  bool is_constant_thrust() const { return constant_; }
  const std::string& name() const { return name_; }
  const std::vector<ThrustPoint>& points() const { return points_; }

  /// The same motor scaled to a new total impulse [N s], keeping the curve's shape: either
  /// the thrust or the time axis is multiplied by impulse / total_impulse(). The propellant
  /// mass scales with the impulse (the specific impulse is kept).
  Motor scaled_to_impulse(double impulse, ImpulseScaling how = ImpulseScaling::thrust) const;

  bool operator==(const Motor&) const = default;

 private:
  Motor() = default;
  void finish();  // validates and builds the cumulative impulse

  std::vector<ThrustPoint> points_;
  std::vector<double> cumulative_impulse_;  // [N s] at each point
  double total_impulse_ = 0.0;              // [N s]
  double propellant_mass_ = 0.0;            // [kg]
  bool constant_ = false;
  std::string name_;
};

}  // namespace caliber
