#include "sim/ascent_margin.hpp"

#include <algorithm>
#include <cmath>

#include "lib/core/errors.hpp"
#include "lib/core/numbers.hpp"

namespace caliber {

LinearCpCurve::LinearCpCurve(const SemiEmpiricalAero& aero, double max_mach, double step)
    : step_(step) {
  if (!(std::isfinite(step) && step > 0.0 && step <= 1.0)) {
    throw InputError("linear centre-of-pressure curve: the Mach step must be in (0, 1], got " +
                     format_number(step));
  }
  if (!(std::isfinite(max_mach) && max_mach > 0.0)) {
    throw InputError("linear centre-of-pressure curve: the highest Mach must be > 0, got " +
                     format_number(max_mach));
  }
  const double top = std::min(max_mach, SemiEmpiricalAero::kMaxMach);
  const int n = static_cast<int>(std::ceil(top / step - 1e-9));
  constexpr double h = 1e-4;  // central-difference step of the slopes (truncation ~1e-9 m)
  x_.reserve(static_cast<std::size_t>(n + 1));
  slope_.reserve(static_cast<std::size_t>(n + 1));
  for (int i = 0; i <= n; ++i) {
    const double m = std::min(step * i, SemiEmpiricalAero::kMaxMach);
    x_.push_back(aero.x_cp(0.0, m));
    // One-sided at the ends of the model's range (the model clamps Mach there).
    const double lo = std::max(m - h, 0.0), hi = std::min(m + h, SemiEmpiricalAero::kMaxMach);
    slope_.push_back((aero.x_cp(0.0, hi) - aero.x_cp(0.0, lo)) / (hi - lo));
  }
}

double LinearCpCurve::x_cp(double mach) const {
  if (!std::isfinite(mach)) return std::nan("");
  const double m = std::max(mach, 0.0);
  const std::size_t last = x_.size() - 1;
  const double end = step_ * static_cast<double>(last);
  if (m >= end) return x_[last] + slope_[last] * (m - end);
  const std::size_t i = std::min(static_cast<std::size_t>(m / step_), last - 1);
  // Cubic Hermite on [m_i, m_i+1] (de Boor, "A Practical Guide to Splines", ch. IV).
  const double s = (m - step_ * static_cast<double>(i)) / step_;
  const double s2 = s * s, s3 = s2 * s;
  return (2 * s3 - 3 * s2 + 1) * x_[i] + (s3 - 2 * s2 + s) * step_ * slope_[i] +
         (-2 * s3 + 3 * s2) * x_[i + 1] + (s3 - s2) * step_ * slope_[i + 1];
}

}  // namespace caliber
