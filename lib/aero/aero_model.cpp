#include "lib/aero/aero_model.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <tuple>

#include "lib/core/errors.hpp"
#include "lib/core/units.hpp"
#include "lib/environment/atmosphere.hpp"

namespace caliber {
namespace {

constexpr double kGamma = 1.4;

double clamp_mach(double mach) { return std::clamp(mach, 0.0, SemiEmpiricalAero::kMaxMach); }

// 0 below a, 1 above b, C1-smooth in between.
double smoothstep(double x, double a, double b) {
  const double t = std::clamp((x - a) / (b - a), 0.0, 1.0);
  return t * t * (3.0 - 2.0 * t);
}

// Cubic Hermite through (x0, y0, slope d0) and (x1, y1, slope d1).
double hermite(double x, double x0, double y0, double d0, double x1, double y1, double d1) {
  const double h = x1 - x0, t = (x - x0) / h;
  const double t2 = t * t, t3 = t2 * t;
  return (2 * t3 - 3 * t2 + 1) * y0 + (t3 - 2 * t2 + t) * h * d0 + (-2 * t3 + 3 * t2) * y1 +
         (t3 - t2) * h * d1;
}

// Linear interpolation in a short table, held at the ends.
double table_lookup(const double* x, const double* y, int n, double v) {
  if (v <= x[0]) return y[0];
  if (v >= x[n - 1]) return y[n - 1];
  int i = 1;
  while (x[i] < v) ++i;
  return y[i - 1] + (y[i] - y[i - 1]) * (v - x[i - 1]) / (x[i] - x[i - 1]);
}

// Blunt-trailing-edge (two-dimensional base) drag of flat fins on their base area: subsonic
// 0.12 + 0.13 M^2, supersonic 0.25 / M, equal at Mach 1 (OpenRocket technical documentation
// eqs. 3.94-3.95, after Hoerner).
double fin_base_drag(double m) { return m < 1.0 ? 0.12 + 0.13 * m * m : 0.25 / m; }

// Stagnation-pressure drag of a blunt face, 0.85 (p_0 - p) / q (Hoerner, "Fluid-Dynamic Drag",
// 1965, ch. 15; OpenRocket technical documentation eq. 3.87) with the exact stagnation
// pressure: isentropic below Mach 1, behind a normal shock (Rayleigh's pitot formula) above
// (NACA Report 1135, eqs. 44 and 100), continuous at Mach 1 where OpenRocket's polynomial fits
// step by 0.5 %.
double stagnation_drag(double m) {
  constexpr double g = 1.4;
  const double m2 = m * m;
  if (m2 < 1e-12) return 0.85;
  double p0_over_p;
  if (m <= 1.0) {
    p0_over_p = std::pow(1.0 + 0.5 * (g - 1.0) * m2, g / (g - 1.0));
  } else {
    p0_over_p = std::pow(0.5 * (g + 1.0) * m2, g / (g - 1.0)) *
                std::pow((g + 1.0) / (2.0 * g * m2 - (g - 1.0)), 1.0 / (g - 1.0));
  }
  return 0.85 * (p0_over_p - 1.0) * 2.0 / (g * m2);
}

// Measured pressure drag of fineness-3 noses from free flight (NASA TR R-100, "Collection of
// Zero-Lift Drag Data on Bodies of Revolution from Free-Flight Investigations", 1961, p. 16),
// the data OpenRocket tabulates: Mach points and C_D on the nose's frontal area.
struct NoseDragData {
  std::vector<double> mach, cd;
  double at(double m) const {
    if (std::isnan(m)) return m;  // the search below would leave the table
    if (m <= mach.front()) return cd.front();
    if (m >= mach.back()) return cd.back();
    const auto it = std::upper_bound(mach.begin(), mach.end(), m);
    const std::size_t i = static_cast<std::size_t>(it - mach.begin());
    return cd[i - 1] + (cd[i] - cd[i - 1]) * (m - mach[i - 1]) / (mach[i] - mach[i - 1]);
  }
};

const NoseDragData kEllipsoid{{1.2, 1.25, 1.3, 1.4, 1.6, 2.0, 2.4},
                              {0.110, 0.128, 0.140, 0.148, 0.152, 0.159, 0.162}};
const NoseDragData kPowerQuarter{{1.2, 1.3, 1.4, 1.6, 1.8, 2.2, 2.6, 3.0, 3.6},
                                 {0.140, 0.156, 0.169, 0.192, 0.206, 0.227, 0.241, 0.249, 0.252}};
const NoseDragData kPowerHalf{{0.925, 0.95, 1.0, 1.05, 1.1, 1.2, 1.3, 1.7, 2.0},
                              {0, 0.014, 0.050, 0.060, 0.059, 0.081, 0.084, 0.085, 0.078}};
const NoseDragData kPowerThreeQuarter{
    {0.8, 0.9, 1.0, 1.06, 1.2, 1.4, 1.6, 2.0, 2.8, 3.4},
    {0, 0.015, 0.078, 0.121, 0.110, 0.098, 0.090, 0.084, 0.078, 0.074}};
const NoseDragData kVonKarman{{0.9, 0.95, 1.0, 1.05, 1.1, 1.2, 1.4, 1.6, 2.0, 3.0},
                              {0, 0.010, 0.027, 0.055, 0.070, 0.081, 0.095, 0.097, 0.091, 0.083}};
const NoseDragData kLvHaack{{0.9, 0.95, 1.0, 1.05, 1.1, 1.2, 1.4, 1.6, 2.0},
                            {0, 0.010, 0.024, 0.066, 0.084, 0.100, 0.114, 0.117, 0.113}};
const NoseDragData kParabolic{{0.95, 0.975, 1.0, 1.05, 1.1, 1.2, 1.4, 1.7},
                              {0, 0.016, 0.041, 0.092, 0.109, 0.119, 0.113, 0.108}};
const NoseDragData kParabolicHalf{{0.8, 0.9, 0.95, 1.0, 1.05, 1.1, 1.3, 1.5, 1.8},
                                  {0, 0.016, 0.042, 0.100, 0.126, 0.125, 0.100, 0.090, 0.088}};
const NoseDragData kParabolicThreeQuarter{{0.9, 0.95, 1.0, 1.05, 1.1, 1.2, 1.4, 1.7},
                                          {0, 0.023, 0.073, 0.098, 0.107, 0.106, 0.089, 0.082}};

// Cone and ogive near Mach 1 (OpenRocket technical documentation sec. 3.4.2, after
// Hoerner): C_D(1) = sin(phi), C_D(1.3) = 2.1 sin^2(phi) + 0.6019 sin(phi), slopes
// 4/(gamma+1)(1 - sin(phi)/2) and -1.1341 sin(phi), joined by a cubic.
double ogive_transonic(double sinphi, double m) {
  const double v1 = sinphi, v2 = 2.1 * sinphi * sinphi + 0.6019 * sinphi;
  const double d1 = 4.0 / 2.4 * (1.0 - 0.5 * sinphi), d2 = -1.1341 * sinphi;
  const double h = 0.3, t = (m - 1.0) / h;
  const double h00 = 2 * t * t * t - 3 * t * t + 1, h10 = t * t * t - 2 * t * t + t;
  const double h01 = -2 * t * t * t + 3 * t * t, h11 = t * t * t - t * t;
  return h00 * v1 + h10 * h * d1 + h01 * v2 + h11 * h * d2;
}

}  // namespace

double nose_pressure_drag(const NoseGeometry& nose, double mach) {
  const double sinphi = std::sin(nose.base_half_angle);
  const double fineness = nose.length / (2.0 * nose.base_radius);
  // The shape's data at its first tabulated Mach (value and slope), extrapolated from
  // fineness 3 by C = C_stag (C_3 / C_stag)^(ln(f + 1) / ln 4) (OpenRocket's method), then
  // the subsonic fill-in C = a M^b + C(0) with C(0) = 0.8 sin^2(phi) matching value and slope.
  auto blend = [](const NoseDragData& a, const NoseDragData& b, double p) {
    NoseDragData out;
    std::vector<double> m = a.mach;
    m.insert(m.end(), b.mach.begin(), b.mach.end());
    std::sort(m.begin(), m.end());
    m.erase(std::unique(m.begin(), m.end()), m.end());
    for (double x : m) {
      out.mach.push_back(x);
      out.cd.push_back(p * b.at(x) + (1 - p) * a.at(x));
    }
    return out;
  };
  std::optional<NoseDragData> data;
  switch (nose.shape) {
    case NoseShape::conical:
    case NoseShape::ogive:
    case NoseShape::secant_ogive:
      break;
    case NoseShape::ellipsoid:
      data = kEllipsoid;
      break;
    case NoseShape::power: {
      const double n = nose.parameter;
      NoseDragData blunt;
      for (double x : kPowerQuarter.mach) {
        blunt.mach.push_back(x);
        blunt.cd.push_back(stagnation_drag(x));
      }
      if (n <= 0.25)
        data = blend(blunt, kPowerQuarter, n * 4);
      else if (n <= 0.5)
        data = blend(kPowerQuarter, kPowerHalf, (n - 0.25) * 4);
      else if (n <= 0.75)
        data = blend(kPowerHalf, kPowerThreeQuarter, (n - 0.5) * 4);
      else
        data = kPowerThreeQuarter;  // toward the cone; the cone's own curve starts at Mach 1
      break;
    }
    case NoseShape::parabolic: {
      const double k = nose.parameter;
      if (k <= 0.5)
        data = kParabolicHalf;
      else if (k <= 0.75)
        data = blend(kParabolicHalf, kParabolicThreeQuarter, (k - 0.5) * 4);
      else
        data = blend(kParabolicThreeQuarter, kParabolic, (k - 0.75) * 4);
      break;
    }
    case NoseShape::von_karman:
    case NoseShape::lv_haack:
    case NoseShape::haack:
      data = blend(kVonKarman, kLvHaack, nose.parameter * 3);
      break;
  }
  // Cones and ogives: the cone of the same fineness (half angle atan(R/L)) near and above
  // Mach 1; OpenRocket's ogive factor 0.72 (p - 0.5)^2 + 0.82 is 1 for the cone (p = 0) and
  // the tangent ogive (p = 1), which are the shapes modelled here.
  const double sin_cone = nose.base_radius / std::hypot(nose.length, nose.base_radius);
  double m0, v0, slope;
  if (!data) {
    if (mach >= 1.3) {
      // Supersonic cone: 2.1 sin^2(phi) + 0.5 sin(phi) / sqrt(M^2 - 1) (OpenRocket technical
      // documentation eq. 3.88, after Hoerner), continuous with the transonic cubic at 1.3.
      return 2.1 * sin_cone * sin_cone + 0.5 * sin_cone / std::sqrt(mach * mach - 1.0);
    }
    if (mach >= 1.0) return ogive_transonic(sin_cone, mach);
    m0 = 1.0;
    v0 = ogive_transonic(sin_cone, 1.0);
    slope = (ogive_transonic(sin_cone, 1.02) - v0) / 0.02;
    if (nose.shape != NoseShape::conical) {
      // Ogives meet the body tangentially (no pressure drag at low speed, 0.8 sin^2 of the
      // joint angle): their drag rises from the drag-divergence Mach 0.8 of rounded fore-bodies
      // (Hoerner 1965, ch. 16) to the cone value at Mach 1, a cubic matching values and slopes.
      const double c_low = 0.8 * sinphi * sinphi;
      if (mach <= 0.8) return c_low;
      return hermite(mach, 0.8, c_low, 0.0, 1.0, v0, slope);
    }
  } else {
    const double e = std::log(fineness + 1.0) / std::log(4.0);
    auto scaled = [&](double m) {
      const double stag = stagnation_drag(m);
      return stag * std::pow(std::max(data->at(m), 0.0) / stag, e);
    };
    m0 = data->mach.front();
    v0 = scaled(m0);
    slope = (scaled(data->mach[1]) - v0) / (data->mach[1] - m0);
    if (mach >= m0) return scaled(mach);
  }
  const double c0 = 0.8 * sinphi * sinphi;
  if (v0 < 0.001 || c0 >= v0 - 0.01 || slope <= 0.01)
    return mach >= m0 ? v0 : (v0 < 0.001 ? v0 : c0);
  const double b = m0 * slope / (v0 - c0);
  const double a = (v0 - c0) / std::pow(m0, b);
  return a * std::pow(std::max(mach, 0.0), b) + c0;
}

BusemannCoefficients busemann_coefficients(double mach) {
  // Busemann's second-order expansion with the third-order term of Barrowman's FIN program:
  // the pressure coefficient of a surface inclined at eta to a supersonic stream,
  // C_p = K1 eta + K2 eta^2 + K3 eta^3 (Barrowman 1967; OpenRocket technical documentation
  // eq. 3.41).
  const double m2 = mach * mach, b2 = m2 - 1.0, m4 = m2 * m2;
  BusemannCoefficients k;
  k.k1 = 2.0 / std::sqrt(b2);
  k.k2 = ((kGamma + 1.0) * m4 - 4.0 * b2) / (4.0 * b2 * b2);
  k.k3 = ((kGamma + 1.0) * m4 * m4 + (2.0 * kGamma * kGamma - 7.0 * kGamma - 5.0) * m4 * m2 +
          10.0 * (kGamma + 1.0) * m4 + 8.0) /
         (6.0 * std::pow(b2, 3.5));
  return k;
}

double crossflow_drag_coefficient(double mc, CrossflowSeparation separation) {
  // Circular cylinders normal to the stream, subcritical Reynolds numbers: 1.2 at low speed,
  // a maximum of about 2.1 at Mach 1, falling to 1.34 at Mach 2.9 (Gowen & Perkins, "Drag of
  // circular cylinders for a wide range of Reynolds numbers and Mach numbers", NACA TN 2960,
  // 1953, fig. 9; the curve Jorgensen uses, NASA TR R-474, fig. 3). Read at these points.
  static const double m[] = {0.0, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 1.0, 1.2, 1.5, 2.0, 2.5, 2.9};
  static const double c[] = {1.2, 1.2, 1.23, 1.3, 1.42, 1.6, 1.8,
                             2.0, 2.1, 1.95, 1.7, 1.5,  1.4, 1.34};
  const double a = std::abs(mc);
  if (separation == CrossflowSeparation::turbulent && a < 1.0) {
    // A turbulent boundary layer separates late, as on a cylinder at transcritical Reynolds
    // numbers: 0.7, constant from Re = 3.5e6 (Roshko, "Experiments on the flow past a
    // circular cylinder at very high Reynolds number", J. Fluid Mech. 10, 1961). That holds
    // below the cylinder's critical Mach number, 0.395 (sonic flow first reached on its
    // shoulders: C_p,min = -3 of potential flow by the Karman-Tsien rule); above it shocks fix
    // the separation, and from Mach 1 Gowen & Perkins found no Reynolds-number effect. Between
    // the two the coefficient is taken on the straight line to their 2.1 at Mach 1.
    constexpr double m_crit = 0.395, transcritical = 0.7;
    if (a <= m_crit) return transcritical;
    return transcritical + (2.1 - transcritical) * (a - m_crit) / (1.0 - m_crit);
  }
  return table_lookup(m, c, 14, a);
}

double crossflow_length_factor(double fineness) {
  // Drag of a finite circular cylinder over that of the infinite one, subcritical flow
  // (Goldstein, "Modern Developments in Fluid Dynamics", 1938, as Jorgensen plots it,
  // NASA TR R-474, 1977, fig. 2).
  static const double f[] = {1.0, 2.0, 3.0, 5.0, 10.0, 20.0, 40.0, 100.0};
  static const double e[] = {0.53, 0.57, 0.59, 0.62, 0.66, 0.74, 0.82, 0.91};
  return table_lookup(f, e, 8, fineness);
}

std::pair<double, double> slender_body_interference(double tau) {
  if (tau <= 0.0) return {1.0, 0.0};
  if (tau >= 1.0) return {2.0, 2.0};
  // NACA Report 1307, eq. 22: K_W(B) for slender wing-body combinations; the sum
  // K_W(B) + K_B(W) is the slender-body total (1 + tau)^2 (eq. 23 and Table I).
  const double t2 = tau * tau, t4 = t2 * t2;
  const double u = 1.0 / tau - tau;
  const double kwb =
      (2.0 / kPi) *
      ((1.0 + t4) * (0.5 * std::atan(0.5 * u) + kPi / 4.0) - t2 * (u + 2.0 * std::atan(tau))) /
      ((1.0 - tau) * (1.0 - tau));
  const double kbw = (1.0 + tau) * (1.0 + tau) - kwb;
  return {kwb, kbw};
}

SemiEmpiricalAero::SemiEmpiricalAero(const Airframe& airframe, const AeroModelOptions& options)
    : body_(make_body_geometry(airframe)),
      guides_(airframe.guides),
      options_(options),
      diameter_(airframe.reference_diameter()),
      area_(0.25 * kPi * diameter_ * diameter_),
      roughness_(airframe.roughness) {
  if (!(diameter_ > 0.0) || !(body_.length > 0.0))
    throw InputError("the aerodynamic model needs a body of positive length and diameter");
  if (!(options.fin_cl_max > 0.0 && options.fin_cl_max < 10.0))
    throw InputError("the fins' maximum section lift coefficient must be in (0, 10), got " +
                     std::to_string(options.fin_cl_max));
  // Body components of the linear normal force. Nose: slender-body CN_a = 2 A_base / A_ref, CP
  // at L - V / A_base (Barrowman 1967, eqs. 3-64 and 3-66).
  const double r_nose = body_.nose.base_radius;
  const double a_base = kPi * r_nose * r_nose;
  body_components_.push_back(
      {"nose", 2.0 * a_base / area_, body_.nose.length - body_.nose.volume / a_base});
  for (std::size_t i = 0; i < body_.sections.size(); ++i) {
    const BodySection& sec = body_.sections[i];
    if (sec.is_tube()) continue;
    // Conical transition: CN_a = 2 (A_aft - A_fore) / A_ref, CP at
    // x_t + (L/3)(1 + (1 - d1/d2) / (1 - (d1/d2)^2)) (Barrowman 1967, eqs. 3-72, 3-75),
    // the slender-body result for a frustum.
    const double d1 = sec.fore_diameter, d2 = sec.aft_diameter, L = sec.length;
    const double k = d1 / d2;
    const double x_t = body_.section_start[i];
    body_components_.push_back({sec.name, 0.5 * kPi * (d2 * d2 - d1 * d1) / area_,
                                x_t + (L / 3.0) * (1.0 + (1.0 - k) / (1.0 - k * k))});
  }
  for (const FinSet& fs : airframe.fin_sets) {
    FinSetModel f;
    f.g = make_fin_geometry(fs, options.mac);
    if (f.g.root_leading_edge < 0.0 ||
        f.g.root_leading_edge + f.g.root_chord > body_.length + 1e-9) {
      throw InputError(fs.name + ": the fin root (" + std::to_string(f.g.root_leading_edge) +
                       " to " + std::to_string(f.g.root_leading_edge + f.g.root_chord) +
                       " m) must lie on the body (0 to " + std::to_string(body_.length) + " m)");
    }
    // Body radius where the fins stand (their root mid-chord), for the interference factors.
    f.r = body_.radius_at(f.g.root_leading_edge + 0.5 * f.g.root_chord);
    f.semispan_from_axis = f.r + f.g.span;
    f.tau = f.r / (f.r + f.g.span);
    if (options.interference == Interference::classical_barrowman) {
      f.kwb = 1.0 + f.tau;  // OpenRocket: 1 + r/(s + r) on the fins, nothing carried over
      f.kbw = 0.0;
    } else {
      std::tie(f.kwb, f.kbw) = slender_body_interference(f.tau);
    }
    // Fin-fin interference for more than four fins (Barrowman 1967, table 3-1; OpenRocket).
    static const double factor[] = {1.0, 1.0, 1.0, 1.0, 1.0, 0.948, 0.913, 0.854, 0.81};
    f.count_factor = f.g.count <= 8 ? factor[f.g.count] : 0.75;
    // Spanwise centre of pressure: the MAC station (Barrowman; OpenRocket's roll forcing).
    f.y_cp = f.r + f.g.mac_span;
    for (int i = 0; i < f.g.count; ++i) {
      const double phi = f.g.roll_angle + 2.0 * kPi * i / f.g.count;
      f.cos_phi.push_back(std::cos(phi));
      f.sin_phi.push_back(std::sin(phi));
    }
    sets_.push_back(f);
    fin_geometry_.push_back(f.g);
  }
  // Forward sets first: the downwash acts from a set onto those behind it.
  std::stable_sort(sets_.begin(), sets_.end(), [](const FinSetModel& a, const FinSetModel& b) {
    return a.g.root_leading_edge < b.g.root_leading_edge;
  });
  fin_geometry_.clear();
  for (const auto& f : sets_) fin_geometry_.push_back(f.g);
  // Slender-body integrals by the trapezoidal rule on 4000 stations (converged to ~1e-7):
  // A = pi r^2 on the body and, where fins of semi-span s_m stand, the apparent-mass area
  // pi (s_m^2 - r^2 + r^4 / s_m^2) of the fin-body cross-section (Nielsen, "Missile
  // Aerodynamics", 1960, ch. 5).
  constexpr int n = 4000;
  const double h = body_.length / n;
  for (int i = 0; i <= n; ++i) {
    const double x = i * h;
    const double r = body_.radius_at(x);
    const double a = kPi * r * r;
    double apparent = a;
    for (const FinSetModel& f : sets_) {
      const double xi = x - f.g.root_leading_edge;
      if (xi < 0.0 || xi > f.g.aft_end() - f.g.root_leading_edge) continue;
      double span = 0.0;  // largest span whose chord covers this station
      for (int k = 0; k <= 50; ++k) {
        const double y = f.g.span * k / 50.0;
        const double le = f.g.leading_edge(y);
        if (xi >= le && xi <= le + f.g.chord(y)) span = y;
      }
      if (span > 0.0) {
        const double sm = r + span;
        apparent = std::max(apparent, kPi * (sm * sm - r * r + r * r * r * r / (sm * sm)));
      }
    }
    const double w = (i == 0 || i == n) ? 0.5 * h : h;
    apparent_volume_ += w * apparent;
    apparent_moment_ += w * apparent * x;
  }
  // The body's own volume and first moment exactly as the normal-force components take them
  // (the nose by its Simpson integral, sections as frustums), so that the damping
  // derivatives move with the moment reference exactly as the static moment does.
  const NoseGeometry& nose = body_.nose;
  const std::size_t m = nose.x.size() - 1;
  double mom = 0.0;
  for (std::size_t i = 0; i <= m; ++i) {
    const double w = (i == 0 || i == m) ? 1.0 : (i % 2 ? 4.0 : 2.0);
    mom += w * nose.r[i] * nose.r[i] * nose.x[i];
  }
  volume_ = nose.volume;
  volume_moment_ = kPi * mom * (nose.x[1] - nose.x[0]) / 3.0;
  for (std::size_t i = 0; i < body_.sections.size(); ++i) {
    const BodySection& sec = body_.sections[i];
    const double r1 = 0.5 * sec.fore_diameter, L = sec.length, x0 = body_.section_start[i];
    const double k = L > 0.0 ? (0.5 * sec.aft_diameter - r1) / L : 0.0;
    const double v = kPi * L / 3.0 * (r1 * r1 + r1 * (r1 + k * L) + (r1 + k * L) * (r1 + k * L));
    volume_ += v;
    volume_moment_ += x0 * v + kPi * (r1 * r1 * L * L / 2.0 + 2.0 * r1 * k * L * L * L / 3.0 +
                                      k * k * L * L * L * L / 4.0);
  }
}

double SemiEmpiricalAero::panel_cna(const FinSetModel& f, double mach) const {
  // One panel alone on the reference area, per radian.
  const double af = f.g.area;
  // Subsonic lift-curve slope of the two exposed panels joined at their roots (Helmbold's
  // lifting-surface formula, USAF DATCOM sec. 4.1.3.2, CL_a = 2 pi A / (2 + sqrt(4 + (beta A
  // / cos Gamma_c)^2)), beta = sqrt(1 - M^2), A = 2 s^2 / A_f; in Barrowman's form Diederich's
  // fin formula, Barrowman 1967 eq. 3-6, OpenRocket technical documentation eq. 3.37); one
  // panel takes its share A_f / A_ref.
  const double aspect = f.g.aspect_ratio();
  auto subsonic = [&](double m) {
    const double beta2 = 1.0 - m * m;
    const double x = aspect / f.g.cos_midchord_sweep;
    return 2.0 * kPi * aspect / (2.0 + std::sqrt(4.0 + beta2 * x * x)) * af / area_;
  };
  // Supersonic linear term of Busemann's expansion, K1 = 2 / sqrt(M^2 - 1) on the fin area
  // (Barrowman 1967, sec. 3.3; OpenRocket technical documentation eq. 3.41).
  auto supersonic = [&](double m) { return 2.0 / std::sqrt(m * m - 1.0) * af / area_; };
  const double m = clamp_mach(mach);
  if (m <= 0.9) return subsonic(m);
  if (m >= 1.5) return supersonic(m);
  // Transonic: the cubic matching value and slope at Mach 0.9 and 1.5 (OpenRocket interpolates
  // the fin slope across the transonic range the same way).
  const double h = 1e-5;
  const double d0 = (subsonic(0.9) - subsonic(0.9 - h)) / h;
  const double d1 = (supersonic(1.5 + h) - supersonic(1.5)) / h;
  return hermite(m, 0.9, subsonic(0.9), d0, 1.5, supersonic(1.5), d1);
}

double SemiEmpiricalAero::panel_x_cp(const FinSetModel& f, double mach) const {
  // Chordwise centre of pressure over the MAC: the quarter chord below Mach 0.5,
  // (A beta - 0.67) / (2 A beta - 1) from Mach 2 (supersonic linear theory, Barrowman 1967,
  // OpenRocket technical documentation eqs. 3.44-3.45), a cubic matching value and slope in
  // between.
  const double A = f.g.aspect_ratio();
  auto super = [&](double m) {
    const double ab = A * std::sqrt(m * m - 1.0);
    return (ab - 0.67) / (2.0 * ab - 1.0);
  };
  const double m = clamp_mach(mach);
  double frac = 0.25;
  if (m >= 2.0) {
    frac = super(m);
  } else if (m > 0.5) {
    const double h = 1e-5;
    frac = hermite(m, 0.5, 0.25, 0.0, 2.0, super(2.0), (super(2.0 + h) - super(2.0)) / h);
  }
  return f.g.root_leading_edge + f.g.mac_lead + frac * f.g.mac_length;
}

double SemiEmpiricalAero::fin_cn_alpha_single(double mach, std::size_t set) const {
  return panel_cna(sets_.at(set), mach);
}

SemiEmpiricalAero::MachState SemiEmpiricalAero::mach_state(double mach) const {
  MachState s;
  s.mach = clamp_mach(mach);
  const double m = s.mach;
  // Body cross-flow: eta C_dc (A_plan / A_ref) sin^2(alpha) (Allen & Perkins, NACA Report
  // 1048, 1951; Jorgensen, NASA TR R-474, 1977, eq. 1), C_dc of the cross-flow Mach number.
  s.crossflow_k = crossflow_length_factor(body_.length / diameter_) * body_.planform_area / area_;
  // Supersonic weight: the subsonic vortex lift fades out and Busemann's higher-order terms
  // fade in across the transonic range, continuously.
  const double w = smoothstep(m, 0.9, 1.5);
  for (const FinSetModel& f : sets_) {
    FinAtMach a;
    a.cna1 = panel_cna(f, m) * f.count_factor;
    a.x_cp = panel_x_cp(f, m);
    a.x_area = f.g.root_leading_edge + f.g.area_centroid;
    // Non-linear panel lift: the panels' own viscous cross-flow, C_dc sin^2(a) on their area
    // (Jorgensen's wing term, NASA TR R-474, 1977, after Flax & Lawrence's low-aspect-ratio
    // wing theory), C_dc = 1.98 of the flat plate broadside to the stream (Hoerner, "Fluid-
    // Dynamic Drag", 1965, p. 3-16); it fades out through the transonic range.
    a.kv = (1.0 - w) * 1.98 * f.g.area / area_ * f.count_factor;
    // Stall: the circulatory lift of a panel stops at the section's maximum lift coefficient
    // (lifting-line view: the sections of a finite panel carry its own lift coefficient, so
    // a panel of lower aspect ratio and slope stalls at a larger angle). Leading-edge stall is
    // a subsonic phenomenon: the limit fades out with the subsonic terms.
    a.circ_max = w < 1.0 ? options_.fin_cl_max * f.g.area / area_ / (1.0 - w)
                         : std::numeric_limits<double>::infinity();
    // Busemann's second- and third-order terms (Barrowman 1967; OpenRocket technical
    // documentation eq. 3.41), taken at Mach 1.5 and above where the expansion holds.
    const BusemannCoefficients bk = busemann_coefficients(std::max(m, 1.5));
    const double k2 = bk.k2, k3 = bk.k3;
    a.k2 = w * k2 * f.g.area / area_ * f.count_factor;
    a.k3 = w * k3 * f.g.area / area_ * f.count_factor;
    s.fins.push_back(a);
  }
  // Downwash of forward sets on those behind: the horseshoe vortex of the forward set's
  // lift, of semi-span r + (pi/4) s (elliptic loading), seen on the axis at the aft set's
  // centre of pressure by the Biot-Savart law (bound vortex and both trailing legs):
  // eps = Gamma / (2 pi b' V) [1 + l / sqrt(l^2 + b'^2) + b'^2 / (l sqrt(l^2 + b'^2))],
  // Gamma / V = A_ref CN_a,fwd alpha / (4 b') from L = rho V Gamma 2 b' (Kutta-Joukowski).
  for (std::size_t j = 0; j < sets_.size(); ++j) {
    for (std::size_t k = 0; k < j; ++k) {
      const FinSetModel& fw = sets_[k];
      const double l =
          s.fins[j].x_cp - (fw.g.root_leading_edge + fw.g.mac_lead + 0.25 * fw.g.mac_length);
      if (!(l > 0.0)) continue;
      const double bv = fw.r + 0.25 * kPi * fw.g.span;
      const double cna_fw =
          0.5 * fw.g.count * s.fins[k].cna1 * (fw.kwb + fw.kbw) * (1.0 - s.fins[k].eps);
      const double root = std::sqrt(l * l + bv * bv);
      const double gamma_per_alpha = area_ * cna_fw / (4.0 * bv);
      const double e = gamma_per_alpha / (2.0 * kPi * bv) * (1.0 + l / root + bv * bv / (l * root));
      s.fins[j].eps += e;
      s.fins[j].eps_x += e * s.fins[k].x_cp;
    }
    if (s.fins[j].eps > 0.95) {  // a set wholly in the wake keeps 5 % of its lift
      s.fins[j].eps_x *= 0.95 / s.fins[j].eps;
      s.fins[j].eps = 0.95;
    }
  }
  return s;
}

double SemiEmpiricalAero::downwash_gradient(double mach, std::size_t set) const {
  return mach_state(mach).fins.at(set).eps;
}

SemiEmpiricalAero::PanelLoad SemiEmpiricalAero::panel_load(const FinSetModel& f, const FinAtMach& m,
                                                           double sl) const {
  // The equivalent angle of attack (Hemsch & Nielsen, "Equivalent angle-of-attack method for
  // estimating nonlinear aerodynamics of missile fins", J. Spacecraft Rockets 20, 1983; the
  // method of Missile DATCOM): the body's upwash multiplies the cross-flow velocity normal to
  // the panel by K_W(B) while the axial velocity is unchanged, so the panel meets its local
  // flow at tan(a_eq) = K_W(B) tan(a), in the dynamic pressure q (cos^2 a + K_W(B)^2 sin^2 a),
  // and carries the panel-alone normal force of that angle. At small angles this is
  // K_W(B) CN_a1 a (NACA Report 1307); the cross-flow term grows as (K_W(B) sin a)^2.
  const double s = std::min(std::abs(sl), 1.0), c = std::sqrt(1.0 - s * s);
  const double w = f.kwb * s;  // normal velocity over V
  const double q = c * c + w * w;
  const double root = std::sqrt(q);
  const double se = w / root, ce = c / root;  // sine and cosine of a_eq
  // Panel alone to 90 deg: the circulatory lift CN_a1 sin cos up to the stall limit, plus the
  // cross-flow (or, supersonic, Busemann's higher-order) terms. Past 45 deg the circulatory
  // part falls with sin cos, so a panel broadside to the stream has the flat plate's 1.98.
  // The cross-flow pressure is uniform over the panel: its force acts at the planform's
  // centroid, where Missile DATCOM's equivalent-angle method puts a panel's non-linear normal
  // force (Exocet deck, exocet_leading_zero_format/for006.dat: 2.994 m and 4.671 m for the
  // wing and the tail at every Mach, their planform centroids to 1e-4).
  const double circulatory = std::min(m.cna1 * se * ce, m.circ_max);
  PanelLoad out;
  out.at_cp = std::copysign(q * (circulatory + m.k2 * se * se + m.k3 * se * se * se), sl);
  out.at_centroid = std::copysign(q * m.kv * se * se, sl);
  return out;
}

SemiEmpiricalAero::Loads SemiEmpiricalAero::loads(const MachState& s, double alpha_t, double dy,
                                                  double dz) const {
  // dy, dz: unit vector of the cross-flow velocity (v, w) in body axes; the body's normal
  // force opposes it: CN (toward -z) = dz * N, CY (toward +y) = -dy * N.
  Loads out;
  const double a = std::abs(alpha_t);
  const double sa = std::sin(a);
  auto add = [&](double n, double x) {  // force of magnitude n along -(dy, dz) at x
    out.cn += dz * n;
    out.cy -= dy * n;
    out.cn_x += dz * n * x;
    out.cy_x -= dy * n * x;
  };
  // Body potential terms of Jorgensen (NASA TR R-474, eq. 1): CN_a sin(2a) cos(a/2) / 2.
  for (const auto& c : body_components_)
    add(c.cn_alpha * 0.5 * std::sin(2.0 * a) * std::cos(0.5 * a), c.x_cp);
  // Body cross-flow at the planform centroid (Jorgensen, NASA TR R-474, eq. 1), with the
  // cross-flow drag coefficient of the cross-flow Mach number and the separation.
  const double viscous =
      s.crossflow_k * crossflow_drag_coefficient(s.mach * sa, options_.crossflow) * sa * sa;
  add(viscous, body_.planform_centroid);
  out.body_viscous = viscous;
  // Fin panels: each sees the cross-flow component normal to it, reduced by the downwash of
  // the sets ahead, and carries the panel load of panel_load() at its equivalent angle of
  // attack; the body carries the lift K_B(W) / K_W(B) times the panel's over onto itself at
  // the same station (the equivalent-angle-of-attack method, Hemsch & Nielsen, J. Spacecraft
  // Rockets 20, 1983; at small angles K_W(B) + K_B(W) of NACA Report 1307).
  // Panel normal n_i = (cos phi_i, sin phi_i). Three or more evenly spaced fins are taken as
  // axisymmetric: their panels are summed in the pitch plane (the cross-flow toward -z with
  // the fins at their roll angles, the orientation Missile DATCOM's PHI = 0 runs use) and the
  // resulting force is turned into the actual cross-flow plane, without induced roll; one or
  // two fins are summed in the actual plane, side force and rolling moment included.
  for (std::size_t j = 0; j < sets_.size(); ++j) {
    const FinSetModel& f = sets_[j];
    const FinAtMach& m = s.fins[j];
    const bool axisymmetric = f.g.count >= 3;
    const double ey = axisymmetric ? 0.0 : dy, ez = axisymmetric ? 1.0 : dz;
    // Panel loads in the (ey, ez) frame: [0] at the centre of pressure, [1] at the centroid.
    double fn[2] = {0.0, 0.0}, fy[2] = {0.0, 0.0};
    double roll = 0.0, beyond = 0.0;
    const double carry = 1.0 + f.kbw / f.kwb;
    for (std::size_t i = 0; i < f.cos_phi.size(); ++i) {
      const double cn = ey * f.cos_phi[i] + ez * f.sin_phi[i];
      const double sl = sa * cn * (1.0 - m.eps);  // sine of the panel's own angle
      const PanelLoad on_panel = panel_load(f, m, sl);
      const double panel[2] = {on_panel.at_cp * carry, on_panel.at_centroid * carry};
      for (int k = 0; k < 2; ++k) {
        // Force -n_i * panel: CN = -F_z = sin(phi) panel, CY = F_y = -cos(phi) panel.
        fn[k] += f.sin_phi[i] * panel[k];
        fy[k] -= f.cos_phi[i] * panel[k];
      }
      // Rolling moment of the panel's own load at its spanwise centre, -y_cp F / l (a load
      // lifting a starboard panel rolls to port); the carried-over lift acts on the axis.
      roll -= f.y_cp * (on_panel.at_cp + on_panel.at_centroid) / diameter_;
      // Beyond the small-angle value (K_W(B) + K_B(W)) CN_a1 sin(a).
      beyond += (f.sin_phi[i] * ez - f.cos_phi[i] * ey) *
                (panel[0] + panel[1] - (f.kwb + f.kbw) * m.cna1 * sl);
    }
    const double x[2] = {m.x_cp, m.x_area};
    for (int k = 0; k < 2; ++k) {
      if (axisymmetric) {
        add(fn[k], x[k]);  // along -(dy, dz)
      } else {
        out.cn += fn[k];
        out.cy += fy[k];
        out.cn_x += fn[k] * x[k];
        out.cy_x += fy[k] * x[k];
      }
    }
    if (!axisymmetric) out.cll += roll;
    out.fin_nonlinear += beyond;
  }
  return out;
}

std::vector<NormalForceComponent> SemiEmpiricalAero::components(double mach) const {
  std::vector<NormalForceComponent> out = body_components_;
  const MachState s = mach_state(mach);
  for (std::size_t j = 0; j < sets_.size(); ++j) {
    const FinSetModel& f = sets_[j];
    // CN_a of a set = (N/2) CN_a1 for N >= 3 evenly spaced fins (the sum of sin^2 over the
    // fins' roll angles), reduced by the downwash of the sets ahead.
    double sum_sin2 = 0.0;
    for (double sp : f.sin_phi) sum_sin2 += sp * sp;
    const double set = sum_sin2 * s.fins[j].cna1 * (1.0 - s.fins[j].eps);
    const std::string prefix = sets_.size() > 1 ? f.g.name + ": " : std::string();
    if (options_.interference == Interference::classical_barrowman) {
      out.push_back(
          {prefix + "fins with body interference 1 + r/(s+r)", set * f.kwb, s.fins[j].x_cp});
    } else {
      out.push_back({prefix + "fins in presence of the body K_W(B)", set * f.kwb, s.fins[j].x_cp});
      // The carried-over lift acts over the root chord; slender-body theory puts it at the
      // fins' own chordwise centre of pressure (NACA Report 1307, "subsonic speeds").
      out.push_back(
          {prefix + "body lift carried over from the fins K_B(W)", set * f.kbw, s.fins[j].x_cp});
    }
  }
  return out;
}

double SemiEmpiricalAero::cn_alpha(double mach) const {
  double sum = 0.0;
  for (const auto& c : components(mach)) sum += c.cn_alpha;
  return sum;
}

NormalForceAtAlpha SemiEmpiricalAero::normal_force(double alpha, double mach) const {
  const MachState s = mach_state(mach);
  NormalForceAtAlpha r;
  const double a = std::abs(alpha);
  if (a < 1e-9) {
    double cna = 0.0, mom = 0.0;
    for (const auto& c : components(mach)) {
      cna += c.cn_alpha;
      mom += c.cn_alpha * c.x_cp;
    }
    r.x_cp = mom / cna;
    return r;
  }
  // In the plane of the first fin set's roll angle (pitch plane for roll angle 0).
  const Loads l = loads(s, a, 0.0, 1.0);
  r.cn = alpha < 0.0 ? -l.cn : l.cn;
  r.x_cp = l.cn_x / l.cn;
  r.body_viscous = l.body_viscous;
  r.fin_nonlinear = l.fin_nonlinear;
  return r;
}

double SemiEmpiricalAero::x_cp(double alpha, double mach) const {
  return normal_force(alpha, mach).x_cp;
}

double SemiEmpiricalAero::skin_friction(double reynolds, double mach, double length) const {
  // Turbulent flat plate with a roughness limit (OpenRocket technical documentation sec.
  // 3.4.1, eqs. 3.79-3.81, after Barrowman's TIR-33): 1 / (1.50 ln Re - 5.6)^2 with the
  // compressibility factor (1 - 0.1 M^2) below Mach 0.9 and (1 + 0.15 M^2)^-0.58 above 1.1,
  // blended linearly between so that the coefficient has no step at Mach 1; roughness-limited
  // 0.032 (eps/L)^0.2 / (1 + 0.18 M^2). The larger applies.
  if (reynolds < 1e4) return 1.48e-2;
  const double m2 = mach * mach;
  const double w = std::clamp((mach - 0.9) / 0.2, 0.0, 1.0);
  const double compress = (1.0 - w) * (1.0 - 0.1 * m2) + w * std::pow(1.0 + 0.15 * m2, -0.58);
  const double turbulent = 1.0 / std::pow(1.50 * std::log(reynolds) - 5.6, 2) * compress;
  const double rough =
      roughness_ > 0.0 ? 0.032 * std::pow(roughness_ / length, 0.2) / (1.0 + 0.18 * m2) : 0.0;
  return std::max(turbulent, rough);
}

DragBreakdown SemiEmpiricalAero::drag(double mach, bool power_on) const {
  const double m = clamp_mach(mach);
  const AirState air = Atmosphere(options_.temperature_offset).at(options_.site_altitude);
  const double speed = std::max(m, 0.01) * air.speed_of_sound;
  const double nu = air.viscosity / air.density;
  const double m2 = m * m;
  DragBreakdown d;
  d.reynolds = speed * body_.length / nu;
  // Body friction with Barrowman's fineness correction (1 + 1/(2 f_B)) on the wetted area
  // (OpenRocket technical documentation eq. 3.81).
  const double fineness = body_.length / diameter_;
  const double cf_body = skin_friction(d.reynolds, m, body_.length);
  d.body_friction = cf_body * (1.0 + 1.0 / (2.0 * fineness)) * body_.wetted_area / area_;
  // Nose pressure drag: 0.8 sin^2(phi) at Mach 0 (phi the joint angle, OpenRocket technical
  // documentation eq. 3.86), rising through the transonic range to the wave drag.
  d.nose_pressure = nose_pressure_drag(body_.nose, m);
  // Base drag on the base area. Subsonic: 0.12, the low-speed value of a blunt base behind
  // a cylindrical body (Hoerner, "Fluid-Dynamic Drag", 1965, ch. 3; the constant of
  // OpenRocket's eq. 3.94), held up to Mach 0.8: below the base flow's critical Mach number
  // the base pressure coefficient stays near its incompressible value (Missile DATCOM's run of
  // the Skyward rocket, tests/data/datcom/skyward_3fin_beta_alt_sweep, has its axial force
  // less the friction constant within 2 % from Mach 0.1 to 0.8); OpenRocket's + 0.13 M^2 is
  // not taken. Supersonic: 0.25 / M (OpenRocket technical documentation eq. 3.95). A cubic
  // matching values and slopes joins them over the base's drag rise from Mach 0.8 to 1.
  const double a_aft = kPi * body_.aft_radius * body_.aft_radius;
  auto base_on_base_area = [](double mm) {
    if (mm <= 0.8) return 0.12;
    if (mm >= 1.0) return 0.25 / mm;
    return hermite(mm, 0.8, 0.12, 0.0, 1.0, 0.25, -0.25);
  };
  const double a_nozzle = power_on ? 0.25 * kPi * std::pow(options_.nozzle_exit_diameter, 2) : 0.0;
  d.base = base_on_base_area(m) * std::max(a_aft - a_nozzle, 0.0) / area_;
  for (std::size_t j = 0; j < sets_.size(); ++j) {
    const FinGeometry& g = sets_[j].g;
    // Fin friction on both faces, thickness correction (1 + 2 t / c_mac) (same source).
    const double re_fin = speed * g.mac_length / nu;
    const double cf_fin = skin_friction(re_fin, m, g.mac_length);
    d.fin_friction +=
        cf_fin * (1.0 + 2.0 * g.thickness / g.mac_length) * 2.0 * g.count * g.area / area_;
    // Edge pressure drag on the frontal area N t s (OpenRocket technical documentation eqs.
    // 3.89-3.92, after Hoerner): a rounded leading edge (1 - M^2)^-0.417 - 1 below Mach 0.9,
    // 1 - 1.785 (M - 0.9) to Mach 1, 1.214 - 0.502/M^2 + 0.1095/M^4 above; a blunt one the
    // stagnation pressure 0.85 q_stag/q; both times cos^2 of the leading-edge sweep. A blunt
    // trailing edge has the two-dimensional base drag, a rounded one half of it.
    const double frontal = g.count * g.thickness * g.span / area_;
    const double cos2 = g.cos_leading_edge_sweep * g.cos_leading_edge_sweep;
    double le = 0.0;
    if (g.edges == FinEdges::square) {
      le = stagnation_drag(m);
    } else if (g.edges == FinEdges::rounded) {
      // Between Mach 0.9 and 1 the line joins the two formulas' values (OpenRocket's
      // 1 - 1.785 (M - 0.9) steps by 0.2 % at 0.9).
      const double at09 = std::pow(1.0 - 0.81, -0.417) - 1.0, at1 = 1.214 - 0.502 + 0.1095;
      le = m < 0.9   ? std::pow(1.0 - m2, -0.417) - 1.0
           : m < 1.0 ? at09 + (at1 - at09) * (m - 0.9) / 0.1
                     : 1.214 - 0.502 / m2 + 0.1095 / (m2 * m2);
    }
    d.fin_leading_edge += le * cos2 * frontal;
    const double te = g.edges == FinEdges::square    ? fin_base_drag(m)
                      : g.edges == FinEdges::rounded ? 0.5 * fin_base_drag(m)
                                                     : 0.0;
    d.fin_trailing_edge += te * frontal;
    // Airfoil sections: supersonic thickness (wave) drag of a biconvex section,
    // (16/3)(t/c)^2 / sqrt(M^2 - 1) on the planform of both faces' projection (Ackeret's
    // linear theory; Liepmann & Roshko, "Elements of Gasdynamics", 1957, sec. 8.7), faded in
    // from Mach 0.9 and held at its Mach 1.2 value below 1.2 where linear theory fails.
    if (g.edges == FinEdges::airfoil && g.thickness > 0.0) {
      const double tc = g.thickness / g.mac_length;
      const double beta = std::sqrt(std::max(m2 - 1.0, 1.44 - 1.0));
      d.fin_wave +=
          smoothstep(m, 0.9, 1.2) * (16.0 / 3.0) * tc * tc / beta * g.count * g.area / area_;
    }
  }
  // Rail guides. Buttons: short cylinders standing in the boundary layer, C_D 0.8 on their
  // frontal area h w (Hoerner 1965, ch. 8, "protuberances"), scaled with the stagnation
  // pressure through the transonic range; two of them. Lug: a tube along the body, its
  // frontal disc at max(1.3 - l/d, 1) times the stagnation pressure drag (OpenRocket
  // technical documentation sec. 3.4.3).
  if (guides_.kind == RailGuides::Kind::buttons) {
    d.guides = 2.0 * 0.8 * stagnation_drag(m) / 0.85 * guides_.height * guides_.width / area_;
  } else if (guides_.kind == RailGuides::Kind::lug) {
    const double l = std::abs(guides_.aft_position - guides_.fore_position);
    const double w = guides_.width;
    d.guides = std::max(1.3 - l / w, 1.0) * stagnation_drag(m) * 0.25 * kPi * w * w / area_;
  }
  d.total = d.body_friction + d.fin_friction + d.nose_pressure + d.base + d.fin_leading_edge +
            d.fin_trailing_edge + d.fin_wave + d.guides;
  return d;
}

DragCurve SemiEmpiricalAero::drag_curve() const {
  std::vector<double> mach, on, off;
  for (double m : default_mach_axis(kMaxMach)) {
    mach.push_back(m);
    on.push_back(drag(m, true).total);
    off.push_back(drag(m, false).total);
  }
  return DragCurve(mach, on, off);
}

DampingDerivatives SemiEmpiricalAero::damping(double mach, double x_ref) const {
  DampingDerivatives d;
  const double c = diameter_, S = area_;
  const double L = body_.length, a_b = kPi * body_.aft_radius * body_.aft_radius;
  // Body by slender-body theory (Munk; Nielsen, "Missile Aerodynamics", 1960, ch. 5): the
  // local cross-flow of a body pitching at q about x_ref is V alpha + q (x - x_ref), so
  // dN/dx = rho V^2 d/dx[A (alpha + q (x - x_ref)/V)]. Integrated over the body,
  // CN_q = 4 A_b (L - x_ref) / (S c) and
  // CLM_q = 4 (-A_b (L - x_ref)^2 + int A (x - x_ref) dx) / (S c^2): the lift of the pitching
  // cylinder (the A q / V term), missing from a lever-arm estimate, is kept.
  d.cn_q = 4.0 * a_b * (L - x_ref) / (S * c);
  d.clm_q =
      4.0 * (-a_b * (L - x_ref) * (L - x_ref) + volume_moment_ - x_ref * volume_) / (S * c * c);
  // Alpha-dot: the cross-flow acceleration V alpha-dot on the apparent mass rho A_a(x) per
  // unit length: CN_ad = 4 int A_a dx / (S c), CLM_ad = -4 int A_a (x - x_ref) dx / (S c^2).
  d.cn_alphadot = 4.0 * apparent_volume_ / (S * c);
  d.clm_alphadot = -4.0 * (apparent_moment_ - x_ref * apparent_volume_) / (S * c * c);
  const MachState s = mach_state(mach);
  for (std::size_t j = 0; j < sets_.size(); ++j) {
    const FinSetModel& f = sets_[j];
    const FinAtMach& m = s.fins[j];
    double sum_sin2 = 0.0;
    for (double sp : f.sin_phi) sum_sin2 += sp * sp;
    const double cna = sum_sin2 * m.cna1 * (f.kwb + f.kbw);  // undisturbed set slope
    // Fins: each set sees the local angle alpha + q (x_j - x_ref)/V less the downwash of the
    // forward sets, eps (alpha + q (x_k - x_ref)/V) (the lever-arm method of the tail
    // contributions to C_Lq and C_mq, Etkin & Reid, "Dynamics of Flight", 1996).
    const double arm = (m.x_cp - x_ref) - (m.eps_x - m.eps * x_ref);
    d.cn_q += 2.0 * cna * arm / c;
    d.clm_q -= 2.0 * cna * arm * (m.x_cp - x_ref) / (c * c);
    // Downwash lag: the wake reaches set j (x_j - x_k)/V after it left set k, so the aft set
    // sees eps alpha(t - l/V): CN_ad = 2 CN_a,j sum_k eps_k (x_j - x_k)/c (Etkin & Reid,
    // tail-lag term), CLM_ad = -CN_ad (x_j - x_ref)/c.
    const double lag = 2.0 * cna * (m.eps * m.x_cp - m.eps_x) / c;
    d.cn_alphadot += lag;
    d.clm_alphadot -= lag * (m.x_cp - x_ref) / c;
    // Roll damping by strip theory: a strip at radius y sees the angle p y / V; with the fin's
    // lift slope per unit area CN_a1 A_ref / A_f, CLL_p = -2 N CN_a1 int c(eta)(r + eta)^2
    // d eta / (A_f l^2) (Barrowman 1967, sec. 3.4; OpenRocket eq. 3.71).
    double integral = 0.0;
    constexpr int strips = 200;
    for (int i = 0; i < strips; ++i) {
      const double eta = (i + 0.5) * f.g.span / strips;
      const double y = f.r + eta;
      integral += f.g.chord(eta) * y * y * f.g.span / strips;
    }
    d.cll_p -= 2.0 * f.g.count * m.cna1 * integral / (f.g.area * c * c);
  }
  // Yaw plane by the rocket's axial symmetry: a yaw rate r is the pitch rate seen from the
  // side, CY_r = CN_q and CLN_r = CLM_q (with DATCOM's signs, CY to starboard, CLN nose right).
  d.cy_r = d.cn_q;
  d.cln_r = d.clm_q;
  return d;
}

double SemiEmpiricalAero::cll_delta(double mach, int set) const {
  // Roll forcing of canted fins: each fin's lift CN_a1 delta at its spanwise centre of
  // pressure r + y_MAC, C_l = N (r + y_MAC) CN_a1 delta / d (Barrowman 1967, roll forcing;
  // OpenRocket technical documentation eq. 3.69). Positive cant, positive roll rate.
  const MachState s = mach_state(mach);
  double sum = 0.0;
  for (std::size_t j = 0; j < sets_.size(); ++j) {
    if (set >= 0 && static_cast<std::size_t>(set) != j) continue;
    sum += sets_[j].g.count * sets_[j].y_cp * s.fins[j].cna1 / diameter_;
  }
  return sum;
}

double SemiEmpiricalAero::cll_cant(double mach) const {
  double sum = 0.0;
  for (std::size_t j = 0; j < sets_.size(); ++j)
    sum += cll_delta(mach, static_cast<int>(j)) * sets_[j].g.cant;
  return sum;
}

AeroTables SemiEmpiricalAero::tables(const AeroGrid& grid, double x_ref,
                                     const DragCurve* axial) const {
  const std::size_t na = grid.alpha.size(), nb = grid.beta.size(), nm = grid.mach.size();
  std::array<std::vector<double>, kCoefficientCount> v;
  for (auto& t : v) t.assign(na * nb * nm, 0.0);
  std::vector<double> ca_on(nm, 0.0);
  std::vector<MachSlopes> slopes(nm);
  const double c = diameter_;
  for (std::size_t i = 0; i < nm; ++i) {
    const double mach = grid.mach[i];
    const double cd_off = axial ? axial->cd(mach, false) : drag(mach, false).total;
    ca_on[i] = cd_off - (axial ? axial->cd(mach, true) : drag(mach, true).total);
    const DampingDerivatives damp = damping(mach, x_ref);
    const MachState s = mach_state(mach);
    double cna = 0.0, mom = 0.0;
    for (const auto& comp : components(mach)) {
      cna += comp.cn_alpha;
      mom += comp.cn_alpha * comp.x_cp;
    }
    slopes[i].cn_alpha = cna;
    slopes[i].clm_alpha = (cna * x_ref - mom) / c;
    slopes[i].cll_delta = cll_delta(mach);
    const double cll0 = cll_cant(mach);
    for (std::size_t j = 0; j < nb; ++j) {
      const double beta = grid.beta[j];
      for (std::size_t k = 0; k < na; ++k) {
        const double alpha = grid.alpha[k];
        const std::size_t at = (i * nb + j) * na + k;
        // Total angle of attack and the plane it lies in: the cross-flow direction in the
        // body y-z plane is (sin b, cos b sin a), of length sin(alpha_total).
        const double vy = std::sin(beta), wz = std::cos(beta) * std::sin(alpha);
        const double cross = std::hypot(vy, wz);
        const double alpha_t = std::acos(std::clamp(std::cos(alpha) * std::cos(beta), -1.0, 1.0));
        double cn = 0.0, cy = 0.0, clm = 0.0, cln = 0.0, cll = cll0;
        if (cross > 1e-12) {
          const Loads l = loads(s, alpha_t, vy / cross, wz / cross);
          cn = l.cn;
          cy = l.cy;
          clm = (cn * x_ref - l.cn_x) / c;
          cln = -(l.cy_x - cy * x_ref) / c;
          cll += l.cll;
        }
        // Axial force: the zero-lift drag, taken independent of alpha (skin friction and base
        // pressure act along the axis).
        v[kCA][at] = cd_off;
        v[kCN][at] = cn;
        v[kCY][at] = cy;
        v[kCLM][at] = clm;
        v[kCLN][at] = cln;
        v[kCLL][at] = cll;
        v[kCNq][at] = damp.cn_q;
        v[kCLMq][at] = damp.clm_q;
        v[kCNad][at] = damp.cn_alphadot;
        v[kCLMad][at] = damp.clm_alphadot;
        v[kCLLp][at] = damp.cll_p;
        v[kCYr][at] = damp.cy_r;
        v[kCLNr][at] = damp.cln_r;
        // Zero at these symmetries: CA_q (axial force is even in q), CY_p and CLN_p (no side
        // force from roll rate without Magnus terms), CLL_r (no roll from yaw rate).
      }
    }
  }
  AeroReference ref{area_, diameter_, diameter_, x_ref};
  return AeroTables(grid.alpha, grid.beta, grid.mach, std::move(v), ref, std::move(ca_on),
                    std::move(slopes));
}

StaticMarginModel::StaticMarginModel(const SemiEmpiricalAero& aero, const MassModel& mass)
    : diameter_(aero.diameter()), mass_(mass) {
  for (int i = 0; i <= 30; ++i) alpha_.push_back(deg_to_rad(i));
  for (int i = 0; i <= 80; ++i) mach_.push_back(0.05 * i);
  for (double m : mach_) {
    for (double a : alpha_) x_cp_.push_back(aero.x_cp(a, m));
  }
}

StaticMarginModel::StaticMarginModel(const AeroTables& t, double diameter, const MassModel& mass)
    : diameter_(diameter), mass_(mass) {
  for (int i = 0; i <= 30; ++i) alpha_.push_back(deg_to_rad(i));
  for (int i = 0; i <= 80; ++i) mach_.push_back(0.05 * i);
  const double c = t.reference().length, x_ref = t.reference().moment_reference;
  for (double m : mach_) {
    for (double a : alpha_) {
      const double aa = std::max(a, deg_to_rad(1.0));
      const CoefficientSet p = t.evaluate(aa, 0.0, m);
      double ratio = p[kCLM] / p[kCN];
      if (a < deg_to_rad(1.0)) {
        const CoefficientSet n = t.evaluate(-aa, 0.0, m);
        ratio = (p[kCLM] - n[kCLM]) / (p[kCN] - n[kCN]);
      }
      x_cp_.push_back(x_ref - c * ratio);
    }
  }
}

double StaticMarginModel::x_cp(double alpha, double mach) const {
  if (!(std::isfinite(alpha) && std::isfinite(mach))) return std::nan("");
  const double a = std::clamp(std::abs(alpha), alpha_.front(), alpha_.back());
  const double m = std::clamp(mach, mach_.front(), mach_.back());
  const double da = alpha_[1] - alpha_[0], dm = mach_[1] - mach_[0];
  const std::size_t i = std::min(static_cast<std::size_t>(m / dm), mach_.size() - 2);
  const std::size_t k = std::min(static_cast<std::size_t>(a / da), alpha_.size() - 2);
  const double wm = (m - mach_[i]) / dm, wa = (a - alpha_[k]) / da;
  const std::size_t na = alpha_.size();
  return (1 - wm) * ((1 - wa) * x_cp_[i * na + k] + wa * x_cp_[i * na + k + 1]) +
         wm * ((1 - wa) * x_cp_[(i + 1) * na + k] + wa * x_cp_[(i + 1) * na + k + 1]);
}

}  // namespace caliber
