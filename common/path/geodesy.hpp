// WGS-84 geodetic coordinates <-> a local East-North-Up frame about an origin.
//
// Exact, not a flat-earth approximation: geodetic -> ECEF (closed form) -> rotation into the tangent
// frame at the origin, and back through ECEF -> geodetic (Bowring's start, iterated to machine
// precision). A waypoint on the ellipsoid (h = 0) a few km from the origin lies a little below the
// tangent plane (up ~ -d^2 / 2R, about -0.08 m at 1 km); paths use its east/north components.
#pragma once

#include <Eigen/Core>

namespace curvetrack::path {

// WGS-84 ellipsoid.
constexpr double kWgs84SemiMajorAxis = 6378137.0;               // a [m]
constexpr double kWgs84Flattening = 1.0 / 298.257223563;        // f
constexpr double kWgs84EccentricitySquared = kWgs84Flattening * (2.0 - kWgs84Flattening);  // e^2

struct Geodetic {
  double lat_deg = 0.0;   // latitude [deg], north positive
  double lon_deg = 0.0;   // longitude [deg], east positive
  double height = 0.0;    // above the ellipsoid [m]
};

// Throw std::invalid_argument for a non-finite input or |lat| > 90 deg.
Eigen::Vector3d geodetic_to_ecef(const Geodetic& g);
Geodetic ecef_to_geodetic(const Eigen::Vector3d& ecef);

// The local ENU frame about one origin (x east, y north, z up).
class LocalEnu {
 public:
  // Throws std::invalid_argument for a non-finite origin, |lat| > 90 or |lon| > 180 deg.
  LocalEnu(double origin_lat_deg, double origin_lon_deg, double origin_height = 0.0);

  const Geodetic& origin() const { return origin_; }

  Eigen::Vector3d to_enu(const Geodetic& g) const;
  Geodetic to_geodetic(const Eigen::Vector3d& enu) const;

  // East/north of a point on the ellipsoid (h = 0), and back: the point on the ellipsoid whose
  // ENU east/north are (east, north), found by solving for its up component.
  Eigen::Vector2d to_east_north(double lat_deg, double lon_deg) const;
  Geodetic from_east_north(double east, double north) const;

 private:
  Geodetic origin_;
  Eigen::Vector3d origin_ecef_;
  Eigen::Matrix3d ecef_to_enu_;  // rows: east, north, up unit vectors in ECEF
};

}  // namespace curvetrack::path
