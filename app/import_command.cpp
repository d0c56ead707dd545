#include "app/import_command.hpp"

#include <CLI/CLI.hpp>
#include <filesystem>
#include <iostream>
#include <sstream>

#include "lib/core/numbers.hpp"
#include "lib/io/ork_import.hpp"
#include "lib/io/output_file.hpp"
#include "studies/output.hpp"

namespace caliber::cli {

CLI::App* add_import_command(CLI::App& app, ImportOptions& o) {
  CLI::App* cmd = app.add_subcommand(
      "import",
      "turn an OpenRocket design (.ork) into a caliber design file: airframe, masses, motor, "
      "recovery");
  cmd->add_option("ORK", o.ork, "the OpenRocket design file")->required();
  cmd->add_option("-o,--out", o.out, "the design file to write (default: print it)")
      ->type_name("FILE.yaml");
  cmd->add_flag("--sustainer-only", o.sustainer_only,
                "a multi-stage design: import the top stage alone, as it flies after separation");
  cmd->add_option("--config", o.config_id,
                  "the flight configuration whose motor and deployments are taken (default: "
                  "OpenRocket's default one)")
      ->type_name("ID");
  cmd->add_option("--motor", o.motor,
                  "the motor's thrust curve (default: looked up by designation in the shipped "
                  "catalog)")
      ->type_name("FILE");
  return cmd;
}

int run_import_command(const ImportOptions& o) {
  OrkImportOptions parse;
  parse.sustainer_only = o.sustainer_only;
  parse.config_id = o.config_id;
  const OrkDesign design = read_ork_file(o.ork, parse);
  OrkImportSettings settings;
  settings.motor_file = o.motor;
  if (!o.out.empty()) {
    const std::filesystem::path parent = std::filesystem::path(o.out).parent_path();
    settings.output_dir = parent.empty() ? "." : parent.string();
  }
  const OrkImport imported = import_ork(design, settings);
  for (const std::string& w : imported.warnings) std::cerr << "caliber import: note: " << w << "\n";
  if (o.out.empty()) {
    write_stdout(imported.yaml);
    return 0;
  }
  write_text_file(o.out, imported.yaml);
  const Config& c = imported.config;
  std::ostringstream done;
  done << "wrote " << o.out << ": " << c.name << ", " << c.rocket.body.size() << " body parts, "
       << 1 + c.rocket.more_fins.size() << " fin set(s), " << c.rocket.mass.components.size()
       << " mass items (" << format_fixed("%.3f", c.rocket.mass.empty) << " kg empty), motor "
       << c.motor.name()
       << (c.recovery ? ", " + std::to_string(c.recovery->parachutes.size()) + " parachute(s)"
                      : std::string())
       << "\n";
  write_stdout(done.str());
  return 0;
}

}  // namespace caliber::cli
