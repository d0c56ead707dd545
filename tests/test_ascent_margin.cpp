// The static margin over the ascent (sim/ascent_margin.hpp): the linear centre-of-pressure
// curve against the aerodynamic model it tabulates, and the 2DOF's margin bookkeeping against
// the definition (x_CP(alpha -> 0, Mach) - x_CG(t)) / d evaluated by hand at its events and
// along its recorded trajectory.
#include <catch2/catch.hpp>
#include <cmath>

#include "lib/aero/aero_model.hpp"
#include "lib/core/errors.hpp"
#include "lib/environment/atmosphere.hpp"
#include "lib/io/config.hpp"
#include "sim/ascent_margin.hpp"
#include "sim/flight2d.hpp"

using namespace caliber;

TEST_CASE("The linear CP curve interpolates the model's alpha -> 0 centre of pressure",
          "[margin]") {
  const Config c = load_example_config({{"aerodynamics.cd", "build-up"}});
  const SemiEmpiricalAero aero = aero_model(c);
  const LinearCpCurve curve(aero, 1.6);
  CHECK(curve.last_mach() == Approx(1.6).epsilon(1e-12));
  // At the knots the curve is the model (Hermite interpolation passes through its data).
  for (int i = 0; i <= 32; ++i) {
    const double m = 0.05 * i;
    CHECK(curve.x_cp(m) == Approx(aero.x_cp(0.0, m)).margin(1e-12));
  }
  // Between them the cubic Hermite's error is O(h^4 x''''): observed 1.1e-6 m at h = 0.05
  // through the transonic blend (0.9 to 1.5), 2e-3 of a millimetre, i.e. 1e-5 cal. The bound
  // 1e-5 m is 10 x that; a piecewise-linear table at the same knots errs by ~1e-4 m.
  double worst = 0.0;
  for (int i = 0; i < 320; ++i) {
    const double m = 0.005 * i + 0.0025;
    worst = std::max(worst, std::abs(curve.x_cp(m) - aero.x_cp(0.0, m)));
  }
  CHECK(worst < 1e-5);
  // C^1 beyond the last knot: it goes on along the end slope.
  const double end = curve.x_cp(1.6), slope = (curve.x_cp(1.6) - curve.x_cp(1.6 - 1e-6)) / 1e-6;
  CHECK(curve.x_cp(1.7) == Approx(end + 0.1 * slope).epsilon(1e-6));
  CHECK_THROWS_WITH(LinearCpCurve(aero, 1.0, 0.0), Catch::Contains("Mach step must be in (0, 1]"));
  CHECK_THROWS_WITH(LinearCpCurve(aero, -1.0), Catch::Contains("highest Mach must be > 0"));
}

