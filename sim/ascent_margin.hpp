#pragma once
// The static margin as the field judges it (docs/models.md, "Static margin"): (x_CP - x_CG)/d
// with the linear (alpha -> 0) centre of pressure at the Mach flown and the CG of the moment,
// over the ascent from rail exit to apogee (RocketPy's stability_margin(mach, t), OpenRocket's
// design view). A flight evaluates it at every step, so the centre of pressure is tabulated
// once per design on a Mach grid and interpolated by a C^1 piecewise cubic: the optimizer
// differentiates the margin's extremes by finite differences, which a piecewise-linear table
// would break at every knot.
#include <limits>
#include <vector>

#include "lib/aero/aero_model.hpp"

namespace caliber {

/// x_CP(alpha -> 0, Mach) of an aerodynamic model as a cubic Hermite spline on equally spaced
/// Mach knots, with the model's own slope at each knot (central differences of step 1e-4).
/// Interpolation error: O(step^4 x''''); 1e-6 m at step 0.05 for the example (tested).
class LinearCpCurve {
 public:
  LinearCpCurve() = default;
  /// Knots from Mach 0 to at least `max_mach` (capped at SemiEmpiricalAero::kMaxMach), `step`
  /// apart. Throws InputError for a step or Mach that is not positive.
  LinearCpCurve(const SemiEmpiricalAero& aero, double max_mach, double step = 0.05);

  /// [m] aft of the nose tip. Beyond the last knot the curve goes on along its end slope
  /// (C^1; a flight that fast has failed its Mach requirement anyway); below 0 it is held.
  double x_cp(double mach) const;
  bool empty() const { return x_.empty(); }
  double last_mach() const { return step_ * static_cast<double>(x_.size() - 1); }

 private:
  double step_ = 0.05;
  std::vector<double> x_, slope_;  // [m], [m per unit Mach] at the knots
};

/// The margin at one instant, with what it is made of.
struct MarginSample {
  double margin = std::numeric_limits<double>::quiet_NaN();  ///< [cal]
  double time = std::numeric_limits<double>::quiet_NaN();    ///< [s] since ignition
  double mach = std::numeric_limits<double>::quiet_NaN();
  double x_cg = std::numeric_limits<double>::quiet_NaN();  ///< [m] aft of the nose tip
  double x_cp = std::numeric_limits<double>::quiet_NaN();  ///< [m] linear, at that Mach
};

/// The linear margin over the ascent: where it is lowest and highest, and its values at rail
/// exit and burnout. NaN everywhere when the flight had no margin model.
struct AscentMargins {
  MarginSample rail_exit;  ///< alpha 0, loaded CG: the nominal (no-wind) margin off the rail
  MarginSample burnout;
  MarginSample min, max;  ///< extremes from rail exit to apogee (at steps and events)
  bool valid() const { return min.margin == min.margin; }
};

/// What the margin bookkeeping needs besides the flight: the curve and the CG history's
/// what-if factor. cg_travel_factor k scales the CG's travel about the empty CG,
/// x_cg' = x_cg,empty + k (x_cg - x_cg,empty): 1 is the mass model's; the requirement
/// derivation asks which k the band needs (the CG travel the structure must not exceed).
struct MarginModel {
  LinearCpCurve linear_cp;  ///< empty: no margin bookkeeping
  double diameter = 0.0;    ///< [m] the caliber
  double cg_travel_factor = 1.0;
  bool empty() const { return linear_cp.empty(); }
};

}  // namespace caliber
