#pragma once
// caliber's semi-empirical aerodynamics of a finned rocket (its replacement for Missile
// DATCOM) from Mach 0 to kMaxMach and angles of attack to 30 deg and beyond: normal force and
// centre of pressure by components (nose, transitions, body cross-flow, each fin set with its
// interference at the panels' equivalent angle of attack, non-linear panel lift and stall, and
// the downwash of forward sets), the zero-lift drag
// build-up with transonic and supersonic terms, damping derivatives, fin cant and roll, and
// the 17 coefficient tables. Sources are cited at each formula in aero_model.cpp.
#include <string>
#include <utility>
#include <vector>

#include "lib/aero/aero_tables.hpp"
#include "lib/aero/drag.hpp"
#include "lib/aero/geometry.hpp"
#include "lib/mass/mass_model.hpp"

namespace caliber {

/// One component's share of the normal-force slope at alpha -> 0.
struct NormalForceComponent {
  std::string name;
  double cn_alpha;  ///< [1/rad] on the reference area
  double x_cp;      ///< [m] aft of the nose tip
};

/// Normal force and its centre at one total angle of attack, split into the linear
/// (potential) part and the non-linear parts.
struct NormalForceAtAlpha {
  double cn = 0.0;             ///< whole rocket
  double x_cp = 0.0;           ///< [m] aft of the nose tip
  double body_viscous = 0.0;   ///< body cross-flow (Jorgensen's viscous term)
  double fin_nonlinear = 0.0;  ///< fin panels beyond their linear lift
};

/// Zero-lift drag coefficient by component, on the reference area.
struct DragBreakdown {
  double body_friction = 0.0;
  double fin_friction = 0.0;
  double nose_pressure = 0.0;  ///< subsonic fore-body pressure drag and supersonic wave drag
  double base = 0.0;
  double fin_leading_edge = 0.0;
  double fin_trailing_edge = 0.0;
  double fin_wave = 0.0;  ///< supersonic thickness drag of airfoil-section fins
  double guides = 0.0;    ///< rail buttons or launch lug
  double total = 0.0;
  double reynolds = 0.0;  ///< on the body length
};

/// Damping derivatives about a moment reference, per radian of the non-dimensional rates
/// (q c/2V, alpha-dot c/2V, p l/2V, r l/2V), c = l = body diameter.
struct DampingDerivatives {
  double cn_q = 0.0, clm_q = 0.0;
  double cn_alphadot = 0.0, clm_alphadot = 0.0;
  double cll_p = 0.0;
  double cy_r = 0.0, cln_r = 0.0;
};

/// Slender-body fin-body interference factors (Pitts, Nielsen & Kaattari, NACA Report 1307,
/// 1957, eqs. 22 and 23): lift of the fins in presence of the body, K_W(B), and lift carried
/// over onto the body, K_B(W), relative to the fins alone, as functions of
/// tau = body radius / (body radius + exposed span).
std::pair<double, double> slender_body_interference(double tau);

/// Pressure drag of a nose on its base area at a Mach number: 0.8 sin^2(phi) at Mach 0,
/// filled in as a M^b + C(0) up to the shape's measured transonic value (fineness-3 free-flight
/// data of NASA TR R-100 extrapolated to the nose's fineness), the method of OpenRocket; cones
/// and ogives take the cone of the same fineness beyond Mach 1.
double nose_pressure_drag(const NoseGeometry& nose, double mach);

/// Busemann's coefficients of the supersonic pressure coefficient C_p = K1 eta + K2 eta^2 +
/// K3 eta^3 of a surface inclined at eta (Mach > 1).
struct BusemannCoefficients {
  double k1, k2, k3;
};
BusemannCoefficients busemann_coefficients(double mach);

/// How the boundary layer separates in the body's cross-flow.
enum class CrossflowSeparation {
  turbulent,  ///< from a turbulent boundary layer, as the friction model assumes (default)
  laminar,    ///< from a laminar boundary layer: subcritical cylinder values
};

/// Cross-flow drag coefficient of a circular cylinder at the cross-flow Mach number. Laminar
/// separation: subcritical cylinders (Gowen & Perkins, NACA TN 2960, 1953), 1.2 at low speed.
/// Turbulent: the transcritical cylinder, 0.7 (Roshko, J. Fluid Mech. 10, 1961), up to the
/// cylinder's critical Mach number 0.395, then rising to Gowen & Perkins' 2.1 at Mach 1 (no
/// Reynolds-number effect in their supersonic data), their curve above.
double crossflow_drag_coefficient(double crossflow_mach, CrossflowSeparation separation);

/// Jorgensen's finite-length factor eta of the body cross-flow at a fineness ratio
/// (NASA TR R-474, 1977, fig. 2, after Goldstein's cylinder data).
double crossflow_length_factor(double fineness);

/// Fin-body interference of the normal-force model.
enum class Interference {
  slender_body,         ///< K_W(B) + K_B(W), Pitts, Nielsen & Kaattari, NACA Report 1307
  classical_barrowman,  ///< 1 + r/(s + r), as OpenRocket
};

/// Options of the model.
struct AeroModelOptions {
  Interference interference = Interference::slender_body;
  MacIntegration mac = MacIntegration::exact;
  double site_altitude = 0.0;         ///< [m] where Reynolds numbers are taken
  double temperature_offset = 0.0;    ///< [K]
  double nozzle_exit_diameter = 0.0;  ///< [m]
  CrossflowSeparation crossflow = CrossflowSeparation::turbulent;
  /// Maximum lift coefficient of the fin sections: the panels' circulatory lift stops growing
  /// there (stall). Thin flat plates and thin symmetric sections at the Reynolds numbers of
  /// rocket fins (1e5 to 1e6) reach 0.8 to 1.1; 0.9 is the middle of that range.
  double fin_cl_max = 0.9;
};

class SemiEmpiricalAero {
 public:
  /// Highest Mach of the formulas; coefficients are held beyond it.
  static constexpr double kMaxMach = 4.0;

