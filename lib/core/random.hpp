#pragma once
// Reproducible random numbers for Monte Carlo: a counter-based stream per (seed, sample index),
// so that every sample's numbers depend only on those two and any thread count or split across
// processes gives the same results; and the distributions of uncertain values.
#include <cstdint>
#include <string>

namespace caliber {

/// SplitMix64 (Steele, Lea & Flood, "Fast splittable pseudorandom number generators",
/// OOPSLA 2014): a tiny generator whose state is one 64-bit counter; seeded from
/// (seed, sample index) it gives each sample an independent, reproducible stream.
class SampleRandom {
 public:
  SampleRandom(std::uint64_t seed, std::uint64_t sample);
  std::uint64_t next();
  double uniform();  ///< in (0, 1), 53 random bits
  double normal();   ///< standard normal, Box-Muller (both values used in turn)

 private:
  std::uint64_t state_;
  bool have_spare_ = false;
  double spare_ = 0.0;
};

enum class DistributionKind { normal, uniform, truncated_normal, triangular, lognormal };

/// A distribution of one value, parameters in SI.
struct Distribution {
  DistributionKind kind = DistributionKind::normal;
  double a = 0.0, b = 0.0, c = 0.0, d = 0.0;  ///< see describe(): mean sd | min max | mean sd min
                                              ///< max | min mode max | median sigma
  bool mean_is_nominal = false;  ///< normal / truncated normal without a mean: the design's value
  bool sd_is_relative = false;   ///< b is a fraction of the mean (relative_sd), not an sd
  /// uniform: a and b are fractions of the design's value, the ends nominal (1 + a) and
  /// nominal (1 + b) (relative_min, relative_max: a spread that carries over to another design).
  bool bounds_are_relative = false;
  /// One draw (lib/core/random.cpp).
  double sample(SampleRandom& rng) const;
  std::string describe(double unit_factor, const std::string& unit) const;
  bool operator==(const Distribution&) const = default;
};

}  // namespace caliber
