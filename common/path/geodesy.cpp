#include "path/geodesy.hpp"

#include <Eigen/Dense>
#include <cmath>
#include <stdexcept>
#include <string>

#include "core/angles.hpp"

namespace curvetrack::path {
namespace {

constexpr double kDegToRad = kPi / 180.0;

void check_geodetic(const Geodetic& g, bool check_longitude)
{
  if (!std::isfinite(g.lat_deg) || !std::isfinite(g.lon_deg) || !std::isfinite(g.height)) {
    throw std::invalid_argument("geodetic coordinates must be finite");
  }
  if (std::abs(g.lat_deg) > 90.0) {
    throw std::invalid_argument("latitude " + std::to_string(g.lat_deg) + " deg is outside [-90, 90]");
  }
  if (check_longitude && std::abs(g.lon_deg) > 180.0) {
    throw std::invalid_argument("longitude " + std::to_string(g.lon_deg) + " deg is outside [-180, 180]");
  }
}

}  // namespace

Eigen::Vector3d geodetic_to_ecef(const Geodetic& g)
{
  check_geodetic(g, false);
  const double lat = g.lat_deg * kDegToRad;
  const double lon = g.lon_deg * kDegToRad;
  const double sin_lat = std::sin(lat);
  const double cos_lat = std::cos(lat);
  const double n = kWgs84SemiMajorAxis / std::sqrt(1.0 - kWgs84EccentricitySquared * sin_lat * sin_lat);
  return {(n + g.height) * cos_lat * std::cos(lon), (n + g.height) * cos_lat * std::sin(lon),
          (n * (1.0 - kWgs84EccentricitySquared) + g.height) * sin_lat};
}

Geodetic ecef_to_geodetic(const Eigen::Vector3d& ecef)
{
  if (!ecef.allFinite()) throw std::invalid_argument("ECEF coordinates must be finite");
  const double a = kWgs84SemiMajorAxis;
  const double e2 = kWgs84EccentricitySquared;
  const double b = a * (1.0 - kWgs84Flattening);
  const double ep2 = (a * a - b * b) / (b * b);
  const double x = ecef.x(), y = ecef.y(), z = ecef.z();
  const double p = std::hypot(x, y);
  // Bowring's formula as the start, then fixed-point iterations on the latitude (converges in 2-3).
  const double theta = std::atan2(z * a, p * b);
  double lat = std::atan2(z + ep2 * b * std::pow(std::sin(theta), 3), p - e2 * a * std::pow(std::cos(theta), 3));
  double h = 0.0;
  for (int iteration = 0; iteration < 10; ++iteration) {
    const double sin_lat = std::sin(lat);
    const double n = a / std::sqrt(1.0 - e2 * sin_lat * sin_lat);
    // Height valid at every latitude (no division by cos(lat)).
    h = p * std::cos(lat) + z * sin_lat - a * a / n;
    const double next = std::atan2(z, p * (1.0 - e2 * n / (n + h)));
    if (std::abs(next - lat) < 1e-15) { lat = next; break; }
    lat = next;
  }
  {
    const double sin_lat = std::sin(lat);
    const double n = a / std::sqrt(1.0 - e2 * sin_lat * sin_lat);
    h = p * std::cos(lat) + z * sin_lat - a * a / n;
  }
  Geodetic g;
  g.lat_deg = lat / kDegToRad;
  g.lon_deg = std::atan2(y, x) / kDegToRad;
  g.height = h;
  return g;
}

LocalEnu::LocalEnu(double origin_lat_deg, double origin_lon_deg, double origin_height)
{
  origin_ = {origin_lat_deg, origin_lon_deg, origin_height};
  check_geodetic(origin_, true);
  origin_ecef_ = geodetic_to_ecef(origin_);
  const double lat = origin_lat_deg * kDegToRad;
  const double lon = origin_lon_deg * kDegToRad;
  const double sl = std::sin(lat), cl = std::cos(lat), so = std::sin(lon), co = std::cos(lon);
  ecef_to_enu_ << -so, co, 0.0,  //
      -sl * co, -sl * so, cl,    //
      cl * co, cl * so, sl;
}

Eigen::Vector3d LocalEnu::to_enu(const Geodetic& g) const { return ecef_to_enu_ * (geodetic_to_ecef(g) - origin_ecef_); }

Geodetic LocalEnu::to_geodetic(const Eigen::Vector3d& enu) const
{
  if (!enu.allFinite()) throw std::invalid_argument("ENU coordinates must be finite");
  return ecef_to_geodetic(origin_ecef_ + ecef_to_enu_.transpose() * enu);
}

Eigen::Vector2d LocalEnu::to_east_north(double lat_deg, double lon_deg) const
{
  Geodetic g{lat_deg, lon_deg, 0.0};
  check_geodetic(g, true);
  const Eigen::Vector3d enu = to_enu(g);
  return {enu.x(), enu.y()};
}

Geodetic LocalEnu::from_east_north(double east, double north) const
{
  if (!std::isfinite(east) || !std::isfinite(north)) throw std::invalid_argument("ENU coordinates must be finite");
  // Find the up component that puts the point on the ellipsoid: dh/dup is the cosine between
  // the two local verticals, ~1 within a few hundred km, so the plain iteration converges fast.
  double up = -origin_.height;
  Geodetic g = to_geodetic({east, north, up});
  for (int iteration = 0; iteration < 20 && std::abs(g.height) > 1e-10; ++iteration) {
    up -= g.height;
    g = to_geodetic({east, north, up});
  }
  return g;
}

}  // namespace curvetrack::path
