#pragma once
// The schema of the design file (see lib/io/schema.hpp): one describe function per section,
// and the words of every enumeration, which the command line uses too.
#include <string>
#include <vector>

#include "lib/io/config.hpp"
#include "lib/io/schema.hpp"
#include "lib/io/schema_visitors.hpp"

namespace caliber {

/// Walks a whole configuration (every section of a design file).
void describe(ConfigVisitor& v, Config& config);
/// Walks a Monte Carlo study (the `monte_carlo` section of a design or study file).
void describe(ConfigVisitor& v, MonteCarloConfig& study);

const EnumWords<FlightModel>& flight_model_words();
const EnumWords<Integrator>& integrator_words();
const EnumWords<Objective>& objective_words();
const EnumWords<UnitSystem>& unit_system_words();
const EnumWords<SolverKind>& solver_words();
const EnumWords<NoseShape>& nose_shape_words();
const EnumWords<FinShape>& fin_shape_words();
const EnumWords<DistributionKind>& distribution_words();

/// Every number of a configuration with its key path, bound to `config` (the pointers stay
/// valid while `config` lives and keeps its lists' sizes).
std::vector<SchemaField> config_numbers(Config& config);

/// A study parameter of a design-file number: its quantity and unit from the schema. Throws
/// InputError when the path is not a number a Monte Carlo study may vary.
UncertainParameter uncertain_parameter(const std::string& path, const Distribution& d);

/// The generated YAML reference of the design file (docs/config-reference.md).
std::string config_reference_markdown();

/// Key paths whose --set replaces other keys of the same section: a motor is given either
/// as constant thrust or as a file, C_D as a number or a file.
struct OverrideReplacement {
  std::string path;                   ///< set with --set
  std::vector<std::string> replaces;  ///< removed from the document unless also set
};
const std::vector<OverrideReplacement>& override_replacements();

}  // namespace caliber
