#include "app/commands.hpp"

#include <filesystem>
#include <iostream>

#include "app/mpi_support.hpp"
#include "lib/core/errors.hpp"
#include "lib/core/units.hpp"
#include "lib/io/config.hpp"
#include "lib/io/config_schema.hpp"
#include "sim/flight2d.hpp"
#include "sim/flight6d.hpp"
#include "studies/aero_study.hpp"
#include "studies/design_report.hpp"
#include "studies/design_study.hpp"
#include "studies/landing_output.hpp"
#include "studies/mc_study.hpp"
#include "studies/output.hpp"
#include "studies/response.hpp"
#include "studies/sweep.hpp"

namespace caliber::cli {
namespace {

std::vector<Override> overrides_of(const DesignOptions& d) {
  std::vector<Override> out;
  for (const std::string& s : d.sets) out.push_back(parse_override(s));
  return out;
}

ConfigSource source_of(const DesignOptions& d) {
  return d.config.empty() ? ConfigSource::example() : ConfigSource::file(d.config);
}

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

std::string fixed(double x, int decimals) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, x);
  return buf;
}

}  // namespace

int run_sim(const SimOptions& options) {
  std::vector<Override> overrides = overrides_of(options.design);
  if (!options.integrator.empty())
    overrides.push_back({"simulation.integrator", options.integrator});
  if (!options.model.empty()) overrides.push_back({"simulation.model", options.model});
  const Config config = source_of(options.design).load(overrides);
  const bool want_trajectory = !options.trajectory.empty() || !options.design.out.empty();
  const bool six = config.simulation.model == FlightModel::rigid_body_6dof;
  std::vector<OutputRow> rows;
  std::optional<DescentResult> descent;
  std::string notes;
  std::string model;
  Flight2DOutput flight2;
  Flight6DOutput flight6;
  if (six) {
    RigidBodyVehicle vehicle = RigidBodyVehicle::from_config(config);
    vehicle.damping = !options.no_damping;
    Flight6DOptions o = Flight6DOptions::from_config(config.simulation);
    o.record_trajectory = want_trajectory;
    flight6 = fly_6dof(vehicle, o);
    rows = flight6d_rows(flight6.result);
    descent = flight6.result.descent;
    notes = data_range_notes(flight6.result.above_atmosphere_data, flight6.result.above_wind_data);
    model = std::string("6DOF rigid body") + (options.no_damping ? " without damping" : "") + ", " +
            (config.aero.tables_file.empty() ? "semi-empirical tables"
                                             : "tables " + config.aero.tables_file);
  } else {
    if (options.no_damping) throw InputError("--no-damping applies to --model 6dof only");
    flight2 = fly_2dof(config, want_trajectory);
    rows = flight_rows(flight2.result);
    descent = flight2.descent;
    notes = data_range_notes(flight2.above_atmosphere_data, 0.0);
    model = "2DOF point mass";
  }
  const std::string title = "caliber sim: " + config.name + " (" + config.source + ")\n" +
                            "model: " + model + ", " + integrator_label(config) + "; motor " +
                            config.motor.name() + ", " + fixed(config.motor.total_impulse(), 1) +
                            " N s in " + fixed(config.motor.burn_time(), 2) + " s";
  const std::vector<std::pair<std::string, std::string>> info{{"name", config.name},
                                                              {"model", six ? "6dof" : "2dof"}};
  if (descent) {
    for (const OutputRow& r : descent_rows(*descent, config)) rows.push_back(r);
  }
  if (options.json) {
    std::cout << format_json(rows, info);
  } else {
    std::cout << format_table(title, rows) << notes;
  }
  auto write_trajectory = [&](const std::filesystem::path& file) {
    if (six) {
      write_trajectory6d_csv(file, flight6.trajectory);
    } else {
      write_trajectory_csv(file, flight2.trajectory);
    }
  };
  if (!options.trajectory.empty()) write_trajectory(options.trajectory);
  if (!options.design.out.empty()) {
    const std::filesystem::path dir(options.design.out);
    make_output_dir(dir);
    write_text_file(dir / "config.resolved.yaml", resolved_config_yaml(config));
    write_text_file(dir / "summary.json", format_json(rows, info));
    write_trajectory(dir / "trajectory.csv");
    std::string written = "summary.json,trajectory.csv,config.resolved.yaml";
    const std::vector<DescentSample>& track = six ? flight6.descent_track : flight2.descent_track;
    if (!track.empty()) {
      write_descent_csv(dir / "descent.csv", track);
      written += ",descent.csv";
    }
    if (config.site.latitude) {
      // The nominal flight on a map: the ascent and the descent in the launch frame.
      std::vector<Eigen::Vector3d> ascent;
      if (six) {
        for (const Trajectory6DSample& p : flight6.trajectory) ascent.push_back(p.position);
      } else {
        for (const TrajectorySample& p : flight2.trajectory) {
          ascent.push_back({p.downrange, 0.0, -p.altitude});
        }
      }
      write_kml(dir / "flight.kml", flight_kml_scene(config, ascent, track));
      written += ",flight.kml";
    }
    if (!options.json) std::cout << "wrote " << dir.string() << "/{" << written << "}\n";
  }
  return 0;
}

