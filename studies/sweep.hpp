#pragma once
// One-at-a-time sensitivity of the 2DOF flight to any numeric configuration value
// (docs/models.md, "Reference inputs": C_D, burn time, launch elevation).
#include <filesystem>
#include <string>
#include <vector>

#include "lib/io/config.hpp"
#include "sim/flight_result.hpp"

namespace caliber {

struct SweepSpec {
  std::string path;  ///< config key path, e.g. "rail.elevation"
  std::string from;  ///< first value, optionally with a unit ("80 deg")
  std::string to;    ///< last value, same unit as `from`
  int steps = 11;    ///< number of values, >= 2
};

struct SweepPoint {
  double value = 0.0;   ///< in the unit the sweep was given in
  FlightResult result;  ///< valid when error is empty
  std::string error;    ///< why this flight failed, in words
};

struct SweepResult {
  std::string path;
  std::string unit;  ///< unit of the values ("" for the field's default unit)
  std::vector<SweepPoint> points;
};

/// Flies the design once per value. A value that makes the design invalid stops the sweep
/// with InputError; a flight that fails is recorded with its reason and the sweep goes on.
SweepResult run_sweep(const ConfigSource& source, const std::vector<Override>& overrides,
                      const SweepSpec& spec);

/// The printed table: one line per value, failed flights with their reason.
std::string format_sweep_text(const SweepResult& sweep, const SweepSpec& spec,
                              const std::string& design, const Display& display = Display());
/// sweep.csv: the swept value (unit in the header), the outputs and a status column.
std::string sweep_csv(const SweepResult& sweep);
/// sweep.gp: four panels over the swept value, from sweep.csv.
std::string sweep_gnuplot_script(const SweepResult& sweep);

/// Writes sweep.csv, and sweep.gp + sweep.png when gnuplot is installed, into `dir`.
/// Returns the files written (sweep.png only when gnuplot made it).
std::vector<std::filesystem::path> write_sweep(const SweepResult& sweep,
                                               const std::filesystem::path& dir);

}  // namespace caliber
