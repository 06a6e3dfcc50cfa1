// curvetrack-estimator: the onboard EKF over the sensor topics, publishing `state`.
#include <iostream>

#include "config/command_line.hpp"
#include "dds/shutdown.hpp"
#include "estimator/estimator_node.hpp"
#include "estimator/estimator_params.hpp"
#include "service/node_options.hpp"

int main(int argc, char** argv)
{
  using namespace curvetrack;
  dds::Shutdown::install();
  auto [args, params] = config::parse_or_exit<estimator::EstimatorParams>(argc, argv);  // exit 2 before DDS
  try {
    dds::Node node(service::node_options(args));
    estimator::EstimatorNode estimator(node, params);
    return estimator.run();
  } catch (const InputError& e) {
    config::exit_with_input_error(argv[0], e);
  } catch (const std::exception& e) {
    std::cerr << argv[0] << ": error: " << e.what() << std::endl;
    return 1;
  }
}
