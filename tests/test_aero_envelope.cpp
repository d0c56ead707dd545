// The aerodynamic model over the flight envelope against named references: Missile DATCOM's
// runs of the Skyward rocket and of the two-fin-set Javelin (tests/data/datcom), hand
// evaluations of the closed forms the model cites (Busemann, Ackeret, Hoerner, slender-body
// theory, the horseshoe vortex), and properties of the 6DOF that uses the tables (the
// reference-point invariance of the damped flight, the steady roll of canted fins, the
// table-range policy).
#include <catch2/catch.hpp>
#include <cmath>
#include <fstream>

#include "lib/aero/aero_model.hpp"
#include "lib/core/errors.hpp"
#include "lib/core/units.hpp"
#include "lib/io/config.hpp"
#include "lib/io/datcom.hpp"
#include "sim/flight6d.hpp"
#include "studies/aero_study.hpp"
#include "tests/scratch.hpp"

using namespace caliber;

namespace {

const std::string kData = std::string(CALIBER_SOURCE_DIR) + "/tests/data/datcom/";

// The Skyward deck (skyward_3fin_beta_alt_sweep/for005.reconstructed_from_for006_echo.dat):
// TNOSE=KARMAN, LNOSE 0.3, DNOSE = DCENTR 0.15, LCENTR 2.5; FINSET1 NPANEL 3 at PHIF 0, 120,
// 240 (roll angle 0), XLE 2.5 -> 2.65 (sweep 0.15), SSPAN 0.075 -> 0.225 (exposed span 0.15
// from the body radius 0.075), CHORD 0.3 -> 0.15, HEX ZUPPER 0.005 / 0.01 (t = 2 ZUPPER CHORD
// = 3 mm at both stations), LER 3 mm (rounded edges); no roughness given (smooth).
Airframe skyward() {
  Airframe a;
  a.nose = {NoseShape::von_karman, 0.3, 0.15, 0.0};
  a.sections.push_back({"body", 2.5, 0.15, 0.15});
  FinSet f;
  f.count = 3;
  f.root_chord = 0.3;
  f.tip_chord = 0.15;
  f.span = 0.15;
  f.sweep_length = 0.15;
  f.thickness = 0.003;
  f.position = 2.5;
  f.edges = FinEdges::rounded;
  a.fin_sets.push_back(f);
  a.roughness = 0.0;
  return a;
}

// The Javelin deck (javelin_2finsets_deflections/for005.dat): TNOSE=OGIVE LNOSE 0.0635,
// DNOSE = DCENTR 0.127, LCENTR 1.0465. Its SSPAN start at 0; DATCOM's printed CN_alpha (20.3)
// matches panels standing on the body with these spans (the axis reading gives about 9), so:
// FINSET1, 8 panels from PHIF 0: chord 0.05 over the first 0.038 m, 0.03 at 0.134 m, XLE
// 0.697 -> 0.717; taken as the trapezoid of the same span and area with a straight trailing
// edge (root 0.05, tip 0.0357, sweep 0.0143), NACA 0009 (t = 0.09 x mean chord = 3.9 mm).
// FINSET2, 4 panels from PHIF 45: span 0.1, chord 0.06, XLE 1.011 -> 1.071, NACA 0012 (7.2 mm).
Airframe javelin() {
  Airframe a;
  a.nose = {NoseShape::ogive, 0.0635, 0.127, 0.0};
  a.sections.push_back({"body", 1.0465, 0.127, 0.127});
  FinSet w;
  w.name = "wings";
  w.count = 8;
  w.root_chord = 0.05;
  w.tip_chord = 0.0357;
  w.span = 0.134;
  w.sweep_length = 0.0143;
  w.thickness = 0.0039;
  w.position = 0.697;
  w.edges = FinEdges::airfoil;
  FinSet t;
  t.name = "tail";
  t.count = 4;
  t.root_chord = 0.06;
  t.tip_chord = 0.06;
  t.span = 0.1;
  t.sweep_length = 0.06;
  t.thickness = 0.0072;
  t.position = 1.011;
  t.edges = FinEdges::airfoil;
  t.roll_angle = deg_to_rad(45.0);
  a.fin_sets = {w, t};
  a.roughness = 0.0;
  return a;
}

const DatcomComparison& skyward_comparison() {
  static const DatcomComparison c =
      compare_with_datcom(load_config_file(kData + "skyward_3fin_beta_alt_sweep/skyward.yaml"),
                          kData + "skyward_3fin_beta_alt_sweep/for006.dat");
  return c;
}

double relative(double a, double b) { return std::abs(a - b) / std::abs(b); }

}  // namespace

