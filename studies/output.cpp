#include "studies/output.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <iomanip>
#include <sstream>

#include "lib/core/units.hpp"
#include "lib/io/csv.hpp"
#include "studies/json_output.hpp"

namespace caliber {

std::vector<OutputRow> flight_rows(const FlightResult& r) {
  return {
      {"apogee_m", "apogee above the site", r.apogee, "m"},
      {"apogee_time_s", "time to apogee", r.apogee_time, "s"},
      {"apogee_speed_mps", "speed at apogee", r.apogee_speed, "m/s"},
      {"apogee_downrange_m", "downrange at apogee", r.apogee_downrange, "m"},
      {"max_speed_mps", "maximum speed", r.max_speed, "m/s"},
      {"max_speed_time_s", "time of maximum speed", r.max_speed_time, "s"},
      {"max_mach", "maximum Mach number", r.max_mach, ""},
      {"max_acceleration_mps2", "maximum acceleration", r.max_acceleration, "m/s^2"},
      {"max_acceleration_g", "maximum acceleration", r.max_acceleration / kStandardGravity, "g"},
      {"rail_exit_speed_mps", "rail-exit speed", r.rail_exit_speed, "m/s"},
      {"rail_exit_time_s", "rail-exit time", r.rail_exit_time, "s"},
      {"burnout_time_s", "burnout time", r.burnout_time, "s"},
      {"burnout_altitude_m", "burnout altitude above the site", r.burnout_altitude, "m"},
      {"burnout_speed_mps", "burnout speed", r.burnout_speed, "m/s"},
      {"liftoff_mass_kg", "lift-off mass", r.liftoff_mass, "kg"},
      {"rail_exit_alpha_deg", "rail-exit angle of attack (cross wind)",
       rad_to_deg(r.rail_exit_alpha), "deg"},
      {"static_margin_rail_exit_cal", "static margin at rail exit (cross wind)",
       r.static_margin_rail_exit, "cal"},
      {"static_margin_burnout_cal", "static margin at burnout", r.static_margin_burnout, "cal"},
      {"static_margin_min_cal", "static margin, minimum over the ascent", r.static_margin_min,
       "cal"},
      {"static_margin_max_cal", "static margin, maximum over the ascent", r.static_margin_max,
       "cal"},
  };
}

std::vector<OutputRow> flight6d_rows(const Flight6DResult& r) {
  std::vector<OutputRow> rows = flight_rows(r.flight);
  rows.insert(rows.begin() + 4,
              {"apogee_crossrange_m", "cross-range at apogee (right +)", r.apogee_crossrange, "m"});
  rows.insert(rows.begin() + 3, {"apogee_horizontal_speed_mps", "horizontal speed at apogee",
                                 r.apogee_horizontal_speed, "m/s"});
  rows.push_back(
      {"max_alpha_deg", "max angle of attack after rail exit", rad_to_deg(r.max_alpha), "deg"});
  if (r.table_range_evaluations > 0) {
    rows.push_back({"table_range_evaluations", "evaluations beyond the tables (held at the edge)",
                    static_cast<double>(r.table_range_evaluations), ""});
  }
  if (r.max_mach_beyond_tables > 0.0) {
    rows.push_back({"max_mach_beyond_tables", "Mach beyond the tables (clamped)",
                    r.max_mach_beyond_tables, ""});
  }
  if (r.max_alpha_beyond_tables > 0.0 || r.max_beta_beyond_tables > 0.0) {
    rows.push_back({"max_angle_beyond_tables_deg", "angle of attack or sideslip beyond the tables",
                    rad_to_deg(std::max(r.max_alpha_beyond_tables, r.max_beta_beyond_tables)),
                    "deg"});
  }
  return rows;
}

std::string format_table(const std::string& title, const std::vector<OutputRow>& rows,
                         const Display& display) {
  std::size_t width = 8;
  for (const auto& row : rows) width = std::max(width, row.label.size());
  std::ostringstream out;
  out << title << "\n";
  out << "  " << std::left << std::setw(static_cast<int>(width)) << "quantity"
      << "  " << std::right << std::setw(12) << "value"
      << "  unit\n";
  for (const auto& row : rows) {
    const double value = display.value_for(row.value, row.unit);
    out << "  " << std::left << std::setw(static_cast<int>(width)) << row.label << "  "
        << std::right << std::setw(12) << std::fixed
        << std::setprecision(std::abs(value) >= 100 ? 1 : 3) << value << "  "
        << display.unit_for(row.unit) << "\n";
  }
  return out.str();
}

std::string format_json(const std::vector<OutputRow>& rows,
                        const std::vector<std::pair<std::string, std::string>>& extra) {
  JsonObject j = JsonObject::object();
  for (const auto& [k, v] : extra) j[k] = v;
  for (const auto& row : rows) j[row.key] = json_number(row.value);
  return json_text(j);
}

std::string trajectory6d_csv(const std::vector<Trajectory6DSample>& samples) {
  CsvWriter csv;
  csv.header({"time_s",
              "x_m",
              "y_m",
              "altitude_m",
              "vx_mps",
              "vy_mps",
              "vz_mps",
              "speed_mps",
              "psi_deg",
              "theta_deg",
              "phi_deg",
              "p_degps",
              "q_degps",
              "r_degps",
              "alpha_deg",
              "beta_deg",
              "mach",
              "dynamic_pressure_Pa",
              "static_margin_cal",
              "on_rail"});
  for (const Trajectory6DSample& s : samples) {
    csv.numbers({s.time, s.position.x(), s.position.y(), -s.position.z(), s.velocity.x(),
                 s.velocity.y(), s.velocity.z(), s.velocity.norm(), rad_to_deg(s.psi),
                 rad_to_deg(s.theta), rad_to_deg(s.phi), rad_to_deg(s.rates.x()),
                 rad_to_deg(s.rates.y()), rad_to_deg(s.rates.z()), rad_to_deg(s.alpha),
                 rad_to_deg(s.beta), s.mach, s.dynamic_pressure, s.static_margin})
        .integer(s.on_rail ? 1 : 0)
        .end_row();
  }
  return csv.take();
}

std::string trajectory_csv(const std::vector<TrajectorySample>& samples) {
  CsvWriter csv;
  csv.header({"time_s", "downrange_m", "altitude_m", "velocity_x_mps", "velocity_up_mps",
              "speed_mps", "mach", "acceleration_mps2", "thrust_N", "drag_N", "mass_kg",
              "dynamic_pressure_Pa", "flight_path_angle_deg", "on_rail"});
  for (const TrajectorySample& s : samples) {
    csv.numbers({s.time, s.downrange, s.altitude, s.velocity_x, s.velocity_up, s.speed, s.mach,
                 s.acceleration, s.thrust, s.drag, s.mass, s.dynamic_pressure,
                 rad_to_deg(s.flight_path_angle)})
        .integer(s.on_rail ? 1 : 0)
        .end_row();
  }
  return csv.take();
}

void write_trajectory_csv(const std::filesystem::path& file,
                          const std::vector<TrajectorySample>& samples) {
  write_text_file(file, trajectory_csv(samples));
}

void write_trajectory6d_csv(const std::filesystem::path& file,
                            const std::vector<Trajectory6DSample>& samples) {
  write_text_file(file, trajectory6d_csv(samples));
}

}  // namespace caliber
