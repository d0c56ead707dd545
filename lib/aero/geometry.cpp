#include "lib/aero/geometry.hpp"

#include <algorithm>
#include <cmath>

#include "lib/core/errors.hpp"
#include "lib/core/units.hpp"

namespace caliber {

double nose_radius(const Nose& nose, double R, double x) {
  const double L = nose.length;
  const double s = std::clamp(x / L, 0.0, 1.0);
  switch (nose.shape) {
    case NoseShape::conical:
      return R * s;
    case NoseShape::ogive:
    case NoseShape::secant_ogive: {
      // Circular arc through the tip (0, 0) and the base (L, R) with radius rho; the
      // tangent ogive has rho_t = (R^2 + L^2) / (2R) and its centre at (L, R - rho_t).
      const double c = std::hypot(L, R);
      const double rho_t = c * c / (2.0 * R);
      const double rho = nose.shape == NoseShape::ogive ? rho_t : nose.parameter * rho_t;
      const double t = std::sqrt(std::max(rho * rho - 0.25 * c * c, 0.0));
      const double xc = 0.5 * L + t * R / c;
      const double yc = 0.5 * R - t * L / c;
      const double x0 = s * L;
      return yc + std::sqrt(std::max(rho * rho - (x0 - xc) * (x0 - xc), 0.0));
    }
    case NoseShape::ellipsoid:
      return R * std::sqrt(std::max(s * (2.0 - s), 0.0));
    case NoseShape::von_karman:
    case NoseShape::lv_haack:
    case NoseShape::haack: {
      const double theta = std::acos(1.0 - 2.0 * s);
      const double c = nose.parameter;
      const double sin_t = std::sin(theta);
      return R / std::sqrt(kPi) *
             std::sqrt(
                 std::max(theta - 0.5 * std::sin(2.0 * theta) + c * sin_t * sin_t * sin_t, 0.0));
    }
    case NoseShape::power:
      return R * std::pow(s, nose.parameter);
    case NoseShape::parabolic: {
      const double k = nose.parameter;
      return R * (2.0 * s - k * s * s) / (2.0 - k);
    }
  }
  return R * s;
}

NoseGeometry make_nose_geometry(const Nose& nose) {
  const double R = 0.5 * nose.base_diameter;
  NoseGeometry g;
  g.shape = nose.shape;
  g.parameter = nose.parameter;
  g.length = nose.length;
  g.base_radius = R;
  constexpr int n = 2000;  // even: composite Simpson; profile integrals converge to ~1e-9
  const double h = nose.length / n;
  g.x.resize(n + 1);
  g.r.resize(n + 1);
  for (int i = 0; i <= n; ++i) {
    g.x[i] = i * h;
    g.r[i] = nose_radius(nose, R, g.x[i]);
  }
  double vol = 0.0, area = 0.0, moment = 0.0;
  for (int i = 0; i <= n; ++i) {
    const double w = (i == 0 || i == n) ? 1.0 : (i % 2 ? 4.0 : 2.0);
    vol += w * g.r[i] * g.r[i];
    area += w * 2.0 * g.r[i];
    moment += w * 2.0 * g.r[i] * g.x[i];
  }
  g.volume = kPi * vol * h / 3.0;
  g.planform_area = area * h / 3.0;
  g.planform_centroid = moment * h / 3.0 / g.planform_area;
  for (int i = 1; i <= n; ++i) {  // frustum surfaces of the polyline
    const double dr = g.r[i] - g.r[i - 1];
    g.wetted_area += kPi * (g.r[i] + g.r[i - 1]) * std::hypot(h, dr);
  }
  // Joint angle from the chord over the last 1 % of the length (as OpenRocket takes it, so
  // that the subsonic pressure-drag fill-in matches its classical numbers).
  const double dx = 0.01 * nose.length;
  g.base_half_angle = std::atan(std::max(R - nose_radius(nose, R, nose.length - dx), 0.0) / dx);
  return g;
}

double FinGeometry::chord(double y) const {
  const double eta = std::clamp(y / span, 0.0, 1.0);
  if (shape == FinShape::elliptical) return root_chord * std::sqrt(std::max(1.0 - eta * eta, 0.0));
  return root_chord + (tip_chord - root_chord) * eta;
}

double FinGeometry::leading_edge(double y) const {
  const double eta = std::clamp(y / span, 0.0, 1.0);
  if (shape == FinShape::elliptical) return sweep_length * eta + 0.5 * (root_chord - chord(y));
  return sweep_length * eta;
}

double FinGeometry::aft_end() const {
  if (shape == FinShape::elliptical) return root_leading_edge + sweep_length + root_chord;
  return root_leading_edge + std::max(root_chord, sweep_length + tip_chord);
}

FinGeometry make_fin_geometry(const FinSet& f, MacIntegration mac) {
  if (f.count < 1 || !(f.root_chord > 0.0) || !(f.span > 0.0) || !(f.thickness >= 0.0) ||
      !(f.tip_chord >= 0.0)) {
    throw InputError(f.name +
                     ": a fin set needs a fin count >= 1, positive root chord and span, "
                     "and a tip chord and thickness >= 0");
  }
  FinGeometry g;
  g.shape = f.shape;
  g.name = f.name;
  g.count = f.count;
  g.root_chord = f.root_chord;
  g.tip_chord = f.shape == FinShape::elliptical ? 0.0 : f.tip_chord;
  g.span = f.span;
  g.sweep_length = f.sweep_length;
  g.thickness = f.thickness;
  g.root_leading_edge = f.position;
  g.edges = f.edges;
  g.cant = f.cant;
  g.roll_angle = f.roll_angle;
  const double cr = g.root_chord, ct = g.tip_chord, s = g.span;
  if (f.shape == FinShape::elliptical) {
    // Ellipse: A = pi c_r s / 4; MAC = (1/A) int c^2 dy = 8 c_r / (3 pi) at the span station
    // (1/A) int c y dy = 4 s / (3 pi); its leading edge follows from LE(y) above.
    g.area = 0.25 * kPi * cr * s;
  } else {
    g.area = 0.5 * (cr + ct) * s;
  }
  if (mac == MacIntegration::exact) {
    if (f.shape == FinShape::elliptical) {
      g.mac_length = 8.0 * cr / (3.0 * kPi);
      g.mac_span = 4.0 * s / (3.0 * kPi);
      g.mac_lead = g.sweep_length * g.mac_span / s + 0.5 * (cr - g.mac_length);
    } else {
      // Trapezoid: MAC = (2/3)(cr + ct - cr ct/(cr + ct)), at span station
      // (s/3)(cr + 2ct)/(cr + ct) (Barrowman, NAR TIR-33, 1966).
      g.mac_length = (2.0 / 3.0) * (cr + ct - cr * ct / (cr + ct));
      g.mac_span = (s / 3.0) * (cr + 2.0 * ct) / (cr + ct);
      g.mac_lead = g.sweep_length * g.mac_span / s;
    }
  } else {
    // OpenRocket's FinSetCalc: 48 spanwise stations y_i = i s / 47, equally weighted.
    constexpr int n = 48;
    double area = 0.0, len = 0.0, lead = 0.0, span = 0.0;
    for (int i = 0; i < n; ++i) {
      const double y = i * s / (n - 1);
      const double c = g.chord(y);
      area += c;
      len += c * c;
      lead += g.leading_edge(y) * c;
      span += y * c;
    }
    g.mac_length = len / area;
    g.mac_lead = lead / area;
    g.mac_span = span / area;
  }
  // Chordwise centroid of the planform, int (LE + c/2) c dy / A: for the trapezoid with
  // d = c_t - c_r, [L (c_r/2 + d/3) + (c_r^2 + c_r d + d^2/3)/2] / ((c_r + c_t)/2), L the
  // sweep length; for the ellipse the straight mid-chord line at the area's span station
  // 4 s / (3 pi), L 4 / (3 pi) + c_r / 2.
  if (f.shape == FinShape::elliptical) {
    g.area_centroid = g.sweep_length * 4.0 / (3.0 * kPi) + 0.5 * cr;
  } else {
    const double d = ct - cr;
    g.area_centroid =
        (g.sweep_length * (0.5 * cr + d / 3.0) + 0.5 * (cr * cr + cr * d + d * d / 3.0)) /
        (0.5 * (cr + ct));
  }
  // The ellipse's mid-chord line is straight (offset sweep_length at the tip).
  const double midchord_offset =
      f.shape == FinShape::elliptical ? g.sweep_length : g.sweep_length + 0.5 * (ct - cr);
  g.cos_midchord_sweep = s / std::hypot(s, midchord_offset);
  // Leading edge: the ellipse's mean sweep from the root to the tip.
  const double le_offset =
      f.shape == FinShape::elliptical ? g.sweep_length + 0.5 * cr : g.sweep_length;
  g.cos_leading_edge_sweep = s / std::hypot(s, le_offset);
  return g;
}

double BodyGeometry::radius_at(double x) const {
  if (!(x >= 0.0 && x <= length)) return 0.0;  // also NaN
  if (x < nose.length) {
    // Linear interpolation in the tabulated profile (uniform stations).
    const double h = nose.x[1] - nose.x[0];
    const std::size_t i = std::min(static_cast<std::size_t>(x / h), nose.x.size() - 2);
    const double w = (x - nose.x[i]) / h;
    return nose.r[i] + w * (nose.r[i + 1] - nose.r[i]);
  }
  for (std::size_t i = 0; i < sections.size(); ++i) {
    const BodySection& s = sections[i];
    const double u = x - section_start[i];
    if (u <= s.length || i + 1 == sections.size()) {
      const double w = s.length > 0.0 ? std::clamp(u / s.length, 0.0, 1.0) : 0.0;
      return 0.5 * (s.fore_diameter + w * (s.aft_diameter - s.fore_diameter));
    }
  }
  return nose.base_radius;
}

BodyGeometry make_body_geometry(const Airframe& a) {
  BodyGeometry b;
  b.nose = make_nose_geometry(a.nose);
  b.sections = a.sections;
  b.radius = 0.5 * a.reference_diameter();
  b.length = a.length();
  b.aft_radius = 0.5 * a.aft_diameter();
  // Side-view areas, centroids, wetted areas and volumes of the parts: the nose by
  // integration, each section as a conical frustum (a tube when both ends are equal).
  double area = b.nose.planform_area, moment = b.nose.planform_area * b.nose.planform_centroid;
  b.wetted_area = b.nose.wetted_area;
  b.volume = b.nose.volume;
  double x = a.nose.length;
  for (const BodySection& s : a.sections) {
    b.section_start.push_back(x);
    const double r1 = 0.5 * s.fore_diameter, r2 = 0.5 * s.aft_diameter, L = s.length;
    const double a_s = (r1 + r2) * L;  // trapezoid of the side view
    const double xc = r1 + r2 > 0.0 ? x + L * (r1 + 2.0 * r2) / (3.0 * (r1 + r2)) : x + 0.5 * L;
    area += a_s;
    moment += a_s * xc;
    b.wetted_area += kPi * (r1 + r2) * std::hypot(L, r1 - r2);
    b.volume += kPi * L / 3.0 * (r1 * r1 + r1 * r2 + r2 * r2);
    x += L;
  }
  b.planform_area = area;
  b.planform_centroid = moment / area;
  return b;
}

}  // namespace caliber
