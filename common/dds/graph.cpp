#include "dds/graph.hpp"

#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/domain/DomainParticipantListener.hpp>
#include <fastdds/dds/domain/qos/DomainParticipantQos.hpp>
#include <fastdds/rtps/builtin/data/ParticipantProxyData.h>
#include <fastdds/rtps/builtin/data/ReaderProxyData.h>
#include <fastdds/rtps/builtin/data/WriterProxyData.h>

#include <algorithm>
#include <condition_variable>
#include <map>
#include <mutex>
#include <stdexcept>
#include <tuple>

#include "dds/guid_text.hpp"
#include "dds/node_core.hpp"
#include "names/names.hpp"

namespace curvetrack::dds {

namespace fdds = eprosima::fastdds::dds;
namespace rtps = eprosima::fastrtps::rtps;

namespace {

std::string ros_topic_of(const std::string& dds_topic)
{
  try {
    return names::from_dds_topic_name(dds_topic);
  } catch (const std::exception&) {
    return "";
  }
}

template <class ProxyQos>
void copy_qos(const ProxyQos& qos, DiscoveredEndpoint& e)
{
  e.reliability = qos.m_reliability.kind == fdds::RELIABLE_RELIABILITY_QOS ? QosPreset::Reliability::kReliable
                                                                            : QosPreset::Reliability::kBestEffort;
  e.durability = qos.m_durability.kind == fdds::VOLATILE_DURABILITY_QOS ? QosPreset::Durability::kVolatile
                                                                         : QosPreset::Durability::kTransientLocal;
}

}  // namespace

class Graph::Impl : public fdds::DomainParticipantListener {
 public:
  explicit Impl(const Node& node)
  {
    auto* factory = fdds::DomainParticipantFactory::get_instance();
    // The node's profile and, on a secure domain, its identity.
    const fdds::DomainParticipantQos qos = node.participant_qos(node.fully_qualified_name() + "/_graph");
    participant_ = factory->create_participant(static_cast<fdds::DomainId_t>(node.domain_id()), qos, this,
                                               fdds::StatusMask::none());
    if (!participant_)
      throw std::runtime_error("Fast DDS could not create the discovery participant on domain " +
                               std::to_string(node.domain_id()));
  }

  ~Impl() override
  {
    // Stops the callbacks first: the listener (this) must outlive the participant.
    participant_->set_listener(nullptr);
    fdds::DomainParticipantFactory::get_instance()->delete_participant(participant_);
  }

  void on_participant_discovery(fdds::DomainParticipant*, rtps::ParticipantDiscoveryInfo&& info) override
  {
    const std::string id = detail::guid_prefix_text(info.info.m_guid.guidPrefix);
    {
      std::lock_guard<std::mutex> lock(mutex_);
      if (info.status == rtps::ParticipantDiscoveryInfo::REMOVED_PARTICIPANT ||
          info.status == rtps::ParticipantDiscoveryInfo::DROPPED_PARTICIPANT) {
        participants_.erase(id);
        for (auto it = endpoints_.begin(); it != endpoints_.end();)
          it = it->second.participant == id ? endpoints_.erase(it) : std::next(it);
      } else {
        const std::string name = info.info.m_participantName.to_string();
        participants_[id] = name;
        for (auto& [guid, e] : endpoints_)
          if (e.participant == id) e.node = name;
      }
      ++generation_;
    }
    changed_.notify_all();
  }

  void on_publisher_discovery(fdds::DomainParticipant*, rtps::WriterDiscoveryInfo&& info) override
  {
    const bool removed = info.status == rtps::WriterDiscoveryInfo::REMOVED_WRITER;
    DiscoveredEndpoint e = describe(info.info, DiscoveredEndpoint::Kind::kWriter);
    copy_qos(info.info.m_qos, e);
    update(std::move(e), removed);
  }

  void on_subscriber_discovery(fdds::DomainParticipant*, rtps::ReaderDiscoveryInfo&& info) override
  {
    const bool removed = info.status == rtps::ReaderDiscoveryInfo::REMOVED_READER;
    DiscoveredEndpoint e = describe(info.info, DiscoveredEndpoint::Kind::kReader);
    copy_qos(info.info.m_qos, e);
    update(std::move(e), removed);
  }

  std::vector<DiscoveredEndpoint> endpoints() const
  {
    std::vector<DiscoveredEndpoint> out;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      for (const auto& [guid, e] : endpoints_) out.push_back(e);
    }
    std::sort(out.begin(), out.end(), [](const DiscoveredEndpoint& a, const DiscoveredEndpoint& b) {
      return std::tie(a.dds_topic, a.kind, a.guid) < std::tie(b.dds_topic, b.kind, b.guid);
    });
    return out;
  }

  std::uint64_t generation() const
  {
    std::lock_guard<std::mutex> lock(mutex_);
    return generation_;
  }

  bool wait_for_change(std::uint64_t seen, std::chrono::milliseconds timeout) const
  {
    std::unique_lock<std::mutex> lock(mutex_);
    return changed_.wait_for(lock, timeout, [&] { return generation_ > seen; });
  }

 private:
  template <class Proxy>
  DiscoveredEndpoint describe(const Proxy& proxy, DiscoveredEndpoint::Kind kind)
  {
    DiscoveredEndpoint e;
    e.kind = kind;
    e.guid = detail::guid_text(proxy.guid());
    e.participant = detail::guid_prefix_text(proxy.guid().guidPrefix);
    e.dds_topic = proxy.topicName().to_string();
    e.topic = ros_topic_of(e.dds_topic);
    e.type_name = proxy.typeName().to_string();
    return e;
  }

  void update(DiscoveredEndpoint e, bool removed)
  {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      if (removed) {
        endpoints_.erase(e.guid);
      } else {
        const auto p = participants_.find(e.participant);
        if (p != participants_.end()) e.node = p->second;
        endpoints_[e.guid] = std::move(e);
      }
      ++generation_;
    }
    changed_.notify_all();
  }

  fdds::DomainParticipant* participant_ = nullptr;
  mutable std::mutex mutex_;
  mutable std::condition_variable changed_;
  std::map<std::string, DiscoveredEndpoint> endpoints_;  // by GUID
  std::map<std::string, std::string> participants_;      // GUID prefix -> name
  std::uint64_t generation_ = 0;
};

Graph::Graph(const Node& node) : impl_(std::make_unique<Impl>(node)) {}
Graph::~Graph() = default;

std::vector<DiscoveredEndpoint> Graph::endpoints() const { return impl_->endpoints(); }
std::uint64_t Graph::generation() const { return impl_->generation(); }
bool Graph::wait_for_change(std::uint64_t seen, std::chrono::milliseconds timeout) const
{
  return impl_->wait_for_change(seen, timeout);
}

std::string Graph::participant_id(const Node& node)
{
  return detail::guid_prefix_text(node.participant()->guid().guidPrefix);
}

QosPreset compatible_reader_qos(const std::vector<DiscoveredEndpoint>& writers, std::int32_t depth)
{
  QosPreset q{QosPreset::Reliability::kReliable, QosPreset::Durability::kVolatile, depth};
  bool all_transient_local = !writers.empty();
  for (const auto& w : writers) {
    if (w.reliability == QosPreset::Reliability::kBestEffort) q.reliability = QosPreset::Reliability::kBestEffort;
    if (w.durability != QosPreset::Durability::kTransientLocal) all_transient_local = false;
  }
  if (all_transient_local) q.durability = QosPreset::Durability::kTransientLocal;
  return q;
}

}  // namespace curvetrack::dds
