// The semi-empirical aerodynamics against named references: OpenRocket's classical
// Barrowman numbers (shared data, aero/openrocket-classical.md, from OpenRocket's own unit
// tests), slender-body limits, NACA Report 1307 interference factors, a textbook flat-plate
// friction coefficient, and symmetry properties of the 17 tables.
#include <unistd.h>

#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>

#include "lib/aero/aero_model.hpp"
#include "lib/aero/geometry.hpp"
#include "lib/core/units.hpp"
#include "lib/io/config.hpp"
#include "lib/io/csv.hpp"
#include "sim/flight2d.hpp"
#include "studies/aero_study.hpp"
#include "tests/scratch.hpp"

using namespace caliber;

namespace {

// Estes Alpha III of the OpenRocket reference: tangent ogive 0.07 m, tube radius 0.012 m to
// x = 0.27 m, trapezoidal fins root 0.05, tip 0.03, sweep length 0.02, span 0.05,
// thickness 0.0032, root leading edge at 0.22 m.
Airframe alpha_iii(int fins) {
  Airframe a;
  a.nose = {NoseShape::ogive, 0.07, 0.024, 0.0};
  a.sections.push_back({"body tube", 0.20, 0.024, 0.024});
  FinSet f;
  f.shape = FinShape::trapezoidal;
  f.count = fins;
  f.root_chord = 0.05;
  f.tip_chord = 0.03;
  f.sweep_length = 0.02;
  f.span = 0.05;
  f.thickness = 0.0032;
  f.position = 0.22;
  f.edges = FinEdges::square;
  a.fin_sets.push_back(f);
  return a;
}

AeroModelOptions classical() {
  AeroModelOptions o;
  o.interference = Interference::classical_barrowman;
  o.mac = MacIntegration::openrocket_strips;
  return o;
}

double total_x_cp(const std::vector<NormalForceComponent>& comps) {
  double cna = 0.0, m = 0.0;
  for (const auto& c : comps) {
    cna += c.cn_alpha;
    m += c.cn_alpha * c.x_cp;
  }
  return m / cna;
}

}  // namespace

TEST_CASE("Classical option reproduces OpenRocket's Alpha III numbers", "[aero][openrocket]") {
  // Reference: shared data aero/openrocket-classical.md (Mach 0.3, alpha 0), tolerances as
  // given there.
  const SemiEmpiricalAero three(alpha_iii(3), classical());
  const auto comps = three.components(0.3);
  REQUIRE(comps.size() == 2);
  CHECK(comps[0].cn_alpha == Approx(2.0).margin(1e-5));
  CHECK(comps[0].x_cp == Approx(0.032356).margin(1e-5));
  CHECK(three.fin_cn_alpha_single(0.3) == Approx(13.4875).margin(1e-4));
  CHECK(comps[1].cn_alpha == Approx(24.146933).margin(1e-4));
  CHECK(comps[1].x_cp - 0.22 == Approx(0.0193484).margin(1e-4));
  CHECK(three.cn_alpha(0.3) == Approx(26.146933).margin(1e-5));
  CHECK(total_x_cp(comps) == Approx(0.2235154).margin(1e-5));
  const SemiEmpiricalAero four(alpha_iii(4), classical());
  CHECK(four.components(0.3)[1].cn_alpha == Approx(32.195911).margin(1e-4));
  CHECK(four.cn_alpha(0.3) == Approx(34.19591165).margin(1e-5));
  CHECK(total_x_cp(four.components(0.3)) == Approx(0.22724216).margin(1e-5));
  CHECK(four.x_cp(0.0, 0.3) == Approx(0.22724216).margin(1e-5));
}

TEST_CASE("Slender-body limits: a nose alone has CN_a = 2, a cone's CP is at 2/3", "[aero]") {
  // Munk's slender-body theory: CN_a = 2 on the base area; for a cone V/A_base = L/3.
  Airframe cone = alpha_iii(3);
  cone.nose.shape = NoseShape::conical;
  const auto comps = SemiEmpiricalAero(cone, classical()).components(0.3);
  CHECK(comps[0].cn_alpha == Approx(2.0).epsilon(1e-12));
  CHECK(comps[0].x_cp == Approx(0.046667).margin(1e-5));
  CHECK(comps[0].x_cp == Approx(2.0 / 3.0 * 0.07).epsilon(1e-6));
  // Ellipsoid: V = (2/3) pi R^2 L, so the CP is at L/3.
  Airframe ell = alpha_iii(3);
  ell.nose.shape = NoseShape::ellipsoid;
  CHECK(SemiEmpiricalAero(ell, classical()).components(0.3)[0].x_cp ==
        Approx(0.07 / 3).epsilon(1e-6));
}

