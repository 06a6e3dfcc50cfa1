// The error every MCAP reader throws on a file it cannot read: it names the byte offset where the
// problem is, so a user (and recover()) knows where a recording was cut or damaged.
#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>

namespace curvetrack::mcap {

class FormatError : public std::runtime_error {
 public:
  enum class Kind {
    Truncated,    // the file ends inside a record, or before the footer (e.g. the writer was killed)
    Corrupt,      // a CRC mismatch, a malformed record, bad magic
    Unsupported,  // valid MCAP we do not read (e.g. a compressed chunk)
  };

  FormatError(Kind kind, std::uint64_t offset, const std::string& file, const std::string& what)
      : std::runtime_error(format(kind, offset, file, what)), kind_(kind), offset_(offset), file_(file), detail_(what)
  {
  }

  Kind kind() const { return kind_; }
  // Byte offset from the start of the file of the record (or field) where reading stopped.
  std::uint64_t offset() const { return offset_; }
  const std::string& file() const { return file_; }
  const std::string& detail() const { return detail_; }

  static const char* kind_name(Kind kind)
  {
    switch (kind) {
      case Kind::Truncated: return "truncated";
      case Kind::Corrupt: return "corrupt";
      case Kind::Unsupported: return "unsupported";
    }
    return "?";
  }

 private:
  static std::string format(Kind kind, std::uint64_t offset, const std::string& file, const std::string& what)
  {
    return (file.empty() ? std::string("<mcap>") : file) + ": " + kind_name(kind) + " MCAP at byte offset " +
           std::to_string(offset) + ": " + what;
  }

  Kind kind_;
  std::uint64_t offset_;
  std::string file_;
  std::string detail_;
};

}  // namespace curvetrack::mcap
