// The planner's DDS wiring: mission/path (latched) out, mission/request in, SIGHUP reloads the
// path file; every refusal is logged and counted (`missions_refused`) and the old path stays.
#pragma once

// Eigen before Fast DDS headers (their macros break Eigen's 2-vector constructor otherwise).
#include "mission_planner/mission_planner.hpp"

#include <memory>
#include <mutex>

#include "curvetrack_msgs/MissionRequest.h"
#include "curvetrack_msgs/Path.h"
#include "dds/node.hpp"
#include "mission_planner/mission_planner_params.hpp"
#include "service/diagnostics.hpp"

namespace curvetrack::mission_planner {

class MissionPlannerNode {
 public:
  // planner holds the already-validated first mission.
  MissionPlannerNode(dds::Node& node, MissionPlannerParams params, MissionPlanner planner);
  ~MissionPlannerNode();
  void reload_file();  // SIGHUP
  void run();          // until shutdown

 private:
  void publish_current();
  void log_outcome(const Outcome& o, const std::string& what);

  dds::Node& node_;
  MissionPlannerParams params_;
  std::mutex mutex_;
  MissionPlanner planner_;
  service::Diagnostics diagnostics_;
  std::unique_ptr<dds::Publisher<curvetrack_msgs::msg::Path>> path_pub_;
  std::unique_ptr<dds::Subscription<curvetrack_msgs::msg::MissionRequest>> request_sub_;
};

}  // namespace curvetrack::mission_planner
