// Builds MCAP recordings like curvetrack-recorder writes them (omgidl schemas with the IDL text, or
// as with --schema-encoding ros2msg the .msg text under the ROS 2 name; cdr channels named by the
// ROS topic with dds_topic/dds_type metadata, CDR payloads from the generated PubSubTypes), for
// tests of tools that read recordings.
#pragma once

#include <cmath>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "curvetrack_msgs/idl_text.hpp"
#include "curvetrack_msgs/msg_text.hpp"
#include "curvetrack_msgs/type_names.hpp"
#include "mcap/channel_metadata.hpp"
#include "mcap/writer.hpp"
#include "report/cdr_codec.hpp"

namespace curvetrack::test {

inline builtin_interfaces::msg::Time stamp_of(double seconds)
{
  const auto ns = static_cast<std::int64_t>(std::llround(seconds * 1e9));
  builtin_interfaces::msg::Time t;
  t.sec(static_cast<std::int32_t>(ns / 1000000000));
  t.nanosec(static_cast<std::uint32_t>(ns % 1000000000));
  return t;
}

class RecordingBuilder {
 public:
  explicit RecordingBuilder(const std::string& path, bool ros2msg = false) : writer_(path, options()), ros2msg_(ros2msg)
  {}

  // Writes msg on topic (channel created on first use), logged at `seconds`.
  template <class PubSubType, class Msg>
  void write(const std::string& topic, const std::string& type_name, Msg& msg, double seconds)
  {
    auto found = channels_.find(topic);
    if (found == channels_.end()) {
      const auto schema = add_schema(type_name);
      namespace k = mcap::channel_metadata;
      const auto id = writer_.add_channel(schema, topic, "cdr",
                                          {{k::kDdsTopic, "rt" + topic}, {k::kDdsType, type_name},
                                           {k::kReliability, "reliable"}, {k::kDurability, "volatile"},
                                           {k::kHistory, "keep_last"}, {k::kDepth, "10"}});
      found = channels_.emplace(topic, id).first;
    }
    const auto bytes = report::encode_cdr<PubSubType>(msg);
    const auto ns = static_cast<std::uint64_t>(std::llround(seconds * 1e9)) + 1'000'000'000ull;
    writer_.write(found->second, sequence_++, ns, ns, bytes.data(), bytes.size());
  }

  // Raw bytes on a channel of the given type (for undecodable payloads).
  void write_raw(const std::string& topic, const std::string& type_name, const std::vector<std::uint8_t>& bytes)
  {
    const auto schema = add_schema(type_name);
    const auto id = writer_.add_channel(schema, topic, "cdr", {{mcap::channel_metadata::kDdsType, type_name}});
    writer_.write(id, sequence_++, 1, 1, bytes.data(), bytes.size());
  }

  void close() { writer_.close(); }

 private:
  static mcap::WriterOptions options()
  {
    mcap::WriterOptions o;
    o.chunk_size = 64 * 1024;
    return o;
  }

  std::uint16_t add_schema(const std::string& type_name)
  {
    if (ros2msg_)
      return writer_.add_schema(curvetrack_msgs::ros_type_name(type_name), "ros2msg",
                                curvetrack_msgs::ros2msg_schema(type_name));
    return writer_.add_schema(type_name, "omgidl", curvetrack_msgs::self_contained_idl(type_name));
  }

  mcap::Writer writer_;
  bool ros2msg_ = false;
  std::map<std::string, std::uint16_t> channels_;
  std::uint32_t sequence_ = 0;
};

}  // namespace curvetrack::test
