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
#include "lib/environment/atmosphere.hpp"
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
    // (+5 to +8 %), the centre of pressure at 1 deg within 0.15 cal (measured <= 0.11 cal to
    // Mach 0.8, 0.14 and 0.17 cal at Mach 0.9 and 1, where DATCOM's body lift grows).
    CHECK(relative(r.ca0[0], r.ca0[1]) < 0.10);
    CHECK(relative(r.clm_q[0], r.clm_q[1]) < 0.25);
    CHECK(std::abs(r.x_cp0[0] - r.x_cp0[1]) / d < (r.mach <= 0.8 + 1e-9 ? 0.15 : 0.2));
    // Roll damping: strip theory within 2 % of DATCOM; 10 % leaves room for the Mach trend.
    CHECK(relative(r.cll_p[0], r.cll_p[1]) < 0.10);
    // CN(1 deg) / 1 deg is 10-15 % below DATCOM's (the 10 % is not met). The short
    // component is the body: Missile DATCOM adds an afterbody lift to slender-body theory (its
    // body-alone page of the Exocet deck, exocet_leading_zero_format/for006.dat, has the
    // potential CN slope 2.92 per rad where slender-body theory gives 2.0, centred 72 % down
    // the afterbody), while its fin-alone slope is Helmbold's within 2 %. This pins the gap.
    CHECK(r.cn_alpha[0] < r.cn_alpha[1]);
    CHECK(relative(r.cn_alpha[0], r.cn_alpha[1]) < 0.16);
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
    // Centre of pressure: the 0.15 cal at every alpha to 7.5 deg, met to Mach 0.6
    // (measured at most 0.09 cal). Beyond, caliber's is aft at 7.5 deg by 0.15, 0.18, 0.24 and
    // 0.34 cal at Mach 0.7, 0.8, 0.9 and 1: its centre at 1 deg is already 0.08-0.15 cal aft
    // there (DATCOM's afterbody lift) and DATCOM's travel grows with Mach faster than the
    // cross-flow terms' (below). The bounds sit just above those measurements.
    const double dx = std::abs(r.x_cp[0] - r.x_cp[1]) / d;
    CHECK(dx < (r.mach <= 0.6 + 1e-9 ? 0.15 : (r.mach <= 0.8 + 1e-9 ? 0.2 : 0.35)));
    // CN: 10-12.4 % below DATCOM to Mach 0.9, 14.7 % at Mach 1, the linear deficit of the
    // first test case; the 10 % is not met. DATCOM prints CN to three decimals, 0.1
    // deg's 0.023 only to 2 %: compared from 0.5 deg.
    if (r.alpha_deg >= 0.5) {
      CHECK(r.cn[0] < r.cn[1]);
      CHECK(relative(r.cn[0], r.cn[1]) < (r.mach <= 0.9 + 1e-9 ? 0.13 : 0.16));
    }
  }
  CHECK(rows == 70);  // 7 positive alphas x 10 Machs
  // CP travel from 1 to 7.5 deg, DATCOM 0.145 to 0.36 cal from Mach 0.1 to 1: the issue's
  // 30 % met to Mach 0.8 (caliber 0.154 to 0.178 cal, +6 % to -27 %), not at Mach 0.9 (-33 %)
  // and 1 (-45 %). The non-linear force sits where DATCOM's does: the body's cross-flow of a
  // turbulent boundary layer at the body's planform centroid, the fins' cross-flow at their
  // equivalent angle at the fins' planform centroid (Missile DATCOM's own centre for a
  // panel's non-linear force, checked on the Exocet deck in the planform test below). With
  // that force at the panels' centre of pressure the travel was 0.187-0.214 cal (+29 % at
  // Mach 0.1); with all of it at the body's centroid, 0.52-0.55 cal. A quarter more or less
  // travel breaks the 30 % band at Mach 0.1 or 0.8; the pin at Mach 0.3 (caliber's own
  // number, exact: 3 %) guards the model directly.
  for (const auto& r : c.mach) {
    INFO("Mach " << r.mach);
    if (r.mach <= 0.8 + 1e-9) CHECK(std::abs(r.travel[0] / r.travel[1] - 1.0) < 0.30);
  }
  CHECK(c.mach[2].travel[0] == Approx(0.1567).epsilon(0.03));
  CHECK(c.mach[9].travel[0] < 0.7 * c.mach[9].travel[1]);  // the pinned gap at Mach 1
}

