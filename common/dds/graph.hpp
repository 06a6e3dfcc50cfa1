// What DDS discovery knows about the domain: every remote reader and writer (topic, type, QoS,
// the node it belongs to), kept up to date as endpoints come and go — for `curvetrack-topic
// list/info` and for the recorder, which subscribes to topics as they appear.
//
// A Graph has a DDS participant of its own (on the node's domain, with the profile the node
// loaded), created with its listener in place so no discovery event is missed. It sees the
// endpoints of every other participant, the given node's included (tell them apart with
// Graph::participant_id).
#pragma once

#include <chrono>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "dds/node.hpp"
#include "dds/qos.hpp"

namespace curvetrack::dds {

struct DiscoveredEndpoint {
  enum class Kind { kWriter, kReader };
  Kind kind = Kind::kWriter;
  std::string guid;         // the endpoint's GUID, e.g. "01.0f.a3.4c.5d.6e.00.00.01.00.00.00|0.0.1.3"
  std::string participant;  // its participant's GUID prefix, e.g. "01.0f.a3.4c.5d.6e.00.00.01.00.00.00"
  std::string node;         // the participant's name (for curvetrack nodes "/uav1/controller"); "" if unknown
  std::string dds_topic;    // "rt/uav1/state"
  std::string topic;        // "/uav1/state"; "" when the DDS topic is not a ROS 2 topic
  std::string type_name;    // the DDS name, "curvetrack_msgs::msg::dds_::VehicleState_"
  QosPreset::Reliability reliability = QosPreset::Reliability::kReliable;
  QosPreset::Durability durability = QosPreset::Durability::kVolatile;  // transient/persistent count as transient_local
};

class Graph {
 public:
  // Throws std::runtime_error if Fast DDS cannot create the participant.
  explicit Graph(const Node& node);
  ~Graph();
  Graph(const Graph&) = delete;
  Graph& operator=(const Graph&) = delete;

  // The endpoints known now, ordered by topic, then kind, then GUID.
  std::vector<DiscoveredEndpoint> endpoints() const;
  // Increases with every change (an endpoint or participant discovered, changed or gone).
  std::uint64_t generation() const;
  // Blocks until generation() > seen or the timeout passes; true on a change.
  bool wait_for_change(std::uint64_t seen, std::chrono::milliseconds timeout) const;

  // The GUID prefix of a node's participant, as DiscoveredEndpoint::participant spells it.
  static std::string participant_id(const Node& node);

 private:
  class Impl;
  std::unique_ptr<Impl> impl_;
};

// The QoS a reader should request to match every one of the given writers (DDS matching:
// reliable only if all of them offer reliable, transient_local only if all offer it), with the
// given history depth. No writers: reliable, volatile.
QosPreset compatible_reader_qos(const std::vector<DiscoveredEndpoint>& writers, std::int32_t depth);

}  // namespace curvetrack::dds
