// Running a shell command from a test and reading what it printed (for tools that are checked by
// their output, and for the independent MCAP reader in tests/tools).
#pragma once

#include <string>

namespace curvetrack::test {

struct CommandResult {
  int status = -1;  // exit code; -1 if it could not run or was killed
  std::string out;  // its stdout (add 2>&1 to the command for stderr too)
};

CommandResult run_command(const std::string& command);

// tests/tools: @mcap/core and the scripts that drive it.
std::string tools_dir();

// Why the independent MCAP reader (@mcap/core under node) cannot run here, or "" if it can.
std::string missing_independent_mcap_reader();

// Why the independent message decoders (tests/tools/mcap_decode_compare.mjs: Foxglove's ROS 2 and
// OMG IDL libraries under node) cannot run here, or "" if they can.
std::string missing_independent_message_decoders();

}  // namespace curvetrack::test
