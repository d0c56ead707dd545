#pragma once
#include <stdexcept>
#include <string>

namespace caliber {

/// Bad input from the user: a config value, a file, a command-line argument. The message
/// is complete and meant to be printed as it is.
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A flight that cannot go on or gives no meaningful result (the design is physically
/// impossible, the rocket never leaves the rail, the state became non-finite). Carries the
/// simulated time at which it happened.
class SimulationError : public std::runtime_error {
 public:
  SimulationError(const std::string& what, double time) : std::runtime_error(what), time_(time) {}
  /// [s] simulated time of the failure.
  double time() const { return time_; }

 private:
  double time_;
};

/// An output that could not be written: a file or the standard output (a full disk, a
/// file-size limit, no permission). The message names the file and the system's reason. The
/// command stops: a run never claims a file it did not write.
class OutputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace caliber
