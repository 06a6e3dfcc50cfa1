// The planner's logic without DDS: missions validated before they replace the current one.
#include <gtest/gtest.h>

#include "config/command_line.hpp"
#include "mission_planner/mission_planner.hpp"
#include "mission_planner/mission_planner_params.hpp"

using namespace curvetrack;
using mission_planner::MissionPlanner;

namespace {
const std::string kPaths = std::string(CURVETRACK_SOURCE_DIR) + "/deploy/paths/";
const std::string kBadPaths = std::string(CURVETRACK_TEST_DATA_DIR) + "/paths/";

curvetrack_msgs::msg::MissionRequest square(double side, double v_d, InputBox box)
{
  curvetrack_msgs::msg::MissionRequest r;
  r.frame("enu");
  r.closed(true);
  r.v_d(v_d);
  r.box().v_min(box.v_min);
  r.box().v_max(box.v_max);
  r.box().w_max(box.w_max);
  for (auto [x, y] : std::vector<std::pair<double, double>>{{0, 0}, {side, 0}, {side, side}, {0, side}, {0, 0}}) {
    curvetrack_msgs::msg::Point2 p;
    p.x(x);
    p.y(y);
    r.waypoints().push_back(p);
  }
  return r;
}
}  // namespace

TEST(MissionPlanner, AcceptsTheTrainingPathAsPathOne)
{
  MissionPlanner planner(InputBox{});
  const auto o = planner.load_file(kPaths + "training.yaml");
  ASSERT_TRUE(o.accepted) << o.error;
  ASSERT_TRUE(planner.current().has_value());
  EXPECT_EQ(planner.current()->path_id, 1u);
  EXPECT_DOUBLE_EQ(planner.current()->v_d, 19.0);
  const auto m = mission_planner::to_path_message(*planner.current(), 5.0);
  EXPECT_EQ(m.path_id(), 1u);
  EXPECT_EQ(m.control_points().size(), 5u);
  EXPECT_FALSE(m.closed());
  EXPECT_NEAR(m.length(), planner.current()->path.length(), 1e-9);
  EXPECT_GT(m.samples().size(), 600u);
  EXPECT_DOUBLE_EQ(m.box().w_max(), 0.6);
  EXPECT_DOUBLE_EQ(m.v_d(), 19.0);
}

TEST(MissionPlanner, RefusesAnInfeasiblePathNamingTheArcLengthAndKeepsTheOld)
{
  MissionPlanner planner(InputBox{});
  ASSERT_TRUE(planner.load_file(kPaths + "training.yaml").accepted);
  const auto o = planner.load_file(kBadPaths + "infeasible.yaml");
  EXPECT_FALSE(o.accepted);
  EXPECT_NE(o.error.find("s ="), std::string::npos) << o.error;
  EXPECT_NE(o.error.find("infeasible.yaml"), std::string::npos) << o.error;
  EXPECT_EQ(planner.current()->path_id, 1u);
  EXPECT_EQ(planner.refused(), 1u);
  const auto missing = planner.load_file(kBadPaths + "no_such_file.yaml");
  EXPECT_FALSE(missing.accepted);
  EXPECT_EQ(planner.refused(), 2u);
  // A good one again gets a new id.
  ASSERT_TRUE(planner.load_file(kPaths + "training.yaml").accepted);
  EXPECT_EQ(planner.current()->path_id, 2u);
}

TEST(MissionPlanner, HilPathNeedsItsOwnBox)
{
  MissionPlanner tight(InputBox{10.0, 18.0, 0.6});
  const auto o = tight.load_file(kPaths + "hil.yaml");
  ASSERT_TRUE(o.accepted) << o.error;
  EXPECT_TRUE(tight.current()->path.closed());
  EXPECT_NE(tight.current()->origin_lat_deg, 0.0);
}

TEST(MissionPlanner, RequestsAreValidatedWithTheirOwnBox)
{
  MissionPlanner planner(InputBox{});
  ASSERT_TRUE(planner.load_file(kPaths + "training.yaml").accepted);
  const auto ok = planner.request(square(800.0, 19.0, InputBox{}));
  ASSERT_TRUE(ok.accepted) << ok.error;
  EXPECT_EQ(planner.current()->path_id, 2u);
  EXPECT_EQ(planner.current()->source, "mission/request");
  // A tiny square at speed turns faster than w_max: refused, naming s; the old path stays.
  const auto tight = planner.request(square(40.0, 19.0, InputBox{}));
  EXPECT_FALSE(tight.accepted);
  EXPECT_NE(tight.error.find("s ="), std::string::npos) << tight.error;
  EXPECT_EQ(planner.current()->path_id, 2u);
  auto bad_frame = square(800.0, 19.0, InputBox{});
  bad_frame.frame("utm");
  EXPECT_FALSE(planner.request(bad_frame).accepted);
  const auto bad_box = planner.request(square(800.0, 19.0, InputBox{20.0, 10.0, 0.6}));
  EXPECT_FALSE(bad_box.accepted);
  EXPECT_NE(bad_box.error.find("box"), std::string::npos);
  const auto slow = planner.request(square(800.0, 12.0, InputBox{}));  // v_d below v_min
  EXPECT_FALSE(slow.accepted);
  EXPECT_EQ(planner.refused(), 4u);
  EXPECT_EQ(planner.current()->path_id, 2u);
}

