// Keys of the Channel metadata map in curvetrack recordings: the DDS topic and its QoS, as strings,
// so replay can re-create an equivalent writer and tools can show what was recorded.
#pragma once

namespace curvetrack::mcap::channel_metadata {

constexpr const char* kDdsTopic = "dds_topic";        // the DDS topic name, e.g. "rt/uav1/mission/path"
constexpr const char* kDdsType = "dds_type";          // the DDS type name, e.g. "curvetrack_msgs::msg::dds_::Path_"
constexpr const char* kReliability = "reliability";   // "reliable" | "best_effort"
constexpr const char* kDurability = "durability";     // "volatile" | "transient_local" | "transient" | "persistent"
constexpr const char* kHistory = "history";           // "keep_last" | "keep_all"
constexpr const char* kDepth = "depth";               // decimal history depth, e.g. "1"
// rosbag2's key (MCAP registry, ros2 profile): a YAML list of the QoS each writer offered, in rmw's
// terms. Written by the recorder with --schema-encoding ros2msg (docs/formats.md).
constexpr const char* kOfferedQosProfiles = "offered_qos_profiles";

}  // namespace curvetrack::mcap::channel_metadata
