#pragma once
// One progress line for every long command: "label: done/total unit (pct %) ETA mm:ss" on
// stderr, rewritten in place with \r, only when stderr is a terminal (quiet when piped), at most
// a few updates a second, safe to advance from the threads of an OpenMP loop (an atomic count;
// one thread at a time writes), ended with a newline and the time taken.
//
// The computations that take long do not depend on it: they take a ProgressFn (done, total)
// and know nothing of terminals; the commands make the line and pass its fn().
#include <atomic>
#include <exception>
#include <functional>
#include <mutex>
#include <string>
#include <string_view>

namespace caliber {

/// How far a computation is: `done` of `total` steps (total may grow as it learns more).
/// Called from any thread; an empty function is no report.
using ProgressFn = std::function<void(long done, long total)>;

/// ETA [s] of the rest at the mean rate so far: elapsed * (total - done) / done; NaN before the
/// first step is done (no rate yet).
double progress_eta(long done, long total, double elapsed);

/// "mm:ss", or "h:mm:ss" from an hour on; "--:--" for a time not known (NaN, negative).
std::string progress_clock(double seconds);

/// The line's text: "label: done/total unit (pct %) ETA mm:ss"; with total 0 (not known yet)
/// only "label".
std::string progress_line(std::string_view label, std::string_view unit, long done, long total,
                          double elapsed);

class ProgressLine {
 public:
  struct Options {
    bool enabled = false;                         ///< write at all (a terminal)
    std::function<void(std::string_view)> write;  ///< where the text goes
    std::function<double()> now;                  ///< [s] a monotonic clock
    double min_interval = 0.2;                    ///< [s] between updates: at most 5 a second
  };
  /// stderr, enabled when it is a terminal, the steady clock.
  static Options terminal();
  /// As terminal(), enabled only if `show` too (e.g. a --no-progress option, or a rank of MPI).
  static Options terminal(bool show);

  ProgressLine(std::string label, std::string unit, long total, Options options = terminal());
  ~ProgressLine();
  ProgressLine(const ProgressLine&) = delete;
  ProgressLine& operator=(const ProgressLine&) = delete;

  /// One more (or n more) step done. Thread-safe.
  void advance(long n = 1);
  /// Sets how far it is (the largest `done` reported wins) and the total. Thread-safe.
  void update(long done, long total);
  /// A ProgressFn feeding update(); valid while this line lives.
  ProgressFn fn();
  /// Ends the line: "label: [done/total unit] done in x.x s" and a newline. Idempotent; the
  /// destructor calls it, or, when an exception leaves the scope, ends the line without "done".
  void finish();

  long done() const { return done_.load(); }
  long total() const { return total_.load(); }
  /// How many times the line was written (the throttle's measure).
  long writes() const { return writes_; }

 private:
  void maybe_write(bool force);
  void put(const std::string& text);

  std::string label_, unit_;
  Options options_;
  double start_ = 0.0, last_ = 0.0;
  std::atomic<long> done_{0}, total_{0};
  std::mutex write_mutex_;
  std::size_t shown_ = 0;  // length of the text on the line now (to blank a longer old one)
  long writes_ = 0;
  bool finished_ = false;
  int exceptions_ = std::uncaught_exceptions();  // at construction: an error leaves it when more
};

}  // namespace caliber
