// A service's clock: steady wall time, or sim time fed from /clock (use_sim_time). Shutdown
// (SIGINT/SIGTERM) wakes every sleeper on it.
#pragma once

#include <memory>

#include "curvetrack_msgs/Clock.h"
#include "dds/node.hpp"
#include "time/clock.hpp"

namespace curvetrack::service {

class ServiceClock {
 public:
  // service: who reads /clock (the topic contract, dds/topics.hpp).
  ServiceClock(dds::Node& node, dds::topics::Service service, bool use_sim_time);
  ~ServiceClock();

  time::Clock& clock() { return *clock_; }
  bool use_sim_time() const { return sim_ != nullptr; }
  // Sim time only (nullptr otherwise): to register Stepper / on_advance callbacks.
  time::SimClock* sim_clock() { return sim_; }
  time::TimePoint now() const { return clock_->now(); }

 private:
  std::unique_ptr<time::Clock> clock_;
  time::SimClock* sim_ = nullptr;
  std::unique_ptr<dds::Subscription<curvetrack_msgs::msg::Clock>> clock_sub_;
};

}  // namespace curvetrack::service
