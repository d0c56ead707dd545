#include "studies/landing_output.hpp"

#include <cmath>
#include <sstream>

#include "lib/core/errors.hpp"
#include "lib/core/numbers.hpp"
#include "lib/core/units.hpp"
#include "lib/io/csv.hpp"

namespace caliber {

std::vector<OutputRow> descent_rows(const DescentResult& d, const Config& design) {
  std::vector<OutputRow> rows{
      {"landing_downrange_m", "landing point along the rail direction", d.landing_point.x(), "m"},
      {"landing_crossrange_m", "landing point right of the rail direction", d.landing_point.y(),
       "m"},
      {"landing_distance_m", "landing distance from the site", d.landing_point.norm(), "m"},
      {"landing_time_s", "time of landing", d.landing_time, "s"},
      {"descent_time_s", "descent time, apogee to landing", d.descent_time, "s"},
      {"landing_descent_rate_mps", "descent rate at landing", d.landing_descent_rate, "m/s"},
      {"landing_horizontal_speed_mps", "horizontal speed at landing", d.landing_horizontal_speed,
       "m/s"},
      {"landing_kinetic_energy_J", "kinetic energy at landing", d.landing_kinetic_energy, "J"},
      {"drift_m", "drift from apogee to landing", d.drift, "m"},
  };
  const std::vector<ParachuteConfig> none;
  const std::vector<ParachuteConfig>& chutes = design.recovery ? design.recovery->parachutes : none;
  for (std::size_t i = 0; i < d.deployments.size() && i < chutes.size(); ++i) {
    const DeploymentResult& p = d.deployments[i];
    const std::string& n = chutes[i].name;
    if (!p.deployed) {
      rows.push_back({n + "_deployed", n + ": deployed (0: landed first)", 0.0, ""});
      continue;
    }
    rows.push_back({n + "_deployment_time_s", n + ": deployment time", p.time, "s"});
    rows.push_back({n + "_deployment_altitude_m", n + ": deployment altitude", p.altitude, "m"});
    rows.push_back(
        {n + "_peak_load_factor", n + ": opening load / weight", p.peak_load_factor, ""});
    rows.push_back(
        {n + "_descent_rate_mps", n + ": descent rate under it", p.descent_rate_end, "m/s"});
  }
  if (d.ballistic) rows.push_back({"ballistic", "ballistic landing (no parachute open)", 1.0, ""});
  return rows;
}

std::string descent_csv(const std::vector<DescentSample>& track) {
  CsvWriter out;
  out.header({"time_s", "x_m", "y_m", "altitude_m", "vx_mps", "vy_mps", "vz_mps", "drag_area_m2"});
  for (const DescentSample& s : track) {
    out.numbers({s.time, s.position.x(), s.position.y(), -s.position.z(), s.velocity.x(),
                 s.velocity.y(), s.velocity.z(), s.drag_area})
        .end_row();
  }
  return out.take();
}

std::string data_range_notes(double above_atmosphere_data, double above_wind_data,
                             const Display& display) {
  const auto height = [&](double x) {
    return format_number(std::round(display.value(x, Quantity::length))) + " " +
           std::string(display.unit(Quantity::length));
  };
  std::ostringstream out;
  if (above_atmosphere_data > 0.0) {
    out << "note: the apogee lies " << height(above_atmosphere_data)
        << " above the top of the measured atmosphere (the air there continues with the ISA "
           "lapse rates)\n";
  }
  if (above_wind_data > 0.0) {
    out << "note: the apogee lies " << height(above_wind_data)
        << " above the top of the wind profile (its last wind is held there)\n";
  }
  return out.str();
}

LaunchSite launch_site(const Config& c) {
  if (!c.site.latitude || !c.site.longitude || !c.rail.azimuth) {
    throw InputError(
        "a map of the flight needs site.latitude, site.longitude and rail.azimuth in the design "
        "file");
  }
  LaunchSite s;
  s.latitude = *c.site.latitude;
  s.longitude = *c.site.longitude;
  s.altitude = c.site.altitude;
  s.azimuth = *c.rail.azimuth;
  return s;
}

KmlScene flight_kml_scene(const Config& c, const std::vector<Eigen::Vector3d>& ascent,
                          const std::vector<DescentSample>& descent) {
  KmlScene scene;
  scene.name = c.name + ": nominal flight";
  scene.site = launch_site(c);
  scene.marks.push_back({"launch site", Eigen::Vector3d::Zero(), c.name});
  if (ascent.size() >= 2) scene.paths.push_back({"ascent", ascent, 0xff0000ff, 3.0});
  if (descent.size() >= 2) {
    KmlPath down{"descent", {}, 0xffff0000, 3.0};
    for (const DescentSample& s : descent) down.points.push_back(s.position);
    scene.paths.push_back(down);
    const Eigen::Vector3d land = descent.back().position;
    std::ostringstream text;
    text << "landing " << format_number(std::round(descent.back().time)) << " s after ignition, "
         << format_number(std::round(std::hypot(land.x(), land.y()))) << " m from the site";
    scene.marks.push_back({"landing", {land.x(), land.y(), 0.0}, text.str()});
  }
  return scene;
}

KmlScene dispersion_kml_scene(const Config& c, const std::vector<Eigen::Vector2d>& points,
                              const LandingDispersion& dispersion) {
  KmlScene scene;
  scene.name = c.name + ": landing dispersion of " + std::to_string(points.size()) + " samples";
  scene.site = launch_site(c);
  scene.marks.push_back({"launch site", Eigen::Vector3d::Zero(), c.name});
  for (const DispersionEllipse& e : dispersion.ellipses) {
    const std::string name =
        format_number(std::round(100.0 * e.probability)) + " % landing ellipse";
    scene.areas.push_back({name, e.outline(), 0xff00ffff, 0x3000ffff});
  }
  if (c.requirements.landing_radius) {
    const DispersionEllipse circle{0.0, Eigen::Vector2d::Zero(), *c.requirements.landing_radius,
                                   *c.requirements.landing_radius, 0.0};
    scene.areas.push_back({"landing radius " + format_number(*c.requirements.landing_radius) + " m",
                           circle.outline(), 0xff00ff00, 0x2000ff00});
  }
  for (std::size_t i = 0; i < points.size(); ++i) {
    scene.marks.push_back(
        {"landing " + std::to_string(i + 1), {points[i].x(), points[i].y(), 0.0}, ""});
  }
  return scene;
}

}  // namespace caliber
