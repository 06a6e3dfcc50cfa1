// Paths shared by the path tests.
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <vector>

#include "core/angles.hpp"

namespace curvetrack::path::testing {

// N control points on a circle of radius r about (cx, cy), counter-clockwise, first at angle 0.
inline std::vector<Eigen::Vector2d> circle_points(int n, double r, double cx = 0.0, double cy = 0.0)
{
  std::vector<Eigen::Vector2d> points;
  for (int k = 0; k < n; ++k) {
    const double a = 2.0 * kPi * k / n;
    points.push_back({cx + r * std::cos(a), cy + r * std::sin(a)});
  }
  return points;
}

// The gentle S of deploy/paths/training.yaml.
inline std::vector<Eigen::Vector2d> training_points()
{
  return {{0, 0}, {1000, 800}, {1200, 0}, {1400, -800}, {2400, 0}};
}

// An irregular open path with strongly varying curvature.
inline std::vector<Eigen::Vector2d> wiggly_points()
{
  return {{0, 0}, {120, 30}, {200, 160}, {150, 260}, {260, 330}, {400, 300}, {430, 150}, {600, 120}};
}

// Table 2 of the paper: [lat, lon] degrees, WP1 == WP8 (closed).
inline std::vector<Eigen::Vector2d> table2_lat_lon()
{
  return {{34.0245, 113.7068}, {34.0288, 113.7032}, {34.0240, 113.7012}, {34.0198, 113.7040},
          {34.0282, 113.7096}, {34.0247, 113.7114}, {34.0212, 113.7106}, {34.0245, 113.7068}};
}

}  // namespace curvetrack::path::testing
