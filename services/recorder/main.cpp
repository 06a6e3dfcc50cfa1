// curvetrack-recorder: records the contract's topics into an MCAP file (see recorder_node.hpp),
// or with --recover FILE rewrites a file cut by SIGKILL as a complete indexed one.
#include <cstdio>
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
#include "service/node_options.hpp"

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
    std::cout << "[recorder] " << (in_place ? input : output) << ": " << report.describe() << std::endl;
    return 0;
  } catch (const mcap::FormatError& e) {
    std::filesystem::remove(target, ec);
    std::cerr << program << ": error: cannot recover: " << e.what() << "\n";
    return InputError::kExitCode;
  } catch (const std::exception& e) {
    std::filesystem::remove(target, ec);
    std::cerr << program << ": error: " << e.what() << "\n";
    return 1;
  }
}

}  // namespace

int main(int argc, char** argv)
{
  using namespace curvetrack;
  dds::Shutdown::install();
  recorder::RecorderFlags flags;
  auto [args, params] = config::parse_or_exit<recorder::RecorderParams>(argc, argv, flags.command_line());
  try {
    flags.apply(params);
  } catch (const InputError& e) {
    config::exit_with_input_error(argv[0], e);
  }
  if (!flags.recover.empty()) return recover_file(argv[0], flags.recover, flags.output);
  try {
    dds::Node node(service::node_options(args));
    recorder::RecorderNode recorder(node, params, std::cout);
    return recorder.run();
  } catch (const InputError& e) {
    config::exit_with_input_error(argv[0], e);
  } catch (const std::system_error& e) {
    std::cerr << argv[0] << ": error: " << e.what() << "\n";
    return InputError::kExitCode;
  } catch (const std::exception& e) {
    std::cerr << argv[0] << ": error: " << e.what() << "\n";
    return 1;
  }
}
