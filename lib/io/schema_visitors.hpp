#pragma once
// The visitors of the configuration schema (lib/io/schema.hpp): strict reading, writing,
// documentation and finding fields by key path. Each takes a `describe` function that walks
// one configuration (or study) through a ConfigVisitor.
#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "lib/io/schema.hpp"
#include "lib/io/yaml_reader.hpp"

namespace caliber {

using Describe = std::function<void(ConfigVisitor&)>;

/// Reads `root` through `describe`; every problem is recorded in `reader` (with its
/// file:line:col or --set origin) and reading goes on. Relative file paths are resolved from
/// `base_dir` (from the working directory for values given with --set).
void read_with_schema(YamlReader& reader, const YAML::Node& root,
                      const std::filesystem::path& base_dir, const Describe& describe);

/// How write_with_schema writes numbers.
enum class NumberStyle {
  /// Shortest round-trip text in SI units (angles in rad): reads back to the same bits
  /// (config.resolved.yaml).
  exact,
  /// 15 significant digits, angles in degrees: a file for people to edit (caliber import),
  /// within 5e-16 of the values (0.1524 m, not 0.15239999999999998 m; 90 deg, not
  /// 1.5707963267948966 rad).
  readable,
};

/// The configuration as YAML: every value explicit, numbers in `style`, so that it reads back
/// to the same configuration (exactly, or to 15 digits).
std::string write_with_schema(const Describe& describe, const std::string& header_comment,
                              NumberStyle style = NumberStyle::exact);

/// The schema as a Markdown reference: one table per section with key path, type and unit,
/// default, allowed range or words, and help; conditions of conditional keys.
std::string document_schema(const Describe& describe, const std::string& title,
                            const std::string& introduction);

/// A number of the configuration found by key path.
struct SchemaField {
  std::string path;  ///< e.g. "rocket.mass.empty", "rocket.fin_sets[0].span"
  FieldInfo info;
  double* value = nullptr;                    ///< the value in the visited configuration
  std::optional<double>* optional = nullptr;  ///< or the optional value
  bool active = true;                         ///< false inside an inactive `when`
};

/// Every number of a configuration with its path (a list of numbers is not included).
std::vector<SchemaField> schema_numbers(const Describe& describe);

/// A key path of a configuration and whether it is in use (not inside an inactive `when`).
struct SchemaPath {
  std::string path;
  bool active = true;
};
/// Every key path of a configuration (lists item by item; the keys of data-keyed mappings are
/// not included).
std::vector<SchemaPath> schema_paths(const Describe& describe);

}  // namespace caliber
