// The participant behind a Node, shared with the node's endpoints so that it outlives them.
// Internal to the DDS layer.
#pragma once

#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/qos/DomainParticipantQos.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/Topic.hpp>

#include <map>
#include <memory>
#include <mutex>
#include <set>
#include <string>

#include "dds/endpoint.hpp"

namespace curvetrack::dds {

class NodeCore {
 public:
  // Throws std::runtime_error if Fast DDS cannot create the participant.
  NodeCore(int domain_id, const eprosima::fastdds::dds::DomainParticipantQos& qos);
  ~NodeCore();
  NodeCore(const NodeCore&) = delete;
  NodeCore& operator=(const NodeCore&) = delete;

  eprosima::fastdds::dds::DomainParticipant* participant() const { return participant_; }
  eprosima::fastdds::dds::Publisher* publisher() const { return publisher_; }
  eprosima::fastdds::dds::Subscriber* subscriber() const { return subscriber_; }
  const std::shared_ptr<SampleRejections>& rejections() const { return rejections_; }
  // With DDS Security on, access control refuses endpoints the enclave's permissions do not
  // allow: what an endpoint's error says then.
  std::string refusal_hint() const
  {
    return secure_ ? "; DDS Security is on: do the enclave's permissions allow it? (deploy/security/permissions.txt)"
                   : "";
  }

  // The DDS topic for a resolved ROS name ("/uav1/state" -> "rt/uav1/state"), created on first
  // use with its type registered. Throws std::runtime_error if the name is taken by another type.
  eprosima::fastdds::dds::Topic* topic(const std::string& ros_name, const TypeInfo& type);

 private:
  std::mutex mutex_;
  eprosima::fastdds::dds::DomainParticipant* participant_ = nullptr;
  bool secure_ = false;
  eprosima::fastdds::dds::Publisher* publisher_ = nullptr;
  eprosima::fastdds::dds::Subscriber* subscriber_ = nullptr;
  std::map<std::string, eprosima::fastdds::dds::Topic*> topics_;
  std::set<std::string> registered_types_;
  std::shared_ptr<SampleRejections> rejections_ = std::make_shared<SampleRejections>();
};

}  // namespace curvetrack::dds
