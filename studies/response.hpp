#pragma once
// The aerodynamic-response study of docs/models.md: free flight (no gravity, no thrust) from
// 100 m/s horizontal with an initial disturbance, damping on and off. Computed into a result
// struct; text, CSV and gnuplot renderers take it.
#include <filesystem>
#include <string>
#include <vector>

#include "lib/io/config.hpp"
#include "sim/flight6d.hpp"

namespace caliber {

/// Settling and oscillation of one response.
struct ResponseMetrics {
  double settling_time =
      0.0;  ///< [s] last time outside 5 % of the initial deviation; NaN: never settles
  double damped_frequency = 0.0;  ///< [rad/s] from the zero crossings; NaN: no oscillation
  double amplitude = 0.0;         ///< [rad] initial deviation of the measured angle
  std::string signal;             ///< "alpha" or "beta"
};

/// Settling time (5 % band around the final value) and damped natural frequency (mean
/// spacing of the zero crossings of x - x_final) of a sampled response x(t).
ResponseMetrics response_metrics(const std::vector<double>& t, const std::vector<double>& x);

/// One free flight of the study.
struct ResponseRun {
  std::string case_name;  ///< "case1_alpha8", ...
  bool damping = true;
  std::vector<Trajectory6DSample> trajectory;
  ResponseMetrics metrics;   ///< of alpha or beta, whichever deviates more
  std::string file() const;  ///< its CSV: case_name + "_damped.csv" or "_undamped.csv"
};

/// The study: the vehicle it flew and the six runs.
struct ResponseStudy {
  std::string design;
  double altitude = 0.0;                             ///< [m] site altitude
  double mass = 0.0, cg = 0.0, pitch_inertia = 0.0;  ///< burnout state [kg, m, kg m^2]
  std::vector<std::string> cases;                    ///< case names in order
  std::vector<ResponseRun> runs;                     ///< per case: damping on, then off
};

/// Flies the three cases of models.md — (alpha, beta) = (8, 0) deg, (8, 8) deg, and (0, 0)
/// with a 10 m/s wind at 90 deg — with damping on and off, on the design's burnout mass, CG
/// and inertia at the site altitude, for 20 s.
ResponseStudy compute_response_study(const Config& config);
std::string format_response_text(const ResponseStudy& study, const Display& display = Display());
/// One run's trajectory: time, alpha, beta, the Euler angles and the rates, in degrees.
std::string response_run_csv(const ResponseRun& run);
std::string response_summary_csv(const ResponseStudy& study);
std::string response_gnuplot_script(const ResponseStudy& study);

/// Computes the study, writes one CSV per run, a summary CSV and plots to `dir`; returns the
/// printed summary.
std::string run_response_study(const Config& config, const std::filesystem::path& dir);

}  // namespace caliber
