// The Fast DDS-facing pieces that the typed (endpoint.cpp) and raw (raw_endpoint.cpp) endpoints
// share: the listeners that keep an EndpointStatus, and what a SampleInfo says about a sample.
// Internal to common/dds: it pulls in Fast DDS headers, which the public headers keep out.
#pragma once

#include <fastdds/dds/publisher/DataWriterListener.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>

#include <memory>
#include <string>

#include "dds/endpoint.hpp"

namespace curvetrack::dds::detail {

// Source and reception timestamps, and the writer's GUID hashed (FNV-1a) into publisher_id.
MessageInfo message_info(const eprosima::fastdds::dds::SampleInfo& sample);

// Counts matches and incompatible-QoS events of a writer, and logs the incompatible ones.
class StatusWriterListener : public eprosima::fastdds::dds::DataWriterListener {
 public:
  StatusWriterListener(std::shared_ptr<EndpointStatus> status, std::string topic);
  void on_publication_matched(eprosima::fastdds::dds::DataWriter*,
                              const eprosima::fastdds::dds::PublicationMatchedStatus& info) override;
  void on_offered_incompatible_qos(eprosima::fastdds::dds::DataWriter*,
                                   const eprosima::fastdds::dds::OfferedIncompatibleQosStatus& s) override;

 private:
  std::shared_ptr<EndpointStatus> status_;
  std::string topic_;
};

// The same for a reader; the endpoints add their own on_data_available.
class StatusReaderListener : public eprosima::fastdds::dds::DataReaderListener {
 public:
  StatusReaderListener(std::shared_ptr<EndpointStatus> status, std::string topic);
  void on_subscription_matched(eprosima::fastdds::dds::DataReader*,
                               const eprosima::fastdds::dds::SubscriptionMatchedStatus& info) override;
  void on_requested_incompatible_qos(eprosima::fastdds::dds::DataReader*,
                                     const eprosima::fastdds::dds::RequestedIncompatibleQosStatus& s) override;
  const std::string& topic_name() const { return topic_; }

 private:
  std::shared_ptr<EndpointStatus> status_;
  std::string topic_;
};

}  // namespace curvetrack::dds::detail
