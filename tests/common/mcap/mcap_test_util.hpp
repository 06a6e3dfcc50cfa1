// Shared by the MCAP tests: a temporary folder, and a small recording whose content is known.
#pragma once

#include <unistd.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <vector>

#include "mcap/channel_metadata.hpp"
#include "mcap/writer.hpp"

namespace curvetrack::mcap::test {

class TempDir {
 public:
  explicit TempDir(const std::string& tag)
  {
    static int counter = 0;
    path_ = std::filesystem::temp_directory_path() /
            ("curvetrack_mcap_" + tag + "_" + std::to_string(::getpid()) + "_" + std::to_string(counter++));
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~TempDir()
  {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  std::string file(const std::string& name) const { return (path_ / name).string(); }

 private:
  std::filesystem::path path_;
};

inline std::vector<std::uint8_t> read_bytes(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  return std::vector<std::uint8_t>(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

inline void write_bytes(const std::string& path, const std::uint8_t* data, std::size_t size)
{
  // A fresh file, not a truncated one: ext4 flushes truncated-and-rewritten files on close (slow).
  std::filesystem::remove(path);
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
}

constexpr const char* kPathIdl = R"(module curvetrack_msgs { module msg {
@final struct Point2 { double x; double y; };
@final struct Path { uint32 path_id; sequence<Point2> control_points; };
}; };
)";
constexpr const char* kStateIdl = R"(module curvetrack_msgs { module msg {
@final struct VehicleState { double x; double y; double psi; double v; };
}; };
)";

// A CDR-looking payload: the 4-byte encapsulation header (CDR little endian) and deterministic bytes.
inline std::vector<std::uint8_t> payload(std::uint32_t seed, std::size_t size)
{
  std::vector<std::uint8_t> p = {0x00, 0x01, 0x00, 0x00};
  std::uint32_t x = seed * 2654435761u + 12345u;
  while (p.size() < size + 4) {
    x ^= x << 13;
    x ^= x >> 17;
    x ^= x << 5;
    p.push_back(static_cast<std::uint8_t>(x));
  }
  return p;
}

struct Expected {
  struct ChannelInfo {
    std::string topic;
    std::string schema_name;
    std::map<std::string, std::string> metadata;
  };
  std::vector<ChannelInfo> channels;  // index = channel id - 1
  std::vector<Message> messages;      // in write order
};

inline std::map<std::string, std::string> qos(const std::string& dds_topic, const std::string& reliability,
                                              const std::string& durability, int depth)
{
  namespace k = channel_metadata;
  return {{k::kDdsTopic, dds_topic}, {k::kReliability, reliability}, {k::kDurability, durability},
          {k::kHistory, "keep_last"}, {k::kDepth, std::to_string(depth)}};
}

// Writes a recording: two schemas, three channels (one never used), `messages` messages with
// strictly increasing log times, alternating channels; returns what was written.
inline Expected write_sample(const std::string& path, int messages, WriterOptions options = {}, std::size_t payload_size = 40)
{
  Expected e;
  Writer writer(path, options);
  const auto path_schema = writer.add_schema("curvetrack_msgs::msg::Path", "omgidl", kPathIdl);
  const auto state_schema = writer.add_schema("curvetrack_msgs::msg::VehicleState", "omgidl", kStateIdl);
  e.channels.push_back({"/uav1/mission/path", "curvetrack_msgs::msg::Path", qos("rt/uav1/mission/path", "reliable", "transient_local", 1)});
  e.channels.push_back({"/uav1/state", "curvetrack_msgs::msg::VehicleState", qos("rt/uav1/state", "best_effort", "volatile", 5)});
  e.channels.push_back({"/uav2/state", "curvetrack_msgs::msg::VehicleState", qos("rt/uav2/state", "best_effort", "volatile", 5)});
  writer.add_channel(path_schema, e.channels[0].topic, "cdr", e.channels[0].metadata);
  writer.add_channel(state_schema, e.channels[1].topic, "cdr", e.channels[1].metadata);
  writer.add_channel(state_schema, e.channels[2].topic, "cdr", e.channels[2].metadata);  // silent
  for (int i = 0; i < messages; ++i) {
    Message m;
    m.channel_id = (i % 3 == 0) ? 1 : 2;
    m.sequence = static_cast<std::uint32_t>(i);
    m.log_time = 1'700'000'000'000'000'000ull + static_cast<std::uint64_t>(i) * 10'000'000ull;
    m.publish_time = m.log_time - 1'000'000ull;
    m.data = payload(static_cast<std::uint32_t>(i), payload_size + static_cast<std::size_t>(i % 7));
    writer.write(m);
    e.messages.push_back(std::move(m));
  }
  writer.close();
  return e;
}

}  // namespace curvetrack::mcap::test