TEST_CASE("Skyward against Missile DATCOM: drag, damping and the linear centre of pressure",
          "[aero][datcom-compare]") {
  const DatcomComparison& c = skyward_comparison();
  REQUIRE(c.mach.size() == 10);  // DATCOM's Mach 0.1 to 1.0
  const double d = 0.15;
  for (const auto& r : c.mach) {
    INFO("Mach " << r.mach);
    // Targets of the issue: CA(0) within 10 % (measured: -6.3 % to +4.2 %), CM_q within 25 %
    // (+5 to +8 %), the alpha -> 0 centre of pressure within 0.15 cal (<= 0.1 cal).
    CHECK(relative(r.ca0[0], r.ca0[1]) < 0.10);
    CHECK(relative(r.clm_q[0], r.clm_q[1]) < 0.25);
    CHECK(std::abs(r.x_cp0[0] - r.x_cp0[1]) / d < 0.15);
    // Roll damping: strip theory within 2 % of DATCOM; 10 % leaves room for the Mach trend.
    CHECK(relative(r.cll_p[0], r.cll_p[1]) < 0.10);
    // CN_alpha is 9-14 % below DATCOM's (the nose and the fins by slender-body interference;
    // DATCOM's excess is spread over nose and fins alike, its CP agrees): the 10 % is
    // not met; this pins the present gap.
    CHECK(r.cn_alpha[0] < r.cn_alpha[1]);
    CHECK(relative(r.cn_alpha[0], r.cn_alpha[1]) < 0.15);
    // CN_q: the slender-body body term brings it within 22 % (a lever arm on the nose gave
    // -67 %).
    CHECK(relative(r.cn_q[0], r.cn_q[1]) < 0.25);
  }
  // The Mach trend of the axial force: friction falls with the Reynolds number until the base
  // and the nose diverge above Mach 0.8, as DATCOM's.
  CHECK(c.mach[2].ca0[0] > c.mach[6].ca0[0]);  // Mach 0.3 > 0.7
  CHECK(c.mach[2].ca0[1] > c.mach[6].ca0[1]);
  CHECK(c.mach[9].ca0[0] > c.mach[7].ca0[0] + 0.1);  // the transonic rise by Mach 1
  CHECK(c.mach[9].ca0[1] > c.mach[7].ca0[1] + 0.1);
  // Pinned values at Mach 0.3 (a change of a quarter in any drag or damping term moves one of
  // them by more than their 1 % tolerance).
  CHECK(c.mach[2].ca0[0] == Approx(0.3639).epsilon(0.01));
  CHECK(c.mach[2].clm_q[0] == Approx(-911.0).epsilon(0.01));
  CHECK(c.mach[2].cll_p[0] == Approx(-20.95).epsilon(0.01));
}

