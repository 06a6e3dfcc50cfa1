#include "dds/endpoint.hpp"

#include <fastdds/rtps/common/Guid.h>
#include <fastdds/rtps/common/InstanceHandle.h>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/qos/DataWriterQos.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/qos/DataReaderQos.hpp>

#include <functional>
#include <stdexcept>

#include "dds/endpoint_listeners.hpp"
#include "dds/guid_text.hpp"
#include "dds/node_core.hpp"
#include "service/log.hpp"

namespace curvetrack::dds {

namespace fdds = eprosima::fastdds::dds;

namespace {

// The participant of the remote endpoint a match status names (its handle is its GUID).
std::string remote_participant(const fdds::InstanceHandle_t& handle)
{
  eprosima::fastrtps::rtps::GUID_t guid;
  eprosima::fastrtps::rtps::iHandle2GUID(guid, handle);
  return detail::guid_prefix_text(guid.guidPrefix);
}

}  // namespace

std::string EndpointStatus::last_incompatible_policy() const
{
  std::lock_guard<std::mutex> lock(mutex_);
  return last_policy_;
}

bool EndpointStatus::wait_for_matched(size_t n, std::chrono::milliseconds timeout) const
{
  std::unique_lock<std::mutex> lock(mutex_);
  return changed_.wait_for(lock, timeout, [&] { return matched_.load() >= n; });
}

bool EndpointStatus::matched_with(const std::string& participant) const
{
  std::lock_guard<std::mutex> lock(mutex_);
  return matched_participants_.count(participant) > 0;
}

void EndpointStatus::on_matched_changed(int current_count, int change, const std::string& remote_participant)
{
  {
    std::lock_guard<std::mutex> lock(mutex_);
    matched_.store(current_count < 0 ? 0 : static_cast<size_t>(current_count));
    if (change > 0) {
      matched_participants_.insert(remote_participant);
    } else if (change < 0) {
      const auto at = matched_participants_.find(remote_participant);
      if (at != matched_participants_.end()) matched_participants_.erase(at);
    }
  }
  changed_.notify_all();
}

void EndpointStatus::on_incompatible(const std::string& policy)
{
  {
    std::lock_guard<std::mutex> lock(mutex_);
    last_policy_ = policy;
    incompatible_.fetch_add(1);
  }
  changed_.notify_all();
}



bool WriterEndpoint::write_untyped(void* data)
{
  const bool ok = writer_->write(data);
  if (ok) published_.fetch_add(1);
  else
    failed_.fetch_add(1);
  return ok;
}

bool detail::wait_for_acknowledgments(fdds::DataWriter* writer, std::chrono::milliseconds timeout)
{
  const eprosima::fastrtps::Duration_t t(static_cast<int32_t>(timeout.count() / 1000),
                                         static_cast<uint32_t>((timeout.count() % 1000) * 1000000));
  return writer->wait_for_acknowledgments(t) == ReturnCode_t::RETCODE_OK;
}

bool WriterEndpoint::wait_for_acknowledgments(std::chrono::milliseconds timeout) const
{
  return detail::wait_for_acknowledgments(writer_, timeout);
}

bool ReaderEndpoint::take_untyped(void* data, MessageInfo* info)
{
  fdds::DataReader* reader = reader_.load();
  if (!reader) return false;
  fdds::SampleInfo sample_info;
  // Skip invalid samples (disposals, unregistrations): they carry no data.
  while (reader->take_next_sample(data, &sample_info) == ReturnCode_t::RETCODE_OK) {
    if (!sample_info.valid_data) continue;
    count_received();
    if (info) *info = detail::message_info(sample_info);
    return true;
  }
  return false;
}

void ReaderEndpoint::reject_exception(const char* where) noexcept
{
  rejected_.fetch_add(1);
  std::string why = "unknown exception";
  try {
    throw;
  } catch (const std::exception& e) {
    why = e.what();
  } catch (...) {}
  node_->rejections()->reject(topic_name_, std::string("exception in ") + where, why);
}

void ReaderEndpoint::reject_by_rule(const std::string& field, const std::string& why) noexcept
{
  rejected_.fetch_add(1);
  node_->rejections()->reject(topic_name_, field, why);
}

bool ReaderEndpoint::wait_for_data(std::chrono::milliseconds timeout)
{
  eprosima::fastrtps::Duration_t t(static_cast<int32_t>(timeout.count() / 1000),
                     static_cast<uint32_t>((timeout.count() % 1000) * 1000000));
  fdds::DataReader* reader = reader_.load();
  return reader && reader->wait_for_unread_message(t);
}

// ---- entity creation and listeners ----

namespace detail {

MessageInfo message_info(const fdds::SampleInfo& sample)
{
  auto ns = [](const eprosima::fastrtps::rtps::Time_t& t) {
    return static_cast<int64_t>(t.seconds()) * 1000000000 + static_cast<int64_t>(t.nanosec());
  };
  MessageInfo info;
  info.source_timestamp_ns = ns(sample.source_timestamp);
  info.reception_timestamp_ns = ns(sample.reception_timestamp);
  const auto& guid = sample.sample_identity.writer_guid();
  uint64_t h = 1469598103934665603ull;  // FNV-1a over the GUID bytes
  for (auto b : guid.guidPrefix.value) h = (h ^ b) * 1099511628211ull;
  for (auto b : guid.entityId.value) h = (h ^ b) * 1099511628211ull;
  info.publisher_id = h;
  return info;
}

StatusWriterListener::StatusWriterListener(std::shared_ptr<EndpointStatus> status, std::string topic)
    : status_(std::move(status)), topic_(std::move(topic))
{
}

void StatusWriterListener::on_publication_matched(fdds::DataWriter*, const fdds::PublicationMatchedStatus& info)
{
  status_->on_matched_changed(info.current_count, info.current_count_change,
                              remote_participant(info.last_subscription_handle));
}

void StatusWriterListener::on_offered_incompatible_qos(fdds::DataWriter*, const fdds::OfferedIncompatibleQosStatus& s)
{
  const std::string policy = qos_policy_name(s.last_policy_id);
  service::log::warn() << "incompatible QoS on " << topic_
                       << " (writer): a reader requests more than offered: " << policy;
  status_->on_incompatible(policy);
}

StatusReaderListener::StatusReaderListener(std::shared_ptr<EndpointStatus> status, std::string topic)
    : status_(std::move(status)), topic_(std::move(topic))
{
}

void StatusReaderListener::on_subscription_matched(fdds::DataReader*, const fdds::SubscriptionMatchedStatus& info)
{
  status_->on_matched_changed(info.current_count, info.current_count_change,
                              remote_participant(info.last_publication_handle));
}

void StatusReaderListener::on_requested_incompatible_qos(fdds::DataReader*,
                                                         const fdds::RequestedIncompatibleQosStatus& s)
{
  const std::string policy = qos_policy_name(s.last_policy_id);
  service::log::warn() << "incompatible QoS on " << topic_
                       << " (reader): a writer offers less than requested: " << policy;
  status_->on_incompatible(policy);
}

}  // namespace detail

WriterEndpoint::WriterEndpoint(std::shared_ptr<NodeCore> node, std::string topic_name, const TypeInfo& type,
                               QosPreset qos)
    : EndpointBase(std::move(topic_name), qos), node_(std::move(node))
{
  listener_ = std::make_unique<detail::StatusWriterListener>(status_, topic_name_);
  fdds::Topic* topic = node_->topic(topic_name_, type);
  const fdds::StatusMask mask = fdds::StatusMask::publication_matched() << fdds::StatusMask::offered_incompatible_qos();
  writer_ = node_->publisher()->create_datawriter(topic, qos_.writer_qos(), listener_.get(), mask);
  if (!writer_)
    throw std::runtime_error("cannot create a DDS writer on " + topic_name_ + " (" + qos_.describe() + ")" +
                             node_->refusal_hint());
}

WriterEndpoint::~WriterEndpoint()
{
  if (!writer_) return;
  // Fast DDS 2.9.1 deletes a writer's history without its lock (RTPSWriter::deinit) while the
  // periodic heartbeat, armed as long as a reliable reader has not acknowledged everything,
  // walks that history: a heartbeat at that moment looped forever in
  // StatefulWriter::add_gaps_for_holes_in_history_ (a sim that never exited; gdb). Once every
  // sample is acknowledged the heartbeat leaves the history alone. Bounded: a dead reader is
  // waited for 0.2 s at most.
  if (qos_.reliability == QosPreset::Reliability::kReliable)
    detail::wait_for_acknowledgments(writer_, std::chrono::milliseconds(200));
  node_->publisher()->delete_datawriter(writer_);
}

class ReaderEndpoint::Listener : public detail::StatusReaderListener {
 public:
  Listener(std::shared_ptr<EndpointStatus> status, std::string topic, std::function<void()> on_data)
      : StatusReaderListener(std::move(status), std::move(topic)), on_data_(std::move(on_data))
  {
  }