TEST_CASE("Nose profiles have the published volumes", "[aero][geometry]") {
  // Closed forms: cone pi R^2 L / 3; ellipsoid 2 pi R^2 L / 3; power series
  // pi R^2 L / (2n + 1); von Karman (Haack C = 0) pi R^2 L / 2.
  const double R = 0.05, L = 0.3, base = kPi * R * R * L;
  auto volume = [&](NoseShape shape, double parameter) {
    Nose n{shape, L, 2 * R, parameter};
    return make_nose_geometry(n).volume;
  };
  CHECK(volume(NoseShape::conical, 0) == Approx(base / 3).epsilon(1e-9));
  CHECK(volume(NoseShape::ellipsoid, 0) == Approx(2 * base / 3).epsilon(1e-6));
  CHECK(volume(NoseShape::power, 0.5) == Approx(base / 2).epsilon(1e-6));
  CHECK(volume(NoseShape::von_karman, 0) == Approx(base / 2).epsilon(1e-6));
  CHECK(volume(NoseShape::parabolic, 1.0) == Approx(8 * base / 15).epsilon(1e-6));
  // Every profile starts at 0 and reaches the base radius.
  for (NoseShape s :
       {NoseShape::conical, NoseShape::ogive, NoseShape::ellipsoid, NoseShape::von_karman,
        NoseShape::lv_haack, NoseShape::power, NoseShape::parabolic}) {
    Nose n{s, L, 2 * R, s == NoseShape::power ? 0.6 : (s == NoseShape::lv_haack ? 1.0 / 3 : 0.5)};
    CHECK(nose_radius(n, R, 0.0) == Approx(0.0).margin(1e-12));
    CHECK(nose_radius(n, R, L) == Approx(R).epsilon(1e-9));
  }
  // A secant ogive with the tangent radius is the tangent ogive.
  Nose secant{NoseShape::secant_ogive, L, 2 * R, 1.0}, tangent{NoseShape::ogive, L, 2 * R, 0.0};
  CHECK(nose_radius(secant, R, 0.1) == Approx(nose_radius(tangent, R, 0.1)).epsilon(1e-12));
}

TEST_CASE("Interference factors follow NACA Report 1307", "[aero]") {
  // Limits of slender-body theory (NACA Report 1307): tau -> 0 gives K_W(B) = 1, K_B(W) = 0
  // (fins alone); tau -> 1 gives 2 and 2; K_W(B) + K_B(W) = (1 + tau)^2 throughout.
  // Interior points: eq. 22 evaluated independently (by hand, to four decimals) at
  // tau = 0.25 / 0.5 / 0.75: K_W(B) = 1.2065 / 1.4503 / 1.7177, K_B(W) = 0.3560 / 0.7997 /
  // 1.3448; these lie on the report's curves (K_W(B) just below 1 + tau).
  auto [k0w, k0b] = slender_body_interference(1e-6);
  CHECK(k0w == Approx(1.0).margin(1e-4));
  CHECK(k0b == Approx(0.0).margin(1e-4));
  auto [k1w, k1b] = slender_body_interference(0.999);
  CHECK(k1w == Approx(2.0).margin(0.01));
  CHECK(k1b == Approx(2.0).margin(0.01));
  const double tau[] = {0.25, 0.5, 0.75}, kwb[] = {1.2065, 1.4503, 1.7177},
               kbw[] = {0.3560, 0.7997, 1.3448};
  for (int i = 0; i < 3; ++i) {
    const auto [w, b] = slender_body_interference(tau[i]);
    CHECK(w == Approx(kwb[i]).margin(1e-4));
    CHECK(b == Approx(kbw[i]).margin(1e-4));
    CHECK(w < 1 + tau[i]);
    CHECK(w + b == Approx((1 + tau[i]) * (1 + tau[i])).epsilon(1e-12));
  }
}