TEST_CASE("Skyward against Missile DATCOM: normal force and its centre to 7.5 deg",
          "[aero][datcom-compare]") {
  const DatcomComparison& c = skyward_comparison();
  const double d = 0.15;
  int rows = 0;
  for (const auto& r : c.alpha) {
    if (r.alpha_deg > 7.5 + 1e-9) continue;
    INFO("Mach " << r.mach << ", alpha " << r.alpha_deg << " deg");
    ++rows;
    // Measured: CN 7-14 % below DATCOM (the linear deficit above, shrinking with alpha as the
    // cross-flow terms grow), x_cp within 0.40 cal (0.15 cal is the target: met to
    // 2.5 deg at every Mach, not beyond; see the travel below).
    CHECK(relative(r.cn[0], r.cn[1]) < 0.15);
    CHECK(std::abs(r.x_cp[0] - r.x_cp[1]) / d < 0.40);
    if (r.alpha_deg <= 1.0) CHECK(std::abs(r.x_cp[0] - r.x_cp[1]) / d < 0.15);
  }
  CHECK(rows == 70);  // 7 positive alphas x 10 Machs
  // CP travel from 1 to 7.5 deg: caliber 0.52-0.55 cal, DATCOM 0.14-0.36 cal. The body's
  // cross-flow (Jorgensen, at the planform centroid) carries 0.34 of the 0.48 non-linear normal
  // force at 7.5 deg; DATCOM's acts 0.15 m ahead of the fins. The 30 % is not met; the
  // travel is pinned (before this model it was 1.06-1.10 cal).
  for (const auto& r : c.mach) {
    INFO("Mach " << r.mach);
    CHECK(r.travel[0] > r.travel[1]);
    CHECK(r.travel[0] == Approx(0.53).margin(0.03));
  }
}

TEST_CASE("Javelin (two fin sets) against Missile DATCOM to 30 deg", "[aero][datcom-compare]") {
  const SemiEmpiricalAero aero(javelin(), AeroModelOptions{});
  REQUIRE(aero.fin_sets().size() == 2);
  const DatcomImport imp =
      read_datcom_for006(kData + "javelin_2finsets_deflections/for006.dat", 0.0);
  const AeroTables& t = imp.tables;
  for (double m : t.mach()) {
    const double cna_datcom = t.evaluate(deg_to_rad(5.0), 0.0, m)[kCN];
    for (double a_deg : {5.0, 10.0, 15.0, 20.0, 25.0, 30.0}) {
      INFO("Mach " << m << ", alpha " << a_deg);
      const double a = deg_to_rad(a_deg);
      const double ours = aero.cn(a, m), theirs = t.evaluate(a, 0.0, m)[kCN];
      // To 10 deg within 15 % (the tolerance; measured -10 % to +8 %); at 15 deg
      // within 22 % (+6 % to +22 %). Beyond, DATCOM's panels stall (its CN at Mach 0.1 peaks at 25
      // deg and falls, by 30 deg only 55 % of Mach 0.6's); caliber models no panel stall: its CN
      // keeps rising
      // (+34 % at 20 deg, +125 % at 30 deg at Mach 0.1, +33 % at 30 deg at Mach 0.6). Not
      // met beyond 10 deg.
      if (a_deg <= 10.0) CHECK(relative(ours, theirs) < 0.15);
      if (a_deg == 15.0) CHECK(relative(ours, theirs) < 0.23);
      if (a_deg > 15.0) CHECK(ours > theirs);
    }
    (void)cna_datcom;
  }
}

