#pragma once
// Rocket geometry derived once from the airframe: the nose profile and its integrals, the
// body (nose and its sections) and the fin planforms. Lengths in m, x measured aft of the nose
// tip.
#include <string>
#include <vector>

#include "lib/aero/airframe.hpp"

namespace caliber {

/// Radius of a nose shape at x in [0, length] (tip at 0, base radius `base_radius`).
/// Profiles: conical; tangent and secant ogive (circular arc through tip and base, radius
/// `parameter` times the tangent-ogive radius); ellipsoid; Haack series (von Karman C = 0,
/// LV-Haack C = 1/3); power series r = R (x/L)^n; parabolic series
/// r = R (2 x/L - K (x/L)^2) / (2 - K). Formulas as in Crowell, "The descriptive geometry of
/// nose cones" (1996).
double nose_radius(const Nose& nose, double base_radius, double x);

/// Integral properties of a nose, by composite Simpson integration of its profile.
struct NoseGeometry {
  NoseShape shape = NoseShape::ogive;
  double parameter = 0.0;          ///< the shape's parameter (Nose)
  double length = 0.0;             ///< [m]
  double base_radius = 0.0;        ///< [m]
  double volume = 0.0;             ///< [m^3]
  double planform_area = 0.0;      ///< [m^2] side-view area
  double planform_centroid = 0.0;  ///< [m] aft of the tip
  double wetted_area = 0.0;        ///< [m^2]
  double base_half_angle = 0.0;    ///< [rad] slope of the last 1 % of the profile at the joint
  std::vector<double> x, r;        ///< profile stations [m]
};

NoseGeometry make_nose_geometry(const Nose& nose);

/// One fin set's planform (trapezoid, clipped delta or ellipse) and its mean aerodynamic chord.
struct FinGeometry {
  FinShape shape = FinShape::trapezoidal;
  int count = 3;
  double root_chord = 0.0, tip_chord = 0.0, span = 0.0;  ///< [m]
  double sweep_length = 0.0;                             ///< [m] leading-edge offset of the tip
  double thickness = 0.0;                                ///< [m]
  double root_leading_edge = 0.0;                        ///< [m] aft of the nose tip
  double area = 0.0;                                     ///< [m^2] one fin's planform
  double mac_length = 0.0;                               ///< [m]
  double mac_lead = 0.0;       ///< [m] MAC leading edge aft of the root leading edge
  double mac_span = 0.0;       ///< [m] spanwise MAC station from the root
  double area_centroid = 0.0;  ///< [m] chordwise centroid of the planform aft of the root LE
  double cos_midchord_sweep = 1.0;
  double cos_leading_edge_sweep = 1.0;
  FinEdges edges = FinEdges::rounded;
  double cant = 0.0;        ///< [rad] (FinSet::cant)
  double roll_angle = 0.0;  ///< [rad] (FinSet::roll_angle)
  std::string name;

  /// [m] chord at the spanwise station y in [0, span] from the root.
  double chord(double y) const;
  /// [m] leading edge at y, aft of the root leading edge.
  double leading_edge(double y) const;
  /// Aspect ratio of the two panels joined at their roots, (2 s)^2 / (2 A).
  double aspect_ratio() const { return 2.0 * span * span / area; }
  /// [m] trailing edge of the whole set, aft of the nose tip.
  double aft_end() const;
};

/// How the mean aerodynamic chord is integrated: exactly, or as OpenRocket does it (48
/// equally weighted spanwise stations), to reproduce its classical numbers.
enum class MacIntegration { exact, openrocket_strips };

/// The planform of a fin set. Elliptical fins: chord c_r sqrt(1 - (y/s)^2), symmetric about
/// the mid-root-chord line (offset aft by sweep_length at the tip). Throws InputError for a
/// set that is not a planform (count < 1, non-positive chord or span, negative thickness).
FinGeometry make_fin_geometry(const FinSet& fins, MacIntegration mac);

/// The whole axisymmetric body: the nose and the sections aft of it.
struct BodyGeometry {
  NoseGeometry nose;
  std::vector<BodySection> sections;
  std::vector<double> section_start;  ///< [m] where each section begins
  double radius = 0.0;                ///< [m] reference (largest) radius
  double length = 0.0;                ///< [m] overall
  double aft_radius = 0.0;            ///< [m] radius at the aft end
  double planform_area = 0.0;         ///< [m^2] side-view area of the whole body
  double planform_centroid = 0.0;     ///< [m]
  double wetted_area = 0.0;           ///< [m^2]
  double volume = 0.0;                ///< [m^3]

  /// [m] body radius at x (0 outside the body).
  double radius_at(double x) const;
};

BodyGeometry make_body_geometry(const Airframe& airframe);

}  // namespace caliber
