#include "lib/core/random.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "lib/core/units.hpp"

namespace caliber {

SampleRandom::SampleRandom(std::uint64_t seed, std::uint64_t sample) {
  // Mix seed and index through one SplitMix64 round each so nearby indices are unrelated.
  state_ = seed * 0x9E3779B97F4A7C15ull;
  state_ = next() ^ (sample + 0x632BE59BD9B4E019ull);
  next();
}

std::uint64_t SampleRandom::next() {
  std::uint64_t z = (state_ += 0x9E3779B97F4A7C15ull);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

double SampleRandom::uniform() { return (static_cast<double>(next() >> 11) + 0.5) * 0x1.0p-53; }

double SampleRandom::normal() {
  if (have_spare_) {
    have_spare_ = false;
    return spare_;
  }
  const double u1 = uniform(), u2 = uniform();
  const double r = std::sqrt(-2.0 * std::log(u1));
  spare_ = r * std::sin(2.0 * kPi * u2);
  have_spare_ = true;
  return r * std::cos(2.0 * kPi * u2);
}

double Distribution::sample(SampleRandom& rng) const {
  switch (kind) {
    case DistributionKind::normal:
      return a + b * rng.normal();
    case DistributionKind::uniform:
      return a + (b - a) * rng.uniform();
    case DistributionKind::truncated_normal: {
      for (int i = 0; i < 10000; ++i) {  // rejection: exact, and deterministic per sample
        const double x = a + b * rng.normal();
        if (x >= c && x <= d) return x;
      }
      return std::clamp(a, c, d);
    }
    case DistributionKind::triangular: {
      // Inverse CDF of the triangular distribution (min a, mode b, max c).
      const double u = rng.uniform(), f = (b - a) / (c - a);
      return u < f ? a + std::sqrt(u * (c - a) * (b - a))
                   : c - std::sqrt((1 - u) * (c - a) * (c - b));
    }
    case DistributionKind::lognormal:
      return a * std::exp(b * rng.normal());
  }
  return a;
}

std::string Distribution::describe(double k, const std::string& unit) const {
  std::ostringstream s;
  const std::string u = unit.empty() ? "" : " " + unit;
  switch (kind) {
    case DistributionKind::normal:
      s << "N(" << a / k << ", " << b / k << ")" << u;
      break;
    case DistributionKind::uniform:
      if (bounds_are_relative) {
        s << "U(" << std::showpos << 100.0 * a << " %, " << 100.0 * b << " %" << std::noshowpos
          << ") of nominal";
      } else {
        s << "U(" << a / k << ", " << b / k << ")" << u;
      }
      break;
    case DistributionKind::truncated_normal:
      s << "N(" << a / k << ", " << b / k << ") in [" << c / k << ", " << d / k << "]" << u;
      break;
    case DistributionKind::triangular:
      s << "Tri(" << a / k << ", " << b / k << ", " << c / k << ")" << u;
      break;
    case DistributionKind::lognormal:
      s << "LogN(median " << a / k << u << ", sigma " << b << ")";
      break;
  }
  return s.str();
}

}  // namespace caliber
