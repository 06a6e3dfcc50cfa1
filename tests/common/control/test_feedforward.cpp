// The common feed-forward (control/feedforward.hpp): the paper's (47), and the wind-aware one that
// holds the VTP's ground track in the estimated wind, inside the box.
#include <gtest/gtest.h>

#include <cmath>

#include "control/feedforward.hpp"
#include "core/angles.hpp"

namespace curvetrack::control {
namespace {

// A closed polygon of 24 points on a 200 m circle: a B-spline path of nearly constant curvature.
path::Path circle(double radius)
{
  std::vector<Eigen::Vector2d> w;
  w.reserve(24);
  for (int k = 0; k < 24; ++k) w.emplace_back(radius * std::cos(k * kPi / 12.0), radius * std::sin(k * kPi / 12.0));
  return path::Path(w, true);
}

FeedforwardParams wind_aware()
{
  FeedforwardParams p;
  p.mode = FeedforwardMode::kWindAware;
  return p;
}

TEST(Feedforward, PaperModeIsEquation47WhateverTheWind)
{
  const path::Path p = circle(200.0);
  const path::PathPoint vtp = p.at(100.0);
  const Eigen::Vector2d u = feedforward(FeedforwardParams{}, p, vtp, 15.0, Eigen::Vector2d(3.0, -2.0), InputBox{});
  EXPECT_DOUBLE_EQ(u.x(), 15.0);
  EXPECT_DOUBLE_EQ(u.y(), 15.0 * vtp.kappa);
}

TEST(Feedforward, WindAwareInStillAirIsThePapers)
{
  const path::Path p = circle(200.0);
  const path::PathPoint vtp = p.at(300.0);
  const InputBox box{10.0, 18.0, 0.6};
  const Eigen::Vector2d u = feedforward(wind_aware(), p, vtp, 15.0, Eigen::Vector2d::Zero(), box);
  EXPECT_NEAR(u.x(), 15.0, 1e-12);
  EXPECT_NEAR(u.y(), 15.0 * vtp.kappa, 1e-12);
}

TEST(Feedforward, WindAwareFliesTheAirVelocityWhoseGroundTrackIsTheVtps)
{
  const path::Path p = circle(200.0);
  const path::PathPoint vtp = p.at(500.0);
  const Eigen::Vector2d t(std::cos(vtp.psi), std::sin(vtp.psi));
  const Eigen::Vector2d n(-t.y(), t.x());
  const InputBox box{10.0, 18.0, 0.6};
  // Tail wind 3 m/s: 12 m/s of air speed; the turn happens in the air mass, v_d^2 kappa / (v_d - 3).
  Eigen::Vector2d u = feedforward(wind_aware(), p, vtp, 15.0, 3.0 * t, box);
  EXPECT_NEAR(u.x(), 12.0, 1e-9);
  EXPECT_NEAR(u.y(), 15.0 * 15.0 * vtp.kappa / 12.0, 1e-9);
  // Cross wind 4 m/s: |v_d t - w| = sqrt(15^2 + 4^2); no along-track component.
  u = feedforward(wind_aware(), p, vtp, 15.0, 4.0 * n, box);
  EXPECT_NEAR(u.x(), std::sqrt(241.0), 1e-9);
  EXPECT_NEAR(u.y(), 15.0 * vtp.kappa, 1e-9);
  // Head wind 3 m/s asks for 18 m/s, the box edge: held speed_margin inside it.
  u = feedforward(wind_aware(), p, vtp, 15.0, -3.0 * t, box);
  EXPECT_NEAR(u.x(), 18.0 - 0.5, 1e-12);
}

TEST(Feedforward, WindAwareStaysInsideTheBoxByItsMargins)
{
  const path::Path p = circle(20.0);  // kappa 0.05: 0.75 rad/s at 15 m/s, beyond w_max 0.6
  const InputBox box{10.0, 18.0, 0.6};
  for (double s : {0.0, 30.0, 77.0})
    for (double wx : {-8.0, 0.0, 8.0})
      for (double wy : {-8.0, 0.0, 8.0}) {
        const Eigen::Vector2d u = feedforward(wind_aware(), p, p.at(s), 15.0, Eigen::Vector2d(wx, wy), box);
        EXPECT_GE(u.x(), 10.5 - 1e-12);
        EXPECT_LE(u.x(), 17.5 + 1e-12);
        EXPECT_LE(std::abs(u.y()), 0.55 + 1e-12);
      }
}

TEST(Feedforward, PreviewTakesTheCurvatureAhead)
{
  // A straight run into a left turn: from 40 m before the turn, a 3 s preview at 15 m/s sees it.
  const path::Path p({{0, 0}, {200, 0}, {300, 0}, {340, 60}, {340, 200}, {340, 400}}, false);
  FeedforwardParams params;
  params.preview = 3.0;
  const path::PathPoint vtp = p.at(150.0);
  const Eigen::Vector2d u = feedforward(params, p, vtp, 15.0, Eigen::Vector2d::Zero(), InputBox{});
  EXPECT_DOUBLE_EQ(u.y(), 15.0 * p.at(150.0 + 45.0).kappa);
  EXPECT_NE(u.y(), 15.0 * vtp.kappa);
}

TEST(Feedforward, RefusesBadParameters)
{
  FeedforwardParams p;
  p.preview = -1.0;
  EXPECT_THROW(p.validate(), std::invalid_argument);
  p = FeedforwardParams{};
  p.speed_margin = NAN;
  EXPECT_THROW(p.validate(), std::invalid_argument);
  EXPECT_THROW(parse_feedforward_mode("windy"), std::invalid_argument);
  EXPECT_EQ(parse_feedforward_mode("wind_aware"), FeedforwardMode::kWindAware);
  EXPECT_STREQ(to_string(FeedforwardMode::kPaper), "paper");
}

}  // namespace
}  // namespace curvetrack::control
