#include "replay/replay_node.hpp"

#include <algorithm>
#include <chrono>
#include <map>
#include <memory>
#include <ostream>
#include <set>
#include <thread>

#include "dds/raw_endpoint.hpp"
#include "dds/shutdown.hpp"
#include "mcap/indexed_reader.hpp"
#include "mcap/stream_reader.hpp"
#include "replay/replay_plan.hpp"

namespace curvetrack::replay {

using namespace std::chrono_literals;

namespace {

struct Output {
  ReplayChannel channel;
  std::unique_ptr<dds::RawPublisher> publisher;
  std::uint64_t since_ack = 0;
};

}  // namespace

int run_replay(dds::Node& node, const ReplayParams& params, std::ostream& log)
{
  // Refuse a damaged file before publishing anything (throws FormatError with the offset).
  const std::uint64_t total = mcap::verify(params.file);
  mcap::IndexedReader reader(params.file);
  const recorder::TopicFilter filter = params.topics.filter();
  const std::vector<ReplayChannel> channels = plan_channels(reader.summary(), filter);

  std::map<std::uint16_t, Output> outputs;
  for (const ReplayChannel& c : channels) {
    Output o;
    o.channel = c;
    // A volatile topic's depth only buffers (late joiners get nothing): a deep history lets a fast
    // replay run ahead of its readers' acknowledgments. Latched topics keep their recorded depth.
    dds::QosPreset qos = c.qos;
    if (qos.durability == dds::QosPreset::Durability::kVolatile) qos.depth = std::max(qos.depth, 1000);
    o.channel.qos = qos;
    o.publisher = std::make_unique<dds::RawPublisher>(node, c.topic, c.type_name, qos);
    log << "[replay] " << c.topic << " [" << c.type_name << "] " << c.qos.describe() << ", " << c.message_count
        << " messages" << std::endl;
    outputs.emplace(c.id, std::move(o));
  }
  if (outputs.empty()) {
    log << "[replay] no channel of " << params.file << " passes the topic filter (" << total << " messages in the file)"
        << std::endl;
    return 0;
  }

  if (params.wait_subscribers > 0) {
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(params.wait_timeout);
    for (auto& [id, o] : outputs) {
      const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now());
      if (!o.publisher->wait_for_subscribers(static_cast<size_t>(params.wait_subscribers), std::max(left, 0ms))) {
        log << "[replay] error: " << o.channel.topic << " has " << o.publisher->matched_count() << " of "
            << params.wait_subscribers << " subscribers after " << params.wait_timeout << " s" << std::endl;
        return 1;
      }
    }
    log << "[replay] matched" << std::endl;
  }

  ReplaySchedule schedule(params.rate);
  const auto start = std::chrono::steady_clock::now();
  std::uint64_t published = 0, refused = 0;
  std::set<std::string> topics;
  for (const auto& c : channels) topics.insert(c.topic);
  dds::RawMessage raw;
  bool stopped = false;
  reader.for_each_message(
        [&](const mcap::Message& m, const mcap::Channel&) {
          if (stopped) return;
          const auto it = outputs.find(m.channel_id);
          if (it == outputs.end()) return;
          if (!schedule.as_fast_as_possible()) {
            const auto due = start + schedule.due(m.log_time);
            const auto now = std::chrono::steady_clock::now();
            if (due > now && dds::Shutdown::wait_for(std::chrono::duration_cast<std::chrono::milliseconds>(due - now))) {
              stopped = true;
              return;
            }
            std::this_thread::sleep_until(due);  // the sub-millisecond rest
          } else if (dds::Shutdown::requested()) {
            stopped = true;
            return;
          }
          Output& o = it->second;
          raw.bytes = m.data;
          if (o.publisher->publish(raw)) ++published;
          else ++refused;
          // As fast as possible, a keep_last writer would overwrite samples a reliable reader has
          // not acknowledged yet: let the readers catch up every half history.
          if (schedule.as_fast_as_possible() && o.channel.qos.reliability == dds::QosPreset::Reliability::kReliable &&
              ++o.since_ack >= static_cast<std::uint64_t>(std::max(1, o.channel.qos.depth / 2))) {
            o.publisher->wait_for_acknowledgments(5s);
            o.since_ack = 0;
          }
        },
        topics);
  // Let reliable readers receive the tail before the writers go away.
  for (auto& [id, o] : outputs)
    if (o.channel.qos.reliability == dds::QosPreset::Reliability::kReliable) o.publisher->wait_for_acknowledgments(5s);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  log << "[replay] " << (stopped ? "stopped after " : "replayed ") << published << " messages on " << outputs.size()
      << " topics in " << seconds << " s" << (refused ? ", " + std::to_string(refused) + " refused" : "") << std::endl;
  if (params.stay && !stopped) dds::Shutdown::wait();
  return refused ? 1 : 0;
}

}  // namespace curvetrack::replay
