#include "service/log.hpp"

#include <cerrno>
#include <cstdlib>
#include <iostream>

#include "core/input_error.hpp"

namespace curvetrack::service {

static_assert(kExitBadInput == InputError::kExitCode, "one exit code for bad input");

const char* to_string(LogLevel level)
{
  switch (level) {
    case LogLevel::kDebug:
      return "debug";
    case LogLevel::kInfo:
      return "info";
    case LogLevel::kWarn:
      return "warn";
    case LogLevel::kError:
      return "error";
  }
  return "?";
}

std::optional<LogLevel> parse_log_level(std::string_view text)
{
  if (text == "debug") return LogLevel::kDebug;
  if (text == "info") return LogLevel::kInfo;
  if (text == "warn" || text == "warning") return LogLevel::kWarn;
  if (text == "error") return LogLevel::kError;
  return std::nullopt;
}

LogLine::LogLine(LogLine&& other) noexcept
    : logger_(other.logger_), level_(other.level_), suffix_(other.suffix_), text_(std::move(other.text_))
{
  other.logger_ = nullptr;
}

LogLine::~LogLine()
{
  if (!logger_) return;
  try {
    text_ << suffix_;
    logger_->write(level_, text_.str());
  } catch (...) {  // a log line never ends the program
  }
}

namespace {

std::string file_name(std::string_view program)
{
  const auto slash = program.find_last_of('/');
  return std::string(slash == std::string_view::npos ? program : program.substr(slash + 1));
}

}  // namespace

Logger::Logger(std::string_view program, std::ostream& out, std::ostream& err, LogLevel level)
    : program_(file_name(program)), out_(out), err_(err), level_(level)
{}

void Logger::set_program(std::string_view program)
{
  std::lock_guard lock(mutex_);
  program_ = file_name(program);
}

std::string Logger::program() const
{
  std::lock_guard lock(mutex_);
  return program_;
}

void Logger::set_level(LogLevel level) { level_.store(level); }

LogLevel Logger::level() const { return level_.load(); }

void Logger::write(LogLevel level, std::string_view message)
{
  std::lock_guard lock(mutex_);
  std::string line;
  line.reserve(program_.size() + message.size() + 12);
  if (!program_.empty()) line.append(program_).append(": ");
  if (level == LogLevel::kDebug) line.append("debug: ");
  if (level == LogLevel::kWarn) line.append("warning: ");
  if (level == LogLevel::kError) line.append("error: ");
  line.append(message).push_back('\n');
  std::ostream& to = level >= LogLevel::kWarn ? err_ : out_;
  to.write(line.data(), static_cast<std::streamsize>(line.size()));
  to.flush();
}

bool Logger::first_time(std::string_view key)
{
  std::lock_guard lock(mutex_);
  if (seen_.find(key) != seen_.end()) return false;
  seen_.emplace(key);
  return true;
}

Logger& logger()
{
  // glibc's program_invocation_short_name: the right prefix even before init().
  static Logger instance(program_invocation_short_name, std::cout, std::cerr);
  return instance;
}

namespace log {

void init(const char* argv0)
{
  if (argv0 && *argv0) logger().set_program(argv0);
  const char* level = std::getenv("CURVETRACK_LOG_LEVEL");
  if (!level || !*level) return;
  const auto parsed = parse_log_level(level);
  if (!parsed)
    throw InputError("<environment>", "CURVETRACK_LOG_LEVEL", 0,
                     "'" + std::string(level) + "' is not a level (debug, info, warn, error)");
  logger().set_level(*parsed);
}

}  // namespace log
}  // namespace curvetrack::service
