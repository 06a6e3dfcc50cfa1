// curvetrack-mcap-info FILE [--verify] [--gaps]: prints what an MCAP recording holds: header,
// schemas, channels with their QoS metadata and message counts, chunks, time range; with --gaps,
// where each topic lost data (metrics/gaps.hpp).
//
// A complete file is summarised from its summary section (fast); --verify, or a file without a
// usable summary, reads it front to back instead, checking every CRC. A truncated or corrupt file
// prints what could be read, then the error with its byte offset, and exits with code 2.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <ctime>
#include <iomanip>
#include <iostream>
#include <map>
#include <string>
#include <system_error>
#include <vector>

#include "core/input_error.hpp"
#include "mcap/indexed_reader.hpp"
#include "mcap/stream_reader.hpp"
#include "metrics/gaps.hpp"
#include "service/log.hpp"

namespace {

using namespace curvetrack::mcap;

struct Contents {
  Header header;
  std::map<std::uint16_t, Schema> schemas;
  std::map<std::uint16_t, Channel> channels;
  std::map<std::uint16_t, std::uint64_t> counts;
  std::uint64_t messages = 0;
  std::uint64_t chunks = 0;
  std::uint64_t start = 0;
  std::uint64_t end = 0;
};

std::string time_text(std::uint64_t ns)
{
  char buf[64];
  std::snprintf(buf, sizeof buf, "%llu.%09llu s", static_cast<unsigned long long>(ns / 1000000000ull),
                static_cast<unsigned long long>(ns % 1000000000ull));
  std::string out = buf;
  // Times after 2000-01-01 are taken as Unix time (system clock); earlier ones as sim or steady time.
  if (ns >= 946684800ull * 1000000000ull) {
    const std::time_t seconds = static_cast<std::time_t>(ns / 1000000000ull);
    std::tm utc{};
    gmtime_r(&seconds, &utc);
    char iso[32];
    std::strftime(iso, sizeof iso, "%Y-%m-%dT%H:%M:%SZ", &utc);
    out += std::string(" (") + iso + ")";
  }
  return out;
}

void print(const std::string& file, std::uint64_t size, const Contents& c, const char* source)
{
  std::cout << "file:     " << file << " (" << size << " bytes, " << source << ")\n";
  std::cout << "profile:  \"" << c.header.profile << "\"   library: \"" << c.header.library << "\"\n";
  std::cout << "messages: " << c.messages << " in " << c.chunks << " chunks\n";
  if (c.messages > 0) {
    std::cout << "start:    " << time_text(c.start) << "\n";
    std::cout << "end:      " << time_text(c.end) << "\n";
    std::cout << "duration: " << std::fixed << std::setprecision(3) << static_cast<double>(c.end - c.start) * 1e-9
              << " s\n";
  }
  std::cout << "schemas:  " << c.schemas.size() << "\n";
  for (const auto& [id, s] : c.schemas)
    std::cout << "  [" << id << "] " << s.name << " (" << s.encoding << ", " << s.data.size() << " bytes)\n";
  std::cout << "channels: " << c.channels.size() << "\n";
  for (const auto& [id, ch] : c.channels) {
    const auto schema = c.schemas.find(ch.schema_id);
    const auto count = c.counts.find(id);
    std::cout << "  [" << id << "] " << ch.topic << "  " << (schema == c.schemas.end() ? "(no schema)" : schema->second.name)
              << "  " << ch.message_encoding << "  " << (count == c.counts.end() ? 0 : count->second) << " messages\n";
    // One line of key=value; a value of several lines (rosbag2's offered_qos_profiles YAML) below
    // it, indented.
    std::string inline_values;
    std::string block_values;
    for (const auto& [k, v] : ch.metadata) {
      if (v.find('\n') == std::string::npos) {
        inline_values.append(inline_values.empty() ? "" : ", ").append(k).append("=").append(v);
        continue;
      }
      block_values += "      " + k + ":\n";
      for (std::size_t start = 0; start < v.size();) {
        const std::size_t end = std::min(v.find('\n', start), v.size());
        block_values += "        " + v.substr(start, end - start) + "\n";
        start = end + 1;
      }
    }
    if (!inline_values.empty()) std::cout << "      " << inline_values << "\n";
    std::cout << block_values;
  }
}

Contents from_summary(const Summary& s)
{
  Contents c;
  c.header = s.header;
  c.schemas = s.schemas;
  c.channels = s.channels;
  c.chunks = s.chunk_indexes.size();
  if (s.statistics) {
    c.messages = s.statistics->message_count;
    c.counts = s.statistics->channel_message_counts;
    c.start = s.statistics->message_start_time;
    c.end = s.statistics->message_end_time;
  }
  return c;
}

// Receive times [s] per topic (all its channels: a writer back after a link cut may get its own).
using TopicTimes = std::map<std::string, std::vector<double>>;

// Per topic: its gaps by the recording rule (metrics::kRecordingGapRule), or that it has none.
void print_gaps(const TopicTimes& times)
{
  using curvetrack::metrics::kRecordingGapRule;
  std::cout << "gaps:     intervals longer than " << kRecordingGapRule.factor << "x the topic's median and "
            << kRecordingGapRule.min_gap << " s (log time)\n";
  for (const auto& [topic, t] : times) {
    std::cout << "  " << topic << "  ";
    if (t.size() < 2) {
      std::cout << t.size() << " message(s): no interval\n";
      continue;
    }
    const curvetrack::metrics::Gaps g = curvetrack::metrics::find_gaps(t, kRecordingGapRule);
    std::cout << std::setprecision(3) << g.gaps << " gap(s), " << g.gap_time << " s in all; median interval " << g.step
              << " s, longest " << g.longest << " s from "
              << time_text(static_cast<std::uint64_t>(std::llround(g.longest_start * 1e9))) << "\n";
  }
}

// Reads the whole file; on a FormatError, fills what was read and rethrows.
void scan(StreamReader& reader, Contents& c, TopicTimes* gaps = nullptr)
{
  Message m;
  auto fill = [&] {
    c.header = reader.header();
    c.schemas = reader.schemas();
    c.channels = reader.channels();
    c.chunks = reader.chunk_count();
  };
  try {
    while (reader.next(m)) {
      if (c.messages == 0 || m.log_time < c.start) c.start = m.log_time;
      if (c.messages == 0 || m.log_time > c.end) c.end = m.log_time;
      ++c.messages;
      ++c.counts[m.channel_id];
      if (gaps) {
        const auto ch = reader.channels().find(m.channel_id);
        (*gaps)[ch == reader.channels().end() ? "?" : ch->second.topic].push_back(static_cast<double>(m.log_time) *
                                                                                  1e-9);
      }
    }
  } catch (const FormatError&) {
    fill();
    throw;
  }
  fill();
}

int usage(int code)
{
  (code == 0 ? std::cout : std::cerr)
      << "usage: curvetrack-mcap-info FILE [--verify] [--gaps]\n"
         "  Prints the channels, schemas, message counts and time range of an MCAP file.\n"
         "  --verify  read every record and check every CRC, even if the file has a summary\n"
         "  --gaps    also list per topic the intervals much longer than its usual one\n"
         "            (lost data: a cut or lossy link); reads every record\n"
         "Exit codes: 0 ok, 2 bad arguments or a truncated/corrupt/unreadable file.\n";
  return code;
}

}  // namespace

