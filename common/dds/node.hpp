// A node: one DDS participant with a ROS 2 style name and namespace, and typed publishers and
// subscriptions created from ROS 2 topic names and the contract's QoS presets.
#pragma once

#include <chrono>
#include <functional>
#include <memory>
#include <optional>
#include <string>

#include "dds/message_types.hpp"
#include "dds/publisher.hpp"
#include "dds/sample_rejections.hpp"
#include "dds/security.hpp"
#include "dds/subscription.hpp"
#include "dds/topics.hpp"

namespace eprosima::fastdds::dds {
class DomainParticipant;
class DomainParticipantQos;
}  // namespace eprosima::fastdds::dds

namespace curvetrack::dds {

struct NodeOptions {
  std::string name;           // node name, e.g. "controller" (ROS 2 rules)
  std::string ns = "/";       // namespace, e.g. "/uav1"
  int domain_id = -1;         // DDS domain; -1: ROS_DOMAIN_ID from the environment, else 0
  std::string profile_file;   // Fast DDS XML profile; empty: see load_profile()
  std::string security_keystore = "";  // DDS Security keystore (deploy/security/make-keystore.sh); empty: off
  std::string security_enclave = "";   // its enclave; empty: the fully qualified node name
};

class Node {
 public:
  // Throws curvetrack::InputError for a bad name, namespace, domain, profile file or keystore
  // (dds/security.hpp; also when Fast DDS refuses the enclave's files), and std::runtime_error if
  // Fast DDS cannot create the participant.
  explicit Node(NodeOptions options);
  ~Node();
  Node(const Node&) = delete;
  Node& operator=(const Node&) = delete;

  const std::string& name() const { return options_.name; }
  const std::string& ns() const { return options_.ns; }
  std::string fully_qualified_name() const;  // "/uav1/controller"
  int domain_id() const { return options_.domain_id; }
  const std::string& profile() const { return profile_; }
  // The QoS of a participant of this node (the node's own, a Graph's): the loaded profile, the
  // name, and DDS Security when the node has a keystore.
  eprosima::fastdds::dds::DomainParticipantQos participant_qos(const std::string& participant_name) const;
  bool secure() const { return security_.has_value(); }

  // "state" -> "/uav1/state"; "/clock" stays. Throws InputError for an invalid name.
  std::string resolve_topic_name(const std::string& name) const;

  // Fast DDS runs a subscription callback holding its reader's lock, and creating an endpoint takes
  // the local readers' locks to pair them: never create (or destroy) an endpoint while holding a
  // lock that a callback of this node takes, or the two threads deadlock.
  template <class Msg>
  std::unique_ptr<Publisher<Msg>> create_publisher(const std::string& topic, const QosPreset& qos)
  {
    return std::unique_ptr<Publisher<Msg>>(new Publisher<Msg>(core_, resolve_topic_name(topic), qos));
  }

  // Callback style: callback runs on a middleware thread for every sample, in order.
  template <class Msg>
  std::unique_ptr<Subscription<Msg>> create_subscription(
      const std::string& topic, const QosPreset& qos,
      typename Subscription<Msg>::Callback callback)
  {
    return std::unique_ptr<Subscription<Msg>>(
        new Subscription<Msg>(core_, resolve_topic_name(topic), qos, std::move(callback)));
  }

  // Take style: the owner calls take()/wait_for_message().
  template <class Msg>
  std::unique_ptr<Subscription<Msg>> create_subscription(const std::string& topic, const QosPreset& qos)
  {
    return create_subscription<Msg>(topic, qos, typename Subscription<Msg>::Callback{});
  }

  // The contract's endpoints (dds/topics.hpp): name, type and QoS from the entry, under scope
  // (TopicSpec::scoped: "" = the node's namespace; the vehicle's namespace for services that
  // serve several). Throws std::logic_error if the contract does not list the service as a
  // writer (reader) of the topic: the table, the docs and the DDS Security grants would be wrong.
  template <class Msg>
  std::unique_ptr<Publisher<Msg>> create_publisher(const topics::Topic<Msg>& topic, topics::Service writer,
                                                   const std::string& scope = "")
  {
    check_contract(topic, writer, true);
    return create_publisher<Msg>(topic.scoped(scope), topic.writer_qos(writer));
  }
  template <class Msg>
  std::unique_ptr<Subscription<Msg>> create_subscription(const topics::Topic<Msg>& topic, topics::Service reader,
                                                         const std::string& scope,
                                                         typename Subscription<Msg>::Callback callback)
  {
    check_contract(topic, reader, false);
    return create_subscription<Msg>(topic.scoped(scope), topic.qos, std::move(callback));
  }
  template <class Msg>
  std::unique_ptr<Subscription<Msg>> create_subscription(const topics::Topic<Msg>& topic, topics::Service reader,
                                                         typename Subscription<Msg>::Callback callback)
  {
    return create_subscription(topic, reader, std::string(), std::move(callback));
  }

  // The samples this node's subscriptions refused, per resolved topic name (what diagnostics
  // publishes as rejected_samples). Shared: it may outlive the node.
  std::shared_ptr<SampleRejections> rejections() const;
  // A service's own check refused a sample of topic (relative names are resolved against this
  // node): counts it and logs once per topic and field. Never throws.
  void reject_sample(const std::string& topic, const std::string& field, const std::string& why) const noexcept;

  // For tools that need the raw participant (topic CLI, recorder): use with care.
  eprosima::fastdds::dds::DomainParticipant* participant() const;
  std::shared_ptr<NodeCore> core() const { return core_; }

 private:
  static void check_contract(const topics::TopicSpec& topic, topics::Service service, bool writer);

  NodeOptions options_;
  std::string profile_;
  std::optional<EnclaveFiles> security_;
  std::shared_ptr<NodeCore> core_;
};

}  // namespace curvetrack::dds
