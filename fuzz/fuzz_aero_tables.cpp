// Fuzz target: the caliber aerodynamic table file (AeroTables::parse). Accepted tables hold
// finite coefficients (|C| <= 1e6 by the reader), and their interpolation stays finite on and
// off the grid and NaN for a NaN argument.
#include "fuzz/fuzz_common.hpp"
#include "lib/aero/aero_tables.hpp"
#include "lib/core/errors.hpp"

using namespace caliber;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    const AeroTables t = AeroTables::parse(fuzz::as_text(data, size), "fuzz.csv");
    const double alphas[] = {-4.0, t.alpha().front(), 0.0, 0.05, t.alpha().back(), 4.0};
    const double machs[] = {0.0, t.mach().front(), 0.7, t.mach().back(), 50.0};
    for (double a : alphas) {
      for (double m : machs) {
        MachSlopes s;
        for (double c : t.evaluate(a, 0.5 * a, m, s))
          fuzz::require(std::isfinite(c), "coefficient");
        fuzz::require(std::isfinite(s.cn_alpha) && std::isfinite(s.clm_alpha), "slopes");
        fuzz::require(std::isfinite(t.power_on_ca_reduction(m)), "power-on CA");
      }
    }
    const double nan = std::nan("");
    for (double c : t.evaluate(nan, 0.0, 0.5)) fuzz::require(std::isnan(c), "NaN alpha");
    for (double c : t.evaluate(0.0, 0.0, nan)) fuzz::require(std::isnan(c), "NaN Mach");
  } catch (const InputError&) {
  }
  return 0;
}
