#include "recorder/recorder_node.hpp"

#include <ctime>
#include <iomanip>
#include <ostream>
#include <sstream>

#include "curvetrack_msgs/idl_text.hpp"
#include "dds/shutdown.hpp"

namespace curvetrack::recorder {

using namespace std::chrono_literals;

std::int32_t contract_depth(const std::string& topic, const std::string& dds_type, const dds::QosPreset& writer_qos)
{
  if (const dds::topics::TopicSpec* entry = dds::topics::find(topic, dds_type)) return entry->qos.depth;
  // Not in the contract (another name, or another type on one of its names): the depth of the
  // preset the writer's QoS looks like.
  if (writer_qos.durability == dds::QosPreset::Durability::kTransientLocal) return dds::QosPreset::latched().depth;
  if (writer_qos.reliability == dds::QosPreset::Reliability::kBestEffort) return dds::QosPreset::sensor().depth;
  return dds::QosPreset::reliable().depth;
}

std::string default_output_name()
{
  const std::time_t now = std::time(nullptr);
  std::tm tm{};
  localtime_r(&now, &tm);
  std::ostringstream out;
  out << "recording-" << std::put_time(&tm, "%Y%m%d-%H%M%S") << ".mcap";
  return out.str();
}

namespace {

mcap::WriterOptions writer_options(const RecorderParams& p)
{
  mcap::WriterOptions o;
  o.profile = "";
  o.library = "curvetrack-recorder";
  o.chunk_size = static_cast<std::uint64_t>(p.chunk_size);
  return o;
}

std::uint64_t wall_ns()
{
  return static_cast<std::uint64_t>(
      std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::system_clock::now().time_since_epoch()).count());
}

std::uint64_t non_negative(int64_t ns) { return ns > 0 ? static_cast<std::uint64_t>(ns) : 0; }

}  // namespace

RecorderNode::RecorderNode(dds::Node& node, const RecorderParams& params, std::ostream& log)
    : node_(node), params_(params), log_(log), filter_(params.topics.filter())
{
  if (params_.output.empty()) params_.output = default_output_name();
  writer_ = std::make_unique<RecordingWriter>(params_.output, writer_options(params_),
                                              parse_schema_encoding(params_.schema_encoding));
  own_participant_ = dds::Graph::participant_id(node_);
  graph_ = std::make_unique<dds::Graph>(node_);
  log_ << "[recorder] writing " << params_.output << " (schemas: " << params_.schema_encoding << ")" << std::endl;
}

RecorderNode::~RecorderNode() = default;