TEST_CASE("Javelin (two fin sets) against Missile DATCOM to 30 deg", "[aero][datcom-compare]") {
  const SemiEmpiricalAero aero(javelin(), AeroModelOptions{});
  REQUIRE(aero.fin_sets().size() == 2);
  const DatcomImport imp =
      read_datcom_for006(kData + "javelin_2finsets_deflections/for006.dat", 0.0);
  const AeroTables& t = imp.tables;
  REQUIRE(t.mach().size() == 6);  // Mach 0.1 to 0.6
  for (double m : t.mach()) {
    for (double a_deg : {5.0, 10.0, 15.0, 20.0, 25.0, 30.0}) {
      INFO("Mach " << m << ", alpha " << a_deg);
      const double a = deg_to_rad(a_deg);
      const double ours = aero.cn(a, m), theirs = t.evaluate(a, 0.0, m)[kCN];
      // The 15 % to 30 deg: met at every Mach to 20 deg (measured -11 % to +12 %)
      // and at Mach 0.4 to 0.6 to 30 deg (-8 % to +10 %), with the panels' stall at their
      // equivalent angle. Not met at Mach 0.1 to 0.3 beyond 20 deg: DATCOM's CN there peaks
      // and falls (at Mach 0.1 4.98 at 30 deg against 8.99 at Mach 0.6; its section stall
      // depends on the chord Reynolds number, 1.2e5 at Mach 0.1), caliber's keeps growing
      // with the cross-flow terms (+30 % and +68 % at 25 and 30 deg at Mach 0.1, +19 % at 30
      // deg at Mach 0.3). Before the stall model: +125 % at 30 deg, Mach 0.1.
      if (a_deg <= 20.0 || m >= 0.4 - 1e-9) {
        CHECK(relative(ours, theirs) < 0.15);
      } else {
        CHECK(ours > theirs);
        CHECK(relative(ours, theirs) < (m < 0.15 ? 0.75 : 0.45));
      }
    }
  }
}

TEST_CASE("Body cross-flow: the cylinder's drag of laminar and of turbulent separation", "[aero]") {
  // Laminar: the subcritical cylinder of Gowen & Perkins (NACA TN 2960, fig. 9), 1.2 at low
  // speed, 2.1 at Mach 1. Turbulent: Roshko's transcritical cylinder, 0.7 (J. Fluid Mech. 10,
  // 1961), to the cylinder's critical Mach number 0.395, then on the line to 2.1 at Mach 1.
  const auto lam = CrossflowSeparation::laminar, turb = CrossflowSeparation::turbulent;
  CHECK(crossflow_drag_coefficient(0.1, lam) == Approx(1.2).epsilon(1e-12));
  CHECK(crossflow_drag_coefficient(0.1, turb) == Approx(0.7).epsilon(1e-12));
  CHECK(crossflow_drag_coefficient(0.395, turb) == Approx(0.7).epsilon(1e-12));
  CHECK(crossflow_drag_coefficient(0.7, turb) == Approx(0.7 + 1.4 * 0.305 / 0.605).epsilon(1e-9));
  for (double mc : {1.0, 1.5, 2.5}) {  // Gowen & Perkins: no Reynolds-number effect from Mach 1
    CHECK(crossflow_drag_coefficient(mc, turb) ==
          Approx(crossflow_drag_coefficient(mc, lam)).epsilon(1e-12));
  }
  CHECK(crossflow_drag_coefficient(1.0 - 1e-9, turb) == Approx(2.1).epsilon(1e-6));
  // The body's viscous normal force: eta C_dc (A_plan / A_ref) sin^2(alpha) (Jorgensen, NASA
  // TR R-474, eq. 1), at Mach 0.3 and 6 deg for both separations.
  for (const auto sep : {lam, turb}) {
    AeroModelOptions o;
    o.crossflow = sep;
    const SemiEmpiricalAero aero(skyward(), o);
    const double a = deg_to_rad(6.0), sa = std::sin(a);
    const double expected = crossflow_length_factor(2.8 / 0.15) * aero.body().planform_area /
                            aero.reference_area() * (sep == lam ? 1.2 : 0.7) * sa * sa;
    CHECK(aero.normal_force(a, 0.3).body_viscous == Approx(expected).epsilon(1e-12));
  }
}

