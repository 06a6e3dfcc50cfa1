// The controller's DDS wiring. Every input is handled under one mutex, so a policy update is
// applied between two control steps (atomic swap), never in the middle of one.
//   in:  state, mission/path (latched), learning/policy (latched), sim/episode (latched), /clock
//   out: control/command, control/tracking, learning/samples, diagnostics
// A watchdog (sim time: every /clock step; wall time: every control_period) sends the safe command while the state
// is older than state_timeout; in lockstep its state_stamp is the current /clock time, so the sim
// keeps stepping on it. One process may serve several vehicles (controller `vehicles`): one
// ControllerNode per vehicle namespace on the process' one participant and clock.
#pragma once

#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "controller/controller.hpp"
#include "dds/node.hpp"
#include "service/diagnostics.hpp"
#include "service/service_clock.hpp"

namespace curvetrack::controller {

class ControllerNode {
 public:
  // vehicle: the namespace whose topics this instance serves ("" = the node's own). With sim time
  // the watchdog runs from here on every /clock step.
  ControllerNode(dds::Node& node, service::ServiceClock& clock, OnboardController logic,
                 const std::string& vehicle = "");
  ~ControllerNode();
  // Wall time: the watchdog's check, every control_period (run_controllers()).
  void watchdog_tick();
  double control_period() const { return logic_.params().control_period; }

 private:
  std::string topic(const std::string& relative) const { return prefix_ + relative; }
  void publish(const StepOutput& out);
  void watchdog(const time::TimePoint& now);
  void sync_counters();

  dds::Node& node_;
  std::string vehicle_;  // the namespace served (the node's own unless given)
  std::string prefix_;   // "" or "<vehicle>/": topic names
  std::string label_;    // "" or "<vehicle>: ": log lines of a process serving several
  service::ServiceClock& clock_;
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
  time::SimClock::Subscription advance_sub_;  // sim time: the watchdog on every /clock step
};

// Until shutdown: with sim time the watchdogs run on /clock; with wall time every control_period.
void run_controllers(service::ServiceClock& clock, const std::vector<std::unique_ptr<ControllerNode>>& nodes);

}  // namespace curvetrack::controller
