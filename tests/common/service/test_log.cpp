// The one logger: line format per level, stdout/stderr split, the level threshold, once-per-key,
// whole lines under concurrency; and the level read from the environment.
#include <gtest/gtest.h>

#include <cstdlib>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "core/input_error.hpp"
#include "service/log.hpp"

namespace curvetrack::service {
namespace {

struct Captured {
  std::ostringstream out, err;
  Logger logger{"/usr/lib/curvetrack/bin/curvetrack-demo", out, err};
};

TEST(Logger, PrefixesTheProgramFileNameAndTagsWarningsAndErrors)
{
  Captured c;
  c.logger.write(LogLevel::kInfo, "published path 3");
  c.logger.write(LogLevel::kWarn, "sample rejected");
  c.logger.write(LogLevel::kError, "cannot open x.yaml");
  EXPECT_EQ(c.out.str(), "curvetrack-demo: published path 3\n");
  EXPECT_EQ(c.err.str(), "curvetrack-demo: warning: sample rejected\ncurvetrack-demo: error: cannot open x.yaml\n");
}

TEST(Logger, StreamLineIsWrittenOnceWhole)
{
  Captured c;
  c.logger.line(LogLevel::kInfo) << "iteration " << 3 << " version " << 4 << ", |dw| " << 0.5;
  EXPECT_EQ(c.out.str(), "curvetrack-demo: iteration 3 version 4, |dw| 0.5\n");
  EXPECT_EQ(c.err.str(), "");
}

TEST(Logger, LevelHidesWhatIsBelowItButNeverErrors)
{
  Captured c;
  c.logger.line(LogLevel::kDebug) << "hidden at info";
  EXPECT_EQ(c.out.str(), "");
  c.logger.set_level(LogLevel::kDebug);
  c.logger.line(LogLevel::kDebug) << "shown";
  EXPECT_EQ(c.out.str(), "curvetrack-demo: debug: shown\n");
  c.logger.set_level(LogLevel::kError);
  c.logger.line(LogLevel::kInfo) << "hidden";
  c.logger.line(LogLevel::kWarn) << "hidden";
  c.logger.line(LogLevel::kError) << "shown";
  EXPECT_EQ(c.out.str(), "curvetrack-demo: debug: shown\n");
  EXPECT_EQ(c.err.str(), "curvetrack-demo: error: shown\n");
}

TEST(Logger, OncePerKeyWritesTheFirstLineOfEachKeyOnly)
{
  Captured c;
  for (int i = 0; i < 3; ++i) {
    c.logger.line_once(LogLevel::kWarn, "state:non-finite") << "non-finite state " << i;
    c.logger.line_once(LogLevel::kWarn, "path") << "bad path " << i;
  }
  EXPECT_EQ(c.err.str(),
            "curvetrack-demo: warning: non-finite state 0 (logged once)\n"
            "curvetrack-demo: warning: bad path 0 (logged once)\n");
}

TEST(Logger, AKeyBelowTheLevelIsNotSpentAndLogsOnceTheLevelAllowsIt)
{
  Captured c;
  c.logger.set_level(LogLevel::kError);
  c.logger.line_once(LogLevel::kWarn, "k") << "hidden";
  c.logger.set_level(LogLevel::kInfo);
  c.logger.line_once(LogLevel::kWarn, "k") << "shown";
  EXPECT_EQ(c.err.str(), "curvetrack-demo: warning: shown (logged once)\n");
}

TEST(Logger, LinesFromManyThreadsNeverInterleave)
{
  Captured c;
  constexpr int kThreads = 4;
  std::vector<std::thread> threads;
  threads.reserve(kThreads);
  for (int t = 0; t < kThreads; ++t)
    threads.emplace_back([&c, t] {
      for (int i = 0; i < 200; ++i) c.logger.line(LogLevel::kInfo) << "thread " << t << " line " << i << " end";
    });
  for (auto& t : threads) t.join();
  std::istringstream lines(c.out.str());
  std::string line;
  int count = 0;
  while (std::getline(lines, line)) {
    ++count;
    EXPECT_EQ(line.rfind("curvetrack-demo: thread ", 0), 0u) << line;
    EXPECT_EQ(line.substr(line.size() - 4), " end") << line;
  }
  EXPECT_EQ(count, 800);
}

TEST(LogLevel, ParsesTheFourNamesAndNothingElse)
{
  EXPECT_EQ(parse_log_level("debug"), LogLevel::kDebug);
  EXPECT_EQ(parse_log_level("info"), LogLevel::kInfo);
  EXPECT_EQ(parse_log_level("warn"), LogLevel::kWarn);
  EXPECT_EQ(parse_log_level("warning"), LogLevel::kWarn);
  EXPECT_EQ(parse_log_level("error"), LogLevel::kError);
  EXPECT_FALSE(parse_log_level("INFO"));
  EXPECT_FALSE(parse_log_level(""));
  EXPECT_FALSE(parse_log_level("verbose"));
}

TEST(LogInit, TakesTheLevelFromTheEnvironmentAndRefusesABadOneNamingTheVariable)
{
  const LogLevel before = logger().level();
  ::setenv("CURVETRACK_LOG_LEVEL", "error", 1);
  log::init("/x/curvetrack-demo");
  EXPECT_EQ(logger().level(), LogLevel::kError);
  EXPECT_EQ(logger().program(), "curvetrack-demo");
  ::setenv("CURVETRACK_LOG_LEVEL", "loud", 1);
  try {
    log::init("/x/curvetrack-demo");
    ADD_FAILURE() << "a bad level must be refused";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "CURVETRACK_LOG_LEVEL");
    EXPECT_NE(std::string(e.what()).find("'loud'"), std::string::npos) << e.what();
  }
  EXPECT_EQ(logger().level(), LogLevel::kError) << "a refused value is not applied";
  ::unsetenv("CURVETRACK_LOG_LEVEL");
  logger().set_level(before);
}

}  // namespace
}  // namespace curvetrack::service
