// Fuzz target: the YAML design file (load_config_text: the schema's reader, the resolver and
// every check). An accepted configuration holds no infinite number, and every finite number
// of an active key lies in its schema range. Relative file paths are taken from examples/.
#include <string>

#include "fuzz/fuzz_common.hpp"
#include "lib/core/errors.hpp"
#include "lib/io/config.hpp"
#include "lib/io/config_schema.hpp"
#include "lib/io/schema_visitors.hpp"

using namespace caliber;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    Config c = load_config_text(fuzz::as_text(data, size), "fuzz.yaml",
                                std::string(CALIBER_SOURCE_DIR) + "/examples");
    for (const SchemaField& f : config_numbers(c)) {
      if (!f.active) continue;
      const double* v = f.value ? f.value : (f.optional && *f.optional ? &**f.optional : nullptr);
      if (!v || std::isnan(*v)) continue;  // absent, or a word such as 'build-up'
      fuzz::require(std::isfinite(*v), f.path.c_str());
      fuzz::require(f.info.range.contains(*v), f.path.c_str());
    }
  } catch (const InputError&) {
  }
  return 0;
}
