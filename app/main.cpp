// caliber: sizes a sounding rocket's motor and fins and checks the design.
// A thin front end: parse the command line, call the library, map errors to exit codes
// (0 ok, 1 failed, 2 bad usage or input). An output that cannot be written (a file, or the
// standard output itself) is a failure: exit 1 with the file named.
#include <CLI/CLI.hpp>
#include <csignal>
#include <iostream>

#include "app/commands.hpp"
#include "app/import_command.hpp"
#include "app/motors_command.hpp"
#include "lib/core/errors.hpp"
#include "lib/io/config_schema.hpp"
#include "lib/io/output_file.hpp"

namespace {

constexpr int kExitFailed = 1;
constexpr int kExitUsage = 2;

// --units on the commands whose printed values follow it (their CSV and JSON files stay SI).
void add_units_option(CLI::App* cmd, caliber::cli::DesignOptions& d) {
  const auto& systems = caliber::unit_system_words();
  cmd->add_option("--units", d.units,
                  "units of the printed values and the report's tables: " + systems.joined() +
                      " (default: the design file's units, si)")
      ->check(CLI::IsMember(systems.word_list()));
}

void add_design_options(CLI::App* cmd, caliber::cli::DesignOptions& d, bool with_out = true) {
  cmd->add_option("CONFIG", d.config,
                  "design file (YAML); without one, the built-in example irec-3km is used");
  cmd->add_option("--set", d.sets,
                  "override a config value by its key path, units allowed: rail.elevation=85, "
                  "rocket.diameter='5 in', motor.file=M.eng (repeatable)")
      ->type_name("PATH=VALUE")
      ->expected(1)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  if (with_out) {
    cmd->add_option("--out", d.out, "directory for the outputs (also gets config.resolved.yaml)")
        ->type_name("DIR");
  }
}

int run(int argc, char** argv) {
  CLI::App app{
      "caliber: derive the motor and fin requirements of a sounding rocket and check "
      "the design.\nRun 'caliber COMMAND --help' for a command's options."};
  app.require_subcommand(1);
  app.set_version_flag("--version", "caliber 0.1.0");

  caliber::cli::DesignOptions design;
  int design_threads = 0;
  CLI::App* design_cmd = app.add_subcommand(
      "design",
      "the main job: derive requirements, optimize (2DOF), verify (6DOF), Monte Carlo, report");
  add_design_options(design_cmd, design);
  add_units_option(design_cmd, design);
  design_cmd
      ->add_option("--threads", design_threads,
                   "OpenMP threads of the Monte Carlo and the catalog search (default: all)")
      ->check(CLI::Range(0, 1024));
  int design_top = 0;
  design_cmd
      ->add_option("--top", design_top,
                   "choose the motor from the catalog (motor.catalog; the shipped one unless the "
                   "file names a folder) and check the best N with the 6DOF")
      ->check(CLI::Range(1, 100));

  caliber::cli::SimOptions sim;
  CLI::App* sim_cmd = app.add_subcommand("sim", "fly the design once and print the flight summary");
  add_design_options(sim_cmd, sim.design);
  add_units_option(sim_cmd, sim.design);
  sim_cmd->add_option("--trajectory", sim.trajectory, "write the trajectory as CSV")
      ->type_name("FILE.csv");
  sim_cmd->add_flag("--json", sim.json, "print the summary as JSON instead of a table");
  const auto& models = caliber::flight_model_words();
  const auto& integrators = caliber::integrator_words();
  sim_cmd->add_option("--model", sim.model, "flight model: " + models.joined())
      ->check(CLI::IsMember(models.word_list()));
  sim_cmd->add_option("--integrator", sim.integrator, "integrator: " + integrators.joined())
      ->check(CLI::IsMember(integrators.word_list()));
  sim_cmd->add_flag("--no-damping", sim.no_damping, "6DOF without the damping derivatives");

  caliber::cli::SweepOptions sweep;
  CLI::App* sweep_cmd = app.add_subcommand(
      "sweep", "one-at-a-time sensitivity of apogee, max speed, max Mach and rail-exit speed");
  add_design_options(sweep_cmd, sweep.design);
  add_units_option(sweep_cmd, sweep.design);
  sweep_cmd->add_option("--param", sweep.param, "config key path to vary, e.g. aerodynamics.cd")
      ->required();
  sweep_cmd->add_option("--from", sweep.from, "first value, unit allowed ('80 deg')")->required();
  sweep_cmd->add_option("--to", sweep.to, "last value, same unit")->required();
  sweep_cmd->add_option("--steps", sweep.steps, "number of values (>= 2)")
      ->check(CLI::Range(2, 100000));

  caliber::cli::AeroOptions aero;
  CLI::App* aero_cmd = app.add_subcommand(
      "aero",
      "build the 17 aerodynamic tables (or import Missile DATCOM output) and summarise them");
  add_design_options(aero_cmd, aero.design);
  aero_cmd->add_option("--from-datcom", aero.datcom, "read Missile DATCOM printed output instead")
      ->type_name("for006.dat");
  aero_cmd
      ->add_option("--compare-datcom", aero.compare,
                   "print the model side by side with Missile DATCOM's output for the same "
                   "geometry")
      ->type_name("for006.dat");

  caliber::cli::DesignOptions fins;
  CLI::App* fins_cmd = app.add_subcommand(
      "fins",
      "fin-sizing study: static margin over alpha x Mach, wind x rail-exit speed, fin size");
  add_design_options(fins_cmd, fins);
  add_units_option(fins_cmd, fins);

  caliber::cli::DesignOptions response;
  CLI::App* response_cmd = app.add_subcommand(
      "response", "aerodynamic response study: three free-flight cases with damping on and off");
  add_design_options(response_cmd, response);
  add_units_option(response_cmd, response);

  caliber::cli::OptimizeOptions optimize;
  CLI::App* optimize_cmd = app.add_subcommand(
      "optimize",
      "search total impulse, empty mass and fin size that meet the requirements (2DOF), "
      "then verify with the 6DOF");
  add_design_options(optimize_cmd, optimize.design);
  add_units_option(optimize_cmd, optimize.design);
  const auto& objectives = caliber::objective_words();
  const auto& solvers = caliber::solver_words();
  optimize_cmd->add_option("--objective", optimize.objective, "objective: " + objectives.joined())
      ->check(CLI::IsMember(objectives.word_list()));
  optimize_cmd->add_option("--solver", optimize.solver, "solver: " + solvers.joined())
      ->check(CLI::IsMember(solvers.word_list()));
  optimize_cmd->add_flag("--no-verify", optimize.no_verify, "skip the 6DOF verification loop");
  optimize_cmd->add_flag("--stats", optimize.stats, "print evaluation counts and wall time");
  optimize_cmd
      ->add_option("--top", optimize.top,
                   "choose the motor from the catalog (motor.catalog; the shipped one unless the "
                   "file names a folder) and check the best N with the 6DOF")
      ->check(CLI::Range(1, 100));

  caliber::cli::DeriveOptions derive;
  CLI::App* derive_cmd = app.add_subcommand(
      "derive",
      "requirement map over total impulse x empty mass and the empty-mass interval per impulse");
  add_design_options(derive_cmd, derive.design);
  add_units_option(derive_cmd, derive.design);
  derive_cmd->add_option("--impulse-points", derive.impulse_points, "grid points in impulse")
      ->check(CLI::Range(2, 200));
  derive_cmd->add_option("--mass-points", derive.mass_points, "grid points in empty mass")
      ->check(CLI::Range(2, 200));

  caliber::cli::McOptions mc;
  CLI::App* mc_cmd = app.add_subcommand(
      "mc", "Monte Carlo robustness check of the design under an uncertainty model");
  add_design_options(mc_cmd, mc.design);
  add_units_option(mc_cmd, mc.design);
  mc_cmd
      ->add_option("--study", mc.study,
                   "study file (YAML with a monte_carlo section; see studies/)")
      ->type_name("FILE");
  mc_cmd->add_option("-n,--samples", mc.samples, "number of samples")
      ->check(CLI::Range(1, 100000000));
  mc_cmd->add_option("--seed", mc.seed, "random seed (same seed, same numbers)")
      ->check(CLI::Range(0L, 2147483647L));
  mc_cmd->add_option("--threads", mc.threads, "OpenMP threads (default: all cores)")
      ->check(CLI::Range(0, 1024));
  mc_cmd->add_option("--model", mc.model, models.joined() + " (default: the study's)")
      ->check(CLI::IsMember(models.word_list()));
  mc_cmd->add_flag("--resume", mc.resume, "continue an interrupted run from DIR/samples.csv");
  mc_cmd->add_option("--replay", mc.replay, "rerun one sample alone and print its flight")
      ->type_name("INDEX");

  std::string reference_out;
  CLI::App* reference_cmd = app.add_subcommand(
      "config-reference",
      "print the design file's YAML reference (every key: type, unit, default, range, help), "
      "generated from the configuration schema");
  reference_cmd->add_option("--out", reference_out, "write it to FILE instead")->type_name("FILE");
  caliber::cli::MotorsOptions motors;
  CLI::App* motors_cmd = caliber::cli::add_motors_command(app, motors);
  caliber::cli::ImportOptions import_options;
  CLI::App* import_cmd = caliber::cli::add_import_command(app, import_options);

  if (argc > 1 && argv[1][0] != '-') {
    bool known = false;
    std::string names;
    for (const CLI::App* sub : app.get_subcommands({})) {
      known = known || sub->get_name() == argv[1];
      names += (names.empty() ? "" : ", ") + sub->get_name();
    }
    if (!known) {
      std::cerr << "caliber: unknown command '" << argv[1] << "' (commands: " << names
                << "; see caliber --help)\n";
      return kExitUsage;
    }
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);  // --help and --version print to the standard output
    return code == 0 ? 0 : kExitUsage;
  }