  /// The model of an airframe with any number of fin sets. Throws InputError for what it
  /// cannot model (no body, a fin set off the body).
  SemiEmpiricalAero(const Airframe& airframe, const AeroModelOptions& options);

  /// Normal-force slope components at alpha -> 0 and the given Mach (clamped to
  /// [0, kMaxMach]).
  std::vector<NormalForceComponent> components(double mach) const;
  double cn_alpha(double mach) const;  ///< [1/rad] whole rocket
  /// Normal force and its centre at a total angle of attack [rad] in the pitch plane (body
  /// x-z) with the fins at their roll angles (for three or more fins, any plane at small
  /// angles).
  NormalForceAtAlpha normal_force(double alpha, double mach) const;
  /// Normal-force coefficient at a total angle of attack [rad] (odd in alpha).
  double cn(double alpha, double mach) const { return normal_force(alpha, mach).cn; }
  /// [m] centre of pressure aft of the nose tip at a total angle of attack [rad].
  double x_cp(double alpha, double mach) const;
  /// Static margin [calibers] = (x_cp - x_cg) / d.
  double static_margin(double alpha, double mach, double x_cg) const {
    return (x_cp(alpha, mach) - x_cg) / diameter_;
  }

  /// Zero-lift drag at a Mach number, at the site altitude; power on = motor burning.
  DragBreakdown drag(double mach, bool power_on) const;
  /// C_D(Mach) from 0 to kMaxMach, power on and off.
  DragCurve drag_curve() const;
  DampingDerivatives damping(double mach, double x_ref) const;
  /// Rolling-moment coefficient per radian of cant of every fin of fin set `set` (of all sets
  /// when set < 0), on the reference area and diameter.
  double cll_delta(double mach, int set = -1) const;
  /// Rolling-moment coefficient of the fins' cant at a Mach number.
  double cll_cant(double mach) const;
  /// The 17 tables on a grid, moments about x_ref [m]. The axial force is the drag build-up,
  /// or `axial` when given (the configured C_D(Mach), so that 2DOF and 6DOF fly the same drag).
  AeroTables tables(const AeroGrid& grid, double x_ref, const DragCurve* axial = nullptr) const;

  const BodyGeometry& body() const { return body_; }
  /// The first fin set (the fins of a single-set rocket).
  const FinGeometry& fins() const { return sets_.at(0).g; }
  const std::vector<FinGeometry>& fin_sets() const { return fin_geometry_; }
  double reference_area() const { return area_; }
  double diameter() const { return diameter_; }

  /// [1/rad] one fin of set `set` alone (no interference) on the reference area.
  double fin_cn_alpha_single(double mach, std::size_t set = 0) const;
  /// Downwash gradient d(eps)/d(alpha) at fin set `set` from the sets ahead of it.
  double downwash_gradient(double mach, std::size_t set) const;

