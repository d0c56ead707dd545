#pragma once
// The design problem (docs/models.md, "The design problem"): choose the motor's total impulse,
// the empty mass and the fin size D so that the 2DOF apogee is on target, the static margin
// over the ascent stays in its band and the other requirements hold. A value type in the
// spirit of pagmo's problems: bounds, and a fitness function returning objective and
// constraints, in one of three formulations:
//  - optimize: the configured objective subject to every requirement;
//  - least violation (phase one): minimise the sum of the squared scaled violations over the
//    bounds alone (docs: "Least violation");
//  - relaxed: the optimize formulation with each requirement's limit moved by a given amount
//    (phase two, the objective among the least-violation designs), or with one requirement's
//    relaxation, or the CG-travel factor, itself the objective (the nearest feasible
//    relaxation of one requirement at a time; optimize/diagnosis.hpp).
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "lib/io/config.hpp"
#include "sim/ascent_margin.hpp"
#include "sim/flight_result.hpp"

namespace caliber {

/// A design: the three variables, SI, the what-if factor of the CG's travel (1 = the mass
/// model's; only the requirement derivation changes it) and the rail elevation (a variable when
/// optimization.elevation is given).
struct DesignPoint {
  double impulse = 0.0;     ///< [N s]
  double empty_mass = 0.0;  ///< [kg]
  double fin_size = 0.0;    ///< [m]
  double cg_travel_factor = 1.0;
  double elevation = 0.0;  ///< [rad] rail elevation; 0: the configuration's rail.elevation
};

/// What one design does.
struct DesignEvaluation {
  DesignPoint point;
  FlightResult flight;    ///< the 2DOF flight
  AscentMargins margins;  ///< the linear margin over the ascent (the band's)
  /// [cal] margin at rail exit at the design wind's angle of attack atan(w / V_rail exit),
  /// loaded CG (optimization.design_wind: the wind case reported at the design).
  double sm_design_wind = 0.0;
  double alpha_design_wind = 0.0;  ///< [rad]
  /// [cal] the same at requirements.min_launch_wind (NaN when it is not set).
  double sm_required_wind = 0.0;
  double thrust_to_weight = 0.0;  ///< average thrust over the lift-off weight
  double liftoff_mass = 0.0;      ///< [kg]
  double thrust = 0.0;            ///< [N] average
  double burn_time = 0.0;         ///< [s]
  double propellant_mass = 0.0;   ///< [kg]
  double cg_loaded = 0.0;         ///< [m] of the mass model (CG travel factor applied)
  double cg_empty = 0.0;          ///< [m]
  double fin_mass = 0.0;          ///< [kg] all fins of the set
  /// [kg] what the empty mass leaves for the parts that scale with it (the structure, or the
  /// ballast): negative where the design cannot be built (NaN: the masses are given values).
  /// Below a floor of 1e-9 of the nominal structure the flight is flown at the floor (the
  /// mass model needs a structure of positive mass).
  double structure_slack = 0.0;
};

/// One requirement of the design, read from requirements.* (and its preset).
struct Requirement {
  enum class Kind {
    apogee,                ///< on target, within +- tolerance
    margin_min,            ///< linear margin over the ascent >= min
    margin_max,            ///< <= max
    launch_wind,           ///< margin at rail exit at min_launch_wind's angle >= launch margin
    max_mach,              ///< max Mach <= limit
    min_rail_exit_speed,   ///< >= limit
    max_acceleration,      ///< <= limit
    min_thrust_to_weight,  ///< >= limit
    /// Physical, not a rule: the empty mass must hold the parts that do not scale with it
    /// (payload, equipment, fins, motor case; with a ballast adjustment every part), or the
    /// structure (ballast) would weigh less than nothing. Never relaxed.
    structure_mass,
  };
  enum class Sense { target, at_least, at_most };
  Kind kind = Kind::apogee;
  Sense sense = Sense::target;
  std::string name;    ///< "static margin over the ascent"
  double limit = 0.0;  ///< SI, calibers or a ratio; the target for Sense::target
  /// One unit of scaled violation: the apogee tolerance, 1 cal for the margins, the limit
  /// itself for the rest (relative).
  double scale = 1.0;
  std::string unit;       ///< "m", "cal", "m/s", "m/s^2", ""
  bool physical = false;  ///< a limit of the model, not of the rules (structure_mass)
  /// What limit and value are (dimensionless for calibers and ratios: `unit` says which).
  Quantity quantity = Quantity::dimensionless;
  double wind = 0.0;  ///< [m/s] launch_wind: the cross wind of its name