TEST_CASE("Fin panels at their equivalent angle: the cross-flow term grows as (K_W(B) sin a)^2",
          "[aero]") {
  // The equivalent angle of attack (Hemsch & Nielsen, J. Spacecraft Rockets 20, 1983): the
  // body's upwash multiplies the panel's normal velocity by K_W(B), tan(a_eq) = K_W(B) tan(a)
  // in the dynamic pressure q (cos^2 a + K_W(B)^2 sin^2 a). Then the panel's load is exactly
  // K_W(B) CN_a1 sin a cos a + K_W(B)^2 C_dc,plate (A_f / A_ref) sin^2 a, and the body carries
  // K_B(W) / K_W(B) of it. By hand for the Skyward at Mach 0.3 and 4 deg: panels at 120 and
  // 240 deg see sin a sin(phi), the one at 0 deg nothing.
  const SemiEmpiricalAero aero(skyward(), AeroModelOptions{});
  const FinGeometry& g = aero.fins();
  const auto [kwb, kbw] = slender_body_interference(0.075 / 0.225);
  const double cna1 = aero.fin_cn_alpha_single(0.3);
  const double kv = 1.98 * g.area / aero.reference_area();
  const double a = deg_to_rad(4.0);
  double beyond = 0.0;
  for (double phi : {deg_to_rad(120.0), deg_to_rad(240.0)}) {
    const double sl = std::sin(a) * std::sin(phi), c = std::sqrt(1 - sl * sl);
    beyond += std::sin(phi) * (kwb + kbw) * (cna1 * sl * (c - 1) + kwb * kv * sl * std::abs(sl));
  }
  const NormalForceAtAlpha nf = aero.normal_force(a, 0.3);
  CHECK(nf.fin_nonlinear == Approx(beyond).epsilon(1e-9));
  CHECK(beyond > 0.0);
  // Where each part acts: the nose's potential lift CN_a sin(2a) cos(a/2) / 2 at its centre,
  // the body's cross-flow at the planform centroid, the panels' circulatory load at their
  // centre of pressure and their cross-flow load at the planform centroid of the fins.
  const auto comps = aero.components(0.3);
  const double x_fins = comps[1].x_cp, x_area = g.root_leading_edge + g.area_centroid;
  double cn = 2.0 * 0.5 * std::sin(2 * a) * std::cos(0.5 * a), moment = cn * comps[0].x_cp;
  cn += nf.body_viscous;
  moment += nf.body_viscous * aero.body().planform_centroid;
  for (double phi : {deg_to_rad(120.0), deg_to_rad(240.0)}) {
    const double sl = std::sin(a) * std::sin(phi), c = std::sqrt(1 - sl * sl);
    const double circulatory = std::sin(phi) * (kwb + kbw) * cna1 * sl * c;
    const double crossflow = std::sin(phi) * (kwb + kbw) * kwb * kv * sl * std::abs(sl);
    cn += circulatory + crossflow;
    moment += circulatory * x_fins + crossflow * x_area;
  }
  CHECK(nf.cn == Approx(cn).epsilon(1e-9));
  CHECK(nf.x_cp == Approx(moment / cn).epsilon(1e-9));
  CHECK(x_area > x_fins);  // the planform centroid is aft of the quarter chord
}

namespace {

// A body with four high-aspect-ratio fins at roll 0 (panels at 0, 90, 180, 270 deg: in pitch
// only the horizontal pair loads): the fin of the Javelin's wings on a plain body.
Airframe cruciform() {
  Airframe a;
  a.nose = {NoseShape::ogive, 0.2, 0.127, 0.0};
  a.sections.push_back({"body", 0.9, 0.127, 0.127});
  FinSet f;
  f.count = 4;
  f.root_chord = 0.05;
  f.tip_chord = 0.05;
  f.span = 0.134;
  f.thickness = 0.004;
  f.position = 1.0;
  f.edges = FinEdges::airfoil;
  a.fin_sets.push_back(f);
  a.roughness = 0.0;
  return a;
}

}  // namespace