  void on_data_available(fdds::DataReader* /*reader*/) override
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!alive_ || !on_data_) return;
    try {
      on_data_();  // guards each sample itself (Subscription<Msg>::drain); this is the last net
    } catch (...) {
      service::log::error_once("dds:on_data:" + topic_name(),
                               "an exception escaped the data handler of " + topic_name());
    }
  }

  // After this returns, on_data_ is never called again.
  void stop()
  {
    std::lock_guard<std::mutex> lock(mutex_);
    alive_ = false;
  }

 private:
  std::function<void()> on_data_;
  std::mutex mutex_;
  bool alive_ = true;
};

ReaderEndpoint::ReaderEndpoint(std::shared_ptr<NodeCore> node, std::string topic_name, const TypeInfo& type,
                               QosPreset qos, std::function<void()> on_data)
    : EndpointBase(std::move(topic_name), qos), node_(std::move(node))
{
  const bool has_callback = static_cast<bool>(on_data);
  listener_ = std::make_unique<Listener>(status_, topic_name_, std::move(on_data));
  fdds::Topic* topic = node_->topic(topic_name_, type);
  fdds::StatusMask mask = fdds::StatusMask::subscription_matched() << fdds::StatusMask::requested_incompatible_qos();
  if (has_callback) mask << fdds::StatusMask::data_available();
  reader_.store(node_->subscriber()->create_datareader(topic, qos_.reader_qos(), listener_.get(), mask));
  if (!reader_.load())
    throw std::runtime_error("cannot create a DDS reader on " + topic_name_ + " (" + qos_.describe() + ")" +
                             node_->refusal_hint());
}

void ReaderEndpoint::enable()
{
  if (reader_.load()->enable() != ReturnCode_t::RETCODE_OK)
    throw std::runtime_error("cannot enable the DDS reader on " + topic_name_ + node_->refusal_hint());
}

void ReaderEndpoint::stop_callbacks() noexcept { listener_->stop(); }

ReaderEndpoint::~ReaderEndpoint()
{
  listener_->stop();
  if (fdds::DataReader* reader = reader_.load()) node_->subscriber()->delete_datareader(reader);
}

}  // namespace curvetrack::dds
