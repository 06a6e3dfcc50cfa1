// How a service's main() ends: the body's code, or the exit code and message for what escaped it.
#include <gtest/gtest.h>

#include <cstdlib>
#include <iostream>
#include <sstream>
#include <stdexcept>

#include "core/input_error.hpp"
#include "service/run_service.hpp"

namespace curvetrack::service {
namespace {

struct Ended {
  int code;
  std::string stderr_text;
};

Ended run(const std::function<int()>& body)
{
  std::ostringstream captured;
  std::streambuf* old = std::cerr.rdbuf(captured.rdbuf());
  const int code = run_service("/usr/bin/curvetrack-demo", body);
  std::cerr.rdbuf(old);
  return {code, captured.str()};
}

TEST(RunService, ReturnsTheBodysCodeAndPrintsNothing)
{
  const Ended e = run([] { return 7; });
  EXPECT_EQ(e.code, 7);
  EXPECT_EQ(e.stderr_text, "");
}

TEST(RunService, InputErrorIsExit2NamingProgramFileAndKey)
{
  const Ended e = run([]() -> int { throw InputError("mission.yaml", "path_file", 3, "no such file"); });
  EXPECT_EQ(e.code, InputError::kExitCode);
  EXPECT_EQ(e.stderr_text, "curvetrack-demo: error: mission.yaml:3: path_file: no such file\n");
}

TEST(RunService, AnyOtherExceptionIsExit1)
{
  const Ended e = run([]() -> int { throw std::runtime_error("cannot create a DDS writer on /uav1/state"); });
  EXPECT_EQ(e.code, 1);
  EXPECT_EQ(e.stderr_text, "curvetrack-demo: error: cannot create a DDS writer on /uav1/state\n");
}

TEST(RunService, ABadLogLevelIsBadInputAndTheBodyDoesNotRun)
{
  ::setenv("CURVETRACK_LOG_LEVEL", "chatty", 1);
  bool ran = false;
  const Ended e = run([&] {
    ran = true;
    return 0;
  });
  ::unsetenv("CURVETRACK_LOG_LEVEL");
  EXPECT_FALSE(ran);
  EXPECT_EQ(e.code, 2);
  EXPECT_EQ(e.stderr_text,
            "curvetrack-demo: error: <environment>: CURVETRACK_LOG_LEVEL: 'chatty' is not a level "
            "(debug, info, warn, error)\n");
}

}  // namespace
}  // namespace curvetrack::service
