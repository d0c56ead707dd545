#pragma once
// The requirement-derivation and optimization commands. Each study is computed into a result
// struct; the printed text, the CSV files and the gnuplot script are rendered from it.
#include <algorithm>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "lib/io/config.hpp"
#include "optimize/derive.hpp"
#include "optimize/design_problem.hpp"
#include "optimize/diagnosis.hpp"
#include "optimize/robust.hpp"
#include "optimize/solvers.hpp"
#include "optimize/verdict.hpp"
#include "studies/mc_study.hpp"

namespace caliber {

/// One impulse of the requirement map: the motor the design would have and the empty masses
/// that keep the apogee in the band.
struct ImpulseRequirement {
  double impulse = 0.0;     ///< [N s]
  double thrust = 0.0;      ///< [N] average thrust of the motor of this impulse
  double burn_time = 0.0;   ///< [s]
  double propellant = 0.0;  ///< [kg]
  MassInterval interval;
};

/// The requirement map, the empty-mass interval per impulse and the fin-size window per point.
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
DeriveStudy compute_derive_study(const Config& config, int impulse_points, int mass_points,
                                 const ProgressFn& progress = {});
std::string format_derive_text(const DeriveStudy& study, const Display& display = Display());
/// requirement_map.csv: impulse x empty mass blocks (a blank line between impulses), with the
/// margins over the ascent, the fin-size window and the margins with the fins re-sized.
std::string requirement_map_csv(const DeriveStudy& study);
/// mass_intervals.csv: per impulse, the motor and the empty-mass interval (edges that are the
/// bound flagged).
std::string mass_intervals_csv(const DeriveStudy& study);
/// A design to mark on the requirement map: its total impulse [N s] and empty mass [kg].
struct MapMark {
  double impulse = 0.0, empty_mass = 0.0;
  std::string label;
};
/// derive.gp: the apogee's contours, each labelled with its level, the band in bold, and the
/// marks (the chosen design) as points with their labels.
std::string derive_gnuplot_script(const DeriveStudy& study, const std::vector<MapMark>& marks = {});

/// Computes the map, writes requirement_map.csv, mass_intervals.csv, the resolved
/// configuration and the plot (with the marks) to `dir`, and returns the printed text.
/// Progress goes to `progress`, or with none to a line of its own on a terminal.
std::string run_derive_study(const Config& config, int impulse_points, int mass_points,
                             const std::filesystem::path& dir,
                             const std::vector<MapMark>& marks = {},
                             const ProgressFn& progress = {});

/// One design of the max-probability comparison: its variables and its probabilities in the loop
/// (the common 2DOF samples) and in the fresh Monte Carlo (another seed, the 6DOF).
struct RobustDesignSide {
  DesignPoint point;
  ProbabilityEstimate in_loop;
  McSummary fresh;
  /// The fresh run's successful apogees counted in the comparison's common bins
  /// (RobustComparison::apogee_lo, apogee_hi; the report's histograms); fresh.failed counts the
  /// others.
  std::vector<long> apogee_bins;
  long binned = 0;  ///< their sum
  /// The in-loop P(all) lies outside the fresh run's Wilson interval.
  bool disagrees = false;
  /// [m above the site] the apogee of the design's nominal 2DOF flight (no uncertainty; the
  /// optimizer's, DesignProblem::evaluate): where the design aims. NaN when it cannot fly.
  double nominal_apogee = NAN;
};

/// The max-probability objective (issue 15): the nominal optimum (min-impulse, every
/// requirement met at the nominal point) and the robust design side by side.
struct RobustComparison {
  RobustDesignSide nominal, robust;
  RobustSolution solution;  ///< max-probability's search
  /// Chance constraints (optimization.chance_constraints): their search instead, and the levels.
  bool chance = false;
  Objective objective = Objective::max_probability;  ///< chance constraints: what they minimise
  ChanceSolution chance_solution;
  std::vector<ChanceConstraint> levels;
  /// A level bounds P(all requirements together): then every graded requirement is bounded by
  /// it and none stays a nominal constraint.
  bool all_bounded() const {
    return std::any_of(levels.begin(), levels.end(), [&](const ChanceConstraint& k) {
      return k.index >= requirement_names.size();
    });
  }
  /// optimization.refine: 6dof: the narrowest stage again on 6DOF samples; the robust side is
  /// then its design.
  std::optional<Refinement6dof> refinement;
  MonteCarloConfig refine_study;  ///< its samples (6DOF, refine_samples, the in-loop seed)
  MonteCarloConfig loop_study;    ///< the in-loop study (2DOF, optimization.samples)
  MonteCarloConfig fresh_study;   ///< the re-check (6DOF, monte_carlo.samples, seed + 1)
  /// The uncertainty model's origin, for the text: "the monte_carlo section", or the
  /// framework's study when the design file has none.
  std::string study_source = "the monte_carlo section";
  std::vector<std::string> requirement_names;          ///< McRequirements order
  double apogee_target = 0.0, apogee_tolerance = 0.0;  ///< [m] the band: centre, half width
  /// [m] how far the robust design's nominal apogee lies above the band's centre (the "aim
  /// off-centre" lever: with impulse free, max-probability chooses it).
  double aim_offset() const { return robust.nominal_apogee - apogee_target; }
  std::vector<std::string> free_names;
  /// [m above the site] the common bins of the fresh apogees: kApogeeBins of equal width from
  /// the lowest apogee of either run (or the band's low edge) to the highest (or its top edge).
  static constexpr int kApogeeBins = 40;
  double apogee_lo = 0.0, apogee_hi = 0.0;
  double seconds = 0.0;  ///< [s] the search and both re-checks
  /// Whether the rail elevation is one of the variables (optimization.elevation).
  bool elevation_free() const {
    return std::find(free_names.begin(), free_names.end(), "elevation") != free_names.end();
  }
};

/// The comparison of the max-probability objective from the nominal optimum `nominal`: the
/// search, then both designs re-checked by a fresh 6DOF Monte Carlo of the monte_carlo section
/// with seed + 1 and its sample count.
RobustComparison compute_robust_comparison(const Config& config, const DesignPoint& nominal,
                                           int threads);
/// The verdict of one chance constraint: every check must agree.
struct ChanceVerdict {
  std::string name;  ///< the requirement's ("all requirements together")
  double level = 0.0;
  long met = 0, samples = 0;  ///< in the loop, the count at the narrowest width
  Probability fresh;          ///< the fresh 6DOF Monte Carlo
  bool loop_met = false;      ///< met / samples >= level
  bool fresh_met = false;     ///< the fresh Wilson interval lies wholly at or above the level
  bool fresh_missed = false;  ///< the fresh estimate is below the level
  std::string text() const;
  /// The verdict's check of this level: it passes only when met in the loop and by the whole
  /// fresh interval ("not shown" fails too); its value is the fresh estimate in %.
  VerdictCheck check() const;
};
std::vector<ChanceVerdict> chance_verdicts(const RobustComparison& comparison);

/// The side-by-side table and the fidelity note.
std::string format_robust_text(const RobustComparison& comparison,
                               const Display& display = Display());
/// robust.json: both designs' variables and probabilities with their Wilson intervals.
std::string robust_json(const RobustComparison& comparison);

/// The report's overlaid apogee histograms of the two fresh 6DOF Monte Carlos in their common
/// bins (failed samples excluded and counted in the legend), the requirement band as two
/// vertical lines. An SVG document.
std::string robust_apogee_histogram_svg(const RobustComparison& comparison,
                                        const RequirementsConfig& requirements);

/// An optimized design and what it does.
struct OptimizeStudy {
  std::string design_name;
  OptimizationConfig optimization;
  RequirementsConfig requirements;  ///< as asked
  std::vector<Requirement> checks;  ///< design_requirements as asked
  DesignSolution solution;          ///< the optimum, or the least-violation design
  std::vector<std::string> free_names;
  /// The design in the problem the last pass solved (the 6DOF-corrected target and band).
  DesignEvaluation evaluation;
  DesignEvaluation two;   ///< the same design against the requirements as asked
  Config design;          ///< the design as a complete configuration (requirements as asked)
  Diagnosis diagnosis;    ///< margin budget, fin window, launch wind; relaxations if infeasible
  bool feasible = false;  ///< the 2DOF design meets every requirement as asked
  std::vector<std::string> at_bounds;  ///< "impulse at its lower bound", ...
  bool verify = false;
  Verification verification;       ///< the 6DOF loop's passes and its last design's check
  std::optional<Verdict> verdict;  ///< with verification: 2DOF and 6DOF (no Monte Carlo)
  /// objective max-probability: the fields above describe the nominal optimum (solved with
  /// min-impulse) except `design`, the robust design; this compares the two.
  std::optional<RobustComparison> robust;
  Config nominal_design;  ///< with max-probability: the nominal optimum's configuration
};

/// Optimizes the design (the least-violation design when nothing is feasible); with `verify`,
/// runs the 6DOF verification loop and gives the verdict of the 2DOF and 6DOF checks.
/// With optimization.objective max-probability, the nominal optimum is solved with min-impulse
/// and the robust design searched from it (compute_robust_comparison) on `threads` threads.
/// The configuration a probabilistic objective (max-probability, chance constraints) flies: the
/// design itself when its monte_carlo section varies something; else the design with the
/// framework's "everything" study about it (studies/design_report.hpp), as `caliber mc` flies
/// then. `source` says which, for the text ("the monte_carlo section", ...).
Config with_uncertainty_model(const Config& design, std::string& source);

OptimizeStudy compute_optimize_study(const Config& config, bool verify, int threads = 0);
/// The printed report (design, flight, margin budget, requirements, diagnosis, verification).
/// The printed result, values in `display`'s units (the verdict's in the units it was made in).
std::string format_optimize_text(const OptimizeStudy& study, bool stats,
                                 const Display& display = Display());

/// Result of `caliber optimize`: the exit code's feasibility, the printed text, and the study
/// (the design job's verdict needs its 2DOF evaluation and 6DOF check).
struct OptimizeOutcome {
  bool feasible = false;
  std::string text;
  OptimizeStudy study;  ///< what the text was rendered from
};

/// Optimizes the design, reports it and writes design.yaml and the resolved configuration.
/// With max-probability, design.yaml is the robust design; nominal_design.yaml and robust.json
/// are written beside it.
OptimizeOutcome run_optimize_study(const Config& config, bool verify, bool stats,
                                   const std::filesystem::path& dir, int threads = 0);

}  // namespace caliber