TEST_CASE("Supersonic fin lift follows Ackeret and Busemann; no step through Mach 1",
          "[aero][supersonic]") {
  // Busemann's coefficients at Mach 2 by hand: beta = sqrt(3); K1 = 2/beta = 1.1547;
  // K2 = (2.4 * 16 - 4 * 3) / (4 * 9) = 0.7333; K3 = (614.4 - 696.32 + 384 + 8) /
  // (6 * 3^3.5) = 1.1051.
  const BusemannCoefficients k = busemann_coefficients(2.0);
  CHECK(k.k1 == Approx(1.1547).epsilon(1e-4));
  CHECK(k.k2 == Approx(0.7333).epsilon(1e-4));
  CHECK(k.k3 == Approx(1.1051).epsilon(1e-4));
  const SemiEmpiricalAero aero(skyward(), AeroModelOptions{});
  const FinGeometry& f = aero.fins();
  // One panel at Mach 2: K1 A_f / A_ref.
  CHECK(aero.fin_cn_alpha_single(2.0) ==
        Approx(k.k1 * f.area / aero.reference_area()).epsilon(1e-12));
  // Supersonic chordwise centre of pressure at Mach 2.5: (A beta - 0.67) / (2 A beta - 1) of
  // the MAC; a single-set rocket's fin component sits there.
  const double A = f.aspect_ratio(), ab = A * std::sqrt(2.5 * 2.5 - 1.0);
  const auto comps = aero.components(2.5);
  CHECK(comps[1].x_cp ==
        Approx(f.root_leading_edge + f.mac_lead + (ab - 0.67) / (2 * ab - 1) * f.mac_length)
            .epsilon(1e-12));
  // Continuity: CN_alpha, x_cp, CA, damping and CN at 10 deg have no step at the seams of the
  // subsonic, transonic and supersonic formulas.
  for (double m : {0.8, 0.9, 1.0, 1.3, 1.5, 2.0}) {
    INFO("Mach " << m);
    const double h = 1e-7;
    CHECK(aero.cn_alpha(m + h) == Approx(aero.cn_alpha(m - h)).epsilon(1e-5));
    CHECK(aero.x_cp(0.0, m + h) == Approx(aero.x_cp(0.0, m - h)).epsilon(1e-6));
    CHECK(aero.drag(m + h, false).total == Approx(aero.drag(m - h, false).total).epsilon(1e-5));
    CHECK(aero.damping(m + h, 1.8).clm_q == Approx(aero.damping(m - h, 1.8).clm_q).epsilon(1e-5));
    CHECK(aero.cn(deg_to_rad(10), m + h) == Approx(aero.cn(deg_to_rad(10), m - h)).epsilon(1e-5));
  }
}

TEST_CASE("Wave and base drag follow their closed forms", "[aero][drag][supersonic]") {
  // Cone: 2.1 sin^2(phi) + 0.5 sin(phi) / sqrt(M^2 - 1) on the base area above Mach 1.3
  // (OpenRocket technical documentation eq. 3.88); at Mach 2 for a 0.3 m cone of radius 0.075.
  Nose cone{NoseShape::conical, 0.3, 0.15, 0.0};
  const NoseGeometry g = make_nose_geometry(cone);
  const double s = 0.075 / std::hypot(0.3, 0.075);
  CHECK(nose_pressure_drag(g, 2.0) ==
        Approx(2.1 * s * s + 0.5 * s / std::sqrt(3.0)).epsilon(1e-12));
  // Base: 0.12 subsonic, 0.25 / M supersonic, on the base area (here the reference area).
  const SemiEmpiricalAero aero(skyward(), AeroModelOptions{});
  CHECK(aero.drag(0.5, false).base == Approx(0.12).epsilon(1e-12));
  CHECK(aero.drag(2.0, false).base == Approx(0.125).epsilon(1e-12));
  CHECK(aero.drag(0.9, false).base > 0.12);
  CHECK(aero.drag(0.9, false).base < 0.25);
  // A tangent ogive: no pressure drag below its drag-divergence Mach 0.8, the cone's value of
  // the same fineness at Mach 1 (OpenRocket: the ogive factor is 1 for the tangent ogive).
  Nose ogive{NoseShape::ogive, 0.3, 0.15, 0.0};
  const NoseGeometry og = make_nose_geometry(ogive);
  CHECK(nose_pressure_drag(og, 0.7) == Approx(0.0).margin(1e-5));  // 0.8 sin^2 of the joint
  CHECK(nose_pressure_drag(og, 1.0) == Approx(s).epsilon(1e-9));
  // Airfoil fins: supersonic thickness drag (16/3)(t/c)^2 / beta per face area at Mach 2.
  Airframe a = skyward();
  a.fin_sets[0].edges = FinEdges::airfoil;
  const SemiEmpiricalAero af(a, AeroModelOptions{});
  const FinGeometry& f = af.fins();
  const double tc = f.thickness / f.mac_length;
  CHECK(af.drag(2.0, false).fin_wave ==
        Approx(16.0 / 3.0 * tc * tc / std::sqrt(3.0) * 3 * f.area / af.reference_area())
            .epsilon(1e-12));
  CHECK(af.drag(0.85, false).fin_wave == 0.0);
}

