#include "app/commands.hpp"

#include <filesystem>

#include "app/mpi_support.hpp"
#include "lib/core/errors.hpp"
#include "lib/io/config.hpp"
#include "lib/io/config_schema.hpp"
#include "lib/io/output_file.hpp"
#include "studies/aero_study.hpp"
#include "studies/catalog_study.hpp"
#include "studies/design_report.hpp"
#include "studies/design_study.hpp"
#include "studies/landing_output.hpp"
#include "studies/mc_study.hpp"
#include "studies/output.hpp"
#include "studies/response.hpp"
#include "studies/sim_study.hpp"
#include "studies/sweep.hpp"

namespace caliber::cli {
namespace {

std::vector<Override> overrides_of(const DesignOptions& d) {
  std::vector<Override> out;
  for (const std::string& s : d.sets) out.push_back(parse_override(s));
  if (!d.units.empty()) out.push_back({"units", d.units});
  return out;
}

ConfigSource source_of(const DesignOptions& d) {
  return d.config.empty() ? ConfigSource::example() : ConfigSource::file(d.config);
}

}  // namespace

int run_sim(const SimOptions& options) {
  std::vector<Override> overrides = overrides_of(options.design);
  if (!options.integrator.empty())
    overrides.push_back({"simulation.integrator", options.integrator});
  if (!options.model.empty()) overrides.push_back({"simulation.model", options.model});
  const Config config = source_of(options.design).load(overrides);
  const bool want_trajectory = !options.trajectory.empty() || !options.design.out.empty();
  const SimStudy study = compute_sim_study(config, options.no_damping, want_trajectory);
  write_stdout(options.json ? sim_summary_json(study)
                            : format_sim_text(study, Display(config.units)));
  if (!options.trajectory.empty()) write_text_file(options.trajectory, sim_trajectory_csv(study));
  if (!options.design.out.empty()) {
    const std::filesystem::path dir(options.design.out);
    make_output_dir(dir);
    write_text_file(dir / "config.resolved.yaml", resolved_config_yaml(config));
    write_text_file(dir / "summary.json", sim_summary_json(study));
    write_text_file(dir / "trajectory.csv", sim_trajectory_csv(study));
    std::string written = "summary.json,trajectory.csv,config.resolved.yaml";
    if (!study.descent_track.empty()) {
      write_text_file(dir / "descent.csv", descent_csv(study.descent_track));
      written += ",descent.csv";
    }
    if (config.site.latitude) {
      // The nominal flight on a map: the ascent and the descent in the launch frame.
      write_text_file(
          dir / "flight.kml",
          kml_document(flight_kml_scene(config, sim_ascent_path(study), study.descent_track)));
      written += ",flight.kml";
    }
    if (!options.json) write_stdout("wrote " + dir.string() + "/{" + written + "}\n");
  }
  return 0;
}

int run_optimize_command(const OptimizeOptions& options) {
  std::vector<Override> overrides = overrides_of(options.design);
  if (!options.objective.empty())
    overrides.push_back({"optimization.objective", options.objective});
  if (!options.solver.empty()) overrides.push_back({"optimization.solver", options.solver});
  if (options.top > 0) overrides.push_back({"motor.catalog.top", std::to_string(options.top)});
  Config config = source_of(options.design).load(overrides);
  const std::string dir = options.design.out.empty() ? "caliber-out/optimize" : options.design.out;
  std::string selection;
  if (config.motor_spec.catalog) {
    const CatalogStudy catalog = run_catalog_study(config, 0, dir);
    selection = format_catalog_text(catalog, Display(config.units)) + "wrote " + dir +
                "/catalog_ranking.csv\n\n";
    if (!catalog.best()) {
      write_stdout(selection);
      return 1;
    }
    config = with_catalog_motor(config, catalog.best()->motor);
  }
  const OptimizeOutcome outcome =
      run_optimize_study(config, !options.no_verify, options.stats, dir);
  write_stdout(selection + outcome.text);
  return outcome.feasible ? 0 : 1;
}

int run_derive_command(const DeriveOptions& options) {
  const Config config = source_of(options.design).load(overrides_of(options.design));
  const std::string dir = options.design.out.empty() ? "caliber-out/derive" : options.design.out;
  write_stdout(run_derive_study(config, options.impulse_points, options.mass_points, dir));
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
    write_stdout(replay_monte_carlo_sample(source, overrides, study, settings,
                                           static_cast<std::size_t>(*options.replay), dir));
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
  if (mpi.rank() == 0) write_stdout(text);
  return 0;
}

int run_design_command(const DesignOptions& options, int threads, int top) {
  const std::string dir = options.out.empty() ? "caliber-out/design" : options.out;
  std::vector<Override> overrides = overrides_of(options);
  if (top > 0) overrides.push_back({"motor.catalog.top", std::to_string(top)});
  write_stdout(run_design_job(source_of(options), overrides, dir, threads).text);
  return 0;  // the report is written; its verdict says whether the design meets the requirements
}

int run_response_command(const DesignOptions& options) {
  const Config config = source_of(options).load(overrides_of(options));
  const std::string dir = options.out.empty() ? "caliber-out/response" : options.out;
  write_stdout(run_response_study(config, dir));
  return 0;
}

int run_sweep_command(const SweepOptions& options) {
  const ConfigSource source = source_of(options.design);
  const std::vector<Override> overrides = overrides_of(options.design);
  const Config base = source.load(overrides);
  const SweepSpec spec{options.param, options.from, options.to, options.steps};
  const SweepResult sweep = run_sweep(source, overrides, spec);
  const std::filesystem::path dir(options.design.out.empty() ? "caliber-out/sweep"
                                                             : options.design.out);
  const auto files = write_sweep(sweep, dir);
  write_text_file(dir / "config.resolved.yaml", resolved_config_yaml(base));
  std::string text = format_sweep_text(sweep, spec, base.name, Display(base.units)) + "wrote";
  // Appended piece by piece: GCC 12 warns falsely (-Wrestrict) on " " + std::string.
  for (const auto& f : files) text.append(" ").append(f.string());
  text.append(" ").append((dir / "config.resolved.yaml").string()).append("\n");
  std::size_t failed = 0;
  for (const SweepPoint& p : sweep.points) failed += p.error.empty() ? 0 : 1;
  if (failed > 0) {
    text += std::to_string(failed) + " of " + std::to_string(sweep.points.size()) +
            " flights failed (reasons above)\n";
  }
  write_stdout(text);
  return failed == sweep.points.size() ? 1 : 0;
}

int run_aero_command(const AeroOptions& options) {
  const Config config = source_of(options.design).load(overrides_of(options.design));
  const std::string dir = options.design.out.empty() ? "caliber-out/aero" : options.design.out;
  write_stdout(run_aero_study(config, options.datcom, dir, options.compare));
  return 0;
}

int run_fins_command(const DesignOptions& options) {
  const std::string dir = options.out.empty() ? "caliber-out/fins" : options.out;
  write_stdout(run_fin_sizing(source_of(options), overrides_of(options), dir).text);
  return 0;
}

int run_config_reference_command(const std::string& out) {
  const std::string text = config_reference_markdown();
  if (out.empty()) {
    write_stdout(text);
  } else {
    write_text_file(out, text);
  }
  return 0;
}

}  // namespace caliber::cli
