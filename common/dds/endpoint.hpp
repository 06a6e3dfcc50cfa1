// Type-erased DDS endpoints: the matching, incompatible-QoS and data-available bookkeeping that
// Publisher<Msg> and Subscription<Msg> share (EndpointBase also serves the raw endpoints of
// raw_endpoint.hpp). Only this layer touches Fast DDS entities.
#pragma once

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <set>
#include <string>

#include "dds/qos.hpp"
#include "dds/sample_rejections.hpp"

namespace eprosima::fastdds::dds {
class TopicDataType;
class DataWriter;
class DataWriterListener;
class DataReader;
}  // namespace eprosima::fastdds::dds

namespace curvetrack::dds {

class NodeCore;

namespace detail {
// DataWriter::wait_for_acknowledgments with a chrono timeout (typed and raw writers).
bool wait_for_acknowledgments(eprosima::fastdds::dds::DataWriter* writer, std::chrono::milliseconds timeout);
}  // namespace detail

// What a typed endpoint tells its untyped base about the message type (message_types.hpp).
struct TypeInfo {
  std::string type_name;                                         // e.g. "curvetrack_msgs::msg::dds_::Path_"
  std::function<eprosima::fastdds::dds::TopicDataType*()> make;  // a new type support object, for the caller
};

// What the middleware tells about one received sample.
struct MessageInfo {
  int64_t source_timestamp_ns = 0;     // when the writer wrote it (writer's clock)
  int64_t reception_timestamp_ns = 0;  // when it arrived here
  uint64_t publisher_id = 0;           // hash of the writer's GUID: tells writers apart
};

// Counters and status common to writers and readers.
class EndpointStatus {
 public:
  size_t matched() const { return matched_.load(); }
  uint64_t incompatible_qos_count() const { return incompatible_.load(); }
  std::string last_incompatible_policy() const;

  // Waits until at least n remote endpoints are matched. False on timeout.
  bool wait_for_matched(size_t n, std::chrono::milliseconds timeout) const;
  // Whether a remote endpoint of this participant (its GUID prefix as Graph gives it,
  // DiscoveredEndpoint::participant) is matched now. Discovery is not matching: a writer seen in
  // the graph may not have matched yet (with security, each pair of participants handshakes first).
  bool matched_with(const std::string& participant) const;

  // Called from the middleware's listener threads: the match count now, and the remote endpoint
  // that matched (change > 0) or went (change < 0).
  void on_matched_changed(int current_count, int change, const std::string& remote_participant);
  void on_incompatible(const std::string& policy);

 private:
  std::atomic<size_t> matched_{0};
  std::atomic<uint64_t> incompatible_{0};
  mutable std::mutex mutex_;
  std::multiset<std::string> matched_participants_;  // one entry per matched remote endpoint
  mutable std::condition_variable changed_;
  std::string last_policy_;
};

// What every endpoint, typed or raw, writer or reader, tells about itself.
class EndpointBase {
 public:
  EndpointBase(const EndpointBase&) = delete;
  EndpointBase& operator=(const EndpointBase&) = delete;
  const std::string& topic_name() const { return topic_name_; }  // ROS 2 name, e.g. "/uav1/state"
  const QosPreset& qos() const { return qos_; }
  const EndpointStatus& status() const { return *status_; }
  size_t matched_count() const { return status_->matched(); }

 protected:
  EndpointBase(std::string topic_name, QosPreset qos)
      : status_(std::make_shared<EndpointStatus>()), topic_name_(std::move(topic_name)), qos_(qos)
  {
  }
  ~EndpointBase() = default;

  std::shared_ptr<EndpointStatus> status_;  // shared with the endpoint's listener
  std::string topic_name_;
  QosPreset qos_;
};

class WriterEndpoint : public EndpointBase {
 public:
  virtual ~WriterEndpoint();
  bool wait_for_subscribers(size_t n, std::chrono::milliseconds timeout) const
  {
    return status_->wait_for_matched(n, timeout);
  }
  uint64_t published_count() const { return published_.load(); }
  // Writes the middleware refused (a full keep_all history, out of resources).
  uint64_t failed_count() const { return failed_.load(); }
  // Blocks until every reliable reader acknowledged every sample written, or the timeout passes
  // (false). Never call it from a receive thread: it waits for what that thread delivers.
  bool wait_for_acknowledgments(std::chrono::milliseconds timeout) const;

 protected:
  // Creates the DDS writer (throws std::runtime_error if Fast DDS refuses).
  WriterEndpoint(std::shared_ptr<NodeCore> node, std::string topic_name, const TypeInfo& type, QosPreset qos);
  bool write_untyped(void* data);

 private:
  std::shared_ptr<NodeCore> node_;  // keeps the participant alive while this endpoint exists
  std::unique_ptr<eprosima::fastdds::dds::DataWriterListener> listener_;
  eprosima::fastdds::dds::DataWriter* writer_ = nullptr;
  std::atomic<uint64_t> published_{0};
  std::atomic<uint64_t> failed_{0};
};

class ReaderEndpoint : public EndpointBase {
 public:
  virtual ~ReaderEndpoint();
  bool wait_for_publishers(size_t n, std::chrono::milliseconds timeout) const
  {
    return status_->wait_for_matched(n, timeout);
  }
  uint64_t received_count() const { return received_.load(); }
  // Samples of this reader dropped because handing them over threw (see reject_exception) or
  // they broke a rule of dds/sample_rules.hpp (reject_by_rule).
  uint64_t rejected_count() const { return rejected_.load(); }

 protected:
  // Creates the DDS reader, disabled: nothing is received until enable(). on_data (may be empty)
  // runs on the middleware's listener thread whenever samples arrive; it is never called after
  // this endpoint's destructor started.
  ReaderEndpoint(std::shared_ptr<NodeCore> node, std::string topic_name, const TypeInfo& type, QosPreset qos,
                 std::function<void()> on_data);
  // Starts the reader. Call once, at the end of the most derived constructor, so that on_data
  // finds the whole object built. Throws if Fast DDS refuses.
  void enable();
  // After this returns, on_data is never called again. The most derived destructor calls it
  // first, for the same reason enable() comes last.
  void stop_callbacks() noexcept;
  // Takes one valid sample into data (of the reader's type). False if none is waiting.
  bool take_untyped(void* data, MessageInfo* info);
  // Blocks until a sample is waiting or the timeout passes.
  bool wait_for_data(std::chrono::milliseconds timeout);
  void count_received() { received_.fetch_add(1); }
  // The guard of every callback: the sample whose hand-over (where: "take" or "callback") threw
  // the current exception is dropped, counted here and in the node's SampleRejections, and
  // logged once. Call only from a catch block; never throws.
  void reject_exception(const char* where) noexcept;
  // A sample that broke a rule (dds/sample_rules.hpp): dropped, counted as reject_exception does.
  void reject_by_rule(const std::string& field, const std::string& why) noexcept;

 private:
  class Listener;
  std::shared_ptr<NodeCore> node_;
  std::unique_ptr<Listener> listener_;
  // Atomic: taken from on the listener thread and on the owner's (take style).
  std::atomic<eprosima::fastdds::dds::DataReader*> reader_{nullptr};
  std::atomic<uint64_t> received_{0};
  std::atomic<uint64_t> rejected_{0};
};

}  // namespace curvetrack::dds
