// curvetrack-recorder: records the contract's topics into an MCAP file (see recorder_node.hpp),
// or with --recover FILE rewrites a file cut by SIGKILL as a complete indexed one.
#include <filesystem>
#include <iostream>
#include <system_error>

#include "config/command_line.hpp"
#include "core/input_error.hpp"
#include "dds/shutdown.hpp"
#include "mcap/format_error.hpp"
#include "mcap/recover.hpp"
#include "recorder/recorder_node.hpp"
#include "recorder/recorder_params.hpp"
#include "service/log.hpp"
#include "service/node_options.hpp"
#include "service/run_service.hpp"

namespace {

int recover_file(const std::string& program, const std::string& input, const std::string& output)
{
  using namespace curvetrack;
  std::error_code ec;
  if (!std::filesystem::is_regular_file(input, ec))
    config::exit_with_input_error(program, InputError(input, "--recover", 0, "no such file"));
  const bool in_place = output.empty() || std::filesystem::equivalent(input, output, ec);
  const std::string target = in_place ? input + ".recovering" : output;
  try {
    const mcap::RecoveryReport report = mcap::recover(input, target);
    if (in_place) std::filesystem::rename(target, input);
    service::log::info() << (in_place ? input : output) << ": " << report.describe();
    return service::kExitSuccess;
  } catch (const mcap::FormatError& e) {
    std::filesystem::remove(target, ec);
    service::log::error() << "cannot recover: " << e.what();
    return service::kExitBadInput;
  } catch (const std::exception& e) {
    std::filesystem::remove(target, ec);
    service::log::error(e.what());
    return service::kExitFailure;
  }
}

}  // namespace

int main(int argc, char** argv)
{
  using namespace curvetrack;
  dds::Shutdown::install();
  recorder::RecorderFlags flags;
  auto parsed = config::parse_or_exit<recorder::RecorderParams>(argc, argv, flags);
  // References, not a structured binding: C++17 lambdas (run_service's) may not capture one.
  auto& args = parsed.args;
  auto& params = parsed.params;
  if (!flags.recover.empty()) return recover_file(argv[0], flags.recover, flags.output);
  // A folder that does not exist is a bad argument (2); a file that cannot be written once
  // recording is a runtime failure (1, run_service).
  const std::filesystem::path folder = std::filesystem::path(params.output).parent_path();
  std::error_code ec;
  if (!folder.empty() && !std::filesystem::is_directory(folder, ec))
    config::exit_with_input_error(
        argv[0], InputError("<command line>", "output", 0, "folder '" + folder.string() + "' does not exist"));
  config::exit_if_checked(parsed.args);  // --check: everything above passed
  return service::run_service(argv[0], [&] {
    dds::Node node(service::node_options(args));
    recorder::RecorderNode recorder(node, params, std::cout);
    return recorder.run();
  });
}
