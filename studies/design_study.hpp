#pragma once
// The requirement-derivation and optimization commands: tables, files and plots.
#include <filesystem>
#include <string>

#include "lib/io/config.hpp"
#include "optimize/derive.hpp"
#include "optimize/diagnosis.hpp"
#include "optimize/solvers.hpp"
#include "optimize/verdict.hpp"

namespace caliber {

/// Result of `caliber optimize`: the exit code's feasibility, the printed text, and what the
/// design job's verdict needs (the design's 2DOF evaluation and its 6DOF check).
struct OptimizeOutcome {
  bool feasible = false;
  std::string text;
  DesignSolution solution;
  Diagnosis diagnosis;
  DesignEvaluation two;            ///< the design against the requirements as configured
  std::optional<SixDofCheck> six;  ///< with verification
  std::optional<Verdict> verdict;  ///< with verification (no Monte Carlo)
};

/// The requirement map over impulse x empty mass and the empty-mass interval per impulse.
std::string run_derive_study(const Config& config, int impulse_points, int mass_points,
                             const std::filesystem::path& dir);

/// Optimizes the design, reports it (design, flight, margins, active constraints, feasibility)
/// and writes design.yaml; with `verify`, runs the 6DOF verification loop.
OptimizeOutcome run_optimize_study(const Config& config, bool verify, bool stats,
                                   const std::filesystem::path& dir);

}  // namespace caliber