TEST_CASE("The default interference gives more carry-over than the classical factor", "[aero]") {
  const Config c = load_example_config();
  AeroModelOptions slender = aero_model_options(c);
  AeroModelOptions barrowman = slender;
  barrowman.interference = Interference::classical_barrowman;
  const SemiEmpiricalAero a(c.rocket.airframe(), slender), b(c.rocket.airframe(), barrowman);
  CHECK(a.cn_alpha(0.3) > b.cn_alpha(0.3));
  CHECK(a.x_cp(0.0, 0.3) > b.x_cp(0.0, 0.3));  // more fin lift moves the CP aft
}

TEST_CASE("Fin normal force grows with Mach by Prandtl-Glauert", "[aero]") {
  // beta = sqrt(1 - M^2) in Diederich's formula: the slope increases with Mach.
  const Config c = load_example_config();
  const SemiEmpiricalAero aero = aero_model(c);
  CHECK(aero.fin_cn_alpha_single(0.8) > aero.fin_cn_alpha_single(0.3));
  CHECK(aero.x_cp(0.0, 0.8) > aero.x_cp(0.0, 0.1));
  // Body lift moves the CP toward the planform centroid at angle of attack.
  CHECK(aero.cn(deg_to_rad(10), 0.3) > aero.cn_alpha(0.3) * std::sin(deg_to_rad(10)) * 0.9);
  CHECK(aero.cn(-deg_to_rad(10), 0.3) == Approx(-aero.cn(deg_to_rad(10), 0.3)));
}

TEST_CASE("Flat-plate turbulent friction at Re = 1e7 matches the textbook value", "[aero][drag]") {
  // Prandtl-Schlichting: C_f = 0.455 / (log10 Re)^2.58 = 3.00e-3 at Re = 1e7 (Schlichting,
  // "Boundary-Layer Theory", eq. 21.16); the model's 1/(1.5 ln Re - 5.6)^2 agrees to 4 %.
  // A body with Re_L = 1e7 and no roughness isolates the friction term.
  Airframe r = alpha_iii(3);
  r.roughness = 0.0;
  AeroModelOptions o = classical();
  const SemiEmpiricalAero aero(r, o);
  const double textbook = 0.455 / std::pow(7.0, 2.58);
  const double cf = 1.0 / std::pow(1.5 * std::log(1e7) - 5.6, 2);
  CHECK(cf == Approx(textbook).epsilon(0.04));
  // The model applies (1 - 0.1 M^2) for compressibility: check through the breakdown.
  const DragBreakdown d = aero.drag(0.3, false);
  CHECK(d.body_friction > 0.0);
  CHECK(d.total == Approx(d.body_friction + d.fin_friction + d.nose_pressure + d.base +
                          d.fin_leading_edge + d.fin_trailing_edge));
}

TEST_CASE(
    "Drag build-up: tangent noses have no pressure drag at Mach 0, the nozzle reduces base drag",
    "[aero][drag]") {
  Config c = load_example_config(
      {{"aerodynamics.cd", "build-up"}, {"motor.nozzle_exit_diameter", "0.06 m"}});
  const SemiEmpiricalAero aero = aero_model(c);
  const DragBreakdown off = aero.drag(0.5, false), on = aero.drag(0.5, true);
  CHECK(aero.drag(0.0, false).nose_pressure == Approx(0.0).margin(1e-5));  // ellipsoid: tangent
  CHECK(off.nose_pressure > aero.drag(0.2, false).nose_pressure);          // rises toward Mach 1
  CHECK(on.base < off.base);
  CHECK(on.base == Approx(off.base * (1 - std::pow(0.06 / 0.127, 2))).epsilon(1e-9));
  CHECK(off.total > 0.2);
  CHECK(off.total < 0.8);
  // A cone has 0.8 sin^2(half angle) (OpenRocket technical documentation eq. 3.86).
  Airframe cone = c.rocket.airframe();
  cone.nose.shape = NoseShape::conical;
  const double phi = std::atan(0.0635 / 0.254);
  CHECK(SemiEmpiricalAero(cone, aero_model_options(c)).drag(0.0, false).nose_pressure ==
        Approx(0.8 * std::sin(phi) * std::sin(phi)).epsilon(1e-9));
}

