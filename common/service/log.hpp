// The one logger of every executable, and the one exit-code policy.
//
// A line is "<program>: <message>" for info, "<program>: warning: <message>" and
// "<program>: error: <message>" for the others; info and debug go to stdout, warnings and errors
// to stderr; every line is written whole and flushed (the launcher and the tests read pipes).
// <program> is the executable's file name (argv[0] without its folder).
//
// The level comes from the environment: CURVETRACK_LOG_LEVEL=debug|info|warn|error (default
// info); a message below it is not written. Messages logged "once" per key are written the first
// time their key is seen only, and say so (a stream of rejected samples gives one line ending in
// " (logged once)"; count them in diagnostics).
//
//   service::log::info() << "published path " << id;          // stream form, one line
//   service::log::warn_once("state:non-finite", "state sample rejected: ...");
//
// Thread-safe: lines from several threads never interleave.
#pragma once

#include <atomic>
#include <cstdint>
#include <iosfwd>
#include <mutex>
#include <optional>
#include <set>
#include <sstream>
#include <string>
#include <string_view>

namespace curvetrack::service {

// Exit codes of every executable.
inline constexpr int kExitSuccess = 0;
inline constexpr int kExitFailure = 1;   // a runtime failure: DDS refused an entity, a file could not be written
inline constexpr int kExitBadInput = 2;  // bad input: command line, config, input file (InputError::kExitCode)

enum class LogLevel : std::uint8_t { kDebug = 0, kInfo = 1, kWarn = 2, kError = 3 };

const char* to_string(LogLevel level);
// "debug", "info", "warn" (or "warning"), "error"; nullopt for anything else.
std::optional<LogLevel> parse_log_level(std::string_view text);

class Logger;

// One line being composed with <<; written when it goes out of scope (if enabled).
class LogLine {
 public:
  LogLine(Logger* logger, LogLevel level, const char* suffix = "") : logger_(logger), level_(level), suffix_(suffix) {}
  LogLine(LogLine&& other) noexcept;
  LogLine(const LogLine&) = delete;
  LogLine& operator=(const LogLine&) = delete;
  LogLine& operator=(LogLine&&) = delete;
  ~LogLine();

  template <typename T>
  LogLine& operator<<(const T& value)
  {
    if (logger_) text_ << value;
    return *this;
  }

 private:
  Logger* logger_;  // nullptr: disabled (below the level, or a key already logged)
  LogLevel level_;
  const char* suffix_;
  std::ostringstream text_;
};

class Logger {
 public:
  // program: a path or a name (its file name is used); out: info and debug; err: warnings, errors.
  Logger(std::string_view program, std::ostream& out, std::ostream& err, LogLevel level = LogLevel::kInfo);

  void set_program(std::string_view program);
  std::string program() const;
  void set_level(LogLevel level);
  LogLevel level() const;
  bool enabled(LogLevel level) const { return level >= level_.load(std::memory_order_relaxed); }

  void write(LogLevel level, std::string_view message);
  // True the first time key is seen (and records it); false after.
  bool first_time(std::string_view key);

  LogLine line(LogLevel level) { return LogLine(enabled(level) ? this : nullptr, level); }
  // Ends with " (logged once)": the reader knows that repeats are not shown.
  LogLine line_once(LogLevel level, std::string_view key)
  {
    return LogLine(enabled(level) && first_time(key) ? this : nullptr, level, " (logged once)");
  }

 private:
  mutable std::mutex mutex_;
  std::string program_;
  std::ostream& out_;
  std::ostream& err_;
  std::atomic<LogLevel> level_;
  std::set<std::string, std::less<>> seen_;
};

// The process's logger (stdout, stderr; the program name from /proc until init() names it).
Logger& logger();

namespace log {

// Names the program after argv0 and sets the level from CURVETRACK_LOG_LEVEL; throws InputError
// naming the variable for a value that is not a level. run_service() calls it.
void init(const char* argv0);

inline void debug(std::string_view m)
{
  if (logger().enabled(LogLevel::kDebug)) logger().write(LogLevel::kDebug, m);
}
inline void info(std::string_view m)
{
  if (logger().enabled(LogLevel::kInfo)) logger().write(LogLevel::kInfo, m);
}
inline void warn(std::string_view m)
{
  if (logger().enabled(LogLevel::kWarn)) logger().write(LogLevel::kWarn, m);
}
inline void error(std::string_view m) { logger().write(LogLevel::kError, m); }

inline LogLine debug() { return logger().line(LogLevel::kDebug); }
inline LogLine info() { return logger().line(LogLevel::kInfo); }
inline LogLine warn() { return logger().line(LogLevel::kWarn); }
inline LogLine error() { return logger().line(LogLevel::kError); }

// Written the first time key is seen only (keys are shared across levels).
inline void info_once(std::string_view key, std::string_view m) { logger().line_once(LogLevel::kInfo, key) << m; }
inline void warn_once(std::string_view key, std::string_view m) { logger().line_once(LogLevel::kWarn, key) << m; }
inline void error_once(std::string_view key, std::string_view m) { logger().line_once(LogLevel::kError, key) << m; }
inline LogLine warn_once(std::string_view key) { return logger().line_once(LogLevel::kWarn, key); }

}  // namespace log
}  // namespace curvetrack::service
