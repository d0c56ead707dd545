#include "studies/sim_study.hpp"

#include "lib/core/errors.hpp"
#include "studies/landing_output.hpp"

namespace caliber {
namespace {

std::string integrator_label(const Config& c) {
  switch (c.simulation.integrator) {
    case Integrator::dopri:
      return "adaptive Dormand-Prince 5(4), tolerance " + format_number(c.simulation.tolerance);
    case Integrator::ab2:
      return "Adams-Bashforth 2, step " + format_number(c.simulation.step) + " s";
    case Integrator::rk4:
      break;
  }
  return "RK4, step " + format_number(c.simulation.step) + " s";
}

}  // namespace

SimStudy compute_sim_study(const Config& config, bool no_damping, bool record_trajectory) {
  SimStudy s;
  s.design = config.name;
  s.source = config.source;
  s.six_dof = config.simulation.model == FlightModel::rigid_body_6dof;
  std::string model;
  if (s.six_dof) {
    RigidBodyVehicle vehicle = RigidBodyVehicle::from_config(config);
    vehicle.damping = !no_damping;
    Flight6DOptions o = Flight6DOptions::from_config(config.simulation);
    o.record_trajectory = record_trajectory;
    Flight6DOutput flight = fly_6dof(vehicle, o);
    s.rows = flight6d_rows(flight.result);
    s.trajectory_6dof = std::move(flight.trajectory);
    s.descent = flight.result.descent;
    s.descent_track = std::move(flight.descent_track);
    s.notes = data_range_notes(flight.result.above_atmosphere_data, flight.result.above_wind_data,
                               Display(config.units));
    model = std::string("6DOF rigid body") + (no_damping ? " without damping" : "") + ", " +
            (config.aero.tables_file.empty() ? "semi-empirical tables"
                                             : "tables " + config.aero.tables_file);
  } else {
    if (no_damping) throw InputError("--no-damping applies to --model 6dof only");
    Flight2DOutput flight = fly_2dof(config, record_trajectory);
    s.rows = flight_rows(flight.result);
    s.trajectory_2dof = std::move(flight.trajectory);
    s.descent = flight.descent;
    s.descent_track = std::move(flight.descent_track);
    s.notes = data_range_notes(flight.above_atmosphere_data, 0.0, Display(config.units));
    model = "2DOF point mass";
  }
  if (s.descent) {
    for (const OutputRow& r : descent_rows(*s.descent, config)) s.rows.push_back(r);
  }
  s.description =
      "model: " + model + ", " + integrator_label(config) + "; motor " + config.motor.name() +
      ", " +
      Display(config.units).with_unit("%.1f", config.motor.total_impulse(), Quantity::impulse) +
      " in " + format_fixed("%.2f", config.motor.burn_time()) + " s";
  return s;
}

std::string format_sim_text(const SimStudy& s, const Display& display) {
  return format_table("caliber sim: " + s.design + " (" + s.source + ")\n" + s.description, s.rows,
                      display) +
         s.notes;
}

std::string sim_summary_json(const SimStudy& s) {
  return format_json(s.rows, {{"name", s.design}, {"model", s.six_dof ? "6dof" : "2dof"}});
}

std::string sim_trajectory_csv(const SimStudy& s) {
  return s.six_dof ? trajectory6d_csv(s.trajectory_6dof) : trajectory_csv(s.trajectory_2dof);
}

std::vector<Eigen::Vector3d> sim_ascent_path(const SimStudy& s) {
  std::vector<Eigen::Vector3d> path;
  if (s.six_dof) {
    for (const Trajectory6DSample& p : s.trajectory_6dof) path.push_back(p.position);
  } else {
    // The point mass flies in the vertical plane of the rail.
    for (const TrajectorySample& p : s.trajectory_2dof) {
      path.push_back({p.downrange, 0.0, -p.altitude});
    }
  }
  return path;
}

}  // namespace caliber