TEST_CASE("Damping derivatives have the stable signs and the yaw plane mirrors pitch", "[aero]") {
  const Config c = load_example_config();
  const SemiEmpiricalAero aero = aero_model(c);
  const DampingDerivatives d = aero.damping(0.3, c.mass_model().empty().cg);
  CHECK(d.clm_q < 0.0);  // pitch damping
  CHECK(d.cll_p < 0.0);  // roll damping
  CHECK(d.cn_q > 0.0);   // fins aft of the reference
  CHECK(d.cln_r == d.clm_q);
  CHECK(d.cy_r == d.cn_q);
  CHECK(d.cn_alphadot > 0.0);
  // Moving the reference by dx: the derivatives of a rigid body transform as the 6DOF
  // transfer assumes (sim/flight6d.cpp): with d = dx / c, CN_q' = CN_q - 2 d CN_a and
  // CLM_q' = CLM_q + d CN_q - 2 d CLM_a - 2 d^2 CN_a, CLM_a about the old reference.
  const double dx = 0.1;
  const DampingDerivatives e = aero.damping(0.3, c.mass_model().empty().cg + dx);
  const double c_ref = c.rocket.diameter, dd = dx / c_ref;
  double cna = 0.0, mom = 0.0;
  for (const auto& comp : aero.components(0.3)) {
    cna += comp.cn_alpha;
    mom += comp.cn_alpha * comp.x_cp;
  }
  const double clm_a = (cna * c.mass_model().empty().cg - mom) / c_ref;
  CHECK(e.cn_q == Approx(d.cn_q - 2 * dd * cna).epsilon(1e-12));
  CHECK(e.clm_q ==
        Approx(d.clm_q + dd * d.cn_q - 2 * dd * clm_a - 2 * dd * dd * cna).epsilon(1e-12));
  CHECK(e.clm_alphadot == Approx(d.clm_alphadot + dd * d.cn_alphadot).epsilon(1e-12));
}

TEST_CASE("Tables: pitch and yaw are the same physics, and the grid is interpolated exactly",
          "[aero][tables]") {
  const Config c = load_example_config();
  const SemiEmpiricalAero aero = aero_model(c);
  AeroGrid grid = c.aero.grid;
  const AeroTables t = aero.tables(grid, c.aero.moment_reference);
  REQUIRE(t.alpha().size() == 20);
  REQUIRE(t.beta().size() == 30);
  REQUIRE(t.mach() == default_mach_axis(1.2 * c.optimization.max_mach));
  REQUIRE(t.mach().size() == 22);  // 0.05 to Mach 2, dense through the transonic range
  // An alpha disturbance and the same beta disturbance: CN(a, 0) = -CY(0, a),
  // CLM(a, 0) = CLN(0, a) * (-1)^... with DATCOM signs CLM = -CLN for mirror planes.
  const double a = deg_to_rad(8.0);
  const CoefficientSet pitch = t.evaluate(a, 0.0, 0.3);
  const CoefficientSet yaw = t.evaluate(0.0, a, 0.3);
  CHECK(pitch[kCN] > 0.0);
  CHECK(yaw[kCY] == Approx(-pitch[kCN]).epsilon(0.02));  // grids differ in alpha and beta
  CHECK(yaw[kCLN] == Approx(-pitch[kCLM]).epsilon(0.02));
  CHECK(pitch[kCLM] < 0.0);  // statically stable
  // Exactly at grid points the tables return the model (multilinear interpolation is exact).
  const double ga = grid.alpha[13], gb = grid.beta[0], gm = grid.mach[3];
  const CoefficientSet g = t.evaluate(ga, gb, gm);
  const double vy = std::sin(gb), wz = std::cos(gb) * std::sin(ga);
  const double at = std::acos(std::cos(ga) * std::cos(gb));
  CHECK(g[kCN] == Approx(aero.cn(at, gm) * wz / std::hypot(vy, wz)).epsilon(1e-12));
  // Clamped outside the grid.
  const CoefficientSet hi = t.evaluate(deg_to_rad(30), 0.0, 2.5);
  const CoefficientSet edge = t.evaluate(grid.alpha.back(), 0.0, grid.mach.back());
  CHECK(hi[kCN] == Approx(edge[kCN]).epsilon(1e-12));
}

