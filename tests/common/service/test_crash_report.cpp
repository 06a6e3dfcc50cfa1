// A fatal signal is reported with the program's name and a backtrace, and the process still dies of
// that signal (the exit status a test or a supervisor sees does not change).
#include <gtest/gtest.h>
#include <signal.h>

#include <csignal>

#include "service/crash_report.hpp"

namespace curvetrack::service {
namespace {

[[noreturn]] void crash_with(int sig)
{
  install_crash_report("/usr/bin/curvetrack-demo");
  std::raise(sig);
  std::abort();  // not reached: raise() of a fatal signal does not return
}

TEST(CrashReport, SegmentationFaultPrintsTheProgramAndABacktraceAndStillDiesOfIt)
{
  if (!crash_report_available()) GTEST_SKIP() << "sanitizer build: the sanitizer reports fatal signals";
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  EXPECT_EXIT(crash_with(SIGSEGV), testing::KilledBySignal(SIGSEGV),
              "curvetrack-demo: fatal signal SIGSEGV \\(fault address 0x[0-9a-f]+\\), backtrace:\n"
              ".*test_service\\(\\+0x[0-9a-f]+\\)\\[0x[0-9a-f]+\\]");  // frames: binary(+offset) [address]
}

TEST(CrashReport, AbortIsReportedToo)
{
  if (!crash_report_available()) GTEST_SKIP() << "sanitizer build: the sanitizer reports fatal signals";
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  EXPECT_EXIT(crash_with(SIGABRT), testing::KilledBySignal(SIGABRT),
              "curvetrack-demo: fatal signal SIGABRT, backtrace:");
}

}  // namespace
}  // namespace curvetrack::service
