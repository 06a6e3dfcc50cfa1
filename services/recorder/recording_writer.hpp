// The recorder's file: one MCAP channel per (topic, type) with the type's schema — its
// self-contained OMG IDL, or with SchemaEncoding::kRos2Msg its ROS 2 .msg text as rosbag2 writes
// it —, the DDS topic and QoS in the channel metadata, and per-topic counts of what was received
// and what was written. No DDS here: the recorder node feeds it.
#pragma once

#include <atomic>
#include <cstdint>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "dds/qos.hpp"
#include "mcap/writer.hpp"

namespace curvetrack::recorder {

// How a recording describes its types (the Schema records' encoding, MCAP format registry):
//   kOmgIdl   schema "curvetrack_msgs::msg::Path", encoding omgidl, the self-contained IDL of idl/
//   kRos2Msg  schema "curvetrack_msgs/msg/Path", encoding ros2msg, the .msg text of idl/ros2 with
//             the types it uses, the file's profile "ros2" and rosbag2's offered_qos_profiles in
//             each channel: what ROS 2 tooling (ros2 bag, Foxglove) opens natively.
enum class SchemaEncoding { kOmgIdl, kRos2Msg };
// "omgidl", "ros2msg".
const char* schema_encoding_name(SchemaEncoding encoding);
// The encoding of that name; throws std::invalid_argument naming both for any other text.
SchemaEncoding parse_schema_encoding(const std::string& name);

// Channel metadata for a topic recorded with this QoS (keys: mcap/channel_metadata.hpp).
std::map<std::string, std::string> channel_metadata(const std::string& dds_topic, const std::string& type_name,
                                                    const dds::QosPreset& qos);
// rosbag2's offered_qos_profiles value: a YAML list with one entry per offered QoS (history,
// depth, reliability, durability, deadline, lifespan, liveliness, liveliness_lease_duration,
// avoid_ros_namespace_conventions). Policies are rmw's enum values, which every rosbag2 from
// Humble on reads (later ones also take names, Humble only numbers); the durations are Fast DDS'
// defaults, infinite, as rmw spells infinity ({9223372036, 854775807}).
std::string offered_qos_profiles(const std::vector<dds::QosPreset>& offered);
// The QoS recorded in a channel's metadata; missing keys take the reliable(10) defaults.
// Throws std::invalid_argument for a value it does not know.
dds::QosPreset qos_from_metadata(const std::map<std::string, std::string>& metadata);

struct TopicCounts {
  std::string topic;
  std::string type_name;
  std::uint64_t received = 0;  // samples handed to write()
  std::uint64_t written = 0;   // of those, in the file (or in its open chunk)
};

class RecordingWriter {
 public:
  // Creates path (see mcap::Writer). Chunks end by size (options.chunk_size) or when
  // flush_older_than() says so (options.max_chunk_duration_ns is not used). With kRos2Msg the
  // header's profile is "ros2" whatever options says. Throws std::system_error /
  // std::invalid_argument.
  RecordingWriter(const std::string& path, const mcap::WriterOptions& options,
                  SchemaEncoding encoding = SchemaEncoding::kOmgIdl);

  // The channel for (topic, type), added on first use; type_name is the DDS type name as
  // discovered (curvetrack_msgs::msg::dds_::Path_). With omgidl the schema is named after the IDL
  // struct (curvetrack_msgs::msg::Path: omgidl names a type the schema text defines), with ros2msg
  // after the ROS 2 interface (curvetrack_msgs/msg/Path, as rosbag2 does); the DDS name goes into
  // the dds_type metadata. `offered` is the QoS of each writer known now (ros2msg:
  // offered_qos_profiles, written once with the channel; empty: qos). Throws
  // std::invalid_argument if the type's schema is not known (curvetrack_msgs::self_contained_idl,
  // curvetrack_msgs::ros2msg_schema).
  std::uint16_t add_topic(const std::string& topic, const std::string& dds_topic, const std::string& type_name,
                          const dds::QosPreset& qos, const std::vector<dds::QosPreset>& offered = {});

  SchemaEncoding schema_encoding() const { return encoding_; }

  // Thread-safe: one message as received (CDR bytes with the encapsulation header). Times in ns.
  // The log time is raised to the channel's previous one if it is earlier (a retransmitted
  // sample arrives with a later reception time than those delivered after it), so each topic's
  // log times follow its delivery order.
  // False if it could not be written (counted as received, not written; the error is kept).
  bool write(std::uint16_t channel, const std::uint8_t* data, std::size_t size, std::uint64_t log_time,
             std::uint64_t publish_time);

  // Writes the open chunk if it holds messages written more than max_age_ns ago (so a killed
  // recorder loses at most that much). Returns true if it wrote one.
  bool flush_older_than(std::uint64_t now_ns, std::uint64_t max_age_ns);
  void close();

  std::vector<TopicCounts> counts() const;
  std::uint64_t received() const { return received_.load(); }
  std::uint64_t written() const { return written_.load(); }
  // Messages in completed chunks on disk (what a streaming reader sees after a SIGKILL).
  std::uint64_t durable() const;
  std::string last_error() const;
  const std::string& path() const { return writer_.path(); }

 private:
  mcap::Writer writer_;
  SchemaEncoding encoding_;
  mutable std::mutex mutex_;
  std::map<std::pair<std::string, std::string>, std::uint16_t> channels_;
  std::map<std::uint16_t, TopicCounts> counts_;
  std::map<std::uint16_t, std::uint32_t> sequence_;
  std::map<std::uint16_t, std::uint64_t> last_log_time_;
  std::atomic<std::uint64_t> received_{0};
  std::atomic<std::uint64_t> written_{0};
  std::uint64_t durable_ = 0;
  std::uint64_t chunk_count_ = 0;
  std::uint64_t open_chunk_first_ns_ = 0;  // wall time the open chunk got its first message (0: empty)
  std::string last_error_;
};

}  // namespace curvetrack::recorder