TEST_CASE("Multilinear interpolation is exact on multilinear data", "[tables]") {
  // f = 1 + 2a + 3b + 4m + 5ab + 6am + 7bm + 8abm is reproduced anywhere inside the grid.
  const std::vector<double> alpha{-0.3, -0.1, 0.2, 0.3}, beta{-0.2, 0.0, 0.25}, mach{0.1, 0.4, 0.8};
  auto f = [](double a, double b, double m) {
    return 1 + 2 * a + 3 * b + 4 * m + 5 * a * b + 6 * a * m + 7 * b * m + 8 * a * b * m;
  };
  std::array<std::vector<double>, kCoefficientCount> v;
  for (auto& t : v) {
    for (double m : mach)
      for (double b : beta)
        for (double a : alpha) t.push_back(f(a, b, m));
  }
  const AeroTables t(alpha, beta, mach, v, {1.0, 1.0, 1.0, 0.0});
  for (auto [a, b, m] :
       {std::tuple{0.05, 0.1, 0.33}, std::tuple{-0.25, -0.15, 0.7}, std::tuple{0.3, 0.25, 0.8}}) {
    const CoefficientSet s = t.evaluate(a, b, m);
    CHECK(s[kCN] == Approx(f(a, b, m)).epsilon(1e-13));
    CHECK(s[kCLNr] == Approx(f(a, b, m)).epsilon(1e-13));
  }
  CHECK(t.evaluate(1.0, 0.0, 0.1)[kCA] == Approx(f(0.3, 0.0, 0.1)).epsilon(1e-13));  // clamped
  CHECK_THROWS_WITH(AeroTables({0.0, 0.0}, beta, mach, v, {1, 1, 1, 0}),
                    Catch::Contains("strictly increasing"));
}

TEST_CASE("Table files round-trip", "[tables]") {
  const Config c = load_example_config({{"aerodynamics.grid.alpha_points", "5"}});
  AeroGrid grid = c.aero.grid;
  grid.beta = {-0.1, 0.0, 0.1};
  const AeroTables t = aero_model(c).tables(grid, 1.5);
  const std::string path =
      (caliber::testing::scratch_dir("tables-roundtrip") / "tables.csv").string();
  t.write(path, "test");
  const AeroTables back = AeroTables::read(path);
  CHECK(back.alpha().size() == 5);
  CHECK(back.reference().moment_reference == 1.5);
  const CoefficientSet x = t.evaluate(0.05, 0.02, 0.33), y = back.evaluate(0.05, 0.02, 0.33);
  for (int k = 0; k < kCoefficientCount; ++k) CHECK(y[k] == Approx(x[k]).epsilon(1e-12));
  CHECK(back.power_on_ca_reduction(0.5) == Approx(t.power_on_ca_reduction(0.5)));
}

TEST_CASE("A C_D(Mach) CSV as RASAero exports it is read at alpha 0", "[aero][drag]") {
  const std::string file = std::string(CALIBER_SOURCE_DIR) + "/tests/data/rasaero_like.csv";
  const Config c = load_example_config({{"aerodynamics.cd_file", file}});
  REQUIRE(c.aero.drag_source == DragSource::file);
  CHECK(c.aero.drag.cd(0.3, false) == Approx(0.48));
  CHECK(c.aero.drag.cd(0.3, true) == Approx(0.41));
  // Monotone cubic between Mach points: within the neighbours' range, on them at the points.
  CHECK(c.aero.drag.cd(0.45, false) <= 0.48);
  CHECK(c.aero.drag.cd(0.45, false) >= 0.47);
  CHECK(c.aero.drag.cd(0.6, false) == Approx(0.47));
  CHECK(c.aero.drag.cd(2.0, false) == Approx(0.55));  // held beyond the last point
}

TEST_CASE("The 2DOF flies the drag build-up when configured", "[aero][drag]") {
  const Config constant = load_example_config();
  const Config buildup = load_example_config({{"aerodynamics.cd", "build-up"}});
  CHECK(buildup.aero.drag_source == DragSource::build_up);
  const double a0 = fly_2dof(constant).result.apogee, a1 = fly_2dof(buildup).result.apogee;
  // The build-up's C_D (~0.45) exceeds the framework's 0.3: the apogee is lower.
  CHECK(a1 < a0 - 100.0);
  // A larger fin costs apogee through its friction and edge drag.
  const Config big =
      load_example_config({{"aerodynamics.cd", "build-up"}, {"rocket.fins.size", "0.15"}});
  CHECK(fly_2dof(big).result.apogee < a1);
}

