#pragma once
// Results where users can take them: named rows printed as a table or JSON, trajectories as
// CSV. Files are written through lib/io/output_file.hpp (every write checked) and lib/io/csv.hpp
// (RFC 4180 quoting, exact numbers).
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "lib/core/numbers.hpp"
#include "lib/core/units.hpp"
#include "lib/io/output_file.hpp"
#include "sim/flight6d.hpp"
#include "sim/flight_result.hpp"

namespace caliber {

/// A named number with its unit, in the order it is printed.
struct OutputRow {
  std::string key;    ///< machine name with unit suffix, e.g. "apogee_m" (CSV/JSON)
  std::string label;  ///< human label, e.g. "apogee above the site"
  double value;       ///< in the unit of `unit`
  std::string unit;   ///< e.g. "m"
};

/// The summary of a flight as rows (SI, except Mach and angles in degrees at this boundary).
std::vector<OutputRow> flight_rows(const FlightResult& r);

/// The 6DOF summary: flight_rows plus apogee position, horizontal speed, max angle of attack.
std::vector<OutputRow> flight6d_rows(const Flight6DResult& r);

/// Rows as an aligned table with units under a title, in `display`'s units.
std::string format_table(const std::string& title, const std::vector<OutputRow>& rows,
                         const Display& display = Display());

/// Rows as a JSON object {"key": value, ...} (null where a value does not exist); `extra` are
/// string fields put first. Any text is escaped (quotes, backslashes, control characters).
std::string format_json(const std::vector<OutputRow>& rows,
                        const std::vector<std::pair<std::string, std::string>>& extra = {});

/// A 2DOF trajectory as CSV text with units in the headers.
std::string trajectory_csv(const std::vector<TrajectorySample>& samples);

/// A 6DOF trajectory as CSV text: t, position, velocity, Euler angles, rates, alpha, beta,
/// Mach, dynamic pressure, static margin (units in the headers, angles in degrees).
std::string trajectory6d_csv(const std::vector<Trajectory6DSample>& samples);

/// The same written to a file (OutputError when it cannot be).
void write_trajectory_csv(const std::filesystem::path& file,
                          const std::vector<TrajectorySample>& samples);
void write_trajectory6d_csv(const std::filesystem::path& file,
                            const std::vector<Trajectory6DSample>& samples);

}  // namespace caliber
