#include "support/command.hpp"

#include <sys/wait.h>

#include <cstdio>
#include <filesystem>

namespace curvetrack::test {

CommandResult run_command(const std::string& command)
{
  CommandResult r;
  FILE* pipe = ::popen(command.c_str(), "r");
  if (!pipe) return r;
  char buf[4096];
  std::size_t n;
  while ((n = std::fread(buf, 1, sizeof buf, pipe)) > 0) r.out.append(buf, n);
  const int status = ::pclose(pipe);
  r.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

std::string tools_dir() { return std::string(CURVETRACK_SOURCE_DIR) + "/tests/tools"; }

std::string missing_independent_mcap_reader()
{
  if (run_command("command -v node >/dev/null 2>&1").status != 0) return "node is not installed";
  if (!std::filesystem::exists(tools_dir() + "/node_modules/@mcap/core/package.json"))
    return "@mcap/core is not installed: run `npm ci` in tests/tools";
  return "";
}

std::string missing_independent_message_decoders()
{
  if (std::string why = missing_independent_mcap_reader(); !why.empty()) return why;
  for (const char* package : {"@foxglove/rosmsg", "@foxglove/rosmsg2-serialization", "@foxglove/omgidl-parser",
                              "@foxglove/omgidl-serialization"}) {
    if (!std::filesystem::exists(tools_dir() + "/node_modules/" + package + "/package.json"))
      return std::string(package) + " is not installed: run `npm ci` in tests/tools";
  }
  return "";
}

}  // namespace curvetrack::test
