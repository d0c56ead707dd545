// Fuzz target: the OpenRocket .ork reader (ZIP, gzip or XML bytes). An accepted design has a
// finite positive reference length and finite masses.
#include "fuzz/fuzz_common.hpp"
#include "lib/core/errors.hpp"
#include "lib/io/ork_file.hpp"

using namespace caliber;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    OrkImportOptions o;
    o.sustainer_only = size > 0 && data[size - 1] % 2 == 1;
    const OrkDesign d = parse_ork(fuzz::as_text(data, size), "fuzz.ork", o);
    fuzz::require(d.reference_length > 0.0 && std::isfinite(d.reference_length), "reference");
    for (const OrkMassItem& m : d.masses) fuzz::require(std::isfinite(m.mass), "mass");
    fuzz::require(std::isfinite(d.structure_mass()), "structure mass");
  } catch (const InputError&) {
  }
  return 0;
}