int main(int argc, char** argv)
{
  namespace service = curvetrack::service;
  constexpr int kBadInput = service::kExitBadInput;
  std::string file;
  bool verify_all = false;
  bool gaps = false;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "-h" || arg == "--help") return usage(0);
    if (arg == "--verify") verify_all = true;
    else if (arg == "--gaps")
      gaps = true;
    else if (!arg.empty() && arg[0] == '-') {
      service::log::error() << "unknown option '" << arg << "'";
      return usage(kBadInput);
    } else if (file.empty()) file = arg;
    else return usage(kBadInput);
  }
  if (file.empty()) return usage(kBadInput);

  try {
    std::string summary_problem;
    if (!verify_all && !gaps) {
      try {
        const Summary s = read_summary(file);
        print(file, s.file_size, from_summary(s), "summary");
        return 0;
      } catch (const FormatError& e) {
        summary_problem = e.what();  // fall back to reading it front to back
      }
    }
    StreamReader reader(file);
    Contents c;
    TopicTimes times;
    try {
      scan(reader, c, gaps ? &times : nullptr);
    } catch (const FormatError& e) {
      print(file, reader.file_size(), c, "read up to the error");
      service::log::error() << e.what();
      if (e.kind() == FormatError::Kind::Truncated)
        service::log::error() << "a recording cut off (e.g. its recorder was killed) can be rewritten with "
                                 "`curvetrack-recorder --recover FILE`";
      return kBadInput;
    }
    print(file, reader.file_size(), c,
          verify_all || gaps ? "verified: every record read and CRC checked" : "read front to back");
    if (gaps) print_gaps(times);
    if (!summary_problem.empty()) service::log::warn() << "no usable summary: " << summary_problem;
    return 0;
  } catch (const std::system_error& e) {
    service::log::error() << e.what();
    return kBadInput;
  }
}
