#include "lib/core/progress.hpp"

#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <exception>

namespace caliber {

double progress_eta(long done, long total, double elapsed) {
  if (done <= 0 || total <= 0) return NAN;
  if (done >= total) return 0.0;
  return elapsed * static_cast<double>(total - done) / static_cast<double>(done);
}

std::string progress_clock(double seconds) {
  if (!std::isfinite(seconds) || seconds < 0) return "--:--";
  const long s = std::lround(seconds);
  char buf[32];
  if (s >= 3600) {
    std::snprintf(buf, sizeof buf, "%ld:%02ld:%02ld", s / 3600, (s / 60) % 60, s % 60);
  } else {
    std::snprintf(buf, sizeof buf, "%02ld:%02ld", s / 60, s % 60);
  }
  return buf;
}

std::string progress_line(std::string_view label, std::string_view unit, long done, long total,
                          double elapsed) {
  std::string out(label);
  if (total <= 0) return out;
  // Whole per cent, rounded down: 100 % only when all is done.
  const long pct =
      static_cast<long>(100.0 * static_cast<double>(done) / static_cast<double>(total));
  out.append(": ").append(std::to_string(done)).append("/").append(std::to_string(total));
  if (!unit.empty()) out.append(" ").append(unit);
  out.append(" (").append(std::to_string(pct)).append(" %) ETA ");
  out.append(progress_clock(progress_eta(done, total, elapsed)));
  return out;
}

ProgressLine::Options ProgressLine::terminal() { return terminal(true); }

ProgressLine::Options ProgressLine::terminal(bool show) {
  Options o;
  o.enabled = show && isatty(STDERR_FILENO) != 0;
  o.write = [](std::string_view s) {
    std::fwrite(s.data(), 1, s.size(), stderr);
    std::fflush(stderr);
  };
  o.now = [] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch())
        .count();
  };
  return o;
}

ProgressLine::ProgressLine(std::string label, std::string unit, long total, Options options)
    : label_(std::move(label)), unit_(std::move(unit)), options_(std::move(options)) {
  total_ = total;
  if (!options_.enabled) return;
  start_ = last_ = options_.now();
  put(progress_line(label_, unit_, 0, total, 0.0));
}

ProgressLine::~ProgressLine() {
  if (std::uncaught_exceptions() > exceptions_) {
    // Left by an error: no "done"; the line ends so that the error's message starts afresh.
    std::lock_guard<std::mutex> lock(write_mutex_);
    if (options_.enabled && !finished_) options_.write("\n");
    finished_ = true;
    return;
  }
  finish();
}

void ProgressLine::advance(long n) {
  done_.fetch_add(n);
  maybe_write(false);
}

void ProgressLine::update(long done, long total) {
  total_.store(total);
  long was = done_.load();
  while (done > was && !done_.compare_exchange_weak(was, done)) {
  }
  maybe_write(false);
}

ProgressFn ProgressLine::fn() {
  return [this](long done, long total) { update(done, total); };
}

void ProgressLine::maybe_write(bool force) {
  if (!options_.enabled) return;
  // One thread writes; the others go on with their work rather than wait for the terminal.
  std::unique_lock<std::mutex> lock(write_mutex_, std::try_to_lock);
  if (!lock.owns_lock() || finished_) return;
  const double t = options_.now();
  const long done = done_.load(), total = total_.load();
  if (!force && t - last_ < options_.min_interval && !(total > 0 && done == total)) return;
  last_ = t;
  put(progress_line(label_, unit_, done, total, t - start_));
}

void ProgressLine::put(const std::string& text) {
  std::string s = "\r" + text;
  if (text.size() < shown_) s += std::string(shown_ - text.size(), ' ');
  shown_ = text.size();
  ++writes_;
  options_.write(s);
}

void ProgressLine::finish() {
  if (!options_.enabled) return;
  std::lock_guard<std::mutex> lock(write_mutex_);
  if (finished_) return;
  finished_ = true;
  const long done = done_.load(), total = total_.load();
  char took[64];
  std::snprintf(took, sizeof took, "done in %.1f s", options_.now() - start_);
  std::string text = label_ + ": ";
  if (total > 0) {
    text.append(std::to_string(done)).append("/").append(std::to_string(total)).append(" ");
    if (!unit_.empty()) text.append(unit_).append(" ");
  }
  put(text.append(took));
  options_.write("\n");
}

}  // namespace caliber