  try {
    if (*design_cmd) return caliber::cli::run_design_command(design, design_threads, design_top);
    if (*sim_cmd) return caliber::cli::run_sim(sim);
    if (*sweep_cmd) return caliber::cli::run_sweep_command(sweep);
    if (*aero_cmd) return caliber::cli::run_aero_command(aero);
    if (*fins_cmd) return caliber::cli::run_fins_command(fins);
    if (*response_cmd) return caliber::cli::run_response_command(response);
    if (*optimize_cmd) return caliber::cli::run_optimize_command(optimize);
    if (*derive_cmd) return caliber::cli::run_derive_command(derive);
    if (*mc_cmd) return caliber::cli::run_mc_command(mc);
    if (*reference_cmd) return caliber::cli::run_config_reference_command(reference_out);
    if (*motors_cmd) return caliber::cli::run_motors_command(motors);
    if (*import_cmd) return caliber::cli::run_import_command(import_options);
  } catch (const caliber::OutputError& e) {
    std::cerr << "caliber: " << e.what() << "\n";
    return kExitFailed;
  } catch (const caliber::InputError& e) {
    std::cerr << "caliber: " << e.what() << "\n";
    return kExitUsage;
  } catch (const caliber::SimulationError& e) {
    std::cerr << "caliber: the flight failed at t = " << e.time() << " s: " << e.what() << "\n";
    return kExitFailed;
  } catch (const std::exception& e) {
    std::cerr << "caliber: " << e.what() << "\n";
    return kExitFailed;
  }
  return kExitUsage;
}

}  // namespace

int main(int argc, char** argv) {
  // Beyond a file-size limit, a write then fails with EFBIG (reported with the file's name)
  // instead of the signal ending the process without a word.
  std::signal(SIGXFSZ, SIG_IGN);
  const int code = run(argc, argv);
  // Whatever is still buffered for the standard output must get there too.
  try {
    caliber::flush_stdout();
  } catch (const caliber::OutputError& e) {
    std::cerr << "caliber: " << e.what() << "\n";
    return kExitFailed;
  }
  return code;
}
