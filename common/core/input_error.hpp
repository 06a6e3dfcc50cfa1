// One error type for bad user input (config files, path files, command lines): it names where
// the problem is, so every tool can print "FILE:LINE: KEY: what" and exit with code 2.
#pragma once

#include <stdexcept>
#include <string>

namespace curvetrack {

class InputError : public std::runtime_error {
 public:
  // line is 1-based; 0 when unknown (e.g. a command-line override).
  InputError(std::string file, std::string key, int line, const std::string& what)
      : std::runtime_error(format(file, key, line, what)),
        file_(std::move(file)), key_(std::move(key)), line_(line), detail_(what)
  {
  }

  const std::string& file() const { return file_; }
  const std::string& key() const { return key_; }
  int line() const { return line_; }
  const std::string& detail() const { return detail_; }

  // Exit code of a tool that stops on bad input.
  static constexpr int kExitCode = 2;

 private:
  static std::string format(const std::string& file, const std::string& key, int line, const std::string& what)
  {
    std::string out = file.empty() ? std::string("<input>") : file;
    if (line > 0) out += ":" + std::to_string(line);
    out += ": ";
    if (!key.empty()) out += key + ": ";
    return out + what;
  }

  std::string file_;
  std::string key_;
  int line_;
  std::string detail_;
};

}  // namespace curvetrack
