#include "sim/landing.hpp"

#include <Eigen/Eigenvalues>
#include <cmath>
#include <numbers>
#include <string>

#include "lib/core/errors.hpp"
#include "lib/core/numbers.hpp"

namespace caliber {

double ellipse_radius_factor(double p) {
  if (!(p > 0.0 && p < 1.0)) {
    throw InputError(
        "landing dispersion: expected an ellipse probability between 0 and 1 "
        "(exclusive), got " +
        format_number(p));
  }
  return std::sqrt(-2.0 * std::log1p(-p));
}

bool DispersionEllipse::contains(const Eigen::Vector2d& p) const {
  const Eigen::Vector2d d = p - center;
  const double c = std::cos(orientation), s = std::sin(orientation);
  const double u = c * d.x() + s * d.y(), v = -s * d.x() + c * d.y();
  // A degenerate ellipse (b = 0: every sample on a line; a = 0: all at one point) holds the
  // points of its segment, to rounding of the rotation.
  const double slack = 1e-9 * std::max(semi_major, d.norm());
  if (semi_minor == 0.0) return std::abs(v) <= slack && std::abs(u) <= semi_major + slack;
  const double x = u / semi_major, y = v / semi_minor;
  return x * x + y * y <= 1.0;
}

std::vector<Eigen::Vector2d> DispersionEllipse::outline(int vertices) const {
  if (vertices < 3) {
    throw InputError("landing dispersion: an ellipse outline needs at least 3 vertices, got " +
                     std::to_string(vertices));
  }
  std::vector<Eigen::Vector2d> out;
  out.reserve(static_cast<std::size_t>(vertices));
  const double c = std::cos(orientation), s = std::sin(orientation);
  for (int k = 0; k < vertices; ++k) {
    const double a = 2.0 * std::numbers::pi * k / vertices;
    const double u = semi_major * std::cos(a), v = semi_minor * std::sin(a);
    out.emplace_back(center.x() + c * u - s * v, center.y() + s * u + c * v);
  }
  return out;
}

DispersionEllipse dispersion_ellipse(const Eigen::Vector2d& mean, const Eigen::Matrix2d& cov,
                                     double probability) {
  const double k = ellipse_radius_factor(probability);
  const double scale = std::max(1.0, cov.cwiseAbs().maxCoeff());
  if (!cov.allFinite() || !mean.allFinite() || std::abs(cov(0, 1) - cov(1, 0)) > 1e-12 * scale) {
    throw InputError("landing dispersion: the covariance must be a finite symmetric matrix");
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> es(cov);
  const Eigen::Vector2d lambda = es.eigenvalues();  // increasing
  if (lambda[0] < -1e-12 * scale) {
    throw InputError(
        "landing dispersion: the covariance is not positive semi-definite "
        "(eigenvalue " +
        format_number(lambda[0]) + " m^2)");
  }
  DispersionEllipse e;
  e.probability = probability;
  e.center = mean;
  e.semi_major = k * std::sqrt(std::max(lambda[1], 0.0));
  e.semi_minor = k * std::sqrt(std::max(lambda[0], 0.0));
  const Eigen::Vector2d major = es.eigenvectors().col(1);
  double angle = std::atan2(major.y(), major.x());
  if (angle <= -std::numbers::pi / 2) angle += std::numbers::pi;
  if (angle > std::numbers::pi / 2) angle -= std::numbers::pi;
  e.orientation = angle;
  return e;
}

namespace {

void check_points(std::span<const Eigen::Vector2d> points, std::size_t minimum) {
  if (points.size() < minimum) {
    throw InputError("landing dispersion: needs at least " + std::to_string(minimum) +
                     " landing points, got " + std::to_string(points.size()));
  }
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (!points[i].allFinite()) {
      throw InputError("landing dispersion: landing point " + std::to_string(i + 1) +
                       " is not finite (" + format_number(points[i].x()) + ", " +
                       format_number(points[i].y()) + ")");
    }
  }
}

}  // namespace

LandingDispersion landing_dispersion(std::span<const Eigen::Vector2d> points) {
  check_points(points, 3);
  LandingDispersion d;
  d.count = static_cast<int>(points.size());
  const double n = static_cast<double>(points.size());
  for (const Eigen::Vector2d& p : points) d.mean += p;
  d.mean /= n;
  for (const Eigen::Vector2d& p : points) {
    const Eigen::Vector2d r = p - d.mean;
    d.covariance += r * r.transpose();
  }
  d.covariance /= n - 1.0;
  return landing_dispersion(d.count, d.mean, d.covariance);
}

LandingDispersion landing_dispersion(int count, const Eigen::Vector2d& mean,
                                     const Eigen::Matrix2d& covariance) {
  if (count < 3 || !mean.allFinite() || !covariance.allFinite()) {
    throw InputError("landing dispersion: expected at least 3 finite landing points, got " +
                     std::to_string(count));
  }
  LandingDispersion d;
  d.count = count;
  d.mean = mean;
  d.covariance = covariance;
  d.covariance(1, 0) = d.covariance(0, 1);
  const double levels[3] = {0.50, 0.95, 0.99};
  for (int i = 0; i < 3; ++i) d.ellipses[i] = dispersion_ellipse(d.mean, d.covariance, levels[i]);
  return d;
}

Probability probability_within(std::span<const Eigen::Vector2d> points,
                               const Eigen::Vector2d& center, double radius) {
  check_points(points, 1);
  if (!(std::isfinite(radius) && radius >= 0.0) || !center.allFinite()) {
    throw InputError(
        "landing dispersion: expected a finite radius >= 0 m around a finite "
        "point, got radius " +
        format_number(radius));
  }
  long k = 0;
  for (const Eigen::Vector2d& p : points) k += (p - center).norm() <= radius;
  return wilson_interval(k, static_cast<long>(points.size()));
}

Probability probability_inside(std::span<const Eigen::Vector2d> points,
                               const DispersionEllipse& ellipse) {
  check_points(points, 1);
  long k = 0;
  for (const Eigen::Vector2d& p : points) k += ellipse.contains(p);
  return wilson_interval(k, static_cast<long>(points.size()));
}

}  // namespace caliber
