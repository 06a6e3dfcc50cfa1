#include "dds/node.hpp"

#include <fastdds/rtps/attributes/PropertyPolicy.h>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/domain/qos/DomainParticipantQos.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>

#include <cstdlib>
#include <stdexcept>

#include "core/input_error.hpp"
#include "dds/node_core.hpp"
#include "dds/profile.hpp"
#include "names/names.hpp"

namespace curvetrack::dds {

namespace fdds = eprosima::fastdds::dds;

namespace {

int resolve_domain_id(int requested)
{
  if (requested >= 0) {
    if (requested > 232) throw InputError("<command line>", "domain_id", 0, "DDS domain id must be in [0, 232]");
    return requested;
  }
  const char* env = std::getenv("ROS_DOMAIN_ID");
  if (!env || !*env) return 0;
  char* end = nullptr;
  const long id = std::strtol(env, &end, 10);
  if (*end != '\0' || id < 0 || id > 232)
    throw InputError("<environment>", "ROS_DOMAIN_ID", 0, std::string("must be an integer in [0, 232], got '") + env + "'");
  return static_cast<int>(id);
}

}  // namespace

NodeCore::NodeCore(int domain_id, const fdds::DomainParticipantQos& qos)
    : secure_(eprosima::fastrtps::rtps::PropertyPolicyHelper::find_property(qos.properties(), "dds.sec.auth.plugin") !=
              nullptr)
{
  auto* factory = fdds::DomainParticipantFactory::get_instance();
  participant_ = factory->create_participant(static_cast<fdds::DomainId_t>(domain_id), qos);
  if (!participant_) throw std::runtime_error("Fast DDS could not create a participant on domain " + std::to_string(domain_id));
  publisher_ = participant_->create_publisher(fdds::PUBLISHER_QOS_DEFAULT);
  // Readers start disabled: each endpoint enables its reader once the object its listener calls
  // into is complete (a latched sample arrives at once, on another thread).
  fdds::SubscriberQos subscriber_qos = fdds::SUBSCRIBER_QOS_DEFAULT;
  subscriber_qos.entity_factory().autoenable_created_entities = false;
  subscriber_ = participant_->create_subscriber(subscriber_qos);
  if (!publisher_ || !subscriber_) throw std::runtime_error("Fast DDS could not create a publisher/subscriber");
}

NodeCore::~NodeCore()
{
  if (participant_) {
    participant_->delete_contained_entities();
    fdds::DomainParticipantFactory::get_instance()->delete_participant(participant_);
  }
}

fdds::Topic* NodeCore::topic(const std::string& ros_name, const TypeInfo& type)
{
  std::lock_guard<std::mutex> lock(mutex_);
  const std::string dds_name = names::to_dds_topic_name(ros_name);
  auto it = topics_.find(dds_name);
  if (it != topics_.end()) {
    if (it->second->get_type_name() != type.type_name)
      throw std::runtime_error("topic " + ros_name + " already has type " + it->second->get_type_name() +
                               ", not " + type.type_name);
    return it->second;
  }
  if (registered_types_.insert(type.type_name).second) {
    fdds::TypeSupport support(type.make());
    if (support.register_type(participant_, type.type_name) != ReturnCode_t::RETCODE_OK)
      throw std::runtime_error("cannot register DDS type " + type.type_name);
  }
  fdds::Topic* topic = participant_->create_topic(dds_name, type.type_name, fdds::TOPIC_QOS_DEFAULT);
  if (!topic) throw std::runtime_error("cannot create DDS topic " + dds_name);
  topics_[dds_name] = topic;
  return topic;
}

Node::Node(NodeOptions options) : options_(std::move(options))
{
  try {
    names::validate_node_name(options_.name);
  } catch (const names::NameError& e) {
    throw InputError("<command line>", "name", 0, e.what());
  }
  try {
    options_.ns = names::normalize_namespace(options_.ns);
  } catch (const names::NameError& e) {
    throw InputError("<command line>", "ns", 0, e.what());
  }
  options_.domain_id = resolve_domain_id(options_.domain_id);
  profile_ = load_profile(options_.profile_file);
  if (!options_.security_keystore.empty()) {
    if (options_.security_enclave.empty()) options_.security_enclave = fully_qualified_name();
    security_ = check_enclave(options_.security_keystore, options_.security_enclave);
  }
  try {
    core_ = std::make_shared<NodeCore>(options_.domain_id, participant_qos(fully_qualified_name()));
  } catch (const std::runtime_error&) {
    if (!security_) throw;
    // The files passed check_enclave(): what Fast DDS refused is their content (a permissions
    // document for another subject, out of its validity, a governance it cannot parse).
    throw InputError(
        options_.security_keystore + "/enclaves" + security_->enclave, "--security", 0,
        "Fast DDS refused a participant with this enclave's governance or permissions (its log above says why)");
  }
}

fdds::DomainParticipantQos Node::participant_qos(const std::string& participant_name) const
{
  // The profile's QoS arrives only through the factory's default (see profile.hpp).
  fdds::DomainParticipantQos qos = fdds::DomainParticipantFactory::get_instance()->get_default_participant_qos();
  qos.name(participant_name);
  if (security_) enable_security(qos, *security_);
  return qos;
}

Node::~Node() = default;

std::string Node::fully_qualified_name() const
{
  return names::fully_qualified_node_name(options_.ns, options_.name);
}

void Node::check_contract(const topics::TopicSpec& topic, topics::Service service, bool writer)
{
  if (writer ? topic.written_by(service) : topic.read_by(service)) return;
  throw std::logic_error(std::string("the topic contract (common/dds/topics.hpp) has no ") +
                         (writer ? "writer" : "reader") + " " + topics::service_name(service) + " of " + topic.name);
}

std::string Node::resolve_topic_name(const std::string& name) const
{
  try {
    return names::resolve_topic_name(name, options_.ns, options_.name);
  } catch (const names::NameError& e) {
    throw InputError("<topic>", name, 0, e.what());
  }
}

fdds::DomainParticipant* Node::participant() const { return core_->participant(); }

std::shared_ptr<SampleRejections> Node::rejections() const { return core_->rejections(); }

void Node::reject_sample(const std::string& topic, const std::string& field, const std::string& why) const noexcept
{
  std::string resolved = topic;
  try {
    resolved = resolve_topic_name(topic);
  } catch (...) {
    // Counted under the name as given.
  }
  core_->rejections()->reject(resolved, field, why);
}

}  // namespace curvetrack::dds
