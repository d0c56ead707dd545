#pragma once
// The requirement-derivation and optimization commands. Each study is computed into a result
// struct; the printed text, the CSV files and the gnuplot script are rendered from it.
#include <filesystem>
#include <string>
#include <vector>

#include "lib/io/config.hpp"
#include "optimize/derive.hpp"
#include "optimize/design_problem.hpp"
#include "optimize/solvers.hpp"

namespace caliber {

/// One impulse of the requirement map: the motor the design would have and the empty masses
/// that keep the apogee in the band.
struct ImpulseRequirement {
  double impulse = 0.0;     ///< [N s]
  double thrust = 0.0;      ///< [N] average thrust of the motor of this impulse
  double propellant = 0.0;  ///< [kg]
  MassInterval interval;
};

/// The requirement map and the empty-mass interval per impulse.
struct DeriveStudy {
  std::string design;
  RequirementsConfig requirements;
  double fin_size = 0.0;  ///< [m] the map's (nominal) fin size
  bool constant_thrust = true;
  std::string motor_name;
  double burn_time = 0.0;  ///< [s] the design's
  RequirementMap map;
  std::vector<ImpulseRequirement> impulses;
};

/// Flies the map. The motor of each impulse is the one the design problem builds (constant
/// thrust keeps its burn time, a curve with scaling thrust keeps its burn time, with scaling
/// time its thrust), so the printed thrust is the thrust that was flown.
DeriveStudy compute_derive_study(const Config& config, int impulse_points, int mass_points);
std::string format_derive_text(const DeriveStudy& study);
/// requirement_map.csv: impulse x empty mass blocks (a blank line between impulses).
std::string requirement_map_csv(const DeriveStudy& study);
/// mass_intervals.csv: per impulse, the motor and the empty-mass interval.
std::string mass_intervals_csv(const DeriveStudy& study);
std::string derive_gnuplot_script(const DeriveStudy& study);

/// Computes the map, writes requirement_map.csv, mass_intervals.csv, the resolved
/// configuration and the plot to `dir`, and returns the printed text.
std::string run_derive_study(const Config& config, int impulse_points, int mass_points,
                             const std::filesystem::path& dir);

/// One requirement checked at the design.
struct RequirementCheck {
  std::string requirement;
  double value = 0.0, limit = 0.0;
  std::string unit;
  bool upper = false;      ///< value <= limit
  double tolerance = 0.0;  ///< the band of an equality; the activity threshold otherwise
  bool equality = false;   ///< |value - limit| <= tolerance
  double margin = 0.0;     ///< > 0 inside the requirement, in `unit`
  bool ok = false;
  bool active = false;     ///< an inequality at its limit
  std::string limit_text;  ///< ">= 1.000", "3000.0 +- 100.0"
};

/// An optimized design and what it does.
struct OptimizeStudy {
  std::string design_name;
  OptimizationConfig optimization;
  RequirementsConfig requirements;  ///< as asked
  SolverResult solution;
  bool least_violation = false;  ///< infeasible: re-solved for the robust centre
  std::vector<std::string> free_names;
  DesignEvaluation evaluation;
  Config design;  ///< the design as a complete configuration
  std::vector<RequirementCheck> checks;
  bool feasible = false;
  std::vector<std::string> at_bounds;  ///< "impulse at its lower bound", ...
  bool verify = false;
  std::vector<VerificationStep> history;  ///< the 6DOF verification loop
};

/// Optimizes the design; with `verify`, runs the 6DOF verification loop on a feasible design.
OptimizeStudy compute_optimize_study(const Config& config, bool verify);
/// The printed report (design, flight, margins, active constraints, feasibility).
std::string format_optimize_text(const OptimizeStudy& study, bool stats);

/// Result of `caliber optimize` for the caller's exit code.
struct OptimizeOutcome {
  bool feasible = false;
  std::string text;
  OptimizeStudy study;  ///< what the text was rendered from
};

/// Optimizes the design, reports it and writes design.yaml and the resolved configuration.
OptimizeOutcome run_optimize_study(const Config& config, bool verify, bool stats,
                                   const std::filesystem::path& dir);

}  // namespace caliber
