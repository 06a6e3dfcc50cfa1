// The estimator's DDS wiring: sensors/gnss, sensors/imu, sensors/airspeed (and sim/episode) in,
// `state` out at publish_rate or once per /clock step (lockstep), diagnostics with the counters.
#pragma once

#include <memory>
#include <mutex>

#include "curvetrack_msgs/Airspeed.h"
#include "curvetrack_msgs/EpisodeStart.h"
#include "curvetrack_msgs/Gnss.h"
#include "curvetrack_msgs/Imu.h"
#include "curvetrack_msgs/VehicleState.h"
#include "dds/node.hpp"
#include "estimator/estimator.hpp"
#include "estimator/estimator_messages.hpp"
#include "estimator/estimator_params.hpp"
#include "service/diagnostics.hpp"
#include "service/service_clock.hpp"
#include "time/clock.hpp"

namespace curvetrack::estimator {

class EstimatorNode {
 public:
  EstimatorNode(dds::Node& node, EstimatorParams params);
  ~EstimatorNode();
  // Until shutdown. Returns the exit code.
  int run();

 private:
  void publish_at(std::int64_t t_ns);
  void update_diagnostics();

  dds::Node& node_;
  EstimatorParams params_;
  std::mutex mutex_;  // guards estimator_ (sensor callbacks, /clock thread, rate loop)
  Estimator estimator_;
  service::ServiceClock clock_;
  std::unique_ptr<service::Diagnostics> diagnostics_;
  std::unique_ptr<dds::Publisher<curvetrack_msgs::msg::VehicleState>> state_pub_;
  std::unique_ptr<dds::Subscription<curvetrack_msgs::msg::Gnss>> gnss_sub_;
  std::unique_ptr<dds::Subscription<curvetrack_msgs::msg::Imu>> imu_sub_;
  std::unique_ptr<dds::Subscription<curvetrack_msgs::msg::Airspeed>> airspeed_sub_;
  std::unique_ptr<dds::Subscription<curvetrack_msgs::msg::EpisodeStart>> episode_sub_;
  time::SimClock::Subscription on_clock_;
};

}  // namespace curvetrack::estimator
