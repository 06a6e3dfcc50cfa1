// Endpoints that carry samples as their serialized bytes (CDR with the 4-byte encapsulation
// header) under the real DDS type name, without deserialising: what the recorder stores and the
// replay republishes, byte for byte, for any type. They match typed endpoints of the same type
// name like any other reader or writer.
//
// One node uses either typed (Publisher<Msg>/Subscription<Msg>) or raw endpoints for a given type
// name: the type registered first under that name serves the whole node (a mix throws).
#pragma once

#include <atomic>
#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "dds/endpoint.hpp"
#include "dds/node.hpp"
#include "dds/qos.hpp"

namespace curvetrack::dds {

// A sample's payload as it travels: encapsulation header (e.g. 00 01 00 00 for CDR_LE) + body.
struct RawMessage {
  std::vector<std::uint8_t> bytes;
};

// A TypeInfo for raw endpoints of the DDS type type_name (for NodeCore::topic()).
TypeInfo raw_type_info(const std::string& type_name);

// The QoS of a raw endpoint: the preset's reliability, durability and depth, with resource limits
// raised to hold the depth (Fast DDS caps a keep_last depth at max_samples_per_instance, 400 by
// default). Writers send heartbeats every 50 ms (readers acknowledge on them).
eprosima::fastdds::dds::DataReaderQos raw_reader_qos(const QosPreset& qos);
eprosima::fastdds::dds::DataWriterQos raw_writer_qos(const QosPreset& qos);

class RawSubscription : public EndpointBase {
 public:
  using Callback = std::function<void(const RawMessage&, const MessageInfo&)>;

  // Subscribes the ROS topic (resolved against the node, e.g. "/uav1/state") as type_name. The
  // callback runs on a middleware thread for every sample, in order; never after the destructor
  // started. Throws InputError for a bad topic name, std::runtime_error if Fast DDS refuses, and
  // std::logic_error if the node already has typed endpoints of type_name.
  RawSubscription(Node& node, const std::string& topic, const std::string& type_name, const QosPreset& qos,
                  Callback callback);
  ~RawSubscription();

  const std::string& type_name() const { return type_name_; }
  bool wait_for_publishers(size_t n, std::chrono::milliseconds timeout) const
  {
    return status_->wait_for_matched(n, timeout);
  }
  // Samples handed to the callback.
  std::uint64_t received_count() const { return counters_->received.load(); }
  // Samples the middleware reports lost before they reached this reader (gaps of a best-effort
  // writer, or samples a reliable writer dropped from its history before delivering them).
  std::uint64_t lost_count() const { return counters_->lost.load(); }
  // Samples refused because the reader's history was full.
  std::uint64_t rejected_count() const { return counters_->rejected.load(); }

  struct Counters {
    std::atomic<std::uint64_t> received{0};
    std::atomic<std::uint64_t> lost{0};
    std::atomic<std::uint64_t> rejected{0};
  };

 private:
  class Listener;
  std::shared_ptr<NodeCore> node_;
  std::shared_ptr<Counters> counters_;
  std::unique_ptr<Listener> listener_;
  eprosima::fastdds::dds::DataReader* reader_ = nullptr;
  std::string type_name_;
};

class RawPublisher : public EndpointBase {
 public:
  // Publishes on the ROS topic as type_name. Throws as RawSubscription does.
  RawPublisher(Node& node, const std::string& topic, const std::string& type_name, const QosPreset& qos);
  ~RawPublisher();

  // Sends the bytes as they are (they must be a complete CDR payload with its encapsulation
  // header). Thread-safe. False if the middleware refused the sample.
  bool publish(const RawMessage& message);

  const std::string& type_name() const { return type_name_; }
  bool wait_for_subscribers(size_t n, std::chrono::milliseconds timeout) const
  {
    return status_->wait_for_matched(n, timeout);
  }
  // Blocks until every matched reliable reader has acknowledged every sample published so far.
  // False on timeout.
  bool wait_for_acknowledgments(std::chrono::milliseconds timeout);
  std::uint64_t published_count() const { return published_.load(); }

 private:
  std::shared_ptr<NodeCore> node_;
  std::unique_ptr<eprosima::fastdds::dds::DataWriterListener> listener_;
  eprosima::fastdds::dds::DataWriter* writer_ = nullptr;
  std::string type_name_;
  std::atomic<std::uint64_t> published_{0};
};

}  // namespace curvetrack::dds
