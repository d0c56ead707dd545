#pragma once
#include <algorithm>
#include <cmath>
#include <vector>

namespace caliber {

/// Zero-lift drag coefficient as a function of Mach, with separate power-on (motor burning:
/// the jet fills part of the base) and power-off curves. Between points the curve is the
/// monotone cubic Hermite interpolant (Fritsch & Carlson, SIAM J. Numer. Anal. 17, 1980):
/// continuously differentiable, so flights and their design derivatives are smooth, and
/// without overshoot between tabulated values. Held constant outside the points. A constant
/// C_D is the one-point curve. Value type.
class DragCurve {
 public:
  /// The same C_D at every Mach, burning or not.
  static DragCurve constant(double cd) { return DragCurve({0.0}, {cd}, {cd}); }

  /// Curves over strictly increasing Mach numbers (checked by the loader).
  DragCurve(std::vector<double> mach, std::vector<double> cd_power_on,
            std::vector<double> cd_power_off)
      : mach_(std::move(mach)), on_(std::move(cd_power_on)), off_(std::move(cd_power_off)) {
    slope_on_ = slopes(on_);
    slope_off_ = slopes(off_);
  }

  /// C_D at a Mach number, with the motor burning or not; NaN for a NaN Mach (the search
  /// below would leave the curve).
  double cd(double mach, bool burning) const {
    if (std::isnan(mach)) return mach;
    const std::vector<double>& c = burning ? on_ : off_;
    if (mach_.size() == 1 || mach <= mach_.front()) return c.front();
    if (mach >= mach_.back()) return c.back();
    const std::vector<double>& d = burning ? slope_on_ : slope_off_;
    const auto it = std::upper_bound(mach_.begin(), mach_.end(), mach);
    const std::size_t i = static_cast<std::size_t>(it - mach_.begin()) - 1;
    const double h = mach_[i + 1] - mach_[i], t = (mach - mach_[i]) / h;
    const double t2 = t * t, t3 = t2 * t;
    const double v = (2 * t3 - 3 * t2 + 1) * c[i] + (t3 - 2 * t2 + t) * h * d[i] +
                     (-2 * t3 + 3 * t2) * c[i + 1] + (t3 - t2) * h * d[i + 1];
    // With Fritsch-Carlson slopes the cubic is monotone on the interval, so it lies between its
    // end values; the clamp removes the rounding that could take it past them (a table's
    // largest C_D, 5, came out 5 + 1 ulp; found by fuzz_drag).
    return std::clamp(v, std::min(c[i], c[i + 1]), std::max(c[i], c[i + 1]));
  }

  bool is_constant() const { return mach_.size() == 1 && on_.front() == off_.front(); }
  const std::vector<double>& mach() const { return mach_; }
  const std::vector<double>& power_on() const { return on_; }
  const std::vector<double>& power_off() const { return off_; }
  bool operator==(const DragCurve&) const = default;

 private:
  // Fritsch-Carlson slopes: harmonic mean of the neighbouring secants where they agree in
  // sign, zero at extrema; one-sided secants at the ends.
  std::vector<double> slopes(const std::vector<double>& c) const {
    const std::size_t n = mach_.size();
    std::vector<double> d(n, 0.0);
    if (n < 2) return d;
    std::vector<double> s(n - 1);
    for (std::size_t i = 0; i + 1 < n; ++i) s[i] = (c[i + 1] - c[i]) / (mach_[i + 1] - mach_[i]);
    d.front() = s.front();
    d.back() = s.back();
    for (std::size_t i = 1; i + 1 < n; ++i) {
      if (s[i - 1] * s[i] <= 0.0) continue;
      const double h0 = mach_[i] - mach_[i - 1], h1 = mach_[i + 1] - mach_[i];
      const double w1 = 2 * h1 + h0, w2 = h1 + 2 * h0;
      d[i] = (w1 + w2) / (w1 / s[i - 1] + w2 / s[i]);
    }
    return d;
  }

  std::vector<double> mach_;
  std::vector<double> on_;
  std::vector<double> off_;
  std::vector<double> slope_on_, slope_off_;
};

}  // namespace caliber
