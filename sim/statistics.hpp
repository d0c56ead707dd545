#pragma once
// Small statistics shared by the Monte Carlo studies and the landing dispersion, and the
// streaming pieces that let a Monte Carlo summary be computed in memory that does not grow
// with the sample count, with numbers that do not depend on the order the samples come in
// (any thread count, any MPI split, a resumed run).
#include <cmath>
#include <cstddef>
#include <vector>

namespace caliber {

/// A probability estimated from k successes in n trials, with the Wilson score 95 % interval
/// (Wilson, J. Am. Stat. Assoc. 22, 1927).
struct Probability {
  double estimate = NAN, low = NAN, high = NAN;
};

/// The Wilson score 95 % interval of `successes` in `trials`; all NaN when trials <= 0.
Probability wilson_interval(long successes, long trials);

/// The exact sum of finite doubles, rounded once to the nearest double at the end (Shewchuk,
/// "Adaptive precision floating-point arithmetic", Discrete Comput. Geom. 18, 1997, the
/// partials algorithm as in Python's math.fsum): the result is the same for any order of
/// the terms. The partials are non-overlapping, so there are at most about 40 of them.
class ExactSum {
 public:
  void add(double x);
  /// The exact sum rounded to the nearest double (ties to even); NaN once a term was not
  /// finite.
  double value() const;

 private:
  std::vector<double> partials_;  ///< increasing magnitude, non-overlapping
  bool finite_ = true;
};

/// Exact order statistics of values that are too many to keep, read in passes over the same
/// data (Monte Carlo samples streamed back from disk). Each pass counts the values in equal
/// bins of the range that holds each wanted rank and narrows the range to that bin's smallest
/// and largest value; once a range holds few enough values they are kept and sorted. The bin
/// index is monotone in the value, so a bin's values are contiguous in sorted order, and the
/// result is the order statistic itself, whatever the order of the values. Memory: `bins`
/// counts per wanted rank and at most `keep` values per wanted rank.
class OrderStatistics {
 public:
  /// `ranks` are 0-based positions in the sorted values, each below `count`; `min` and `max`
  /// are the values' extremes (a first pass finds them).
  OrderStatistics(std::vector<long> ranks, long count, double min, double max, int bins = 1024,
                  long keep = 4096);
  /// True when every rank is known: no more passes needed.
  bool done() const;
  /// One value of the pass (every value once per pass).
  void add(double x);
  /// Ends a pass: narrows the ranges or resolves the ranks.
  void end_pass();
  /// The value of the i-th rank given to the constructor (after done()).
  double value(std::size_t i) const { return targets_[i].value; }

 private:
  struct Target {
    long rank = 0;
    double low = 0.0, high = 0.0;  ///< the rank's value lies in [low, high]
    long below = 0;                ///< values smaller than low
    long inside = 0;               ///< values in [low, high]
    bool resolved = false;
    double value = NAN;
    std::vector<long> counts;         ///< per bin, this pass
    std::vector<double> lows, highs;  ///< per bin: smallest and largest value seen
    std::vector<double> kept;         ///< the values in range, when few enough
  };
  std::size_t bin_of(const Target& t, double x) const;
  void start(Target& t);
  std::vector<Target> targets_;
  int bins_;
  long keep_;
};

/// Linear interpolation between closest ranks (Hyndman & Fan 1996, definition 7): the
/// p-quantile of n sorted values lies between ranks floor(h) and floor(h) + 1, h = (n - 1) p.
struct QuantileRanks {
  long below = 0, above = 0;  ///< the two 0-based ranks
  double weight = 0.0;        ///< of the upper one
};
QuantileRanks quantile_ranks(long count, double p);

}  // namespace caliber
