#pragma once
// Plots of the design report drawn as SVG in C++ (no gnuplot needed, so they are in every
// report): the 6DOF trajectory with its ground track, and the Monte Carlo landing map.
#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "sim/flight6d.hpp"
#include "sim/landing.hpp"

namespace caliber {

/// A panel of an SVG figure: lines (polylines; closed ones are outlines), dots and labelled
/// marks in data coordinates [m]. Equal-aspect panels draw one metre the same on both axes.
struct SvgPanel {
  struct Line {
    std::vector<Eigen::Vector2d> points;
    std::string colour = "#1f4e9c";
    double width = 2.0;
    bool dashed = false, closed = false;
    std::string label;  ///< legend entry (empty: none)
  };
  struct Mark {
    Eigen::Vector2d at;
    std::string colour, label, shape = "circle";  ///< shape: circle, triangle, cross
  };
  std::string title, x_label, y_label;
  bool equal_aspect = false;
  /// y grows downward: with x downrange and y right of it, the view from above (a map).
  bool y_down = false;
  std::vector<Line> lines;
  std::vector<Eigen::Vector2d> dots;
  std::string dot_colour = "#4a7fd4";
  std::vector<Mark> marks;
};

/// Panels side by side in one SVG document `width` x `height` px, each with axes, ticks at
/// 1-2-5 steps, grid, title and legend. Non-finite points are skipped.
std::string svg_figure(const std::vector<SvgPanel>& panels, int width, int height);

/// 1-2-5 tick step for a range spanning `span` with about `ticks` intervals.
double nice_tick_step(double span, int ticks = 5);

/// The 6DOF ascent: altitude over downrange, and the ground track (downrange x, cross-range y
/// right of the rail direction), the launch point and the apogee marked. Empty when the
/// trajectory is.
std::string trajectory_svg(const std::vector<Trajectory6DSample>& trajectory);

/// The landing points with the 1, 2 and 3 sigma ellipses (39.3, 86.5, 98.9 % of the bivariate
/// normal of their mean and covariance), the launch site, the mean landing point and, when
/// given, the landing radius requirement as a circle about the site [m]. At most `max_dots`
/// points are drawn (the first ones).
std::string landing_svg(const std::vector<Eigen::Vector2d>& points,
                        const LandingDispersion& dispersion, std::optional<double> landing_radius,
                        std::size_t max_dots = 4000);

/// Probability inside the k-sigma ellipse of a bivariate normal: 1 - exp(-k^2 / 2).
double sigma_ellipse_probability(double k);

}  // namespace caliber
