#include "dds/raw_endpoint.hpp"

#include <fastdds/rtps/common/SerializedPayload.h>
#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/DataWriterListener.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/publisher/qos/DataWriterQos.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/subscriber/qos/DataReaderQos.hpp>
#include <fastdds/dds/topic/TopicDataType.hpp>

#include <algorithm>
#include <cstring>
#include <mutex>
#include <stdexcept>

#include "dds/endpoint_listeners.hpp"
#include "dds/message_pubsub_types.hpp"
#include "dds/message_types.hpp"
#include "dds/node_core.hpp"
#include "dds/type_support.hpp"

namespace curvetrack::dds {

namespace fdds = eprosima::fastdds::dds;
using eprosima::fastrtps::rtps::SerializedPayload_t;

namespace {

// The largest serialized size Fast DDS' generated code announces for type_name (its payload pools
// start at that size and grow on demand), or a modest default for a type we do not know.
uint32_t typical_size(const std::string& type_name)
{
  uint32_t size = 0;
  for_each_message_type([&](auto tag) {
    using Msg = typename decltype(tag)::type;
    if (size == 0 && type_name == MessageTraits<Msg>::kTypeName) {
      typename MessageTraits<Msg>::PubSubType support;
      size = support.m_typeSize;
    }
  });
  return size ? size : 4096;
}

class RawPubSubType : public fdds::TopicDataType {
 public:
  explicit RawPubSubType(const std::string& type_name)
  {
    setName(type_name.c_str());
    m_typeSize = typical_size(type_name);
    m_isGetKeyDefined = false;  // the contract's types have no keys
  }

  bool serialize(void* data, SerializedPayload_t* payload) override
  {
    const auto& bytes = static_cast<RawMessage*>(data)->bytes;
    if (bytes.size() < 4 || bytes.size() > payload->max_size) return false;
    std::memcpy(payload->data, bytes.data(), bytes.size());
    payload->length = static_cast<uint32_t>(bytes.size());
    payload->encapsulation = (bytes[1] & 1) ? CDR_LE : CDR_BE;
    return true;
  }

  bool deserialize(SerializedPayload_t* payload, void* data) override
  {
    auto& bytes = static_cast<RawMessage*>(data)->bytes;
    bytes.assign(payload->data, payload->data + payload->length);
    return true;
  }

  std::function<uint32_t()> getSerializedSizeProvider(void* data) override
  {
    return [data] { return static_cast<uint32_t>(static_cast<RawMessage*>(data)->bytes.size()); };
  }

  void* createData() override { return new RawMessage(); }
  void deleteData(void* data) override { delete static_cast<RawMessage*>(data); }
  bool getKey(void*, eprosima::fastrtps::rtps::InstanceHandle_t*, bool) override { return false; }
};

fdds::TopicDataType* make_raw_support(const std::string& type_name)
{
  auto* type = new RawPubSubType(type_name);
  detail::announce_no_type_information(*type);  // as the typed endpoints
  return type;
}

// The topic for a raw endpoint; refuses a node whose type of that name is a typed one.
fdds::Topic* raw_topic(NodeCore& core, const std::string& topic, const std::string& type_name)
{
  fdds::Topic* t = core.topic(topic, raw_type_info(type_name));
  fdds::TypeSupport registered = core.participant()->find_type(type_name);
  if (registered.empty() || dynamic_cast<RawPubSubType*>(registered.get()) == nullptr)
    throw std::logic_error("this node already uses typed endpoints of " + type_name +
                           "; raw endpoints need a node of their own");
  return t;
}

template <class Qos>
void raise_limits(const QosPreset& preset, Qos& qos)
{
  auto& limits = qos.resource_limits();
  if (limits.max_samples_per_instance > 0 && limits.max_samples_per_instance < preset.depth)
    limits.max_samples_per_instance = preset.depth;
  if (limits.max_samples > 0 && limits.max_samples < limits.max_instances * limits.max_samples_per_instance)
    limits.max_samples = limits.max_instances * limits.max_samples_per_instance;
  if (limits.allocated_samples > limits.max_samples && limits.max_samples > 0) limits.allocated_samples = limits.max_samples;
}

}  // namespace

TypeInfo raw_type_info(const std::string& type_name)
{
  return TypeInfo{type_name, [type_name]() -> fdds::TopicDataType* { return make_raw_support(type_name); }};
}

fdds::DataReaderQos raw_reader_qos(const QosPreset& qos)
{
  fdds::DataReaderQos q = qos.reader_qos();
  raise_limits(qos, q);
  return q;
}

fdds::DataWriterQos raw_writer_qos(const QosPreset& qos)
{
  fdds::DataWriterQos q = qos.writer_qos();
  raise_limits(qos, q);
  // Readers acknowledge on a heartbeat: a faster one (default 3 s) lets wait_for_acknowledgments()
  // return promptly when a replay paces itself on its readers.
  q.reliable_writer_qos().times.heartbeatPeriod = eprosima::fastrtps::Duration_t(0, 50000000);
  return q;
}

// ---- RawSubscription ----

class RawSubscription::Listener : public detail::StatusReaderListener {
 public:
  Listener(std::shared_ptr<EndpointStatus> status, std::shared_ptr<Counters> counters,
           std::shared_ptr<SampleRejections> rejections, std::string topic, Callback cb)
      : StatusReaderListener(std::move(status), std::move(topic)),
        counters_(std::move(counters)),
        rejections_(std::move(rejections)),
        callback_(std::move(cb))
  {
  }

