#pragma once
// An OpenRocket design (lib/io/ork_file.hpp OrkDesign) as a caliber design file: the airframe
// in the general form (every body part with its diameters, every fin set, the rail guides),
// every component's own mass, CG and moments as OpenRocket computes them (overrides applied),
// the selected configuration's motor from a thrust-curve file, the recovery devices, and the
// launch conditions of the configuration's stored simulation. Written through the schema's
// writer and read back through the reader, so the file it gives loads as it is.
#include <string>
#include <vector>

#include "lib/io/config.hpp"
#include "lib/io/ork_file.hpp"

namespace caliber {

struct OrkImportSettings {
  /// Where the design file will be written (relative file names in it are taken from here).
  std::string output_dir = ".";
  /// The motor's thrust curve (any format lib/io/motor_file reads); empty: the motor is looked
  /// up by its designation in the shipped catalog and the motor folder beside it.
  std::string motor_file;
  /// Folders to look the motor up in; empty: the shipped catalog and its parent folder.
  std::vector<std::string> motor_folders;
};

struct OrkImport {
  Config config;                      ///< the design as it loads back
  std::string yaml;                   ///< the design file
  std::vector<std::string> warnings;  ///< the parser's and the import's, in words
};

/// The design file of an imported .ork design. Throws InputError in words when the design
/// cannot become one: no motor in the selected configuration, a motor with no thrust curve to
/// be found, a fin count or a shape the design file cannot hold.
OrkImport import_ork(const OrkDesign& design, const OrkImportSettings& settings = {});

}  // namespace caliber
