#pragma once
// Infeasibility as requirements for the subsystems (issue 11, item 4): what the static margin
// is made of at a design, the fin sizes that meet the margin requirements, the launch-wind
// limit, and, when no design meets every requirement, the nearest feasible relaxation of each
// binding requirement one at a time, computed by the same solvers (not guessed).
#include <limits>
#include <string>
#include <vector>

#include "optimize/design_problem.hpp"
#include "optimize/solvers.hpp"

namespace caliber {

/// The largest cross wind for which the margin at rail exit, at the wind's angle of attack
/// atan(w / V_rail exit) with the loaded CG, stays at or above requirements.launch_wind_margin
/// (the framework's Fig. 6 case).
struct LaunchWindLimit {
  enum class Kind {
    found,         ///< wind is the limit
    none,          ///< the margin is below the minimum even without wind: the limit is 0
    beyond_range,  ///< the margin holds to 30 deg (the end of the check): wind is a lower bound
  };
  Kind kind = Kind::found;
  double wind = 0.0;             ///< [m/s]
  double alpha = 0.0;            ///< [rad] the angle of attack at the limit
  double margin_required = 0.0;  ///< [cal]
};
LaunchWindLimit launch_wind_limit(const DesignProblem& problem, const DesignEvaluation& e);

/// What the margin over the ascent is made of, in calibers. The spread between the lowest and
/// the highest margin is exactly the CG's travel between those instants plus the centre of
/// pressure's shift with Mach between them; the wind case adds its angle-of-attack term at rail
/// exit.
struct MarginBudget {
  double band_min = 0.0;                                       ///< [cal] requirement
  double band_max = std::numeric_limits<double>::quiet_NaN();  ///< NaN: no upper limit
  double spread = 0.0;                                         ///< SM_max - SM_min over the ascent
  double cg_part = 0.0;            ///< (x_cg(at min) - x_cg(at max)) / d
  double mach_part = 0.0;          ///< (x_cp(at max) - x_cp(at min)) / d
  double cg_travel = 0.0;          ///< (x_cg loaded - x_cg empty) / d over the whole burn
  double cg_travel_length = 0.0;   ///< [m] the same in metres
  double design_wind = 0.0;        ///< [m/s] optimization.design_wind
  double alpha_design_wind = 0.0;  ///< [rad]
  double wind_part = 0.0;          ///< SM(rail exit, alpha 0) - SM(rail exit, design wind's alpha)
  LaunchWindLimit launch_wind;
};
MarginBudget margin_budget(const DesignProblem& problem, const DesignEvaluation& e);

/// The fin sizes D (clipped-delta D; trapezoidal: the span) that meet the margin requirements
/// (band over the ascent, and the launch wind when required) at a design's impulse and empty
/// mass, the apogee left to move. An edge that the fin-size bounds clip is the bound, flagged.
struct FinWindow {
  double lower = std::numeric_limits<double>::quiet_NaN();  ///< [m] smallest D that meets them
  double upper = std::numeric_limits<double>::quiet_NaN();  ///< [m] largest
  bool lower_clipped = false;  ///< the lower requirement holds already at the lower bound
  bool upper_clipped = false;  ///< the upper one holds still at the upper bound
  /// The edges each requirement sets, NaN where it sets none within the bounds; the window
  /// is empty when the lower requirement needs larger fins than the upper one allows.
  double needs_at_least = std::numeric_limits<double>::quiet_NaN();  ///< [m] lower limits
  double allows_at_most = std::numeric_limits<double>::quiet_NaN();  ///< [m] upper limit
  bool empty = true;
  std::string note;  ///< in words, when empty or clipped
};
FinWindow fin_window(const DesignProblem& problem, const DesignPoint& at);

/// The nearest feasible relaxation of one requirement alone (the others held).
struct Relaxation {
  std::string what;         ///< "upper limit of the static margin", "CG travel", "launch wind", ...
  std::string requirement;  ///< the requirement's text as configured
  double current = 0.0;     ///< the configured limit (for the CG travel: the design's travel)
  double needed = 0.0;      ///< the limit that relaxation needs
  std::string unit;
  bool suffices = false;  ///< relaxing it alone makes a design meet every other requirement
  DesignPoint design;     ///< that design
  std::string text;       ///< the finding in words, with the numbers
};

/// Why no design meets the requirements and what would make one: the budget and the fin
/// window at the least-violation design, and one relaxation per binding requirement, plus the
/// CG travel the structure must not exceed (when a margin requirement binds) and the extra
/// impulse (when the apogee does with the impulse at its upper bound).
struct Diagnosis {
  MarginBudget budget;
  FinWindow fins;
  std::vector<Relaxation> relaxations;  ///< empty for a feasible design
};
Diagnosis diagnose(const Config& config, const DesignSolution& solution, SolverKind solver);

}  // namespace caliber
