// Fuzz target: --set overrides on the built-in example, one "path=value" per line (at most
// four), then the 2DOF flight of whatever is accepted (RK4 at 0.01 s, so that every input
// costs at most 30 000 steps). An accepted design either flies to a finite result or stops
// with a SimulationError; nothing else escapes, no sanitizer reports.
#include <string>
#include <vector>

#include "fuzz/fuzz_common.hpp"
#include "lib/core/errors.hpp"
#include "lib/io/config.hpp"
#include "sim/flight2d.hpp"

using namespace caliber;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text = fuzz::as_text(data, size);
  std::vector<Override> overrides;
  try {
    std::size_t start = 0;
    while (start <= text.size() && overrides.size() < 4) {
      const std::size_t end = std::min(text.find('\n', start), text.size());
      const std::string line(text.substr(start, end - start));
      if (!line.empty()) overrides.push_back(parse_override(line));
      start = end + 1;
    }
    Config c = load_example_config(overrides);
    c.simulation.integrator = Integrator::rk4;
    c.simulation.step = 0.01;
    c.simulation.max_time = 300.0;
    const FlightResult r = fly_2dof(c).result;
    fuzz::require(std::isfinite(r.apogee) && std::isfinite(r.max_speed), "flight result");
  } catch (const InputError&) {
  } catch (const SimulationError&) {
  }
  return 0;
}