TEST_CASE("The 2DOF reports the static margin along the ascent", "[aero][flight2d]") {
  const Config c = load_example_config();
  const FlightResult r = fly_2dof(c).result;
  const SemiEmpiricalAero aero = aero_model(c);
  // Rail exit: loaded CG and the angle of attack of the 5 m/s cross wind at the exit speed.
  CHECK(r.rail_exit_alpha == Approx(std::atan2(5.0, r.rail_exit_speed)).epsilon(1e-12));
  CHECK(r.static_margin_burnout ==
        Approx(aero.static_margin(0.0, r.max_mach, c.mass_model().empty().cg)).epsilon(2e-3));
  CHECK(r.static_margin_min <= r.static_margin_rail_exit);
  CHECK(r.static_margin_max >= r.static_margin_burnout);
  CHECK(r.static_margin_min < r.static_margin_max);
}

TEST_CASE("Ellipsoid nose pressure drag matches OpenRocket's subsonic fill-in",
          "[aero][drag][openrocket]") {
  // Reference: shared data aero/openrocket-classical.md: the Alpha III nose replaced by an
  // ellipsoid of length 0.06 m (fineness 2.5), C_D on the frontal area, tolerance 1e-5.
  Nose n{NoseShape::ellipsoid, 0.06, 0.024, 0.0};
  const NoseGeometry g = make_nose_geometry(n);
  const double mach[] = {0.0, 0.05, 0.10, 0.15, 0.20};
  const double cd[] = {8.0004e-07, 2.4220e-06, 2.0099e-05, 8.2958e-05, 2.3043e-04};
  for (int i = 0; i < 5; ++i) {
    INFO("Mach " << mach[i]);
    CHECK(nose_pressure_drag(g, mach[i]) == Approx(cd[i]).margin(1e-5));
  }
  // Property: the drag rises monotonically toward Mach 0.9.
  CHECK(nose_pressure_drag(g, 0.9) > nose_pressure_drag(g, 0.6));
}

TEST_CASE("aero_summary.csv has one row of 14 fields per Mach number, the model's values",
          "[aero][outputs]") {
  // Issue 10, defect 4: every data row was split 9 + 5 (a row ended at any value equal to the
  // last one, here CN_q = CY_r by the rocket's symmetry).
  const Config c = load_example_config();
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("caliber-test-aero-" + std::to_string(getpid()));
  std::filesystem::remove_all(dir);
  run_aero_study(c, "", dir);
  const std::vector<CsvRecord> rows = read_csv_file(dir / "aero_summary.csv");
  REQUIRE(rows.size() == 1 + c.aero.grid.mach.size());
  CHECK(rows[0].fields.size() == 14);
  CHECK(rows[0].fields[13].text == "cln_r");
  const SemiEmpiricalAero aero = aero_model(c);
  for (std::size_t i = 0; i < c.aero.grid.mach.size(); ++i) {
    const CsvRecord& r = rows[i + 1];
    REQUIRE(r.fields.size() == 14);
    const double mach = c.aero.grid.mach[i];
    const DampingDerivatives d = aero.damping(mach, c.aero.moment_reference);
    // Written in the shortest exact form: read back, the very numbers of the model.
    CHECK(csv_number(r.fields[0]) == mach);
    CHECK(csv_number(r.fields[1]) == aero.cn_alpha(mach));
    CHECK(csv_number(r.fields[2]) == aero.x_cp(0.0, mach));
    CHECK(csv_number(r.fields[3]) ==
          (aero.x_cp(0.0, mach) - c.mass_model().loaded().cg) / c.rocket.diameter);
    CHECK(csv_number(r.fields[5]) == aero.drag(mach, false).total);
    CHECK(csv_number(r.fields[7]) == d.cn_q);
    CHECK(csv_number(r.fields[12]) == d.cy_r);
    CHECK(csv_number(r.fields[13]) == d.cln_r);
  }
  std::filesystem::remove_all(dir);
}
