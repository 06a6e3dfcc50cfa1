#include "dds/qos.hpp"

#include <fastdds/dds/core/policy/QosPolicies.hpp>
#include <fastdds/dds/publisher/qos/DataWriterQos.hpp>
#include <fastdds/dds/subscriber/qos/DataReaderQos.hpp>

#include <algorithm>

namespace curvetrack::dds {

namespace fdds = eprosima::fastdds::dds;

namespace {

template <class Qos>
void apply(const QosPreset& preset, Qos& qos)
{
  qos.reliability().kind = preset.reliability == QosPreset::Reliability::kReliable
                               ? fdds::RELIABLE_RELIABILITY_QOS
                               : fdds::BEST_EFFORT_RELIABILITY_QOS;
  qos.durability().kind = preset.durability == QosPreset::Durability::kTransientLocal
                              ? fdds::TRANSIENT_LOCAL_DURABILITY_QOS
                              : fdds::VOLATILE_DURABILITY_QOS;
  if (preset.keep_all) {
    qos.history().kind = fdds::KEEP_ALL_HISTORY_QOS;
    qos.history().depth = preset.depth;
    qos.resource_limits().max_samples = preset.depth;
    qos.resource_limits().max_instances = 1;
    qos.resource_limits().max_samples_per_instance = preset.depth;
    qos.resource_limits().allocated_samples = std::min<int32_t>(preset.depth, 100);
    return;
  }
  qos.history().kind = fdds::KEEP_LAST_HISTORY_QOS;
  qos.history().depth = preset.depth;
  // Resource limits must hold the history, or Fast DDS refuses to create the endpoint.
  if (qos.resource_limits().max_samples > 0 && qos.resource_limits().max_samples < preset.depth)
    qos.resource_limits().max_samples = preset.depth;
}

}  // namespace

fdds::DataWriterQos QosPreset::writer_qos() const
{
  fdds::DataWriterQos qos = fdds::DATAWRITER_QOS_DEFAULT;
  apply(*this, qos);
  // Synchronous publication: the lowest latency for the small messages of the contract.
  qos.publish_mode().kind = fdds::SYNCHRONOUS_PUBLISH_MODE;
  // No data sharing: Fast DDS would deliver plain types (Clock) by their own thread, so /clock
  // could overtake the sensors of its lockstep step; everything goes through the SHM/UDP transport.
  qos.data_sharing().off();
  // Reliable-protocol timers tuned for many small samples (docs/design/services.md, QoS). Fast DDS
  // 2.9 by default piggybacks a heartbeat on every write once a keep-last history is full and arms
  // a zero-length NACK-suppression timer per sample and reader: an ACKNACK and two timer-thread
  // wake-ups per sample, which halved the lockstep rate. Instead: a heartbeat every 100 ms and
  // 20 ms of NACK suppression — a lost sample is repaired within about 0.1 s.
  auto& reliable = qos.reliable_writer_qos();
  reliable.disable_heartbeat_piggyback = true;
  reliable.times.heartbeatPeriod = eprosima::fastrtps::Duration_t(0, 100000000);
  reliable.times.nackSupressionDuration = eprosima::fastrtps::Duration_t(0, 20000000);
  // A full keep_all history fails the write at once instead of blocking (see QosPreset::keep_all),
  // and its readers are asked for acknowledgments every 25 ms, so the history empties while the
  // loop runs at full speed (a reader acknowledges when a heartbeat asks it to).
  if (keep_all) {
    // (5 ms, not 0: the same deadline bounds the transport's send, and "already passed" made
    // Fast DDS 2.9 give up sends it would have completed.)
    qos.reliability().max_blocking_time = eprosima::fastrtps::Duration_t(0, 5000000);
    reliable.times.heartbeatPeriod = eprosima::fastrtps::Duration_t(0, 25000000);
  }
  return qos;
}

fdds::DataReaderQos QosPreset::reader_qos() const
{
  fdds::DataReaderQos qos = fdds::DATAREADER_QOS_DEFAULT;
  apply(*this, qos);
  qos.data_sharing().off();  // as the writers
  return qos;
}

std::string QosPreset::describe() const
{
  std::string out = reliability == Reliability::kReliable ? "reliable" : "best_effort";
  out += durability == Durability::kTransientLocal ? ", transient_local" : ", volatile";
  out += (keep_all ? ", keep_all " : ", keep_last ") + std::to_string(depth);
  return out;
}

std::string qos_policy_name(uint32_t policy_id)
{
  switch (policy_id) {
    case fdds::DURABILITY_QOS_POLICY_ID: return "DURABILITY";
    case fdds::DEADLINE_QOS_POLICY_ID: return "DEADLINE";
    case fdds::LATENCYBUDGET_QOS_POLICY_ID: return "LATENCY_BUDGET";
    case fdds::LIVELINESS_QOS_POLICY_ID: return "LIVELINESS";
    case fdds::RELIABILITY_QOS_POLICY_ID: return "RELIABILITY";
    case fdds::DESTINATIONORDER_QOS_POLICY_ID: return "DESTINATION_ORDER";
    case fdds::HISTORY_QOS_POLICY_ID: return "HISTORY";
    case fdds::OWNERSHIP_QOS_POLICY_ID: return "OWNERSHIP";
    case fdds::PRESENTATION_QOS_POLICY_ID: return "PRESENTATION";
    case fdds::PARTITION_QOS_POLICY_ID: return "PARTITION";
    case fdds::DATAREPRESENTATION_QOS_POLICY_ID: return "DATA_REPRESENTATION";
    case fdds::TYPECONSISTENCYENFORCEMENT_QOS_POLICY_ID: return "TYPE_CONSISTENCY_ENFORCEMENT";
    default: return "POLICY_" + std::to_string(policy_id);
  }
}

}  // namespace curvetrack::dds
