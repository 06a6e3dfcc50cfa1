// curvetrack-planner: validates the mission before any DDS entity exists (exit 2 on bad input),
// then publishes it latched; SIGHUP re-reads the path file, mission/request brings a new one.
#include "mission_planner/mission_planner_node.hpp"  // first: Eigen before Fast DDS

#include <atomic>

#include "config/command_line.hpp"
#include "dds/shutdown.hpp"
#include "service/log.hpp"
#include "service/node_options.hpp"
#include "service/run_service.hpp"

using namespace curvetrack;

int main(int argc, char** argv)
{
  dds::Shutdown::install();
  auto parsed = config::parse_or_exit<mission_planner::MissionPlannerParams>(argc, argv);
  // References, not a structured binding: C++17 lambdas (run_service's) may not capture one.
  auto& args = parsed.args;
  auto& params = parsed.params;
  mission_planner::MissionPlanner planner(params.box, params.v_d, params.airframe, params.sources);
  const mission_planner::Outcome first = planner.load_file(params.path_file);
  if (!first.accepted) {
    service::log::error(first.error);
    return service::kExitBadInput;
  }
  config::exit_if_checked(parsed.args);  // --check: everything above passed
  return service::run_service(argv[0], [&] {
    dds::Node node(service::node_options(args));
    mission_planner::MissionPlannerNode service(node, params, std::move(planner));
    // The hangup handler outlives `service`: it reaches it only through this pointer.
    static std::atomic<mission_planner::MissionPlannerNode*> live{nullptr};
    live = &service;
    dds::Shutdown::on_hangup([] {
      if (auto* s = live.load()) s->reload_file();
    });
    service.run();
    live = nullptr;
    return 0;
  });
}
