#pragma once
// Thin adapters from the design problem to NLopt (SLSQP, COBYLA, multi-start SLSQP) and Ipopt
// (TNLP, limited-memory Hessian): variables already scaled to O(1) by the problem, evaluation
// counts, the solver's status in words, and exceptions carried out of the C callbacks.
#include <optional>
#include <string>
#include <vector>

#include "lib/io/config.hpp"
#include "optimize/design_problem.hpp"

namespace caliber {

struct SolverResult {
  std::vector<double> z;  ///< NLP variables at the end
  DesignPoint point;      ///< the design
  double objective = 0.0;
  std::vector<double> constraints;  ///< values at the end (<= 0 / = 0 when satisfied)
  std::string solver;               ///< e.g. "NLopt SLSQP"
  std::string status;               ///< the solver's own status, in words
  bool solver_converged = false;    ///< the solver reports success
  long evaluations = 0;             ///< 2DOF flights flown
  int iterations = 0;               ///< solver calls of the fitness (with or without gradient)
  double seconds = 0.0;             ///< wall time
};

/// Solves the problem with the chosen back end from the problem's start point. An exception
/// inside a callback stops the solver and is rethrown here.
SolverResult solve_design(const DesignProblem& problem, SolverKind solver);

/// "NLopt SLSQP", "Ipopt (limited-memory BFGS)" ...
std::string solver_name(SolverKind solver);

/// The largest violation among a problem's constraints at their values c (|h| for equalities).
double worst_violation(const DesignProblem& problem, const std::vector<double>& c);

/// The design the requirements lead to.
struct DesignSolution {
  SolverResult result;           ///< the optimum, or the least-violation design (phase two)
  bool feasible = false;         ///< every requirement met by result.point (the apogee in its band)
  bool least_violation = false;  ///< no design met them: phases one and two were solved
  /// Phase one's scaled violation of each requirement (design_requirements order; 0 = met;
  /// the apogee's miss of its target) and their sum of squares.
  std::vector<double> violations;
  double violation = 0.0;
  std::optional<SolverResult> phase_one;  ///< when it was solved
  long evaluations = 0;                   ///< 2DOF flights of every phase
  double seconds = 0.0;
};

/// Optimizes; when the solver ends without meeting every requirement, solves the
/// least-violation problem: phase one minimises the sum of the squared scaled violations over
/// the bounds, phase two the objective among its minimisers (each requirement relaxed by its
/// phase-one violation). The same design comes out of every solver that converges.
DesignSolution solve_requirements(const Config& config, SolverKind solver,
                                  const ProblemOptions& options = {});

}  // namespace caliber
