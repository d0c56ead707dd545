#pragma once
// The subcommands of the caliber front end. Each takes parsed options, loads the
// configuration once and calls the library; errors propagate as exceptions to run().
#include <optional>
#include <string>
#include <vector>

namespace caliber::cli {

/// Options every command that reads a design shares.
struct DesignOptions {
  std::string config;             ///< path, or empty for the built-in example
  std::vector<std::string> sets;  ///< --set path=value
  std::string out;                ///< --out DIR, or empty
  std::string units;              ///< --units si|imperial (overrides the file's units), or empty
};

struct SimOptions {
  DesignOptions design;
  std::string trajectory;  ///< --trajectory FILE.csv
  bool json = false;
  std::string integrator;   ///< overrides simulation.integrator when set
  std::string model;        ///< overrides simulation.model when set (2dof | 6dof)
  bool no_damping = false;  ///< 6DOF without the rate and alpha-dot derivatives
};

struct SweepOptions {
  DesignOptions design;
  std::string param;
  std::string from, to;
  int steps = 11;
};

struct AeroOptions {
  DesignOptions design;
  std::string datcom;   ///< --from-datcom for006.dat
  std::string compare;  ///< --compare-datcom for006.dat
};

struct OptimizeOptions {
  DesignOptions design;
  std::string objective, solver;
  bool no_verify = false, stats = false;
  int top = 0;  ///< --top N: choose from the motor catalog (0: as the design file says)
};

struct DeriveOptions {
  DesignOptions design;
  int impulse_points = 15, mass_points = 15;
};

struct McOptions {
  DesignOptions design;
  std::string study;
  std::optional<int> samples;
  std::optional<long> seed;
  int threads = 0;
  std::string model;
  bool resume = false;
  std::optional<long> replay;
};

int run_sim(const SimOptions& options);
int run_design_command(const DesignOptions& options, int threads, int top);
int run_mc_command(const McOptions& options);
int run_optimize_command(const OptimizeOptions& options);
int run_derive_command(const DeriveOptions& options);
int run_response_command(const DesignOptions& options);
int run_aero_command(const AeroOptions& options);
int run_fins_command(const DesignOptions& options);
int run_sweep_command(const SweepOptions& options);
/// Prints (or writes to `out`) the design file's reference generated from the schema.
int run_config_reference_command(const std::string& out);

}  // namespace caliber::cli
