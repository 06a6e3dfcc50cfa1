// Indexed MCAP reading: the summary of a complete file (Header, Footer, Schema and Channel copies,
// Statistics, ChunkIndex records) without scanning its data, and its messages in log-time order by
// way of the chunk index. A file without a summary (e.g. cut by SIGKILL) is a FormatError: read it
// with a StreamReader or recover() it.
#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "mcap/format_error.hpp"
#include "mcap/records.hpp"

namespace curvetrack::mcap {

struct Summary {
  std::uint64_t file_size = 0;
  Header header;
  Footer footer;
  std::map<std::uint16_t, Schema> schemas;
  std::map<std::uint16_t, Channel> channels;
  std::optional<Statistics> statistics;
  std::vector<ChunkIndex> chunk_indexes;      // in file order
  std::vector<SummaryOffset> summary_offsets;
};

// Reads and checks (magic, footer, summary CRC) the summary of path. Throws FormatError (Truncated
// when the file does not end with a Footer and magic; Unsupported when it has no summary section;
// Corrupt otherwise) or std::system_error if it cannot be opened.
Summary read_summary(const std::string& path);

class IndexedReader {
 public:
  explicit IndexedReader(const std::string& path);  // reads the summary: see read_summary()
  ~IndexedReader();
  IndexedReader(const IndexedReader&) = delete;
  IndexedReader& operator=(const IndexedReader&) = delete;

  const Summary& summary() const { return summary_; }

  // Calls visit for every message, or only those on the given topics, in log-time order (equal
  // times in file order). Each chunk's CRC is checked when it is read. Throws FormatError.
  void for_each_message(const std::function<void(const Message&, const Channel&)>& visit,
                        const std::set<std::string>& topics = {}) const;

 private:
  std::string path_;
  int fd_ = -1;
  Summary summary_;
};

}  // namespace curvetrack::mcap
