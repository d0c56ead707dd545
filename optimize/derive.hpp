#pragma once
// Requirement derivation: the map of the 2DOF flight over total impulse x empty mass (with the
// fin sizes that meet the margin requirements at each point, and the margins with the fins
// re-sized), the exact interval of empty mass that keeps the apogee in the band for each
// impulse, and the 6DOF verification loop of an optimized design.
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "lib/core/progress.hpp"
#include "optimize/design_problem.hpp"
#include "optimize/diagnosis.hpp"
#include "optimize/solvers.hpp"
#include "optimize/verdict.hpp"

namespace caliber {

struct MapPoint {
  static constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  double impulse = 0.0, empty_mass = 0.0;  ///< [N s], [kg]
  /// At the nominal fin size.
  double apogee = kNaN, max_mach = kNaN, rail_exit_speed = kNaN;
  double margin_min = kNaN, margin_max = kNaN;  ///< [cal] over the ascent
  /// The fin sizes meeting the margin requirements here (fin_window), and the fins re-sized:
  /// the smallest that meet them, or, where none does, the size that splits the band's
  /// violations equally (the least-violation choice); the margins and apogee with them.
  FinWindow fins;
  double resized_fin_size = kNaN;                               ///< [m]
  double resized_margin_min = kNaN, resized_margin_max = kNaN;  ///< [cal]
  double resized_apogee = kNaN;                                 ///< [m]
  std::string error;  ///< why the flight failed, if it did
};

/// For one impulse, the empty masses whose apogee lies in the band (NaN bounds: none), with
/// the motor of that impulse (thrust and burn time as the configured scaling makes them).
struct MassInterval {
  double impulse = 0.0;                   ///< [N s]
  double thrust = 0.0;                    ///< [N] average
  double burn_time = 0.0;                 ///< [s]
  double propellant_mass = 0.0;           ///< [kg]
  double mass_min = NAN, mass_max = NAN;  ///< [kg]
  /// An edge that is the empty-mass bound, not the band's: the band goes on beyond it.
  bool min_clipped = false, max_clipped = false;
  std::string note;  ///< e.g. "the whole mass range overshoots"
};

struct RequirementMap {
  std::vector<double> impulses, masses;
  std::vector<MapPoint> grid;  ///< impulse-major: grid[i * masses.size() + j]
  std::vector<MassInterval> intervals;
};

/// Flies the grid (fin size at its nominal value, then re-sized per point when `fins` is set)
/// and root-solves the band edges apogee(m) = target -+ tolerance for each impulse (apogee
/// falls with mass). `progress` hears of each grid point and each impulse's interval flown
/// (impulse_points * (mass_points + 1) steps).
RequirementMap derive_requirements(const DesignProblem& problem, int impulse_points,
                                   int mass_points, bool fins = true,
                                   const ProgressFn& progress = {});

/// One pass of the verification loop.
struct VerificationStep {
  int iteration = 0;
  double target_2dof = 0.0;               ///< [m] apogee target given to the 2DOF optimizer
  double margin_min_2dof = 0.0;           ///< [cal] band given to the 2DOF optimizer
  std::optional<double> margin_max_2dof;  ///< [cal]
  double max_mach_2dof = 0.0;             ///< the 2DOF's Mach limit
  DesignSolution solution;
  double apogee_2dof = 0.0, apogee_6dof = NAN;  ///< [m]
};

/// The loop's outcome: its passes, and the 6DOF check of the last design.
struct Verification {
  std::vector<VerificationStep> steps;
  SixDofCheck six;  ///< the last design's 6DOF flight, margins over the ascent included
};

/// The 6DOF check of a design's configuration: dopri at 1e-7, trajectory every 0.05 s.
SixDofCheck check_with_6dof(const Config& design);

/// [cal] how far inside the band the verification loop aims a margin it corrects.
constexpr double kBandInset = 1e-3;
/// How far below the Mach limit the loop aims the 6DOF's Mach when it corrects it.
constexpr double kMachInset = 1e-4;

/// Optimizes with the 2DOF (solve_requirements: the least-violation design when nothing is
/// feasible), flies the design with the 6DOF and corrects the 2DOF's target by the 6DOF's
/// miss until the 6DOF apogee is within `tolerance` [m] of the requirement, and the band by
/// the 6DOF's margin differences until its margin over the ascent is in the band, and the
/// Mach limit by the 6DOF's excess over the 2DOF's Mach until the 6DOF keeps it (at most
/// `max_iterations`), or the 6DOF fails.
Verification verify_with_6dof(const Config& config, SolverKind solver, double tolerance = 5.0,
                              int max_iterations = 8);

}  // namespace caliber
