#include "mission_planner/mission_planner_node.hpp"

#include "dds/shutdown.hpp"
#include "service/log.hpp"

namespace curvetrack::mission_planner {

MissionPlannerNode::MissionPlannerNode(dds::Node& node, MissionPlannerParams params, MissionPlanner planner)
    : node_(node), params_(std::move(params)), planner_(std::move(planner)), diagnostics_(node, "planner")
{
  diagnostics_.counter("missions_accepted") = static_cast<int64_t>(planner_.accepted());
  diagnostics_.counter("missions_refused") = static_cast<int64_t>(planner_.refused());
  path_pub_ = node_.create_publisher(dds::topics::kPath, dds::topics::Service::kPlanner);
  publish_current();
  request_sub_ =
      node_.create_subscription(dds::topics::kMissionRequest, dds::topics::Service::kPlanner,
                                [this](const curvetrack_msgs::msg::MissionRequest& r, const dds::MessageInfo&) {
                                  std::lock_guard<std::mutex> lock(mutex_);
                                  const Outcome o = planner_.request(r);
                                  log_outcome(o, "mission/request");
                                  if (o.accepted) publish_current();
                                });
}

MissionPlannerNode::~MissionPlannerNode() { request_sub_.reset(); }

void MissionPlannerNode::reload_file()
{
  std::lock_guard<std::mutex> lock(mutex_);
  const Outcome o = planner_.load_file(params_.path_file);
  log_outcome(o, "reload of " + params_.path_file);
  if (o.accepted) publish_current();
}

void MissionPlannerNode::log_outcome(const Outcome& o, const std::string& what)
{
  diagnostics_.counter("missions_accepted") = static_cast<int64_t>(planner_.accepted());
  diagnostics_.counter("missions_refused") = static_cast<int64_t>(planner_.refused());
  if (o.accepted) {
    diagnostics_.set_status(service::Level::kOk, "path " + std::to_string(planner_.current()->path_id));
  } else {
    service::log::warn() << "refused " << what << ": " << o.error << " (keeping path "
                         << (planner_.current() ? std::to_string(planner_.current()->path_id) : std::string("none"))
                         << ")";
    diagnostics_.set_status(service::Level::kWarn, "refused a mission: " + o.error);
  }
}

void MissionPlannerNode::publish_current()
{
  if (!planner_.current()) return;
  const Mission& m = *planner_.current();
  path_pub_->publish(to_path_message(m, params_.sample_spacing));
  service::log::info() << "published path " << m.path_id << " on " << path_pub_->topic_name() << " (" << m.source
                       << ", length " << m.path.length() << " m, v_d " << m.v_d << " m/s, box [" << m.box.v_min << ", "
                       << m.box.v_max << "] x +-" << m.box.w_max << ")";
}

void MissionPlannerNode::run()
{
  dds::Shutdown::wait();
}

}  // namespace curvetrack::mission_planner