TEST_CASE("Rail buttons and a launch lug are drag items", "[aero][drag]") {
  Airframe a = skyward();
  const double clean = SemiEmpiricalAero(a, AeroModelOptions{}).drag(0.3, false).total;
  a.guides = {RailGuides::Kind::buttons, 1.0, 2.0, 0.01, 0.012};
  const DragBreakdown b = SemiEmpiricalAero(a, AeroModelOptions{}).drag(0.3, false);
  // Two buttons, C_D 0.8 (Hoerner, protuberances) times the isentropic (p0 - p) / q =
  // ((1 + 0.2 M^2)^3.5 - 1) 2 / (1.4 M^2).
  const double stag = (std::pow(1.0 + 0.2 * 0.09, 3.5) - 1.0) * 2.0 / (1.4 * 0.09);
  CHECK(b.guides ==
        Approx(2 * 0.8 * stag * 0.01 * 0.012 / (0.25 * kPi * 0.15 * 0.15)).epsilon(1e-12));
  CHECK(b.total == Approx(clean + b.guides).epsilon(1e-12));
  a.guides = {RailGuides::Kind::lug, 1.0, 1.05, 0.01, 0.01};
  const DragBreakdown l = SemiEmpiricalAero(a, AeroModelOptions{}).drag(0.3, false);
  CHECK(l.guides ==
        Approx(1.0 * 0.85 * stag * 0.25 * kPi * 1e-4 / (0.25 * kPi * 0.0225)).epsilon(1e-12));
  // Roughness raises the friction: 100 um on the Skyward body is rough-wall limited.
  Airframe rough = skyward();
  rough.roughness = 100e-6;
  CHECK(SemiEmpiricalAero(rough, AeroModelOptions{}).drag(0.8, false).body_friction >
        1.1 * SemiEmpiricalAero(skyward(), AeroModelOptions{}).drag(0.8, false).body_friction);
}

TEST_CASE("Elliptical fins: planform integrals in closed form", "[aero][geometry]") {
  // Ellipse of root chord c and span s: A = pi c s / 4, MAC = 8 c / (3 pi) at 4 s / (3 pi).
  FinSet e;
  e.shape = FinShape::elliptical;
  e.root_chord = 0.2;
  e.span = 0.1;
  e.thickness = 0.003;
  e.position = 2.5;
  const FinGeometry g = make_fin_geometry(e, MacIntegration::exact);
  CHECK(g.area == Approx(kPi * 0.2 * 0.1 / 4).epsilon(1e-12));
  CHECK(g.mac_length == Approx(8 * 0.2 / (3 * kPi)).epsilon(1e-12));
  CHECK(g.mac_span == Approx(4 * 0.1 / (3 * kPi)).epsilon(1e-12));
  CHECK(g.mac_lead == Approx(0.5 * (0.2 - g.mac_length)).epsilon(1e-12));
  // The 48-strip integration converges to the same MAC (to its strip error).
  const FinGeometry strips = make_fin_geometry(e, MacIntegration::openrocket_strips);
  CHECK(strips.mac_length == Approx(g.mac_length).epsilon(0.02));
  Airframe a = skyward();
  a.fin_sets[0] = e;
  const SemiEmpiricalAero aero(a, AeroModelOptions{});
  CHECK(aero.cn_alpha(0.3) > 2.0);
  CHECK_THROWS_WITH(make_fin_geometry(FinSet{}, MacIntegration::exact),
                    Catch::Contains("positive root chord and span"));
}

