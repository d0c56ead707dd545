#pragma once
// The verdict of the design loop (issue 11, item 5), computed, for the reports to render:
// "meets every requirement" only when the 2DOF optimum, the 6DOF check of the same design
// (the margin over the ascent, Mach, apogee and the other limits) and the requested Monte
// Carlo all pass; otherwise each failed check with its value, its limit and where it fails.
#include <optional>
#include <string>
#include <vector>

#include "optimize/design_problem.hpp"
#include "sim/flight6d.hpp"

namespace caliber {

/// One check of the verdict.
struct VerdictCheck {
  std::string stage;        ///< "2DOF optimum", "6DOF check", "Monte Carlo"
  std::string requirement;  ///< "static margin over the ascent >= 1 cal"
  double value = 0.0;       ///< what the stage measured, in `unit` (the verdict's Display)
  double limit = 0.0;
  std::string unit;  ///< "ft", "m/s", "cal", "%", ""
  bool pass = false;
  bool counted = true;  ///< false: reported for information, not a requirement
  std::string where;    ///< "at rail exit (t 0.48 s, Mach 0.07)", "" when it does not apply
};

/// What the Monte Carlo check contributes: samples flown and how many met every requirement.
struct MonteCarloOutcome {
  long samples = 0;
  long met = 0;                  ///< failed samples count as not met
  double low = 0.0, high = 0.0;  ///< 95 % Wilson interval of the probability
};

/// The linear margin over a 6DOF ascent, from its recorded trajectory (rail exit to apogee):
/// (x_CP(alpha -> 0, Mach) - x_CG(t)) / d with the centre of pressure of the vehicle's own
/// margin model (its tables when the design gives them). Invalid when nothing was recorded
/// off the rail.
AscentMargins six_dof_margins(const RigidBodyVehicle& vehicle,
                              const std::vector<Trajectory6DSample>& trajectory);

struct Verdict {
  std::vector<VerdictCheck> checks;
  bool six_dof_checked = false;  ///< a 6DOF flight of the design was flown (or failed)
  bool monte_carlo_checked = false;
  /// Every counted check passes, the 6DOF was flown and, when one was requested, the Monte
  /// Carlo too.
  bool meets_every_requirement = false;
  std::string summary;  ///< one sentence: the verdict, or the failed checks by name
  /// The failed checks, one line each: stage, requirement, value against limit, where.
  std::vector<std::string> failures() const;
  /// Adds a check run after the verdict was made (a chance constraint of the robust design)
  /// and concludes again: a failed counted check fails the verdict.
  void add(VerdictCheck check);
};

/// The 6DOF check of a design: its flight (or why it failed) and its linear margin.
struct SixDofCheck {
  std::string error;       ///< non-empty: the flight failed, in words
  Flight6DResult result;   ///< the flight to apogee
  AscentMargins margins;   ///< six_dof_margins of its trajectory
  double crosswind = 0.0;  ///< [m/s] the wind across the rail it flew
};

/// The verdict of a design from its 2DOF evaluation, the 6DOF check of the same design (none:
/// not flown) and the Monte Carlo outcome (none: not requested). Its text, values and limits
/// are in `display`'s units.
Verdict make_verdict(const DesignProblem& problem, const DesignEvaluation& two,
                     const std::optional<SixDofCheck>& six,
                     const std::optional<MonteCarloOutcome>& mc,
                     const Display& display = Display());

}  // namespace caliber
