#include <gtest/gtest.h>

#include <cmath>

#include "core/angles.hpp"
#include "path/geodesy.hpp"
#include "path_fixtures.hpp"

using curvetrack::kPi;
using namespace curvetrack::path;

namespace {

// Meridian and prime-vertical radii of curvature of WGS-84 at latitude phi (independent formulas).
double meridian_radius(double phi)
{
  const double s = std::sin(phi);
  return kWgs84SemiMajorAxis * (1 - kWgs84EccentricitySquared) / std::pow(1 - kWgs84EccentricitySquared * s * s, 1.5);
}
double prime_vertical_radius(double phi)
{
  const double s = std::sin(phi);
  return kWgs84SemiMajorAxis / std::sqrt(1 - kWgs84EccentricitySquared * s * s);
}
constexpr double kDeg = kPi / 180.0;

}  // namespace

TEST(Geodesy, EcefRoundTrip)
{
  for (const double lat : {-90.0, -89.9999, -45.0, -1e-9, 0.0, 12.3456, 34.0245, 60.0, 89.99, 90.0}) {
    for (const double lon : {-180.0, -113.7, 0.0, 113.7068, 179.9}) {
      for (const double h : {-100.0, 0.0, 1500.0, 20000.0}) {
        const Geodetic g{lat, lon, h};
        const Geodetic back = ecef_to_geodetic(geodetic_to_ecef(g));
        EXPECT_NEAR(back.lat_deg, lat, 1e-11) << lat << " " << lon << " " << h;
        if (std::abs(lat) < 90.0) {
          EXPECT_NEAR(std::remainder(back.lon_deg - lon, 360.0), 0.0, 1e-11);
        }
        EXPECT_NEAR(back.height, h, 1e-6) << lat << " " << lon << " " << h;
      }
    }
  }
}

TEST(Geodesy, KnownEcefPoints)
{
  const Eigen::Vector3d equator = geodetic_to_ecef({0.0, 0.0, 0.0});
  EXPECT_NEAR(equator.x(), kWgs84SemiMajorAxis, 1e-9);
  EXPECT_NEAR(equator.y(), 0.0, 1e-9);
  const Eigen::Vector3d pole = geodetic_to_ecef({90.0, 0.0, 0.0});
  EXPECT_NEAR(pole.z(), kWgs84SemiMajorAxis * (1.0 - kWgs84Flattening), 1e-6);  // b = 6356752.314 m
  EXPECT_NEAR(pole.z(), 6356752.314245, 1e-5);
}

TEST(Geodesy, ThousandthOfADegreeOfLatitudeIsAboutOneHundredElevenMetresNorth)
{
  // Published: 1 deg of latitude = 110574 m at the equator, 111132 m at 45 deg.
  struct Case { double lat; double metres_per_degree; };
  for (const Case c : {Case{0.0, 110574.0}, Case{45.0, 111132.0}}) {
    const LocalEnu enu(c.lat - 0.0005, 20.0);
    const Eigen::Vector2d en = enu.to_east_north(c.lat + 0.0005, 20.0);
    EXPECT_NEAR(en.y(), c.metres_per_degree * 0.001, 0.002) << c.lat;
    EXPECT_NEAR(en.x(), 0.0, 1e-9);
  }
  // And exactly against the meridian radius at the paper's airfield (chord = arc to 1e-9 here).
  const double lat = 34.0245;
  const LocalEnu enu(lat, 113.7068);
  const Eigen::Vector3d north = enu.to_enu({lat + 0.001, 113.7068, 0.0});
  EXPECT_NEAR(north.y(), meridian_radius((lat + 0.0005) * kDeg) * 0.001 * kDeg, 1e-6);
  EXPECT_NEAR(north.x(), 0.0, 1e-9);
  EXPECT_NEAR(north.z(), -north.y() * north.y() / (2.0 * 6.371e6), 2e-5);  // below the tangent plane
  const Eigen::Vector3d east = enu.to_enu({lat, 113.7078, 0.0});
  EXPECT_NEAR(east.x(), prime_vertical_radius(lat * kDeg) * std::cos(lat * kDeg) * 0.001 * kDeg, 1e-6);
  EXPECT_GT(east.x(), 92.0);  // ~92.3 m at 34 deg
  EXPECT_NEAR(east.y(), 0.0, 1e-3);  // the parallel bends slightly toward the pole
}

TEST(Geodesy, LocalEnuRoundTrips)
{
  const LocalEnu enu(34.0245, 113.7068, 0.0);
  EXPECT_NEAR(enu.to_enu({34.0245, 113.7068, 0.0}).norm(), 0.0, 1e-9);
  for (const auto& lat_lon : curvetrack::path::testing::table2_lat_lon()) {
    const Eigen::Vector2d en = enu.to_east_north(lat_lon[0], lat_lon[1]);
    const Geodetic back = enu.from_east_north(en.x(), en.y());
    EXPECT_NEAR(back.lat_deg, lat_lon[0], 1e-11);
    EXPECT_NEAR(back.lon_deg, lat_lon[1], 1e-11);
    EXPECT_NEAR(back.height, 0.0, 1e-8);
    const Geodetic g{lat_lon[0], lat_lon[1], 123.0};
    const Geodetic g_back = enu.to_geodetic(enu.to_enu(g));
    EXPECT_NEAR(g_back.lat_deg, g.lat_deg, 1e-11);
    EXPECT_NEAR(g_back.lon_deg, g.lon_deg, 1e-11);
    EXPECT_NEAR(g_back.height, 123.0, 1e-6);
  }
  for (const double e : {-3000.0, 0.0, 250.0, 5000.0}) {
    for (const double n : {-4000.0, 0.0, 777.0}) {
      const Geodetic g = enu.from_east_north(e, n);
      const Eigen::Vector2d en = enu.to_east_north(g.lat_deg, g.lon_deg);
      EXPECT_NEAR(en.x(), e, 1e-7);
      EXPECT_NEAR(en.y(), n, 1e-7);
    }
  }
}

TEST(Geodesy, RefusesBadCoordinates)
{
  EXPECT_THROW(LocalEnu(91.0, 0.0), std::invalid_argument);
  EXPECT_THROW(LocalEnu(0.0, 181.0), std::invalid_argument);
  EXPECT_THROW(LocalEnu(NAN, 0.0), std::invalid_argument);
  const LocalEnu enu(34.0, 113.0);
  EXPECT_THROW(enu.to_east_north(-90.5, 0.0), std::invalid_argument);
  EXPECT_THROW(enu.to_east_north(0.0, INFINITY), std::invalid_argument);
  EXPECT_THROW(enu.from_east_north(NAN, 0.0), std::invalid_argument);
  EXPECT_THROW(ecef_to_geodetic({NAN, 0.0, 0.0}), std::invalid_argument);
}
