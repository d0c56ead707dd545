#pragma once
// Landing dispersion: the statistics of a set of landing points (Monte Carlo samples) in the
// launch frame's ground plane (x along the rail direction, y to its right).
#include <Eigen/Core>
#include <array>
#include <span>
#include <vector>

#include "sim/statistics.hpp"

namespace caliber {

/// [1] the radius factor k of the ellipse that holds a fraction p of a bivariate normal:
/// (x - mu)^T C^-1 (x - mu) is chi-square with 2 degrees of freedom, whose CDF is
/// 1 - exp(-k^2 / 2), so k^2 = -2 ln(1 - p) (k = 1.177 for 50 %, 2.448 for 95 %, 3.035 for
/// 99 %). Throws InputError unless 0 < p < 1.
double ellipse_radius_factor(double probability);

/// An ellipse in the ground plane.
struct DispersionEllipse {
  double probability = 0.0;  ///< fraction of the fitted bivariate normal inside
  Eigen::Vector2d center = Eigen::Vector2d::Zero();  ///< [m] (x, y)
  double semi_major = 0.0;                           ///< [m]
  double semi_minor = 0.0;                           ///< [m]
  double orientation = 0.0;  ///< [rad] of the major axis from X toward Y, in (-pi/2, pi/2]

  /// True when the point [m] lies inside or on the ellipse.
  bool contains(const Eigen::Vector2d& p) const;
  /// `vertices` points [m] evenly spaced in the ellipse's parameter, counterclockwise in the
  /// (x, y) plane starting at the +major-axis end; the first is not repeated at the end.
  std::vector<Eigen::Vector2d> outline(int vertices = 72) const;
};

/// The ellipse of a bivariate normal N(mean, covariance) that holds `probability` of it:
/// semi-axes k sqrt(lambda_i) along the covariance's eigenvectors, k from
/// ellipse_radius_factor. Throws InputError for a covariance that is not symmetric positive
/// semi-definite or a probability outside (0, 1).
DispersionEllipse dispersion_ellipse(const Eigen::Vector2d& mean, const Eigen::Matrix2d& covariance,
                                     double probability);

/// The statistics of a set of landing points.
struct LandingDispersion {
  int count = 0;
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();        ///< [m]
  Eigen::Matrix2d covariance = Eigen::Matrix2d::Zero();  ///< [m^2] unbiased (n - 1)
  /// The 50, 95 and 99 % ellipses of the bivariate normal with the sample mean and
  /// covariance (the sampling error of those is not included: with n points the axes are
  /// known to about 1/sqrt(2 n)).
  std::array<DispersionEllipse, 3> ellipses;
};

/// Mean, covariance and ellipses of landing points [m]. Throws InputError for fewer than three
/// points or a non-finite one.
LandingDispersion landing_dispersion(std::span<const Eigen::Vector2d> points);
/// The same from moments computed elsewhere (a Monte Carlo summary streams them): `count`
/// points (at least three) of this mean [m] and unbiased covariance [m^2].
LandingDispersion landing_dispersion(int count, const Eigen::Vector2d& mean,
                                     const Eigen::Matrix2d& covariance);

/// The fraction of the points within `radius` [m] of `center` [m] (on the circle counts as
/// inside), with its Wilson 95 % interval. Throws InputError for no points, a non-finite point
/// or a radius that is negative or not finite.
Probability probability_within(std::span<const Eigen::Vector2d> points,
                               const Eigen::Vector2d& center, double radius);

/// The fraction of the points inside an ellipse, with its Wilson 95 % interval (how well the
/// bivariate normal describes the sample: about the ellipse's probability when it does).
Probability probability_inside(std::span<const Eigen::Vector2d> points,
                               const DispersionEllipse& ellipse);

}  // namespace caliber
