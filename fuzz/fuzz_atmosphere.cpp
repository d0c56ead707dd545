// Fuzz target: the atmosphere readers (CSV profile, University of Wyoming sounding), told
// apart by the sounding's column names as read_atmosphere_file does. An accepted profile builds an
// atmosphere and a wind whose values are finite and physical between and beyond the nodes.
#include <sstream>
#include <string>

#include "fuzz/fuzz_common.hpp"
#include "lib/core/errors.hpp"
#include "lib/io/atmosphere_file.hpp"

using namespace caliber;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(fuzz::as_text(data, size));
  const bool wyoming =
      text.find("PRES") != std::string::npos && text.find("HGHT") != std::string::npos;
  std::istringstream in(text);
  try {
    const AtmosphereData a =
        wyoming ? parse_wyoming_sounding(in, "fuzz.txt") : parse_atmosphere_csv(in, "fuzz.csv");
    const double site = 1000.0;
    if (a.has_atmosphere()) {
      const auto p = a.profile(site);
      for (double z : {-4000.0, 0.0, 1500.0, 10000.0, 50000.0, 85000.0}) {
        const AirState s = p->at(z);
        fuzz::require(s.temperature > 0.0 && std::isfinite(s.temperature), "temperature");
        fuzz::require(s.density > 0.0 && std::isfinite(s.density), "density");
      }
    }
    if (a.has_wind()) {
      const auto w = a.wind(site, 0.3);
      for (double h : {-10.0, 0.0, 500.0, 5000.0, 40000.0}) {
        fuzz::require(w->velocity(h).allFinite(), "wind");
      }
    }
  } catch (const InputError&) {
  }
  return 0;
}
