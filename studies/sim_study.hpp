#pragma once
// `caliber sim`: one flight of the design, 2DOF or 6DOF, computed into a result struct and
// rendered as a table, JSON or a trajectory CSV; flown to landing, with its descent.
#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "lib/io/config.hpp"
#include "sim/flight2d.hpp"
#include "sim/flight6d.hpp"
#include "studies/output.hpp"

namespace caliber {

/// One flown design.
struct SimStudy {
  std::string design;       ///< the design's name
  std::string source;       ///< where it was read from
  bool six_dof = false;     ///< the rigid body (else the point mass)
  std::string description;  ///< model, integrator and motor in words (the table's title)
  std::vector<OutputRow> rows;
  std::vector<TrajectorySample> trajectory_2dof;    ///< when recorded (2DOF)
  std::vector<Trajectory6DSample> trajectory_6dof;  ///< when recorded (6DOF)
  std::optional<DescentResult> descent;             ///< simulation.to_landing
  std::vector<DescentSample> descent_track;         ///< when recorded, to landing
  std::string notes;  ///< where the flight went beyond its measured weather data (or empty)
};

/// Flies the configured model with the configured integrator; `no_damping` drops the 6DOF's
/// rate derivatives (InputError for the 2DOF). Throws SimulationError for a failed flight.
SimStudy compute_sim_study(const Config& config, bool no_damping, bool record_trajectory);
/// The summary table under its title.
std::string format_sim_text(const SimStudy& study, const Display& display = Display());
/// The summary as JSON: name, model ("2dof" or "6dof") and every row.
std::string sim_summary_json(const SimStudy& study);
/// The recorded trajectory as CSV (the 2DOF's or the 6DOF's columns).
std::string sim_trajectory_csv(const SimStudy& study);
/// The recorded ascent's points in the launch frame (m, z down), for a map.
std::vector<Eigen::Vector3d> sim_ascent_path(const SimStudy& study);

}  // namespace caliber