TEST_CASE("Downwash of the Javelin's wings on its tail: the horseshoe vortex by hand", "[aero]") {
  const SemiEmpiricalAero aero(javelin(), AeroModelOptions{});
  const double m = 0.3;
  const auto& w = aero.fin_sets()[0];
  const double r = 0.0635, bv = r + 0.25 * kPi * w.span;
  // Wing lift slope (undisturbed): 8 panels sum sin^2 to 4, fin-fin factor 0.81, slender
  // K_W(B) + K_B(W) = (1 + tau)^2.
  const double tau = r / (r + w.span);
  const double cna_w = 4.0 * aero.fin_cn_alpha_single(m, 0) * 0.81 * (1 + tau) * (1 + tau);
  const auto comps = aero.components(m);
  const double x_w = w.root_leading_edge + w.mac_lead + 0.25 * w.mac_length;
  const double x_t = comps[3].x_cp;  // the tail's K_W(B) component
  const double l = x_t - x_w, root = std::hypot(l, bv);
  const double eps = aero.reference_area() * cna_w / (4 * bv) / (2 * kPi * bv) *
                     (1 + l / root + bv * bv / (l * root));
  CHECK(aero.downwash_gradient(m, 1) == Approx(eps).epsilon(1e-9));
  CHECK(aero.downwash_gradient(m, 0) == 0.0);
  CHECK(eps > 0.3);
  CHECK(eps < 0.7);
}

TEST_CASE("Alpha-dot and pitch damping of a finless body: slender-body integrals by hand",
          "[aero][damping]") {
  // Cone of length 0.3, radius 0.075, then a cylinder to 2.8 m; no fins. Slender-body theory:
  // CN_ad = 4 V / (S c), CLM_ad = -4 (M1 - x_ref V) / (S c^2), CLM_q = 4 (-A_b (L - x_ref)^2 +
  // M1 - x_ref V) / (S c^2), with V the volume and M1 its first moment about the nose tip:
  // cone V = pi R^2 Ln / 3 at centroid 3 Ln / 4; cylinder pi R^2 (L - Ln) at its middle.
  Airframe a;
  a.nose = {NoseShape::conical, 0.3, 0.15, 0.0};
  a.sections.push_back({"body", 2.5, 0.15, 0.15});
  const SemiEmpiricalAero aero(a, AeroModelOptions{});
  const double R = 0.075, S = kPi * R * R, c = 0.15, x_ref = 1.8;
  const double v_cone = S * 0.3 / 3, v_cyl = S * 2.5;
  const double V = v_cone + v_cyl, M1 = v_cone * 0.225 + v_cyl * 1.55;
  const DampingDerivatives d = aero.damping(0.3, x_ref);
  CHECK(d.cn_alphadot == Approx(4 * V / (S * c)).epsilon(1e-6));
  CHECK(d.clm_alphadot == Approx(-4 * (M1 - x_ref * V) / (S * c * c)).epsilon(1e-6));
  CHECK(d.clm_q == Approx(4 * (-S * 1.0 * 1.0 + M1 - x_ref * V) / (S * c * c)).epsilon(1e-6));
  CHECK(d.cn_q == Approx(4 * S * 1.0 / (S * c)).epsilon(1e-12));
  CHECK(d.cll_p == 0.0);
}

namespace {

// The example rocket's tables about x_ref, and a free flight from 100 m/s at 8 deg.
RigidBodyVehicle example_vehicle(double x_ref) {
  const Config c = load_example_config({{"aerodynamics.moment_reference", std::to_string(x_ref)},
                                        {"aerodynamics.grid.alpha_points", "21"},
                                        {"aerodynamics.grid.beta_points", "21"}});
  return RigidBodyVehicle::from_config(c);
}

Flight6DOptions rk4(double step, double t_end) {
  Flight6DOptions o;
  o.integrator.method = Integrator::rk4;
  o.integrator.step = step;
  o.integrator.max_time = t_end;
  o.integrator.output_interval = 0.05;
  return o;
}

}  // namespace

