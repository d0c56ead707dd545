#include "sim/statistics.hpp"

#include <algorithm>
#include <stdexcept>

namespace caliber {

Probability wilson_interval(long k, long n) {
  Probability p;
  if (n <= 0) return p;
  const double z = 1.959963984540054, nn = static_cast<double>(n), ph = static_cast<double>(k) / nn;
  const double denom = 1.0 + z * z / nn;
  const double centre = (ph + z * z / (2 * nn)) / denom;
  const double half = z * std::sqrt(ph * (1 - ph) / nn + z * z / (4 * nn * nn)) / denom;
  p.estimate = ph;
  p.low = std::max(0.0, centre - half);
  p.high = std::min(1.0, centre + half);
  return p;
}

void ExactSum::add(double x) {
  if (!std::isfinite(x)) {
    finite_ = false;
    return;
  }
  // Each partial absorbs x by an error-free two-sum (Knuth's, with the larger first); the
  // rounding error stays as a smaller partial.
  std::size_t kept = 0;
  for (double y : partials_) {
    if (std::abs(x) < std::abs(y)) std::swap(x, y);
    const double hi = x + y;
    const double lo = y - (hi - x);
    if (lo != 0.0) partials_[kept++] = lo;
    x = hi;
  }
  partials_.resize(kept);
  partials_.push_back(x);
}

double ExactSum::value() const {
  if (!finite_) return NAN;
  if (partials_.empty()) return 0.0;
  // From the largest partial down until a rounding error appears; then the half-way case
  // is settled by the sign of the next partial (math.fsum's correction).
  std::size_t n = partials_.size();
  double hi = partials_[--n];
  double lo = 0.0;
  while (n > 0) {
    const double x = hi, y = partials_[--n];
    hi = x + y;
    const double yr = hi - x;
    lo = y - yr;
    if (lo != 0.0) break;
  }
  if (n > 0 && ((lo < 0.0 && partials_[n - 1] < 0.0) || (lo > 0.0 && partials_[n - 1] > 0.0))) {
    const double y = lo * 2.0;
    const double x = hi + y;
    const double yr = x - hi;
    if (y == yr) hi = x;
  }
  return hi;
}

OrderStatistics::OrderStatistics(std::vector<long> ranks, long count, double min, double max,
                                 int bins, long keep)
    : bins_(std::max(bins, 2)), keep_(std::max(keep, 1L)) {
  for (long r : ranks) {
    if (r < 0 || r >= count) throw std::invalid_argument("OrderStatistics: rank out of range");
    Target t;
    t.rank = r;
    t.low = min;
    t.high = max;
    t.inside = count;
    start(t);
    targets_.push_back(std::move(t));
  }
}

void OrderStatistics::start(Target& t) {
  t.counts.clear();
  t.lows.clear();
  t.highs.clear();
  t.kept.clear();
  if (t.low == t.high || t.rank == t.below) {
    // One value left, or the rank is the range's smallest value (low is a value seen).
    t.resolved = true;
    t.value = t.low;
  } else if (t.rank == t.below + t.inside - 1) {
    t.resolved = true;
    t.value = t.high;
  } else if (t.inside > keep_) {
    t.counts.assign(static_cast<std::size_t>(bins_), 0);
    t.lows.assign(static_cast<std::size_t>(bins_), INFINITY);
    t.highs.assign(static_cast<std::size_t>(bins_), -INFINITY);
  } else {
    t.kept.reserve(static_cast<std::size_t>(t.inside));
  }
}

bool OrderStatistics::done() const {
  return std::all_of(targets_.begin(), targets_.end(), [](const Target& t) { return t.resolved; });
}

std::size_t OrderStatistics::bin_of(const Target& t, double x) const {
  // floor((x - low) / width) is monotone in x (each rounding is), so bins do not interleave.
  const double width = (t.high - t.low) / bins_;
  if (!(width > 0.0)) return x < t.high ? 0 : static_cast<std::size_t>(bins_ - 1);
  const double i = std::floor((x - t.low) / width);
  return static_cast<std::size_t>(std::clamp(i, 0.0, static_cast<double>(bins_ - 1)));
}

void OrderStatistics::add(double x) {
  for (Target& t : targets_) {
    if (t.resolved || !(x >= t.low && x <= t.high)) continue;
    if (t.counts.empty()) {
      t.kept.push_back(x);
    } else {
      const std::size_t b = bin_of(t, x);
      ++t.counts[b];
      t.lows[b] = std::min(t.lows[b], x);
      t.highs[b] = std::max(t.highs[b], x);
    }
  }
}

void OrderStatistics::end_pass() {
  for (Target& t : targets_) {
    if (t.resolved) continue;
    if (t.counts.empty()) {
      if (static_cast<long>(t.kept.size()) != t.inside)
        throw std::logic_error("OrderStatistics: a pass saw other values than the first");
      std::nth_element(t.kept.begin(), t.kept.begin() + (t.rank - t.below), t.kept.end());
      t.value = t.kept[static_cast<std::size_t>(t.rank - t.below)];
      t.resolved = true;
      t.kept = {};
      continue;
    }
    long below = t.below;
    std::size_t b = 0;
    while (b + 1 < t.counts.size() && below + t.counts[b] <= t.rank) below += t.counts[b++];
    if (t.counts[b] == 0 || below + t.counts[b] <= t.rank)
      throw std::logic_error("OrderStatistics: a pass saw other values than the first");
    t.below = below;
    t.inside = t.counts[b];
    t.low = t.lows[b];
    t.high = t.highs[b];
    start(t);
  }
}

QuantileRanks quantile_ranks(long count, double p) {
  const double h = (static_cast<double>(count) - 1.0) * p;
  QuantileRanks q;
  q.below = static_cast<long>(std::floor(h));
  q.above = std::min(q.below + 1, count - 1);
  q.weight = h - static_cast<double>(q.below);
  return q;
}

}  // namespace caliber
