// The controller's DDS wiring. Every input is handled under one mutex, so a policy update is
// applied between two control steps (atomic swap), never in the middle of one.
//   in:  state, mission/path (latched), learning/policy (latched), sim/episode (latched), /clock
//   out: control/command, control/tracking, learning/samples, diagnostics
// A watchdog (sim time: every /clock step; wall time: every control_period) sends the safe command while the state
// is older than state_timeout; in lockstep its state_stamp is the current /clock time, so the sim
// keeps stepping on it.
#pragma once

#include <memory>
#include <mutex>
#include <string>

#include "controller/controller.hpp"
#include "dds/node.hpp"
#include "service/diagnostics.hpp"
#include "service/service_clock.hpp"

namespace curvetrack::controller {

class ControllerNode {
 public:
  ControllerNode(dds::Node& node, bool use_sim_time, OnboardController logic);
  ~ControllerNode();
  void run();  // the watchdog loop, until shutdown

 private:
  void publish(const StepOutput& out);
  void watchdog(const time::TimePoint& now);
  void sync_counters();

  dds::Node& node_;
  service::ServiceClock clock_;
  service::Diagnostics diagnostics_;
  std::mutex mutex_;
  OnboardController logic_;
  std::unique_ptr<dds::Publisher<curvetrack_msgs::msg::ControlCommand>> command_pub_;
  std::unique_ptr<dds::Publisher<curvetrack_msgs::msg::TrackingStatus>> tracking_pub_;
  std::unique_ptr<dds::Publisher<curvetrack_msgs::msg::IrlSample>> sample_pub_;
  std::unique_ptr<dds::Subscription<curvetrack_msgs::msg::Path>> path_sub_;
  std::unique_ptr<dds::Subscription<curvetrack_msgs::msg::Policy>> policy_sub_;
  std::unique_ptr<dds::Subscription<curvetrack_msgs::msg::EpisodeStart>> episode_sub_;
  std::unique_ptr<dds::Subscription<curvetrack_msgs::msg::VehicleState>> state_sub_;
};

}  // namespace curvetrack::controller
