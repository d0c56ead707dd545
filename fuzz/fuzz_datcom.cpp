// Fuzz target: the Missile DATCOM for006.dat reader; accepted tables interpolate finitely.
#include "fuzz/fuzz_common.hpp"
#include "lib/core/errors.hpp"
#include "lib/io/datcom.hpp"

using namespace caliber;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    const DatcomImport d = parse_datcom_for006(fuzz::as_text(data, size), "for006.dat", 0.0);
    const AeroReference& r = d.tables.reference();
    fuzz::require(r.area > 0.0 && std::isfinite(r.area), "reference area");
    fuzz::require(r.length > 0.0 && std::isfinite(r.length), "reference length");
    for (double a : {-1.0, 0.0, 0.1, 1.0}) {
      for (double m : {0.0, 0.8, 3.0}) {
        for (double c : d.tables.evaluate(a, 0.0, m))
          fuzz::require(std::isfinite(c), "coefficient");
      }
    }
  } catch (const InputError&) {
  }
  return 0;
}
