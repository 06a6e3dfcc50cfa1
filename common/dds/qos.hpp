// The QoS presets of the topic contract (ARCHITECTURE.md), one place to map them onto Fast DDS.
#pragma once

#include <fastdds/dds/publisher/qos/DataWriterQos.hpp>
#include <fastdds/dds/subscriber/qos/DataReaderQos.hpp>
#include <fastdds/dds/topic/qos/TopicQos.hpp>

#include <cstdint>
#include <string>

namespace curvetrack::dds {

struct QosPreset {
  enum class Reliability { kBestEffort, kReliable };
  enum class Durability { kVolatile, kTransientLocal };

  Reliability reliability = Reliability::kReliable;
  Durability durability = Durability::kVolatile;
  int32_t depth = 10;  // history keep_last depth

  // Sensor data: best effort, keep_last 5 — a lost sample is replaced by the next one.
  static QosPreset sensor() { return {Reliability::kBestEffort, Durability::kVolatile, 5}; }
  // The writer side of sensor-like streams (sensors, sim/truth, control/tracking): offered reliable
  // (readers may still take them best effort). Fast DDS 2.9 sends best-effort writers' samples to
  // same-host readers over UDP even when shared memory reaches them; a reliable writer uses SHM, so
  // a lockstep step's sensors travel with its /clock (one transport, one receive thread: in order)
  // and a recorder asking for reliable gets every sample. keep_last 5 never blocks the writer.
  static QosPreset sensor_writer() { return {Reliability::kReliable, Durability::kVolatile, 5}; }
  // Commands, state, status: reliable, keep_last depth.
  static QosPreset reliable(int32_t depth = 10) { return {Reliability::kReliable, Durability::kVolatile, depth}; }
  // Latched: the last sample is kept for late joiners (path, policy).
  static QosPreset latched() { return {Reliability::kReliable, Durability::kTransientLocal, 1}; }
  // The lockstep hops state and control/command: reliable, keep_last depth, and kept for late
  // joiners, so a sample written before the other side's endpoint matched (discovery completes
  // on the two sides at different times) is still delivered when it does.
  static QosPreset reliable_durable(int32_t depth = 10)
  {
    return {Reliability::kReliable, Durability::kTransientLocal, depth};
  }
  // IRL samples: reliable with a deep history so a slow learner loses nothing.
  static QosPreset samples() { return {Reliability::kReliable, Durability::kVolatile, 1000}; }

  eprosima::fastdds::dds::DataWriterQos writer_qos() const;
  eprosima::fastdds::dds::DataReaderQos reader_qos() const;

  // "reliable, transient_local, keep_last 1" — for logs, tools and recordings.
  std::string describe() const;
  bool operator==(const QosPreset& o) const
  {
    return reliability == o.reliability && durability == o.durability && depth == o.depth;
  }
};

// Name of a Fast DDS QoS policy id (as reported by incompatible-QoS statuses), e.g. "RELIABILITY".
std::string qos_policy_name(uint32_t policy_id);

}  // namespace curvetrack::dds
