// Lockstep steps/s over DDS: curvetrack-sim (publish_state, so each step is state -> command ->
// step across two processes) against curvetrack-scripted-commander --constant, the trivial
// responder. Prints the sim's own wall-time figure from its run summary.
//
//   bench_sim_lockstep_dds [kinematic|fixed_wing] [steps] [estimator]
// With "estimator", curvetrack-estimator (clock mode) sits in the loop: sim -> sensors + /clock ->
// estimator -> state -> responder -> command -> sim, three processes per step.
#include <signal.h>

#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>

#include "support/process.hpp"

using namespace std::chrono_literals;

int main(int argc, char** argv)
{
  const std::string model = argc > 1 ? argv[1] : "kinematic";
  const std::string steps = argc > 2 ? argv[2] : "5000";
  const bool with_estimator = argc > 3 && std::string(argv[3]) == "estimator";
  const std::string dir = curvetrack::test::make_temp_dir("curvetrack-bench-sim");
  std::unique_ptr<curvetrack::test::ChildProcess> estimator;
  if (with_estimator)
    estimator = std::make_unique<curvetrack::test::ChildProcess>(std::vector<std::string>{
        curvetrack::test::bin("curvetrack-estimator"), "--ns", "/uav1", "-p", "use_sim_time:=true", "-p", "publish_mode:=clock"});
  curvetrack::test::ChildProcess responder({curvetrack::test::bin("curvetrack-scripted-commander"), "--ns", "/uav1", "--constant"});
  curvetrack::test::ChildProcess sim({curvetrack::test::bin("curvetrack-sim"), "--ns", "/uav1", "-p", "mode:=lockstep",
                                      "-p", std::string("publish_state:=") + (with_estimator ? "false" : "true"), "-p", "model:=" + model, "-p", "max_steps:=" + steps,
                                      "-p", "summary_file:=" + dir + "/summary.yaml"});
  const auto rc = sim.wait_for_exit(600s);
  responder.signal(SIGTERM);
  responder.wait_for_exit(10s);
  if (estimator) {
    estimator->signal(SIGTERM);
    estimator->wait_for_exit(10s);
  }
  if (rc != std::optional<int>(0)) {
    std::cerr << sim.describe() << responder.describe();
    return 1;
  }
  std::ifstream f(dir + "/summary.yaml");
  std::string line;
  std::cout << "lockstep over DDS, model " << model << (with_estimator ? " + estimator" : ", publish_state") << ", "
            << steps << " steps:\n";
  while (std::getline(f, line))
    if (line.rfind("steps_per_second", 0) == 0 || line.rfind("wall_time", 0) == 0 || line.find("lockstep_timeouts") != std::string::npos)
      std::cout << "  " << line << "\n";
  return 0;
}