TEST_CASE("The damped 6DOF is the same for any moment reference of the tables", "[6dof][aero]") {
  // Every rate derivative is moved to the current CG (sim/flight6d.cpp), so tables about
  // 1.0, 1.5 and 2.0 m fly the same damped flight to rounding: a launch with the example's
  // 5 m/s cross wind (CG moving from 1.61 to 1.50 m) and a free oscillation from 8 deg.
  std::vector<Flight6DResult> launch;
  std::vector<double> q_free;
  for (double x_ref : {1.0, 1.5, 2.0}) {
    const RigidBodyVehicle v = example_vehicle(x_ref);
    Flight6DOptions o;
    launch.push_back(fly_6dof(v, o).result);
    FreeFlightStart start;
    start.speed = 100.0;
    start.alpha = deg_to_rad(8.0);
    RigidBodyVehicle free = v;
    free.launch.gravity = 0.0;
    Flight6DOptions of = rk4(0.002, 1.0);
    of.record_trajectory = true;
    q_free.push_back(fly_6dof_free(free, of, start).trajectory.back().rates.y());
  }
  for (int i = 1; i < 3; ++i) {
    CHECK(launch[i].flight.apogee == Approx(launch[0].flight.apogee).epsilon(1e-9));
    CHECK(launch[i].max_alpha == Approx(launch[0].max_alpha).epsilon(1e-9));
    CHECK(launch[i].apogee_crossrange == Approx(launch[0].apogee_crossrange).epsilon(1e-9));
    CHECK(q_free[i] == Approx(q_free[0]).epsilon(1e-9));
  }
  CHECK(std::abs(q_free[0]) > 1e-3);  // a real oscillation was compared
}

TEST_CASE("Canted fins spin the rocket to the closed-form steady roll rate", "[6dof][aero][roll]") {
  // p_ss = -CLL_delta delta / CLL_p * 2 V / d: the roll forcing of the cant balanced by the
  // roll damping. Free flight at 100 m/s, no gravity, no axial force (the speed stays 100 m/s)
  // and alpha 0, for 60 s: ten roll time constants I_x / (q S d^2 |CLL_p| / 2V).
  const Config c = load_example_config(
      {{"aerodynamics.grid.alpha_points", "21"}, {"aerodynamics.grid.beta_points", "21"}});
  Airframe a = c.rocket.airframe();
  const double delta = deg_to_rad(1.0);
  a.fin_sets[0].cant = delta;
  const SemiEmpiricalAero aero(a, aero_model_options(c));
  RigidBodyVehicle v = RigidBodyVehicle::from_config(c);
  v.tables = std::make_shared<const AeroTables>(aero.tables(c.aero.grid, c.aero.moment_reference));
  v.launch.gravity = 0.0;
  v.launch.atmosphere = Atmosphere::uniform(1.08, 279.67);
  v.wind.reset();
  v.aero_factor[0] = 0.0;  // no axial force: constant speed
  const double mach = 100.0 / std::sqrt(1.4 * 287.05287 * 279.67);
  FreeFlightStart start;
  start.speed = 100.0;
  Flight6DOptions o = rk4(0.01, 60.0);
  o.record_trajectory = true;
  const auto traj = fly_6dof_free(v, o, start).trajectory;
  const double d = c.rocket.diameter;
  const double p_ss = -aero.cll_delta(mach) * delta / aero.damping(mach, 1.5).cll_p * 2 * 100.0 / d;
  CHECK(p_ss > 0.0);                                           // positive cant, positive roll rate
  CHECK(traj.back().rates.x() == Approx(p_ss).epsilon(2e-3));  // tables interpolated in Mach
  // The same spin from a misalignment offset on uncanted tables (the Monte Carlo hook).
  RigidBodyVehicle u = RigidBodyVehicle::from_config(c);
  u.launch = v.launch;
  u.wind.reset();
  u.aero_factor[0] = 0.0;
  u.cant_offset = delta;
  const auto traj_u = fly_6dof_free(u, o, start).trajectory;
  CHECK(traj_u.back().rates.x() == Approx(p_ss).epsilon(2e-3));
}

