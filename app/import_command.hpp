#pragma once
// caliber import: an OpenRocket design (.ork) as a caliber design file.
#include <string>

namespace CLI {
class App;
}

namespace caliber::cli {

struct ImportOptions {
  std::string ork;              ///< the .ork file
  std::string out;              ///< -o FILE.yaml; empty: the design on stdout
  bool sustainer_only = false;  ///< --sustainer-only: a multi-stage design's top stage alone
  std::string config_id;        ///< --config ID: the flight configuration (default: OpenRocket's)
  std::string motor;            ///< --motor FILE: the motor's thrust curve
};

/// Declares the `import` subcommand and its options on the front end.
CLI::App* add_import_command(CLI::App& app, ImportOptions& options);

/// Imports the design, prints the warnings on stderr, writes the design file. Returns 0;
/// a design that cannot be imported throws InputError (exit 2).
int run_import_command(const ImportOptions& options);

}  // namespace caliber::cli
