// The test process as one more DDS peer: it watches what the services publish (commands,
// tracking, diagnostics, learner status) and can publish what a test needs (bad policies).
#pragma once

#include <chrono>
#include <condition_variable>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "curvetrack_msgs/ControlCommand.h"
#include "curvetrack_msgs/Diagnostics.h"
#include "curvetrack_msgs/LearnerStatus.h"
#include "curvetrack_msgs/TrackingStatus.h"
#include "dds/node.hpp"
#include "support/process.hpp"
#include "time/time_point.hpp"

namespace flight_test {

namespace msg = curvetrack_msgs::msg;

struct Command {
  double state_stamp;
  double u_v, u_w;
  std::uint32_t policy_version;
  std::uint32_t episode;
  bool safe;
  std::string controller;
};

class Observer {
 public:
  explicit Observer(const std::string& ns = "/uav1")
      : node_(curvetrack::dds::NodeOptions{"flight_test", "/", curvetrack::test::test_domain_id(), ""})
  {
    using curvetrack::dds::MessageInfo;
    using curvetrack::dds::QosPreset;
    commands_sub_ = node_.create_subscription<msg::ControlCommand>(ns + "/control/command", QosPreset::reliable(10),
                                                                   [this](const msg::ControlCommand& m, const MessageInfo&) {
                                                                     std::lock_guard<std::mutex> lock(mutex_);
                                                                     commands_.push_back({seconds(m.state_stamp()), m.u_v(), m.u_w(),
                                                                                          m.policy_version(), m.episode(), m.safe_mode(),
                                                                                          m.controller()});
                                                                     changed_.notify_all();
                                                                   });
    tracking_sub_ = node_.create_subscription<msg::TrackingStatus>(ns + "/control/tracking", QosPreset::sensor(),
                                                                   [this](const msg::TrackingStatus& m, const MessageInfo&) {
                                                                     std::lock_guard<std::mutex> lock(mutex_);
                                                                     tracking_.push_back(m);
                                                                     changed_.notify_all();
                                                                   });
    diagnostics_sub_ = node_.create_subscription<msg::Diagnostics>(ns + "/diagnostics", QosPreset::reliable(10),
                                                                   [this](const msg::Diagnostics& m, const MessageInfo&) {
                                                                     std::lock_guard<std::mutex> lock(mutex_);
                                                                     for (const auto& c : m.counters()) counters_[m.service()][c.name()] = c.value();
                                                                     changed_.notify_all();
                                                                   });
    status_sub_ = node_.create_subscription<msg::LearnerStatus>("/learner/status", QosPreset::reliable(10),
                                                                [this](const msg::LearnerStatus& m, const MessageInfo&) {
                                                                  std::lock_guard<std::mutex> lock(mutex_);
                                                                  status_.push_back(m);
                                                                  changed_.notify_all();
                                                                });
  }

  static double seconds(const builtin_interfaces::msg::Time& t) { return curvetrack::time::to_seconds(curvetrack::time::from_idl(t)); }

  // Waits until pred() (called under the lock) holds.
  // The command reader is volatile: a test that checks every command waits for it to match the
  // controller's writer before commands flow (before the sim starts).
  bool wait_for_command_writer(std::chrono::milliseconds timeout)
  {
    return commands_sub_->wait_for_publishers(1, timeout);
  }

  bool wait(const std::function<bool()>& pred, std::chrono::milliseconds timeout)
  {
    std::unique_lock<std::mutex> lock(mutex_);
    return changed_.wait_for(lock, timeout, pred);
  }

  curvetrack::dds::Node& node() { return node_; }
  std::mutex& mutex() { return mutex_; }
  // Read under mutex() (or inside wait's predicate).
  std::vector<Command> commands_;
  std::vector<msg::TrackingStatus> tracking_;
  std::map<std::string, std::map<std::string, std::int64_t>> counters_;
  std::vector<msg::LearnerStatus> status_;

  std::int64_t counter(const std::string& service, const std::string& name)
  {
    auto s = counters_.find(service);
    if (s == counters_.end()) return -1;
    auto c = s->second.find(name);
    return c == s->second.end() ? -1 : c->second;
  }

 private:
  curvetrack::dds::Node node_;
  std::mutex mutex_;
  std::condition_variable changed_;
  std::unique_ptr<curvetrack::dds::Subscription<msg::ControlCommand>> commands_sub_;
  std::unique_ptr<curvetrack::dds::Subscription<msg::TrackingStatus>> tracking_sub_;
  std::unique_ptr<curvetrack::dds::Subscription<msg::Diagnostics>> diagnostics_sub_;
  std::unique_ptr<curvetrack::dds::Subscription<msg::LearnerStatus>> status_sub_;
};

}  // namespace flight_test