int run_optimize_command(const OptimizeOptions& options) {
  std::vector<Override> overrides = overrides_of(options.design);
  if (!options.objective.empty())
    overrides.push_back({"optimization.objective", options.objective});
  if (!options.solver.empty()) overrides.push_back({"optimization.solver", options.solver});
  const Config config = source_of(options.design).load(overrides);
  const std::string dir = options.design.out.empty() ? "caliber-out/optimize" : options.design.out;
  const OptimizeOutcome outcome =
      run_optimize_study(config, !options.no_verify, options.stats, dir);
  std::cout << outcome.text;
  return outcome.feasible ? 0 : 1;
}

int run_derive_command(const DeriveOptions& options) {
  const Config config = source_of(options.design).load(overrides_of(options.design));
  const std::string dir = options.design.out.empty() ? "caliber-out/derive" : options.design.out;
  std::cout << run_derive_study(config, options.impulse_points, options.mass_points, dir);
  return 0;
}

int run_mc_command(const McOptions& options) {
  const ConfigSource source = source_of(options.design);
  const std::vector<Override> overrides = overrides_of(options.design);
  const std::optional<std::string> study =
      options.study.empty() ? std::nullopt : std::optional<std::string>(options.study);
  McRunSettings settings;
  settings.samples = options.samples;
  settings.seed = options.seed;
  settings.threads = options.threads;
  settings.resume = options.resume;
  if (!options.model.empty()) {
    settings.model =
        options.model == "2dof" ? FlightModel::point_mass_2dof : FlightModel::rigid_body_6dof;
  }
  const std::string dir = options.design.out.empty() ? "caliber-out/mc" : options.design.out;
  if (options.replay) {
    if (*options.replay < 0) throw InputError("--replay: a sample index is >= 0");
    std::cout << replay_monte_carlo_sample(source, overrides, study, settings,
                                           static_cast<std::size_t>(*options.replay), dir);
    return 0;
  }
  MpiSession mpi;
  settings.rank = mpi.rank();
  settings.ranks = mpi.size();
  const std::string text = run_monte_carlo_study(
      source, overrides, study, settings, dir,
      mpi.size() > 1 ? std::function<std::vector<McSample>(std::vector<McSample>)>(
                           [&](std::vector<McSample> mine) { return mpi.gather(std::move(mine)); })
                     : nullptr);
  if (mpi.rank() == 0) std::cout << text;
  return 0;
}

int run_design_command(const DesignOptions& options, int threads) {
  const std::string dir = options.out.empty() ? "caliber-out/design" : options.out;
  std::cout << run_design_job(source_of(options), overrides_of(options), dir, threads).text;
  return 0;  // the report is written; its verdict says whether the design meets the requirements
}

int run_response_command(const DesignOptions& options) {
  const Config config = source_of(options).load(overrides_of(options));
  const std::string dir = options.out.empty() ? "caliber-out/response" : options.out;
  std::cout << run_response_study(config, dir);
  return 0;
}

int run_sweep_command(const SweepOptions& options) {
  const ConfigSource source = source_of(options.design);
  const std::vector<Override> overrides = overrides_of(options.design);
  const Config base = source.load(overrides);
  const SweepResult sweep =
      run_sweep(source, overrides, {options.param, options.from, options.to, options.steps});
  const std::filesystem::path dir(options.design.out.empty() ? "caliber-out/sweep"
                                                             : options.design.out);
  const auto files = write_sweep(sweep, dir);
  write_text_file(dir / "config.resolved.yaml", resolved_config_yaml(base));
  int failed = 0;
  std::cout << "caliber sweep: " << base.name << ", " << options.param << " from " << options.from
            << " to " << options.to << " in " << options.steps << " values (2DOF)\n";
  std::cout << "  " << options.param << (sweep.unit.empty() ? "" : " [" + sweep.unit + "]")
            << "   apogee [m]   max speed [m/s]   max Mach   rail exit [m/s]\n";
  for (const SweepPoint& p : sweep.points) {
    if (!p.error.empty()) {
      ++failed;
      std::cout << "  " << format_number(p.value) << "   failed: " << p.error << "\n";
      continue;
    }
    char line[160];
    std::snprintf(line, sizeof line, "  %-12.6g %12.1f %17.2f %10.3f %17.2f\n", p.value,
                  p.result.apogee, p.result.max_speed, p.result.max_mach, p.result.rail_exit_speed);
    std::cout << line;
  }
  std::cout << "wrote";
  for (const auto& f : files) std::cout << " " << f.string();
  std::cout << " " << (dir / "config.resolved.yaml").string() << "\n";
  if (failed > 0) {
    std::cout << failed << " of " << sweep.points.size() << " flights failed (reasons above)\n";
  }
  return failed == static_cast<int>(sweep.points.size()) ? 1 : 0;
}

int run_aero_command(const AeroOptions& options) {
  const Config config = source_of(options.design).load(overrides_of(options.design));
  const std::string dir = options.design.out.empty() ? "caliber-out/aero" : options.design.out;
  std::cout << run_aero_study(config, options.datcom, dir, options.compare);
  return 0;
}

int run_fins_command(const DesignOptions& options) {
  const std::string dir = options.out.empty() ? "caliber-out/fins" : options.out;
  std::cout << run_fin_sizing(source_of(options), overrides_of(options), dir).text;
  return 0;
}

int run_config_reference_command(const std::string& out) {
  const std::string text = config_reference_markdown();
  if (out.empty()) {
    std::cout << text;
  } else {
    write_text_file(out, text);
  }
  return 0;
}

}  // namespace caliber::cli