void RecorderNode::update_subscriptions()
{
  std::map<std::pair<std::string, std::string>, std::vector<dds::DiscoveredEndpoint>> writers;
  std::map<std::pair<std::string, std::string>, std::string> dds_topics;
  for (const auto& e : graph_->endpoints()) {
    if (e.kind != dds::DiscoveredEndpoint::Kind::kWriter || e.participant == own_participant_ || e.topic.empty()) continue;
    if (!filter_.accepts(e.topic)) continue;
    const auto key = std::make_pair(e.topic, e.type_name);
    writers[key].push_back(e);
    dds_topics[key] = e.dds_topic;
  }
  for (const auto& [key, list] : writers) {
    const auto& [topic, type] = key;
    auto it = recorded_.find(key);
    if (it != recorded_.end()) {
      // A writer that joined later with a weaker QoS does not match the reader made for the first.
      for (const auto& w : list) {
        const bool weaker =
            (w.reliability == dds::QosPreset::Reliability::kBestEffort &&
             it->second.subscription->qos().reliability == dds::QosPreset::Reliability::kReliable) ||
            (w.durability == dds::QosPreset::Durability::kVolatile &&
             it->second.subscription->qos().durability == dds::QosPreset::Durability::kTransientLocal);
        if (weaker && warned_.insert(w.guid).second)
          log_ << "[recorder] warning: a writer of " << topic << " (" << w.node << ") offers a weaker QoS than the "
               << "recorder's reader (" << it->second.subscription->qos().describe() << "): its samples are not recorded"
               << std::endl;
      }
      continue;
    }
    if (curvetrack_msgs::self_contained_idl(type).empty()) {
      if (warned_.insert(topic + "|" + type).second)
        log_ << "[recorder] not recording " << topic << ": type " << type << " is not in the topic contract" << std::endl;
      continue;
    }
    const dds::QosPreset reader_qos = dds::compatible_reader_qos(list, static_cast<std::int32_t>(params_.reader_depth));
    dds::QosPreset writer_qos = reader_qos;
    writer_qos.depth = contract_depth(topic, type, reader_qos);
    std::vector<dds::QosPreset> offered;  // each writer's, for rosbag2's offered_qos_profiles
    for (const auto& w : list) {
      dds::QosPreset q{w.reliability, w.durability, 0};
      q.depth = contract_depth(topic, type, q);
      offered.push_back(q);
    }
    try {
      Recorded r;
      r.channel = writer_->add_topic(topic, dds_topics[key], type, writer_qos, offered);
      RecordingWriter* file = writer_.get();
      const std::uint16_t channel = r.channel;
      r.subscription = std::make_unique<dds::RawSubscription>(
          node_, topic, type, reader_qos, [file, channel](const dds::RawMessage& m, const dds::MessageInfo& info) {
            file->write(channel, m.bytes.data(), m.bytes.size(), non_negative(info.reception_timestamp_ns),
                        non_negative(info.source_timestamp_ns));
          });
      log_ << "[recorder] recording " << topic << " [" << type << "] " << reader_qos.describe() << std::endl;
      recorded_.emplace(key, std::move(r));
    } catch (const std::exception& e) {
      if (warned_.insert(topic + "|" + type).second)
        log_ << "[recorder] cannot record " << topic << " [" << type << "]: " << e.what() << std::endl;
    }
  }
}

void RecorderNode::report_progress(bool force)
{
  for (auto& [key, r] : recorded_) {
    if (!r.subscription) continue;  // closing
    const size_t matched = r.subscription->matched_count();
    if (matched != r.matched) {
      r.matched = matched;
      log_ << "[recorder] matched " << key.first << " publishers " << matched << std::endl;
    }
  }
  const auto now = std::chrono::steady_clock::now();
  if (!force && now - last_report_ < 200ms) return;
  const std::uint64_t received = writer_->received();
  if (received != reported_received_) {
    reported_received_ = received;
    last_report_ = now;
    log_ << "[recorder] received " << received << " written " << writer_->written() << std::endl;
  }
  const std::uint64_t durable = writer_->durable();
  if (durable != reported_durable_) {
    reported_durable_ = durable;
    log_ << "[recorder] file holds " << durable << " messages" << std::endl;
  }
}

int RecorderNode::run()
{
  const auto max_age = static_cast<std::uint64_t>(params_.max_chunk_duration * 1e9);
  while (!dds::Shutdown::requested()) {
    const std::uint64_t seen = graph_->generation();
    update_subscriptions();
    report_progress(false);
    writer_->flush_older_than(wall_ns(), max_age);
    if (!graph_->wait_for_change(seen, 50ms)) dds::Shutdown::wait_for(50ms);
  }
  // No callback writes after the readers are gone; then the summary goes in.
  std::map<std::pair<std::string, std::string>, std::uint64_t> lost;
  for (auto& [key, r] : recorded_) {
    lost[key] = r.subscription->lost_count();
    r.subscription.reset();
  }
  writer_->close();
  report_progress(true);
  log_ << "[recorder] topic counts (received / written / lost in transit):" << std::endl;
  for (const auto& c : writer_->counts())
    log_ << "  " << c.topic << " [" << c.type_name << "] " << c.received << " / " << c.written << " / "
         << lost[{c.topic, c.type_name}] << std::endl;
  const bool complete = writer_->received() == writer_->written();
  if (!complete) log_ << "[recorder] error: not every received sample was written: " << writer_->last_error() << std::endl;
  log_ << "[recorder] closed " << params_.output << " (" << writer_->written() << " messages)" << std::endl;
  return complete ? 0 : 1;
}

}  // namespace curvetrack::recorder
