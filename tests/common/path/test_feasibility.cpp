#include <gtest/gtest.h>

#include "path/feasibility.hpp"
#include "path_fixtures.hpp"

using curvetrack::InputBox;
using namespace curvetrack::path;
namespace fixtures = curvetrack::path::testing;

namespace {

// The largest |kappa| by brute force: every 1 cm of arc length.
CurvatureExtreme brute_force_extreme(const Path& path)
{
  CurvatureExtreme best;
  for (double s = 0.0; s <= path.length(); s += 0.01) {
    const PathPoint p = path.at(s);
    if (std::abs(p.kappa) > std::abs(best.kappa)) best = {s, p.kappa};
  }
  return best;
}

}  // namespace

TEST(Feasibility, MaxCurvatureMatchesBruteForce)
{
  for (const bool closed : {false, true}) {
    const Path path(fixtures::wiggly_points(), closed);
    const CurvatureExtreme found = max_abs_curvature(path);
    const CurvatureExtreme brute = brute_force_extreme(path);
    EXPECT_GE(std::abs(found.kappa), std::abs(brute.kappa) * (1 - 1e-12));
    EXPECT_NEAR(std::abs(found.kappa), std::abs(brute.kappa), 1e-3 * std::abs(brute.kappa));
    EXPECT_NEAR(found.s, brute.s, 0.05);
    EXPECT_NEAR(found.kappa, path.at(found.s).kappa, 1e-9 * std::abs(found.kappa));
  }
}

TEST(Feasibility, NamesTheOffendingArcLengthAndValue)
{
  const Path path(fixtures::wiggly_points(), false);
  const CurvatureExtreme extreme = max_abs_curvature(path);
  // A w_max just below the peak turn rate at v_d = 19 m/s.
  const double peak = 19.0 * std::abs(extreme.kappa);
  const InputBox box{14.0, 24.0, 0.9 * peak};
  const Feasibility result = check_feasibility(path, 19.0, box);
  EXPECT_FALSE(result.feasible);
  EXPECT_EQ(result.violation, Feasibility::Violation::kTurnRate);
  EXPECT_NEAR(result.s, extreme.s, 1e-9);
  EXPECT_NEAR(result.max_turn_rate, peak, 1e-12);
  EXPECT_LT(result.turn_rate_margin, 0.0);
  char expected[64];
  std::snprintf(expected, sizeof expected, "path infeasible at s = %.1f m", extreme.s);
  EXPECT_NE(result.message.find(expected), std::string::npos) << result.message;
  EXPECT_NE(result.message.find("exceeds w_max"), std::string::npos) << result.message;

  // Equality is infeasible too: Assumption 1 asks for strict inequality.
  EXPECT_FALSE(check_feasibility(path, 19.0, InputBox{14.0, 24.0, peak}).feasible);
  const Feasibility ok = check_feasibility(path, 19.0, InputBox{14.0, 24.0, 1.01 * peak});
  EXPECT_TRUE(ok.feasible) << ok.message;
  EXPECT_TRUE(ok.message.empty());
  EXPECT_EQ(ok.violation, Feasibility::Violation::kNone);
  EXPECT_NEAR(ok.turn_rate_margin, 0.01 * peak, 1e-12);
}

TEST(Feasibility, SpeedOutsideTheBox)
{
  const Path path(fixtures::training_points(), false);
  const InputBox hil{10.0, 18.0, 0.6};
  const Feasibility fast = check_feasibility(path, 19.0, hil);
  EXPECT_FALSE(fast.feasible);
  EXPECT_EQ(fast.violation, Feasibility::Violation::kSpeedTooHigh);
  EXPECT_NE(fast.message.find("v_d = 19 m/s is not below v_max = 18 m/s"), std::string::npos) << fast.message;
  EXPECT_EQ(check_feasibility(path, 18.0, hil).violation, Feasibility::Violation::kSpeedTooHigh);
  EXPECT_EQ(check_feasibility(path, 10.0, hil).violation, Feasibility::Violation::kSpeedTooLow);
  EXPECT_EQ(check_feasibility(path, -5.0, hil).violation, Feasibility::Violation::kSpeedTooLow);
  EXPECT_TRUE(check_feasibility(path, 15.0, hil).feasible);
  EXPECT_NEAR(check_feasibility(path, 15.0, hil).speed_margin_low, 5.0, 1e-12);
  EXPECT_NEAR(check_feasibility(path, 15.0, hil).speed_margin_high, 3.0, 1e-12);
}

TEST(Feasibility, RefusesInvalidInput)
{
  const Path path(fixtures::training_points(), false);
  EXPECT_EQ(check_feasibility(path, NAN, InputBox{}).violation, Feasibility::Violation::kInvalidInput);
  const Feasibility bad_box = check_feasibility(path, 19.0, InputBox{18.0, 10.0, 0.6});
  EXPECT_FALSE(bad_box.feasible);
  EXPECT_EQ(bad_box.violation, Feasibility::Violation::kInvalidInput);
  EXPECT_NE(bad_box.message.find("invalid input box"), std::string::npos);
}

TEST(Feasibility, CircleTurnRateIsSpeedOverRadius)
{
  // 64 points on a 100 m circle: kappa ~ 1/R, so at v_d = 19 the turn rate ~ 0.19 rad/s.
  const Path path(fixtures::circle_points(64, 100.0), true);
  const Feasibility result = check_feasibility(path, 19.0, InputBox{});
  EXPECT_TRUE(result.feasible);
  EXPECT_NEAR(result.max_turn_rate, 0.19, 0.19 * 0.01);
  EXPECT_FALSE(check_feasibility(path, 19.0, InputBox{14.0, 24.0, 0.15}).feasible);
}