TEST_CASE("Fin panels stall at their section's maximum lift; broadside they are flat plates",
          "[aero]") {
  AeroModelOptions stalling, unlimited;
  unlimited.fin_cl_max = 5.0;  // above CN_a1 / 2: never reached
  const SemiEmpiricalAero a(cruciform(), stalling), b(cruciform(), unlimited);
  const FinGeometry& g = a.fins();
  const double area = a.reference_area(), m = 0.3;
  const auto [kwb, kbw] = slender_body_interference(0.0635 / (0.0635 + 0.134));
  const double cna1 = a.fin_cn_alpha_single(m);
  // Below the stall the limit changes nothing.
  CHECK(a.cn(deg_to_rad(3.0), m) == Approx(b.cn(deg_to_rad(3.0), m)).epsilon(1e-12));
  // At 30 deg the horizontal panels (sine 0.5, equivalent angle atan(K_W(B) tan 30 deg)) have
  // stalled: their circulatory load stops at 0.9 A_f / A_ref in the local dynamic pressure
  // q = cos^2 + K_W(B)^2 sin^2, instead of K_W(B) CN_a1 sin cos; both panels, with the
  // carry-over K_B(W) / K_W(B).
  const double s = 0.5, c = std::sqrt(0.75), q = c * c + kwb * kwb * s * s;
  const double se = kwb * s / std::sqrt(q), ce = c / std::sqrt(q);
  REQUIRE(cna1 * se * ce > 0.9 * g.area / area);  // past the stall
  const double lost = 2 * (1 + kbw / kwb) * (kwb * cna1 * s * c - q * 0.9 * g.area / area);
  CHECK(b.cn(deg_to_rad(30.0), m) - a.cn(deg_to_rad(30.0), m) == Approx(lost).epsilon(1e-9));
  CHECK(lost > 0.1 * b.cn(deg_to_rad(30.0), m));
  // A lower aspect ratio stalls later: the same panel area as a root chord 0.134, span 0.05
  // fin (A 0.75) has not stalled at 30 deg.
  Airframe low = cruciform();
  low.fin_sets[0].root_chord = low.fin_sets[0].tip_chord = 0.134;
  low.fin_sets[0].span = 0.05;
  low.fin_sets[0].position = 0.95;
  CHECK(SemiEmpiricalAero(low, stalling).cn(deg_to_rad(30.0), m) ==
        Approx(SemiEmpiricalAero(low, unlimited).cn(deg_to_rad(30.0), m)).epsilon(1e-12));
  // Broadside (90 deg) the circulatory part is gone: each horizontal panel is the flat plate
  // of C_D 1.98 (Hoerner) in the dynamic pressure K_W(B)^2 q of the body's cross-flow; the
  // body adds only its viscous cross-flow (the potential term is zero at 90 deg).
  const NormalForceAtAlpha broad = a.normal_force(0.5 * kPi, m);
  CHECK(broad.cn - broad.body_viscous ==
        Approx(2 * (kwb + kbw) * kwb * 1.98 * g.area / area).epsilon(1e-9));
  // A maximum lift coefficient outside (0, 10) is refused.
  AeroModelOptions bad;
  bad.fin_cl_max = 0.0;
  CHECK_THROWS_WITH(SemiEmpiricalAero(cruciform(), bad),
                    Catch::Contains("maximum section lift coefficient must be in (0, 10), got 0"));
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

TEST_CASE("Fin planform centroid: closed forms against strip integration", "[aero][geometry]") {
  // The chordwise centroid int (LE + c/2) c dy / A by 20000 strips, against the closed forms
  // of geometry.cpp, for a swept trapezoid and an ellipse; and against the centre Missile
  // DATCOM prints for a panel's non-linear normal force on the Exocet deck
  // (exocet_leading_zero_format/for006.dat, "CENTER OF PRESSURE FOR NON-LINEAR CN"). Its tail
  // (root 0.2144, tip 0.1379, span 0.296, SWEEP 0 at STA 1: a straight trailing edge, so the
  // leading edge is offset 0.0765; DATCOM's linear centre, 0.0775 m aft of the root, agrees
  // with that reading): -4.07983 cal from XCG 3.243 is 0.12494 m aft of XLE 4.546. DATCOM
  // prints five decimals of a caliber (3.5e-6 m): 1e-4 is the comparison's resolution.
  auto strips = [](const FinGeometry& g) {
    double num = 0.0, den = 0.0;
    for (int i = 0; i < 20000; ++i) {
      const double y = (i + 0.5) * g.span / 20000;
      num += (g.leading_edge(y) + 0.5 * g.chord(y)) * g.chord(y);
      den += g.chord(y);
    }
    return num / den;
  };
  FinSet t;
  t.root_chord = 0.2144;
  t.tip_chord = 0.1379;
  t.span = 0.296;
  t.sweep_length = 0.0765;
  const FinGeometry tail = make_fin_geometry(t, MacIntegration::exact);
  CHECK(tail.area_centroid == Approx(0.12494).epsilon(1e-4));
  CHECK(tail.area_centroid == Approx(strips(tail)).epsilon(1e-7));
  // The same deck's wing (root 0.146, tip 0.111, span 0.375, leading edge swept 34 deg from
  // XLE 2.809): DATCOM's non-linear centre 0.71035 cal ahead of XCG 3.243 (LREF 0.35), at
  // every Mach of the deck, is 0.18538 m aft of the root leading edge.
  FinSet w;
  w.root_chord = 0.146;
  w.tip_chord = 0.111;
  w.span = 0.375;
  w.sweep_length = 0.375 * std::tan(deg_to_rad(34.0));
  CHECK(make_fin_geometry(w, MacIntegration::exact).area_centroid ==
        Approx(3.243 - 0.71035 * 0.35 - 2.809).epsilon(1e-4));
  FinSet e = t;
  e.shape = FinShape::elliptical;
  e.sweep_length = 0.05;
  const FinGeometry ell = make_fin_geometry(e, MacIntegration::exact);
  CHECK(ell.area_centroid == Approx(strips(ell)).epsilon(1e-5));  // the sqrt edge converges slowly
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
  // Dormand-Prince: an accepted step beyond the grid stops the flight...
  o.integrator.method = Integrator::dopri;
  o.integrator.tolerance = 1e-4;
  CHECK_THROWS_WITH(fly_6dof(v, o), Catch::Contains("policy is 'fail'"));
  // ...a rejected trial does not: with the example's 5 m/s wind at a loose tolerance, the
  // first trials after rail exit are too long for the weathercocking and reach angles the
  // flight never does (issue 13); the accepted flight stays within the default grid.
  const RigidBodyVehicle windy = RigidBodyVehicle::from_config(load_example_config());
  const Flight6DResult loose = fly_6dof(windy, o).result;
  CHECK(loose.flight.steps > 0);
  CHECK(loose.flight.apogee == Approx(ok.flight.apogee).epsilon(2e-3));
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

TEST_CASE("The fin study's largest launch wind stops at the model's 30 degrees and says so",
          "[aero][fins]") {
  // The example keeps SM >= 1 cal at rail exit at every wind to 30 deg of angle of attack:
  // the study reports the search's end as a lower bound, in words, not as the answer. With a
  // 1.8 cal lower bound (the example keeps 1.70 cal at rail exit in its 5 m/s wind) the
  // bisection finds a wind below 5 m/s, and says it plainly.
  const FinSizingResult r =
      run_fin_sizing(ConfigSource::example(), {}, caliber::testing::scratch_dir("fins"));
  CHECK(r.max_wind_beyond);
  CHECK(r.max_wind == Approx(r.rail_exit_speed * std::tan(deg_to_rad(30.0))).epsilon(1e-12));
  CHECK_THAT(r.text, Catch::Contains("is beyond") &&
                         Catch::Contains("the end of the aerodynamic model's range"));
  const FinSizingResult strict =
      run_fin_sizing(ConfigSource::example(), {{"requirements.static_margin_min", "1.8"}},
                     caliber::testing::scratch_dir("fins-strict"));
  CHECK_FALSE(strict.max_wind_beyond);
  CHECK(strict.max_wind > 0.0);
  CHECK(strict.max_wind < 5.0);
  // At the wind found the margin at rail exit (loaded CG, alpha atan(w / V)) is the bound.
  const Config c = load_example_config();
  const double v = strict.rail_exit_speed;
  const double a_site = Atmosphere(c.site.temperature_offset).at(c.site.altitude).speed_of_sound;
  const double sm = aero_model(c).static_margin(std::atan2(strict.max_wind, v), v / a_site,
                                                c.mass_model().loaded().cg);
  CHECK(sm == Approx(1.8).margin(1e-6));
  CHECK_THAT(strict.text, !Catch::Contains("is beyond"));
}
