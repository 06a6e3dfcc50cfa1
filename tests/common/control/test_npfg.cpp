// NPFG guidance (control/npfg.hpp): hand-checked cases, the wind triangle, infeasible winds,
// mirror symmetry, and closed-loop convergence of a wind-drifted unicycle onto a line and a circle.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "control/npfg.hpp"
#include "core/angles.hpp"

namespace curvetrack::control {
namespace {

NpfgInput on_straight_track(double ground_speed)
{
  NpfgInput in;
  in.path_tangent = Eigen::Vector2d::UnitX();
  in.ground_velocity = Eigen::Vector2d(ground_speed, 0.0);
  in.airspeed_nominal = 15.0;
  in.airspeed_max = 18.0;
  return in;
}

TEST(Npfg, OnAStraightTrackInStillAirItFliesTheTangent)
{
  const NpfgOutput out = npfg_guidance(on_straight_track(15.0), NpfgParams{});
  EXPECT_NEAR(out.lateral_acceleration, 0.0, 1e-9);
  EXPECT_NEAR(out.bearing.x(), 1.0, 1e-12);
  EXPECT_NEAR(out.track_proximity, 1.0, 1e-12);
  EXPECT_NEAR(out.feasibility, 1.0, 1e-12);
  EXPECT_NEAR(out.airspeed_reference, 15.0, 1e-9);
  // PX4 defaults: period 10 s (above the roll-loop lower bound pi 0.5 / 0.7071 * 1.5 = 3.3 s),
  // track-error bound v_g * period * damping.
  EXPECT_NEAR(out.adapted_period, 10.0, 1e-12);
  EXPECT_NEAR(out.track_error_bound, 15.0 * 10.0 * 0.7071, 1e-9);
}

TEST(Npfg, FarFromTheTrackItFliesStraightAtIt)
{
  NpfgInput in = on_straight_track(15.0);
  in.track_error = 500.0;  // far left of an eastbound track
  const NpfgOutput left = npfg_guidance(in, NpfgParams{});
  EXPECT_NEAR(left.bearing.x(), 0.0, 1e-12);
  EXPECT_NEAR(left.bearing.y(), -1.0, 1e-12);  // due south, towards the track
  EXPECT_NEAR(left.track_proximity, 0.0, 1e-12);
  // Flying east, the reference is 90 deg to the right: the bounded turn p * v_a to the right.
  const double p_gain = 4.0 * kPi * 0.7071 / 10.0;
  EXPECT_NEAR(left.lateral_acceleration, -p_gain * 15.0, 1e-9);
  in.track_error = -500.0;
  EXPECT_NEAR(npfg_guidance(in, NpfgParams{}).lateral_acceleration, p_gain * 15.0, 1e-9);
  // Half-way inside the bound the bearing is between the normal and the tangent.
  in.track_error = 0.5 * 15.0 * 10.0 * 0.7071;
  const NpfgOutput mid = npfg_guidance(in, NpfgParams{});
  EXPECT_GT(mid.bearing.x(), 0.0);
  EXPECT_LT(mid.bearing.y(), 0.0);
  EXPECT_NEAR(mid.bearing.norm(), 1.0, 1e-12);
  EXPECT_LT(mid.lateral_acceleration, 0.0);
}

TEST(Npfg, InACrossWindTheCrabAngleThatHoldsTheTrackNeedsNoTurn)
{
  // Wind 5 m/s from the south: holding an eastbound track takes the air velocity (sqrt(15^2 - 5^2), -5).
  NpfgInput in = on_straight_track(std::sqrt(225.0 - 25.0));
  in.wind = Eigen::Vector2d(0.0, 5.0);
  const NpfgOutput out = npfg_guidance(in, NpfgParams{});
  EXPECT_NEAR(out.lateral_acceleration, 0.0, 1e-9);
  EXPECT_NEAR(out.airspeed_reference, 15.0, 1e-9);
  EXPECT_GT(out.feasibility, 0.99);
  // Pointing the nose along the track instead (drifting north) must turn right, into the wind.
  in.ground_velocity = Eigen::Vector2d(15.0, 5.0);
  EXPECT_LT(npfg_guidance(in, NpfgParams{}).lateral_acceleration, 0.0);
}

TEST(Npfg, OnACircleItCommandsTheCentripetalAcceleration)
{
  NpfgInput in = on_straight_track(15.0);
  in.curvature = 1.0 / 50.0;  // turning left
  const NpfgOutput out = npfg_guidance(in, NpfgParams{});
  EXPECT_NEAR(out.lateral_acceleration, 15.0 * 15.0 / 50.0, 1e-9);
  // A tail wind along the track: ground speed 18, airspeed 15. Holding the circle over ground takes
  // a_lat = v_g^2 kappa v_a / (v_a along the track) = 18^2 / 50.
  in.wind = Eigen::Vector2d(3.0, 0.0);
  in.ground_velocity = Eigen::Vector2d(18.0, 0.0);
  EXPECT_NEAR(npfg_guidance(in, NpfgParams{}).lateral_acceleration, 18.0 * 18.0 / 50.0, 1e-6);
}

TEST(Npfg, AWindStrongerThanTheAirspeedIsInfeasibleButAnswerIsFinite)
{
  NpfgInput in = on_straight_track(-5.0);  // blown backwards
  in.wind = Eigen::Vector2d(-20.0, 0.0);   // a 20 m/s head wind
  const NpfgOutput out = npfg_guidance(in, NpfgParams{});
  EXPECT_EQ(out.feasibility, 0.0);
  EXPECT_TRUE(std::isfinite(out.lateral_acceleration));
  EXPECT_LE(out.airspeed_reference, in.airspeed_max + 1e-9);
  EXPECT_GT(out.airspeed_reference, in.airspeed_nominal);  // asks for more than nominal
  // Between nominal and maximum: a 16.5 m/s head wind is feasible only at more airspeed.
  in.wind = Eigen::Vector2d(-16.5, 0.0);
  in.ground_velocity = Eigen::Vector2d(-1.5, 0.0);
  const NpfgOutput more = npfg_guidance(in, NpfgParams{});
  EXPECT_GT(more.airspeed_reference, 15.0);
  EXPECT_LE(more.airspeed_reference, 18.0 + 1e-9);
}

TEST(Npfg, MirroringTheSituationMirrorsTheCommand)
{
  for (double wy : {-4.0, 0.0, 4.0})
    for (double error : {-40.0, -3.0, 2.0, 60.0})
      for (double kappa : {-0.02, 0.0, 0.01}) {
        NpfgInput in = on_straight_track(14.0);
        in.ground_velocity = Eigen::Vector2d(13.0, 3.0);
        in.wind = Eigen::Vector2d(2.0, wy);
        in.track_error = error;
        in.curvature = kappa;
        NpfgInput mirrored = in;
        mirrored.ground_velocity.y() = -in.ground_velocity.y();
        mirrored.wind.y() = -wy;
        mirrored.track_error = -error;
        mirrored.curvature = -kappa;
        EXPECT_NEAR(npfg_guidance(in, NpfgParams{}).lateral_acceleration,
                    -npfg_guidance(mirrored, NpfgParams{}).lateral_acceleration, 1e-9)
            << wy << " " << error << " " << kappa;
      }
}

TEST(Npfg, RefusesBadParameters)
{
  NpfgParams p;
  p.period = 0.0;
  EXPECT_THROW(p.validate(), std::invalid_argument);
  p = NpfgParams{};
  p.damping = 1.5;
  EXPECT_THROW(p.validate(), std::invalid_argument);
  p = NpfgParams{};
  p.airspeed_buffer = NAN;
  EXPECT_THROW(p.validate(), std::invalid_argument);
  EXPECT_NO_THROW(NpfgParams{}.validate());
}

// A point-mass unicycle in constant wind: x' = v_a (cos psi, sin psi) + w, psi' = a / v_a, with a
// heading-rate limit and an airspeed that follows the reference within [10, 18].
struct Unicycle {
  Eigen::Vector2d position;
  double psi;
  double airspeed = 15.0;
  Eigen::Vector2d air_velocity() const { return airspeed * Eigen::Vector2d(std::cos(psi), std::sin(psi)); }
};

template <class TrackOf>
double fly(Unicycle u, const Eigen::Vector2d& wind, TrackOf track_of, double seconds)
{
  const double dt = 0.02;
  double worst_late = 0.0;
  for (int k = 0; k < static_cast<int>(seconds / dt); ++k) {
    NpfgInput in = track_of(u.position);
    in.wind = wind;
    in.ground_velocity = u.air_velocity() + wind;
    in.airspeed_nominal = 15.0;
    in.airspeed_max = 18.0;
    const NpfgOutput g = npfg_guidance(in, NpfgParams{});
    const double rate = std::clamp(g.lateral_acceleration / u.airspeed, -0.6, 0.6);
    u.airspeed = std::clamp(g.airspeed_reference, 10.0, 18.0);
    u.position += dt * (u.air_velocity() + wind);
    u.psi = wrap_angle(u.psi + dt * rate);
    if (k * dt > 0.75 * seconds) worst_late = std::max(worst_late, std::abs(in.track_error));
  }
  return worst_late;
}

TEST(NpfgClosedLoop, ConvergesOntoALineInWindFromEverySide)
{
  auto east_line = [](const Eigen::Vector2d& p) {
    NpfgInput in;
    in.path_tangent = Eigen::Vector2d::UnitX();
    in.track_error = p.y();
    return in;
  };
  for (int side = 0; side < 8; ++side) {
    const double from = side * kPi / 4.0;
    const Eigen::Vector2d wind = 6.0 * Eigen::Vector2d(std::cos(from), std::sin(from));
    // 80 m right of the line, heading away from it.
    const double late = fly(Unicycle{{0.0, -80.0}, -kPi / 2.0}, wind, east_line, 120.0);
    EXPECT_LT(late, 0.3) << "wind towards " << side * 45 << " deg";
  }
}

TEST(NpfgClosedLoop, HoldsACircleInWind)
{
  const double radius = 120.0;
  auto circle = [radius](const Eigen::Vector2d& p) {  // counter-clockwise around the origin
    NpfgInput in;
    const double theta = std::atan2(p.y(), p.x());
    in.path_tangent = Eigen::Vector2d(-std::sin(theta), std::cos(theta));
    in.track_error = radius - p.norm();  // inside = left of a counter-clockwise circle
    in.curvature = 1.0 / radius;
    return in;
  };
  for (double w : {0.0, 3.0, 6.0}) {
    const double late = fly(Unicycle{{radius + 30.0, 0.0}, kPi / 2.0}, Eigen::Vector2d(w, 0.0), circle, 240.0);
    EXPECT_LT(late, 1.5) << "wind " << w << " m/s";
  }
}

}  // namespace
}  // namespace curvetrack::control