  /// The quantity measured on a design.
  double value(const DesignEvaluation& e) const;
  /// Scaled constraint: (limit - v)/scale for at_least, (v - limit)/scale for at_most,
  /// (v - target)/scale for the target (an equality of the optimizer: it aims at the centre).
  double scaled(const DesignEvaluation& e) const;
  /// Whether a value meets it: the target's band is +- scale. `slack` in scaled units.
  bool met(double v, double slack = 1e-6) const;
  /// "static margin over the ascent >= 1 cal", "apogee 3000 +- 100 m".
  std::string text() const { return text(Display()); }
  /// The same in a unit system's units ("apogee 9842.5 +- 328.1 ft").
  std::string text(const Display& display) const;
  /// `unit` in a unit system ("ft", "cal").
  std::string shown_unit(const Display& display) const;
};

/// The requirements of a configuration in a fixed order: apogee, margin_min, margin_max (if
/// set), launch_wind (if min_launch_wind is set), max_mach, then the optional limits, then the
/// physical structure_mass row when the masses come from parts.
std::vector<Requirement> design_requirements(const Config& config);

/// One constraint of the NLP in g(z) <= 0 (or h(z) = 0) form, with its meaning.
struct ConstraintInfo {
  std::string name;  ///< e.g. "static margin over the ascent >= 1 cal"
  bool equality = false;
};

enum class Formulation { optimize, least_violation };

/// How the problem is posed (see the file comment).
struct ProblemOptions {
  Formulation formulation = Formulation::optimize;
  /// Per requirement (design_requirements order), how far its limit moves, in scaled units
  /// (>= 0; empty: none). A moved apogee target becomes the band |h| <= relaxation.
  std::vector<double> relaxation;
  /// A requirement whose relaxation r >= 0 is an extra variable and the objective (min r).
  int relax_requirement = -1;
  /// The CG-travel factor k in [0, 1] is an extra variable and the objective (max k).
  bool maximize_cg_travel_factor = false;
  /// Where the solvers start (default: the configuration's nominal design).
  std::optional<DesignPoint> start;
};

/// The design problem over the free variables scaled to [0, 1]. Extra variables follow the
/// design variables: the CG-travel factor (when maximised), the epigraph variable t of the
/// robust objective (maximise the smallest normalised margin), the relaxation r.
class DesignProblem {
 public:
  explicit DesignProblem(const Config& config, ProblemOptions options = {});

  /// Number of NLP variables.
  int dimension() const { return static_cast<int>(free_.size()) + extras(); }
  /// Design variables among them (the first ones), the CG-travel factor included.
  int free_variables() const { return static_cast<int>(free_.size()); }
  bool robust() const;
  const std::vector<ConstraintInfo>& constraints() const { return constraint_info_; }
  const std::vector<Requirement>& requirements() const { return requirements_; }
  const ProblemOptions& options() const { return options_; }
  /// Lower and upper bounds of the NLP variables.
  std::vector<double> lower() const;
  std::vector<double> upper() const;
  /// The start (options().start or the nominal design) in NLP variables, clamped to bounds;
  /// extra variables where the start's constraints hold (t, r from its flight).
  std::vector<double> start() const;

  DesignPoint point(const std::vector<double>& z) const;
  /// The NLP design variables of a point (extras not included), clamped to [0, 1].
  std::vector<double> scaled(const DesignPoint& p) const;
  DesignEvaluation evaluate(const DesignPoint& p) const;
  /// Scaled requirement rows of an evaluation (design_requirements order).
  std::vector<double> rows(const DesignEvaluation& e) const;

  /// f(z) and the constraint values c(z), in the order of constraints(). Throws
  /// SimulationError when the flight cannot be flown.
  double fitness(const std::vector<double>& z, std::vector<double>& c) const;
  /// The same with gradients: central differences on the smooth, event-interpolated flight
  /// outputs (step 1e-6 of the scaled variables); the extra variables enter linearly and are
  /// differentiated exactly. jac is row-major [constraint][variable].
  double fitness_gradient(const std::vector<double>& z, std::vector<double>& c,
                          std::vector<double>& grad, std::vector<double>& jac) const;

  /// The complete configuration of a design (what `caliber sim` and `caliber mc` take).
  Config design_config(const DesignPoint& p) const;

  /// Names of the variables the problem frees ("impulse", "empty_mass", "fin_size",
  /// "elevation", "cg_travel_factor").
  std::vector<std::string> free_names() const;
  /// Bounds [SI] of design variable i (0 impulse, 1 empty mass, 2 fin size, 3 CG factor,
  /// 4 rail elevation).
  double lower_bound(int i) const { return lo_[static_cast<std::size_t>(i)]; }
  double upper_bound(int i) const { return hi_[static_cast<std::size_t>(i)]; }
  /// Whether design variable i is free.
  bool is_free(int i) const;
  const Config& config() const { return config_; }
  /// What the problem changed in the configured bounds, in words (e.g. a fin-size bound
  /// lowered to the largest fins that fit on the body).
  const std::vector<std::string>& notes() const { return notes_; }
  /// Evaluations of the 2DOF so far (thread-compatible counter for reporting).
  long evaluations() const { return evaluations_; }

 private:
  struct Base {
    double objective = 0.0;    // the configured objective, scaled
    std::vector<double> rows;  // requirement rows, scaled
  };
  int extras() const;
  Base base(const std::vector<double>& z) const;
  double assemble(const std::vector<double>& z, const Base& b, std::vector<double>& c) const;
  double relaxation(std::size_t i) const;

  Config config_;
  ProblemOptions options_;
  std::vector<Requirement> requirements_;
  // indices 0 impulse, 1 mass, 2 fin size, 3 CG-travel factor, 4 rail elevation
  std::vector<int> free_;
  std::array<double, 5> lo_{}, hi_{}, nominal_{};
  double nominal_liftoff_mass_ = 0.0;  // [kg]
  double margin_mach_ = 0.0;           // highest Mach of the linear CP curve
  double structure_floor_ = 0.0;       // [kg] see DesignEvaluation::structure_slack
  std::vector<ConstraintInfo> constraint_info_;
  std::vector<int> robust_rows_;  // requirements whose margins the robust objective maximises
  std::vector<std::string> notes_;
  mutable long evaluations_ = 0;
};

/// Weight of the fin-size tie-break in the optimize objectives: with a constant C_D and a fixed
/// empty-mass target, the fins change neither the flight nor the objective, so a band wider
/// than the margin's spread leaves D undetermined (solvers would disagree); the smallest fins
/// win such ties at a cost of 1e-4 of the objective per unit of the scaled fin size.
constexpr double kFinTieBreak = 1e-4;

}  // namespace caliber
