// The QoS presets of the topic contract (common/dds/topics.hpp), one place to map them onto Fast DDS.
#pragma once

#include <cstdint>
#include <string>

// Declared only: a service that uses presets compiles without Fast DDS' headers (the layer's
// .cpp files that map presets onto Fast DDS include them).
namespace eprosima::fastdds::dds {
class DataWriterQos;
class DataReaderQos;
}  // namespace eprosima::fastdds::dds

namespace curvetrack::dds {

struct QosPreset {
  enum class Reliability { kBestEffort, kReliable };
  enum class Durability { kVolatile, kTransientLocal };

  Reliability reliability = Reliability::kReliable;
  Durability durability = Durability::kVolatile;
  int32_t depth = 10;  // history keep_last depth; with keep_all the most samples the history holds
  // keep_all: a reliable writer never overwrites a sample a reliable reader has not acknowledged;
  // with `depth` unacknowledged samples in its history a write fails after 5 ms (never waits
  // longer: a write from a receive thread would wait for acknowledgments that thread itself has
  // to deliver).
  bool keep_all = false;

  // Sensor data: best effort, keep_last 5 — a lost sample is replaced by the next one.
  static constexpr QosPreset sensor() { return {Reliability::kBestEffort, Durability::kVolatile, 5}; }
  // The writer side of sensor-like streams (sensors, sim/truth, control/tracking): offered reliable
  // (readers may still take them best effort). Fast DDS 2.9 sends best-effort writers' samples to
  // same-host readers over UDP even when shared memory reaches them; a reliable writer uses SHM, so
  // a lockstep step's sensors travel with its /clock (one transport, one receive thread: in order)
  // and a recorder asking for reliable gets every sample. keep_last 5 never blocks the writer.
  static constexpr QosPreset sensor_writer() { return {Reliability::kReliable, Durability::kVolatile, 5}; }
  // Commands, state, status: reliable, keep_last depth.
  static constexpr QosPreset reliable(int32_t depth = 10)
  {
    return {Reliability::kReliable, Durability::kVolatile, depth};
  }
  // Latched: the last sample is kept for late joiners (path, policy).
  static constexpr QosPreset latched() { return {Reliability::kReliable, Durability::kTransientLocal, 1}; }
  // The lockstep hops state and control/command: reliable, keep_last depth, and kept for late
  // joiners, so a sample written before the other side's endpoint matched (discovery completes
  // on the two sides at different times) is still delivered when it does.
  static constexpr QosPreset reliable_durable(int32_t depth = 10)
  {
    return {Reliability::kReliable, Durability::kTransientLocal, depth};
  }
  // The lockstep loop's streams with the recorder in mind (sim/truth, sensors, state,
  // control/command, control/tracking): as sensor_writer / reliable_durable, but keep_all up to
  // `bound` samples, so a lagging reliable reader (a recorder) is repaired from the history
  // instead of losing what keep_last would overwrite. The sim throttles the loop on it
  // (docs/design/services.md, "Recording a lockstep run").
  static constexpr QosPreset stream_writer(int32_t bound = kSimStreamBound)
  {
    return {Reliability::kReliable, Durability::kVolatile, bound, true};
  }
  static constexpr QosPreset durable_stream_writer(int32_t bound = kLoopStreamBound)
  {
    return {Reliability::kReliable, Durability::kTransientLocal, bound, true};
  }
  // The sim's bound, which paces the loop, is below the bound of the writers it paces (controller,
  // estimator: they write from receive threads and cannot wait), so theirs is never reached while
  // the sim waits: one step writes one sample per stream, and between acknowledgments (a keep_all
  // writer sends a heartbeat every 25 ms) a stream collects about rate x 0.03 s samples (~300 at
  // 10,000 steps/s). A late-joining reader of a durable stream receives its history (at most
  // kLoopStreamBound samples; volatile readers, e.g. `curvetrack-topic hz`, none).
  static constexpr int32_t kSimStreamBound = 1000;
  static constexpr int32_t kLoopStreamBound = 3000;
  // IRL samples: reliable with a deep history so a slow learner loses nothing.
  static constexpr QosPreset samples() { return {Reliability::kReliable, Durability::kVolatile, 1000}; }

  eprosima::fastdds::dds::DataWriterQos writer_qos() const;
  eprosima::fastdds::dds::DataReaderQos reader_qos() const;

  // "reliable, transient_local, keep_last 1" — for logs, tools and recordings.
  std::string describe() const;
  bool operator==(const QosPreset& o) const
  {
    return reliability == o.reliability && durability == o.durability && depth == o.depth && keep_all == o.keep_all;
  }
};

// Name of a Fast DDS QoS policy id (as reported by incompatible-QoS statuses), e.g. "RELIABILITY".
std::string qos_policy_name(uint32_t policy_id);

}  // namespace curvetrack::dds
