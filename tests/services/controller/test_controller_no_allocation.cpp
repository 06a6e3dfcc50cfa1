// The control hot path allocates nothing once running: OnboardController::on_state (the VTP or the
// progress target, the feed-forward, the law, the tracking status and the IRL sample) for every kind.
// Its own binary: it counts allocations with tests/support/allocation_counter.hpp.
#include <gtest/gtest.h>

#include "controller/controller.hpp"
#include "estimation/vehicle_estimate.hpp"
#include "learning/policy_file.hpp"
#include "model/kinematic_model.hpp"
#include "path/path_file.hpp"
#include "support/allocation_counter.hpp"
#include "time/time_point.hpp"

using curvetrack::test::g_allocations;

using namespace curvetrack;
namespace msg = curvetrack_msgs::msg;

namespace {

const std::string kSource = CURVETRACK_SOURCE_DIR;

msg::Path path_message(const path::PathFile& pf)
{
  msg::Path m;
  m.path_id(1);
  m.closed(pf.path.closed());
  m.v_d(pf.v_d);
  m.length(pf.path.length());
  m.box().v_min(10.0);
  m.box().v_max(18.0);
  m.box().w_max(0.6);
  for (const auto& c : pf.path.control_points()) {
    msg::Point2 p;
    p.x(c.x());
    p.y(c.y());
    m.control_points().push_back(p);
  }
  return m;
}

// Allocations during `steps` control steps after `warm_up` steps, flying the kinematic model.
long allocations_in_flight(const controller::ControllerParams& params, int warm_up, int steps)
{
  const path::PathFile pf = path::load_path_file(kSource + "/deploy/paths/hil.yaml");
  controller::OnboardController c(params);
  EXPECT_EQ(c.set_path(path_message(pf)), "");
  model::KinematicModel vehicle;
  const path::PathPoint p0 = pf.path.at(0.0);
  PlanarPose pose{p0.x - 20.0 * std::sin(p0.psi), p0.y + 20.0 * std::cos(p0.psi), p0.psi + 0.4};
  estimation::VehicleEstimate m;
  m.status = estimation::EstimateStatus::kOk;
  long before = 0;
  for (int k = 0; k < warm_up + steps; ++k) {
    if (k == warm_up) before = g_allocations.load();
    m.stamp_ns = time::seconds_to_nanoseconds(0.02 * k);
    m.pose = pose;
    m.course = pose.psi;
    m.v = 15.0;
    m.ground_speed = 15.0;
    m.wind = Eigen::Vector2d::Zero();
    const auto out = c.on_state(m);
    if (!out) {
      ADD_FAILURE() << "no command at step " << k;
      break;
    }
    pose = vehicle.step(pose, out->command.u_v(), out->command.u_w(), 0.02);
  }
  return g_allocations.load() - before;
}

}  // namespace

TEST(ControllerHotPath, NoAllocationPerControlStepForEveryKindAndTarget)
{
  for (const char* kind : {"irl", "plos", "nlgl", "bs", "npfg"}) {
    for (const auto mode : {controller::TargetMode::kTime, controller::TargetMode::kProgress}) {
      controller::ControllerParams params;
      params.kind = control::parse_controller_kind(kind);
      params.vtp = mode;
      params.feedforward.mode = control::parse_feedforward_mode("wind_aware");
      params.heading_source = "course";
      if (params.kind == control::ControllerKind::kIrl) {
        params.policy_file = kSource + "/deploy/policies/flight.yaml";
        params.sample_interval = 0.5;
      }
      const long n = allocations_in_flight(params, 50, 1000);
      EXPECT_EQ(n, 0) << kind << (mode == controller::TargetMode::kProgress ? " (vtp progress)" : " (vtp time)") << ": "
                      << n << " allocations in 1000 control steps";
    }
  }
}

TEST(ControllerHotPath, TheCounterCounts)
{
  const long before = g_allocations.load();
  auto* v = new std::vector<double>(100);
  EXPECT_GT(g_allocations.load() - before, 0);
  delete v;
}
