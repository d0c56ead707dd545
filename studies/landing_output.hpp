#pragma once
// The descent and landing as users take them: summary rows, the descent track as CSV, and the
// flight and the landing area on a map (KML, lib/io/kml.hpp) placed at the design's site.
#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "lib/io/config.hpp"
#include "lib/io/kml.hpp"
#include "sim/descent.hpp"
#include "sim/landing.hpp"
#include "studies/output.hpp"

namespace caliber {

/// Rows of a descent: landing point, time, speeds, drift, and per parachute (named after the
/// design's recovery section, in its order) its deployment and the descent rate under it.
std::vector<OutputRow> descent_rows(const DescentResult& d, const Config& design);

/// A descent track as CSV: t, launch-frame position (altitude up), velocity, drag area.
std::string descent_csv(const std::vector<DescentSample>& track);

/// Notes for a flight that went beyond its measured data (empty when it did not).
std::string data_range_notes(double above_atmosphere_data, double above_wind_data,
                             const Display& display = Display());

/// The design's site on the Earth: site.latitude, longitude, altitude and rail.azimuth.
/// Throws InputError naming the missing keys when the design has no position.
LaunchSite launch_site(const Config& design);

/// The nominal flight on a map: the ascent through `ascent` points and the descent track
/// (launch frame, m), the launch site and the landing point.
KmlScene flight_kml_scene(const Config& design, const std::vector<Eigen::Vector3d>& ascent,
                          const std::vector<DescentSample>& descent);

/// The Monte Carlo landing area on a map: every landing point, the 50, 95 and 99 % ellipses of
/// the dispersion, the launch site and, when given, the landing radius of the requirements as
/// a circle around the site.
KmlScene dispersion_kml_scene(const Config& design, const std::vector<Eigen::Vector2d>& points,
                              const LandingDispersion& dispersion);

}  // namespace caliber
