// The one progress line of the long commands (lib/core/progress.hpp): its text and ETA with an
// injected clock and sink, the throttle, silence when not on a terminal, OpenMP threads, and
// the derivation's steps reported through its callback.
#include <omp.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <catch2/catch.hpp>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "lib/core/progress.hpp"
#include "lib/io/config.hpp"
#include "optimize/derive.hpp"

using namespace caliber;

namespace {

// A line writing into `out` with the clock at `*t` [s].
ProgressLine::Options captured(std::string& out, const double* t, bool enabled = true) {
  ProgressLine::Options o;
  o.enabled = enabled;
  o.write = [&out](std::string_view s) { out += s; };
  o.now = [t] { return *t; };
  return o;
}

// The text after the last \r (what the terminal shows), trailing blanks removed.
std::string shown(const std::string& out) {
  std::string s = out.substr(out.rfind('\r') + 1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\n')) s.pop_back();
  return s;
}

}  // namespace

TEST_CASE("The ETA is the rest at the mean rate so far", "[progress]") {
  // Half the work in 10 s: 10 s to go; a quarter in 10 s: 30 s.
  CHECK(progress_eta(50, 100, 10.0) == 10.0);
  CHECK(progress_eta(25, 100, 10.0) == 30.0);
  CHECK(progress_eta(100, 100, 10.0) == 0.0);
  CHECK(std::isnan(progress_eta(0, 100, 10.0)));  // no rate before the first step
  CHECK(progress_clock(10.0) == "00:10");
  CHECK(progress_clock(125.4) == "02:05");
  CHECK(progress_clock(3725.0) == "1:02:05");
  CHECK(progress_clock(NAN) == "--:--");
  CHECK(progress_line("caliber mc", "samples", 500, 2000, 30.0) ==
        "caliber mc: 500/2000 samples (25 %) ETA 01:30");
  CHECK(progress_line("caliber design: stage 3/5 requirement derivation", "", 0, 0, 1.0) ==
        "caliber design: stage 3/5 requirement derivation");
  // Per cent rounded down: 100 % only when all is done.
  CHECK(progress_line("x", "", 1999, 2000, 1.0).find("(99 %)") != std::string::npos);
}

TEST_CASE("The line rewrites itself in place and ends with the time taken", "[progress]") {
  std::string out;
  double t = 100.0;
  {
    ProgressLine line("caliber derive", "points", 240, captured(out, &t));
    CHECK(shown(out) == "caliber derive: 0/240 points (0 %) ETA --:--");
    t = 110.0;
    line.update(120, 240);
    CHECK(shown(out) == "caliber derive: 120/240 points (50 %) ETA 00:10");
    t = 112.0;
    line.advance(60);
    CHECK(shown(out) == "caliber derive: 180/240 points (75 %) ETA 00:04");
    // A smaller count reported late (another thread) does not move the line back.
    line.update(100, 240);
    CHECK(line.done() == 180);
    t = 114.5;
  }  // the destructor finishes the line
  CHECK(shown(out) == "caliber derive: 180/240 points done in 14.5 s");
  CHECK(out.back() == '\n');
  CHECK(std::count(out.begin(), out.end(), '\n') == 1);
  // A shorter text blanks the rest of the longer one before it.
  const std::size_t last = out.rfind('\r');
  const std::size_t before = out.rfind('\r', last - 1);
  CHECK(out.size() - 1 - last >= last - before);
}

TEST_CASE("A line left by an error ends without saying done", "[progress]") {
  std::string out;
  double t = 0.0;
  try {
    ProgressLine line("caliber derive", "points", 10, captured(out, &t));
    t = 1.0;
    line.advance(5);
    throw std::runtime_error("a flight failed");
  } catch (const std::runtime_error&) {
  }
  CHECK(shown(out) == "caliber derive: 5/10 points (50 %) ETA 00:01");
  CHECK(out.back() == '\n');
  CHECK(out.find("done in") == std::string::npos);
}

TEST_CASE("The line updates at most five times a second", "[progress]") {
  std::string out;
  double t = 0.0;
  ProgressLine line("caliber mc", "samples", 10000, captured(out, &t));
  for (int i = 0; i < 10000; ++i) {
    t = 1e-3 * i;  // 10 s at 1000 steps a second
    line.advance();
  }
  // 10 s / 0.2 s = 50 updates, the first and the last (done == total) besides.
  CHECK(line.writes() >= 45);
  CHECK(line.writes() <= 52);
  CHECK(line.done() == 10000);
}

TEST_CASE("Nothing is written when stderr is not a terminal", "[progress]") {
  std::string out;
  double t = 0.0;
  {
    ProgressLine line("caliber mc", "samples", 10, captured(out, &t, false));
    for (int i = 0; i < 10; ++i) {
      t += 1.0;
      line.advance();
    }
    line.finish();
    CHECK(line.done() == 10);  // still counts
  }
  CHECK(out.empty());
  CHECK_FALSE(ProgressLine::terminal(false).enabled);
  // Under ctest stderr is a pipe or a file: the terminal line is off there.
  CHECK(ProgressLine::terminal().enabled == (isatty(STDERR_FILENO) != 0));
}

TEST_CASE("OpenMP threads advance the line and the count ends at the total", "[progress]") {
  std::string out;
  ProgressLine::Options o;
  o.enabled = true;
  o.write = [&out](std::string_view s) { out += s; };  // unguarded: the line lets one in
  o.now = [] { return omp_get_wtime(); };
  o.min_interval = 0.0;  // every step tries to write: the most contention
  const long total = 200000;
  {
    ProgressLine line("caliber catalog", "", total, o);
#pragma omp parallel for num_threads(4) schedule(dynamic, 64)
    for (long i = 0; i < total; ++i) line.advance();
    CHECK(line.done() == total);
  }
  CHECK(shown(out).find("caliber catalog: 200000/200000 done in") == 0);
  // The callback form (how derive, the catalog and the Monte Carlo report), counts arriving
  // out of order from the threads: the largest wins.
  out.clear();
  {
    ProgressLine line("caliber mc", "samples", total, o);
    const ProgressFn fn = line.fn();
    std::atomic<long> done{0};
#pragma omp parallel for num_threads(4) schedule(dynamic, 64)
    for (long i = 0; i < total; ++i) fn(++done, total);
    CHECK(line.done() == total);
  }
  CHECK(shown(out).find("200000/200000 samples done in") != std::string::npos);
}

TEST_CASE("The requirement derivation reports every grid point and interval", "[progress]") {
  const DesignProblem p(ConfigSource::example().load());
  std::vector<long> seen;
  long told_total = 0;
  const RequirementMap map = derive_requirements(p, 3, 2, false, [&](long done, long total) {
    seen.push_back(done);
    told_total = total;
  });
  // 3 x 2 grid points and 3 impulses' mass intervals.
  CHECK(told_total == 9);
  REQUIRE(seen.size() == 9);
  for (std::size_t i = 0; i < seen.size(); ++i) CHECK(seen[i] == static_cast<long>(i) + 1);
  CHECK(map.grid.size() == 6);
}
