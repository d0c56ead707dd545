// Fuzz target: the C_D(Mach) CSV reader. An accepted table holds C_D in (0, 5] at Mach 0 to
// 100 (drag_file.hpp), and its interpolant stays in that band (monotone cubic: no overshoot).
#include "fuzz/fuzz_common.hpp"
#include "lib/core/errors.hpp"
#include "lib/io/drag_file.hpp"

using namespace caliber;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    const DragTable t = parse_drag_csv(fuzz::as_text(data, size), "fuzz.csv");
    const DragCurve& c = t.curve;
    for (std::size_t i = 0; i < c.mach().size(); ++i) {
      fuzz::require(fuzz::finite_in(c.mach()[i], 0.0, 100.0), "Mach");
      fuzz::require(c.power_on()[i] > 0.0 && c.power_on()[i] <= 5.0, "C_D power on");
      fuzz::require(c.power_off()[i] > 0.0 && c.power_off()[i] <= 5.0, "C_D power off");
    }
    for (double m = 0.0; m <= 5.0; m += 0.05) {
      for (bool on : {false, true}) {
        const double cd = c.cd(m, on);
        fuzz::require(cd > 0.0 && cd <= 5.0, "interpolated C_D");
      }
    }
  } catch (const InputError&) {
  }
  return 0;
}
