#include "lib/propulsion/motor.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "lib/core/errors.hpp"
#include "lib/core/units.hpp"

namespace caliber {
namespace {

bool positive_finite(double x) { return std::isfinite(x) && x > 0.0; }

}  // namespace

Motor Motor::constant(double thrust, double burn_time, double propellant_mass, std::string name) {
  if (!positive_finite(thrust) || !positive_finite(burn_time)) {
    throw InputError("a constant-thrust motor needs a positive thrust and burn time");
  }
  Motor m;
  m.points_ = {{0.0, thrust}, {burn_time, thrust}};
  m.propellant_mass_ = propellant_mass;
  m.constant_ = true;
  m.name_ = std::move(name);
  m.finish();
  return m;
}

Motor Motor::from_curve(std::vector<ThrustPoint> points, double propellant_mass, std::string name) {
  Motor m;
  if (!points.empty() && points.front().time > 0.0) points.insert(points.begin(), {0.0, 0.0});
  m.points_ = std::move(points);
  m.propellant_mass_ = propellant_mass;
  m.name_ = std::move(name);
  m.finish();
  return m;
}

void Motor::finish() {
  if (points_.size() < 2)
    throw InputError("motor '" + name_ + "': a thrust curve needs at least two points");
  for (std::size_t i = 0; i < points_.size(); ++i) {
    const ThrustPoint& p = points_[i];
    if (!std::isfinite(p.time) || !std::isfinite(p.thrust) || p.time < 0.0 || p.thrust < 0.0) {
      std::ostringstream msg;
      msg << "motor '" << name_ << "': point " << i + 1 << " (t = " << p.time
          << " s, F = " << p.thrust << " N) must have a time >= 0 and a thrust >= 0";
      throw InputError(msg.str());
    }
    if (i > 0 && p.time <= points_[i - 1].time) {
      std::ostringstream msg;
      msg << "motor '" << name_ << "': times must increase, but point " << i + 1
          << " (t = " << p.time << " s) does not come after point " << i
          << " (t = " << points_[i - 1].time << " s)";
      throw InputError(msg.str());
    }
  }
  cumulative_impulse_.assign(points_.size(), 0.0);
  for (std::size_t i = 1; i < points_.size(); ++i) {
    const double dt = points_[i].time - points_[i - 1].time;
    cumulative_impulse_[i] =
        cumulative_impulse_[i - 1] + 0.5 * (points_[i].thrust + points_[i - 1].thrust) * dt;
  }
  total_impulse_ = cumulative_impulse_.back();
  if (!positive_finite(total_impulse_)) {
    throw InputError("motor '" + name_ + "': the thrust curve delivers no impulse");
  }
  if (!positive_finite(propellant_mass_)) {
    throw InputError("motor '" + name_ + "': the propellant mass must be positive");
  }
}

// Both lookups return NaN for a NaN time (a flight whose state went non-finite): the binary
// search below would otherwise leave the curve.
double Motor::thrust(double t) const {
  if (std::isnan(t)) return t;
  if (t < 0.0) return 0.0;
  if (constant_) return t <= points_.back().time ? points_.front().thrust : 0.0;
  if (t > points_.back().time) return 0.0;
  const auto it = std::upper_bound(points_.begin(), points_.end(), t,
                                   [](double x, const ThrustPoint& p) { return x < p.time; });
  if (it == points_.end()) return points_.back().thrust;
  const ThrustPoint& b = *it;
  const ThrustPoint& a = *(it - 1);
  return a.thrust + (b.thrust - a.thrust) * (t - a.time) / (b.time - a.time);
}

double Motor::impulse_delivered(double t) const {
  if (std::isnan(t)) return t;
  if (t <= 0.0) return 0.0;
  if (t >= points_.back().time) return total_impulse_;
  const auto it = std::upper_bound(points_.begin(), points_.end(), t,
                                   [](double x, const ThrustPoint& p) { return x < p.time; });
  const std::size_t i = static_cast<std::size_t>(it - points_.begin()) - 1;
  const ThrustPoint& a = points_[i];
  const ThrustPoint& b = points_[i + 1];
  const double dt = t - a.time;
  const double slope = (b.thrust - a.thrust) / (b.time - a.time);
  return cumulative_impulse_[i] + a.thrust * dt + 0.5 * slope * dt * dt;
}

double Motor::max_thrust() const {
  double peak = 0.0;
  for (const ThrustPoint& p : points_) peak = std::max(peak, p.thrust);
  return peak;
}

double Motor::specific_impulse() const {
  return total_impulse_ / (propellant_mass_ * kStandardGravity);
}

Motor Motor::scaled_to_impulse(double impulse, ImpulseScaling how) const {
  if (!positive_finite(impulse)) {
    throw InputError("motor '" + name_ + "': cannot scale to a total impulse that is not positive");
  }
  const double k = impulse / total_impulse_;
  Motor m = *this;
  for (ThrustPoint& p : m.points_) {
    if (how == ImpulseScaling::thrust) {
      p.thrust *= k;
    } else {
      p.time *= k;
    }
  }
  m.propellant_mass_ = propellant_mass_ * k;
  m.finish();
  return m;
}

}  // namespace caliber
