// curvetrack-replay FILE: republishes an MCAP recording over DDS (see replay_node.hpp).
#include <iostream>
#include <system_error>

#include "config/command_line.hpp"
#include "dds/shutdown.hpp"
#include "mcap/format_error.hpp"
#include "replay/replay_node.hpp"
#include "replay/replay_params.hpp"
#include "service/log.hpp"
#include "service/node_options.hpp"
#include "service/run_service.hpp"

int main(int argc, char** argv)
{
  using namespace curvetrack;
  dds::Shutdown::install();
  replay::ReplayFlags flags;
  auto parsed = config::parse_or_exit<replay::ReplayParams>(argc, argv, flags);
  // References, not a structured binding: C++17 lambdas (run_service's) may not capture one.
  auto& args = parsed.args;
  auto& params = parsed.params;
  config::exit_if_checked(parsed.args);  // --check: everything above passed
  return service::run_service(argv[0], [&] {
    try {
      dds::Node node(service::node_options(args));
      return replay::run_replay(node, params, std::cout);
    } catch (const mcap::FormatError& e) {
      service::log::error(e.what());
      if (e.kind() == mcap::FormatError::Kind::Truncated)
        service::log::error() << "if a recorder was killed while writing it, `curvetrack-recorder --recover "
                              << params.file << "` rewrites what it holds as a complete file";
      return service::kExitBadInput;
    } catch (const std::system_error& e) {  // the recording cannot be opened or read
      service::log::error() << params.file << ": " << e.what();
      return service::kExitBadInput;
    } catch (const std::invalid_argument& e) {
      service::log::error() << params.file << ": " << e.what();
      return service::kExitBadInput;
    }
  });
}
