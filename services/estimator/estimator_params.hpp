// Parameters of curvetrack-estimator (ROS 2 layout, block `estimator:`), validated at load.
#pragma once

#include "config/parameter_set.hpp"
#include "config/schema.hpp"
#include "estimation/tracking_ekf.hpp"

namespace curvetrack::estimator {

enum class PublishMode {
  kRate,   // `state` at publish_rate on the service clock (wall, or sim time)
  kClock,  // `state` once per /clock advance, stamped with it (lockstep; needs use_sim_time)
};

struct EstimatorParams {
  PublishMode publish_mode = PublishMode::kRate;
  double publish_rate = 50.0;     // [Hz]
  bool reset_on_episode = true;   // restart the filter at each sim/episode (sim only)
  bool use_sim_time = false;
  estimation::EkfParams ekf;

  static config::Schema schema();
  static EstimatorParams from(const config::ParameterSet& p);
};

}  // namespace curvetrack::estimator
