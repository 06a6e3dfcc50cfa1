// curvetrack-estimator: the onboard EKF over the sensor topics, publishing `state`.
#include "config/command_line.hpp"
#include "dds/shutdown.hpp"
#include "estimator/estimator_node.hpp"
#include "estimator/estimator_params.hpp"
#include "service/node_options.hpp"
#include "service/run_service.hpp"

int main(int argc, char** argv)
{
  using namespace curvetrack;
  dds::Shutdown::install();
  auto parsed = config::parse_or_exit<estimator::EstimatorParams>(argc, argv);  // exit 2 before DDS
  // References, not a structured binding: C++17 lambdas (run_service's) may not capture one.
  auto& args = parsed.args;
  auto& params = parsed.params;
  config::exit_if_checked(parsed.args);  // --check: everything above passed
  return service::run_service(argv[0], [&] {
    dds::Node node(service::node_options(args));
    estimator::EstimatorNode estimator(node, params);
    return estimator.run();
  });
}
