// The flight loop of the services, in one process: the sim's Simulator, the estimator's Estimator
// and the controller's OnboardController stepped in the order of the DDS lockstep protocol
// (docs/design/services.md, "Lockstep"), with the same message conversions. No DDS: a flight of
// 200 s takes a fraction of a second, so design studies can fly thousands of them; the services
// fly exactly the same numbers (tests/services/offline/test_flight_loop.cpp).
//
// Per step k (t_k = k dt):
//   sim.begin_step()                 -> episode starts, sensors released by t_k, truth at t_k
//   estimator: episode restart, every released measurement, then state_at(t_k)
//   controller: on_episode (+ recompute), on_state(state)      -> command, tracking, IRL sample
//   sim.set_command(command); sim.end_step()
#pragma once

#include <functional>
#include <optional>
#include <vector>

#include "controller/controller.hpp"
#include "curvetrack_msgs/Path.h"
#include "curvetrack_msgs/SimTruth.h"
#include "curvetrack_msgs/VehicleState.h"
#include "estimation/tracking_ekf.hpp"
#include "estimator/estimator.hpp"
#include "sim/sim.hpp"

namespace curvetrack::offline {

struct FlightSpec {
  sim::SimParams sim;  // one vehicle; mode and publish settings are ignored
  estimation::EkfParams ekf;
  bool perfect_state = false;  // the sim's truth as the state (publish_state), no estimator
  controller::ControllerParams controller;
  std::optional<learning::PolicyFile> policy;
  curvetrack_msgs::msg::Path path;  // as the planner publishes it (to_path_message)
};

// One control step, as the topics of a recording carry it.
struct FlightStep {
  std::int64_t t_ns = 0;
  bool running = true;  // false while the sim holds the vehicle paused: nothing else is meaningful
  curvetrack_msgs::msg::SimTruth truth;
  curvetrack_msgs::msg::VehicleState state;
  std::optional<controller::StepOutput> output;  // none: the controller did not answer
};

class FlightLoop {
 public:
  explicit FlightLoop(FlightSpec spec);

  // Queues a sim command (a reset, wind) as sim/command would; applied at the next step.
  std::string submit(const sim::SimCommandData& command);
  // Runs one step; returns false once the sim's duration / max_steps is reached.
  bool step(FlightStep* out = nullptr);
  // Runs to the end, calling on_step for every step.
  void run(const std::function<void(const FlightStep&)>& on_step = {});

  sim::Simulator& simulator() { return sim_; }
  controller::OnboardController& controller() { return controller_; }
  const path::Path& path() const { return path_; }

 private:
  FlightSpec spec_;
  path::Path path_;
  sim::Simulator sim_;
  estimator::Estimator estimator_;
  controller::OnboardController controller_;
};

}  // namespace curvetrack::offline
