#pragma once
// What every fuzz target shares: the libFuzzer entry point's contract (a target returns 0 for
// input it rejects with an InputError, and aborts for anything else that is wrong: another
// exception escapes, a sanitizer reports, or an accepted input gives a number that is not
// finite or not in the documented range).
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string_view>

namespace caliber::fuzz {

inline std::string_view as_text(const std::uint8_t* data, std::size_t size) {
  return {reinterpret_cast<const char*>(data), size};
}

/// Aborts with a message when an accepted input broke a promise of its reader.
[[noreturn]] inline void broken(const char* what) {
  std::fprintf(stderr, "fuzz: accepted input broke a promise: %s\n", what);
  std::abort();
}

inline void require(bool ok, const char* what) {
  if (!ok) broken(what);
}

inline bool finite_in(double x, double lo, double hi) {
  return std::isfinite(x) && x >= lo && x <= hi;
}

}  // namespace caliber::fuzz

/// The libFuzzer entry point each target defines.
extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);