TEST_CASE("The 2DOF keeps the linear margin over the ascent, rail exit to apogee", "[margin]") {
  const Config c = load_example_config();
  const SemiEmpiricalAero aero = aero_model(c);
  const MassModel mass = c.mass_model();
  Flight2DOptions o = Flight2DOptions::from_config(c.simulation);
  o.record_trajectory = true;
  const PointMassVehicle v = PointMassVehicle::from_config(c);
  const Flight2DOutput out = fly_2dof(v, o);
  const FlightResult& r = out.result;
  const AscentMargins& m = out.margins;
  REQUIRE(m.valid());
  const double d = c.rocket.diameter;
  // By hand at burnout: the empty CG (all propellant burned) and the Mach of the burnout speed
  // at the burnout altitude; the model evaluated directly, not through the curve (1e-5 cal).
  const double a_bo =
      Atmosphere(c.site.temperature_offset).at(c.site.altitude + r.burnout_altitude).speed_of_sound;
  CHECK(m.burnout.mach == Approx(r.burnout_speed / a_bo).epsilon(1e-12));
  CHECK(m.burnout.x_cg == Approx(mass.empty().cg).epsilon(1e-12));
  CHECK(m.burnout.margin ==
        Approx((aero.x_cp(0.0, r.burnout_speed / a_bo) - mass.empty().cg) / d).margin(1e-5));
  // At rail exit: the CG of the propellant left then, alpha 0 (the nominal margin).
  const double f_exit = c.motor.burned_fraction(r.rail_exit_time);
  CHECK(m.rail_exit.x_cg == Approx(mass.at(f_exit).cg).epsilon(1e-12));
  CHECK(m.rail_exit.margin ==
        Approx((aero.x_cp(0.0, m.rail_exit.mach) - mass.at(f_exit).cg) / d).margin(1e-5));
  // The wind case is separate: 5 m/s across the rail at the rail-exit speed, loaded rocket.
  CHECK(r.rail_exit_alpha == Approx(std::atan2(5.0, r.rail_exit_speed)).epsilon(1e-12));
  // By hand: the CP at that angle of attack and the rail-exit Mach, about the CG then; lower
  // than the alpha-0 margin (the CP moves forward with alpha, as DATCOM's does).
  CHECK(r.static_margin_rail_exit ==
        Approx((aero.x_cp(r.rail_exit_alpha, m.rail_exit.mach) - mass.at(f_exit).cg) / d)
            .margin(1e-3));
  CHECK(r.static_margin_rail_exit < m.rail_exit.margin);
  // Extremes: the framework's rocket is least stable leaving the rail (loaded CG, low Mach)
  // and most stable at burnout (empty CG, highest Mach); no recorded row lies outside them.
  CHECK(m.min.time == Approx(r.rail_exit_time).epsilon(1e-12));
  CHECK(m.max.time == Approx(r.burnout_time).epsilon(1e-12));
  CHECK(r.static_margin_min == m.min.margin);
  CHECK(r.static_margin_max == m.max.margin);
  int rows = 0;
  for (const TrajectorySample& s : out.trajectory) {
    if (s.on_rail) continue;
    const double sm = (aero.x_cp(0.0, s.mach) - mass.at(c.motor.burned_fraction(s.time)).cg) / d;
    CHECK(sm >= m.min.margin - 1e-5);
    CHECK(sm <= m.max.margin + 1e-5);
    ++rows;
  }
  CHECK(rows > 100);
  // The spread is the CG's travel between the two instants plus the CP's shift with Mach.
  CHECK(m.max.margin - m.min.margin ==
        Approx((m.min.x_cg - m.max.x_cg) / d + (m.max.x_cp - m.min.x_cp) / d).epsilon(1e-12));
}

TEST_CASE("The CG-travel factor scales the CG's travel about the empty CG", "[margin]") {
  const Config c = load_example_config();
  const SemiEmpiricalAero aero = aero_model(c);
  PointMassVehicle v = PointMassVehicle::from_config(c);
  const Flight2DOptions o = Flight2DOptions::from_config(c.simulation);
  const double cg_e = v.mass.empty().cg, d = c.rocket.diameter;
  const AscentMargins full = fly_2dof(v, o).margins;
  v.margins.cg_travel_factor = 0.0;  // the CG stays where the empty rocket has it
  const AscentMargins none = fly_2dof(v, o).margins;
  v.margins.cg_travel_factor = 0.5;
  const AscentMargins half = fly_2dof(v, o).margins;
  CHECK(none.rail_exit.x_cg == Approx(cg_e).epsilon(1e-12));
  CHECK(none.rail_exit.margin ==
        Approx((full.rail_exit.x_cp - cg_e) / d).epsilon(1e-12));  // same flight, same Mach
  CHECK(half.rail_exit.x_cg == Approx(cg_e + 0.5 * (full.rail_exit.x_cg - cg_e)).epsilon(1e-12));
  // Without travel only the Mach shift spreads the margin (0.2 cal here, of ~0.97).
  CHECK(none.max.margin - none.min.margin < 0.3);
  CHECK(full.max.margin - full.min.margin > 0.8);
}