namespace {
mission_planner::MissionPlannerParams params_from(const std::vector<std::string>& args)
{
  const config::Parameters parsed = config::parse(args, mission_planner::MissionPlannerParams::schema());
  return mission_planner::MissionPlannerParams::from(parsed.values);
}

mission_planner::MissionPlanner planner_from(const mission_planner::MissionPlannerParams& p)
{
  return mission_planner::MissionPlanner(p.box, p.v_d, p.airframe, p.sources);
}
}  // namespace

TEST(MissionPlanner, AnInfeasibleVdFromTheCommandLineIsBlamedOnTheCommandLine)
{
  const std::string params = std::string(CURVETRACK_SOURCE_DIR) + "/deploy/params/planner_hil.yaml";
  const std::string vehicle = std::string(CURVETRACK_SOURCE_DIR) + "/deploy/params/airframe_hil.yaml";
  const auto p = params_from({"--params-file", params, "--params-file", vehicle, "-p", "v_d:=19"});
  auto planner = planner_from(p);
  const auto o = planner.load_file(p.path_file);
  ASSERT_FALSE(o.accepted);
  // It used to say "deploy/paths/hil.yaml:19: v_d: ...", a line that says v_d: 15.0.
  EXPECT_EQ(o.error.rfind("-p v_d:=19", 0), 0u) << o.error;
  EXPECT_NE(o.error.find("(command line)"), std::string::npos) << o.error;
  EXPECT_NE(o.error.find("not below v_max = 18 m/s"), std::string::npos) << o.error;
  EXPECT_EQ(o.error.find("paths/hil.yaml:"), std::string::npos) << o.error;
  EXPECT_NE(o.error.find("airframe_hil.yaml:"), std::string::npos) << "names where the box was set: " << o.error;
  // The file's own v_d stays the file's fault.
  const auto q = params_from({"--params-file", params, "--params-file", vehicle, "-p", "box.v_max:=14.5"});
  auto own = planner_from(q);
  const auto file_fault = own.load_file(q.path_file);
  ASSERT_FALSE(file_fault.accepted);
  EXPECT_NE(file_fault.error.find("paths/hil.yaml:"), std::string::npos) << file_fault.error;
}

TEST(MissionPlanner, ABoxTheConfiguredAirframeCannotHoldIsRefused)
{
  const std::string hil = std::string(CURVETRACK_SOURCE_DIR) + "/deploy/params/planner_hil.yaml";
  // The published 13.5 kg Aerosonde holds nothing below 16 m/s: the HIL box (10..18) is refused,
  // naming the setting.
  const std::string vehicle = std::string(CURVETRACK_SOURCE_DIR) + "/deploy/params/airframe_hil.yaml";
  const auto heavy = params_from({"--params-file", hil, "--params-file", vehicle, "-p", "fixed_wing.airspeed_min:=16",
                                  "-p", "fixed_wing.airspeed_max:=30"});
  auto refusing = planner_from(heavy);
  const auto o = refusing.load_file(heavy.path_file);
  ASSERT_FALSE(o.accepted);
  EXPECT_NE(o.error.find("the airframe cannot fly this box"), std::string::npos) << o.error;
  EXPECT_NE(o.error.find("fixed_wing.airspeed_min: -p fixed_wing.airspeed_min:=16"), std::string::npos) << o.error;
  EXPECT_NE(o.error.find("10 <= u_v <= 18"), std::string::npos) << o.error;
  // A request with a box inside what the airframe holds is accepted, one above it refused.
  EXPECT_TRUE(refusing.request(square(800.0, 19.0, InputBox{16.0, 24.0, 0.6})).accepted);
  const auto fast = refusing.request(square(800.0, 25.0, InputBox{16.0, 40.0, 0.6}));
  EXPECT_FALSE(fast.accepted);
  EXPECT_NE(fast.error.find("above 30 m/s"), std::string::npos) << fast.error;
  // The shipped HIL airframe holds the whole HIL box.
  const auto shipped = params_from({"--params-file", hil, "--params-file", vehicle});
  ASSERT_GT(shipped.airframe.airspeed_min, 0.0);
  auto flying = planner_from(shipped);
  const auto ok = flying.load_file(shipped.path_file);
  EXPECT_TRUE(ok.accepted) << ok.error;
  // Without airframe limits nothing is assumed.
  const auto unknown = params_from({"--params-file", hil, "-p", "box.v_min:=10", "-p", "box.v_max:=18"});
  auto plain = planner_from(unknown);
  EXPECT_TRUE(plain.load_file(unknown.path_file).accepted);
}