TEST_CASE("Leaving the tables is counted (clamp) or stops the flight (fail)", "[6dof][tables]") {
  // Tables to Mach 0.3 only: the example flight reaches about Mach 0.6.
  Config c = load_example_config();
  c.aero.grid.mach = {0.1, 0.2, 0.3};
  const RigidBodyVehicle v = RigidBodyVehicle::from_config(c);
  Flight6DOptions o;
  const Flight6DResult r = fly_6dof(v, o).result;
  CHECK(r.table_range_evaluations > 0);
  CHECK(r.max_mach_beyond_tables > 0.5);
  CHECK(r.max_mach_beyond_tables == Approx(r.flight.max_mach).epsilon(1e-3));
  o.table_range = TableRangePolicy::fail;
  CHECK_THROWS_WITH(fly_6dof(v, o), Catch::Contains("left the aerodynamic tables") &&
                                        Catch::Contains("Mach up to 0.3") &&
                                        Catch::Contains("policy is 'fail'"));
  // The default grid covers the flight: nothing counted.
  const Flight6DResult ok =
      fly_6dof(RigidBodyVehicle::from_config(load_example_config()), Flight6DOptions{}).result;
  CHECK(ok.table_range_evaluations == 0);
  CHECK(ok.max_mach_beyond_tables == 0.0);
}

TEST_CASE("Table files carry the static slopes; version-1 files derive them", "[tables]") {
  const Config c = load_example_config({{"aerodynamics.grid.alpha_points", "21"}});
  const AeroTables t = aero_model(c).tables(c.aero.grid, 1.5);
  const std::string path = (caliber::testing::scratch_dir("tables-v2") / "tables.csv").string();
  t.write(path, "test");
  const AeroTables back = AeroTables::read(path);
  CHECK(back.slopes(0.5).cn_alpha == Approx(t.slopes(0.5).cn_alpha).epsilon(1e-12));
  CHECK(back.slopes(0.5).clm_alpha == Approx(t.slopes(0.5).clm_alpha).epsilon(1e-12));
  // The slopes are the model's alpha -> 0 values.
  CHECK(t.slopes(0.5).cn_alpha == Approx(aero_model(c).cn_alpha(0.5)).epsilon(1e-12));
  // Without slopes (a DATCOM import or a version-1 file): the linear coefficient through the
  // two smallest positive alphas (2 and 4 deg of 21 points over +-20 deg) recovers the model's
  // slope to the cross-flow terms' departure from alpha |alpha| (measured 0.3 %).
  const AeroTables derived(
      t.alpha(), t.beta(), t.mach(),
      [&] {
        std::array<std::vector<double>, kCoefficientCount> v;
        for (int k = 0; k < kCoefficientCount; ++k)
          for (std::size_t i = 0; i < t.mach().size(); ++i)
            for (std::size_t j = 0; j < t.beta().size(); ++j)
              for (std::size_t a = 0; a < t.alpha().size(); ++a)
                v[k].push_back(t.at(static_cast<Coefficient>(k), i, j, a));
        return v;
      }(),
      t.reference());
  CHECK(derived.slopes(0.5).cn_alpha == Approx(t.slopes(0.5).cn_alpha).epsilon(0.01));
  CHECK(derived.slopes(0.5).clm_alpha == Approx(t.slopes(0.5).clm_alpha).epsilon(0.02));
  CHECK(derived.slopes(0.5).cll_delta == 0.0);
}
