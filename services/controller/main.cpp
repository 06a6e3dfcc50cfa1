// curvetrack-controller: parameters and the policy file are checked before any DDS entity exists
// (exit 2 on bad input); then the node runs until SIGINT/SIGTERM.
#include "controller/controller_node.hpp"  // first: Eigen before Fast DDS

#include "config/command_line.hpp"
#include "dds/shutdown.hpp"
#include "service/log.hpp"
#include "service/node_options.hpp"
#include "service/run_service.hpp"
#include "service/service_clock.hpp"

using namespace curvetrack;

int main(int argc, char** argv)
{
  dds::Shutdown::install();
  auto parsed = config::parse_or_exit<controller::ControllerParams>(argc, argv);
  // References, not a structured binding: C++17 lambdas (run_service's) may not capture one.
  auto& args = parsed.args;
  auto& params = parsed.params;
  std::optional<learning::PolicyFile> policy;
  try {
    if (!params.policy_file.empty()) policy = learning::load_policy_file(params.policy_file);
  } catch (const std::exception& e) {
    service::log::error(e.what());
    return service::kExitBadInput;
  }
  const bool use_sim_time = args.values.get_bool("use_sim_time");
  config::exit_if_checked(parsed.args);  // --check: everything above passed
  return service::run_service(argv[0], [&] {
    dds::Node node(service::node_options(args));
    service::ServiceClock clock(node, dds::topics::Service::kController, use_sim_time);
    // One controller per vehicle namespace, sharing the participant and the clock.
    const std::vector<std::string> vehicles = params.vehicles.empty() ? std::vector<std::string>{""} : params.vehicles;
    std::vector<std::unique_ptr<controller::ControllerNode>> services;
    services.reserve(vehicles.size());
    for (const std::string& vehicle : vehicles)
      services.push_back(std::make_unique<controller::ControllerNode>(
          node, clock, controller::OnboardController(params, policy), vehicle));
    std::string served;
    for (const std::string& vehicle : params.vehicles) served += " " + vehicle;
    curvetrack::service::log::info() << node.fully_qualified_name() << " kind "
                                     << curvetrack::control::to_string(params.kind)
                                     << (policy ? " policy " + params.policy_file : std::string())
                                     << (use_sim_time ? " (sim time)" : "")
                                     << (served.empty() ? std::string() : ", vehicles" + served);
    controller::run_controllers(clock, services);
    return 0;
  });
}