 private:
  struct FinSetModel {
    FinGeometry g;
    double r = 0.0;  // [m] body radius at the root mid-chord
    double tau = 0.0, kwb = 1.0, kbw = 0.0;
    double y_cp = 0.0;          // [m] spanwise centre of pressure from the body axis
    double count_factor = 1.0;  // fin-fin interference of more than four fins
    double semispan_from_axis = 0.0;
    std::vector<double> cos_phi, sin_phi;  // panel roll positions
  };
  // What the normal-force model needs at one Mach number.
  struct FinAtMach {
    double cna1 = 0.0;          // one panel alone, linear, on A_ref [1/rad]
    double kv = 0.0;            // cross-flow coefficient (subsonic, fading out through Mach 1)
    double circ_max = 0.0;      // stall: largest circulatory load of a panel, on A_ref
    double k2 = 0.0, k3 = 0.0;  // Busemann second- and third-order terms (fading in)
    double x_cp = 0.0;          // [m] of the circulatory (and supersonic pressure) load
    double x_area = 0.0;        // [m] planform centroid, where the cross-flow term acts
    double eps = 0.0;           // downwash gradient from the sets ahead
    double eps_x = 0.0;         // [m] sum of each forward set's share of eps times its x_cp
  };
  struct MachState {
    double mach = 0.0;
    double crossflow_k = 0.0;  // eta (A_plan / A_ref): times C_dc sin^2(alpha)
    std::vector<FinAtMach> fins;
  };
  struct Loads {  // coefficients on A_ref; moments about the nose tip, per reference length
    double cn = 0.0, cy = 0.0, cn_x = 0.0, cy_x = 0.0, cll = 0.0;
    double body_viscous = 0.0, fin_nonlinear = 0.0;
  };

  MachState mach_state(double mach) const;
  // Forces at total angle of attack alpha_t, cross-flow direction (cy, cz) (unit vector).
  Loads loads(const MachState& s, double alpha_t, double dir_y, double dir_z) const;
  double panel_cna(const FinSetModel& f, double m) const;
  // Normal force of one panel in presence of the body (on A_ref, without the carry-over),
  // at the sine `sl` of its own geometric angle of attack (signed): the part acting at the
  // panel's centre of pressure and the cross-flow part acting at its planform centroid.
  struct PanelLoad {
    double at_cp = 0.0, at_centroid = 0.0;
  };
  PanelLoad panel_load(const FinSetModel& f, const FinAtMach& m, double sl) const;
  double panel_x_cp(const FinSetModel& f, double m) const;
  double skin_friction(double reynolds, double mach, double length) const;

  BodyGeometry body_;
  std::vector<FinSetModel> sets_;
  std::vector<FinGeometry> fin_geometry_;
  RailGuides guides_;
  AeroModelOptions options_;
  double diameter_;
  double area_;
  double roughness_ = 0.0;                             // [m]
  std::vector<NormalForceComponent> body_components_;  // nose and transitions
  // Slender-body integrals along the body (Mach independent): volume and its first moment
  // about the nose tip [m^3, m^4]; the same for the apparent mass of the body with its fins.
  double volume_ = 0.0, volume_moment_ = 0.0;
  double apparent_volume_ = 0.0, apparent_moment_ = 0.0;
};

/// Centre of pressure over total angle of attack x Mach, tabulated once from the model so that
/// a flight can evaluate the static margin cheaply at every step, with the CG of the rocket's
/// mass model at the fraction of propellant burned.
class StaticMarginModel {
 public:
  StaticMarginModel() = default;
  StaticMarginModel(const SemiEmpiricalAero& aero, const MassModel& mass);
  /// From coefficient tables (e.g. imported from DATCOM): x_cp = x_ref - c CLM/CN at beta 0,
  /// with the slope ratio -CLM_a/CN_a below 1 degree where CLM/CN is ill-defined.
  StaticMarginModel(const AeroTables& tables, double diameter, const MassModel& mass);

  /// The same centre of pressure with another rocket's masses (a Monte Carlo sample's).
  void set_mass(const MassModel& mass) { mass_ = mass; }
  /// [m] centre of pressure aft of the nose tip at total angle of attack [rad] and Mach.
  double x_cp(double alpha, double mach) const;
  /// Static margin [cal] at total angle of attack [rad], Mach, fraction of propellant burned.
  double at(double alpha, double mach, double burned) const {
    return (x_cp(alpha, mach) - mass_.at(burned).cg) / diameter_;
  }
  bool empty() const { return x_cp_.empty(); }

 private:
  std::vector<double> alpha_, mach_, x_cp_;  // x_cp_[i_mach * n_alpha + i_alpha]
  double diameter_ = 1.0;
  MassModel mass_ =
      MassModel::linear({{1.0, 0.0, Eigen::Vector3d::Ones()}, {1.0, 0.0, Eigen::Vector3d::Ones()}});
};

}  // namespace caliber
