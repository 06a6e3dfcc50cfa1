// curvetrack-sim: simulated vehicles (kinematic or 6-DOF fixed wing), wind, sensors and /clock,
// in realtime or lockstep (docs/design/services.md, docs/sim.md).
#include "sim/sim_node.hpp"  // first: Eigen/path before the Fast DDS headers (see sim_node.hpp)

#include "config/command_line.hpp"
#include "dds/shutdown.hpp"
#include "service/node_options.hpp"
#include "service/run_service.hpp"
#include "sim/sim_params.hpp"

int main(int argc, char** argv)
{
  using namespace curvetrack;
  dds::Shutdown::install();
  auto parsed = config::parse_or_exit<sim::SimParams>(argc, argv);  // exit 2 before any DDS entity
  // References, not a structured binding: C++17 lambdas (run_service's) may not capture one.
  auto& args = parsed.args;
  auto& params = parsed.params;
  config::exit_if_checked(parsed.args);  // --check: everything above passed
  return service::run_service(argv[0], [&] {
    dds::Node node(service::node_options(args));
    sim::SimNode sim(node, params);
    return sim.run();
  });
}
