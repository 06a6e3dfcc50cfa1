// curvetrack-learner: parameters, the checkpoint and the initial policy are checked before any
// DDS entity exists (exit 2 on bad input).
#include "learner/learner_node.hpp"  // first: Eigen before Fast DDS

#include "config/command_line.hpp"
#include "dds/shutdown.hpp"
#include "service/log.hpp"
#include "service/node_options.hpp"
#include "service/run_service.hpp"

using namespace curvetrack;

int main(int argc, char** argv)
{
  dds::Shutdown::install();
  auto parsed = config::parse_or_exit<learner::LearnerParams>(argc, argv);
  // References, not a structured binding: C++17 lambdas (run_service's) may not capture one.
  auto& args = parsed.args;
  auto& params = parsed.params;
  std::optional<learner::Checkpoint> resume;
  std::optional<learning::PolicyFile> initial;
  try {
    if (params.resume && !params.checkpoint_file.empty()) resume = learner::load_checkpoint(params.checkpoint_file);
    if (!params.initial_policy_file.empty()) initial = learning::load_policy_file(params.initial_policy_file);
  } catch (const std::exception& e) {
    service::log::error(e.what());
    return service::kExitBadInput;
  }
  config::exit_if_checked(parsed.args);  // --check: everything above passed
  return service::run_service(argv[0], [&] {
    dds::Node node(service::node_options(args));
    learner::LearnerNode service(node, params, resume, initial);
    return service.run();
  });
}