  void on_sample_lost(fdds::DataReader*, const fdds::SampleLostStatus& s) override
  {
    counters_->lost.fetch_add(static_cast<uint64_t>(std::max(0, s.total_count_change)));
  }

  void on_sample_rejected(fdds::DataReader*, const fdds::SampleRejectedStatus& s) override
  {
    counters_->rejected.fetch_add(s.total_count_change);
  }

  void on_data_available(fdds::DataReader* reader) override
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!alive_) return;
    fdds::SampleInfo info;
    try {
      while (reader->take_next_sample(&message_, &info) == ReturnCode_t::RETCODE_OK) {
        if (!info.valid_data) continue;  // disposals, unregistrations: no data
        counters_->received.fetch_add(1);
        // The guard of every callback (as Subscription<Msg>'s): a sample whose callback throws is
        // dropped and counted, and the next one is handed over.
        try {
          if (callback_) callback_(message_, detail::message_info(info));
        } catch (...) {
          reject("callback");
        }
      }
    } catch (...) {
      reject("take");
    }
  }

  void reject(const char* where) noexcept
  {
    std::string why = "unknown exception";
    try {
      throw;
    } catch (const std::exception& e) {
      why = e.what();
    } catch (...) {}
    rejections_->reject(topic_name(), std::string("exception in ") + where, why);
  }

  void stop()
  {
    std::lock_guard<std::mutex> lock(mutex_);
    alive_ = false;
  }

 private:
  std::shared_ptr<Counters> counters_;
  std::shared_ptr<SampleRejections> rejections_;
  Callback callback_;
  std::mutex mutex_;
  bool alive_ = true;
  RawMessage message_;  // reused: its buffer keeps its capacity between samples
};

RawSubscription::RawSubscription(Node& node, const std::string& topic, const std::string& type_name,
                                 const QosPreset& qos, Callback callback)
    : EndpointBase(node.resolve_topic_name(topic), qos),
      node_(node.core()),
      counters_(std::make_shared<Counters>()),
      type_name_(type_name)
{
  listener_ = std::make_unique<Listener>(status_, counters_, node_->rejections(), topic_name_, std::move(callback));
  fdds::Topic* t = raw_topic(*node_, topic_name_, type_name_);
  const fdds::StatusMask mask = fdds::StatusMask::subscription_matched() << fdds::StatusMask::requested_incompatible_qos()
                                << fdds::StatusMask::data_available() << fdds::StatusMask::sample_lost()
                                << fdds::StatusMask::sample_rejected();
  reader_ = node_->subscriber()->create_datareader(t, raw_reader_qos(qos_), listener_.get(), mask);
  if (!reader_) throw std::runtime_error("cannot create a DDS reader on " + topic_name_ + " (" + qos_.describe() + ")");
  // The node's readers start disabled (dds/endpoint.hpp); this one is complete.
  if (reader_->enable() != ReturnCode_t::RETCODE_OK) {
    node_->subscriber()->delete_datareader(reader_);
    throw std::runtime_error("cannot enable the DDS reader on " + topic_name_);
  }
}

RawSubscription::~RawSubscription()
{
  listener_->stop();
  if (reader_) node_->subscriber()->delete_datareader(reader_);
}

// ---- RawPublisher ----

RawPublisher::RawPublisher(Node& node, const std::string& topic, const std::string& type_name, const QosPreset& qos)
    : EndpointBase(node.resolve_topic_name(topic), qos), node_(node.core()), type_name_(type_name)
{
  listener_ = std::make_unique<detail::StatusWriterListener>(status_, topic_name_);
  fdds::Topic* t = raw_topic(*node_, topic_name_, type_name_);
  const fdds::StatusMask mask = fdds::StatusMask::publication_matched() << fdds::StatusMask::offered_incompatible_qos();
  writer_ = node_->publisher()->create_datawriter(t, raw_writer_qos(qos_), listener_.get(), mask);
  if (!writer_) throw std::runtime_error("cannot create a DDS writer on " + topic_name_ + " (" + qos_.describe() + ")");
}

RawPublisher::~RawPublisher()
{
  if (writer_) node_->publisher()->delete_datawriter(writer_);
}

bool RawPublisher::publish(const RawMessage& message)
{
  if (message.bytes.size() < 4) return false;
  const bool ok = writer_->write(const_cast<RawMessage*>(&message));
  if (ok) published_.fetch_add(1);
  return ok;
}

bool RawPublisher::wait_for_acknowledgments(std::chrono::milliseconds timeout)
{
  return detail::wait_for_acknowledgments(writer_, timeout);
}

}  // namespace curvetrack::dds
