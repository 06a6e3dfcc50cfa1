#include "topic/topic_node.hpp"

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <limits>
#include <mutex>
#include <ostream>

#include "cdr/cdr_decoder.hpp"
#include "dds/graph.hpp"
#include "dds/raw_endpoint.hpp"
#include "dds/shutdown.hpp"
#include "dds/topics.hpp"
#include "topic/topic_views.hpp"

namespace curvetrack::topic {

using namespace std::chrono_literals;
using Clock = std::chrono::steady_clock;

namespace {

// Sleeps until `until` unless shutdown comes first; false on shutdown.
bool sleep_until(Clock::time_point until)
{
  const auto now = Clock::now();
  if (until <= now) return !dds::Shutdown::requested();
  return !dds::Shutdown::wait_for(std::chrono::duration_cast<std::chrono::milliseconds>(until - now) + 1ms);
}

std::vector<dds::DiscoveredEndpoint> writers_of(const dds::Graph& graph, const std::string& topic, const std::string& type)
{
  std::vector<dds::DiscoveredEndpoint> out;
  for (const auto& e : graph.endpoints())
    if (e.kind == dds::DiscoveredEndpoint::Kind::kWriter && e.topic == topic && (type.empty() || e.type_name == type))
      out.push_back(e);
  return out;
}

// Learns the topic's type (unless given) and QoS from its publishers; waits for one to appear.
// False if none came before the deadline (or shutdown).
bool discover_topic(const dds::Graph& graph, const TopicCommand& c, std::string& type,
                    std::vector<dds::DiscoveredEndpoint>& writers, std::ostream& err)
{
  const auto start = Clock::now();
  const auto deadline = start + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(c.timeout));
  bool told = false;
  for (;;) {
    const std::uint64_t seen = graph.generation();
    writers = writers_of(graph, c.topic, c.type_name);
    if (!writers.empty()) {
      type = c.type_name.empty() ? writers.front().type_name : c.type_name;
      return true;
    }
    // With --type, subscribe once discovery had its first moment: whoever comes later matches.
    if (!c.type_name.empty() && Clock::now() - start > 300ms) {
      type = c.type_name;
      return true;
    }
    if (!told && Clock::now() - start > 1s) {
      err << "waiting for a publisher on " << c.topic << " ..." << std::endl;
      told = true;
    }
    if (dds::Shutdown::requested()) return false;
    if (c.timeout > 0.0 && Clock::now() >= deadline) return false;
    graph.wait_for_change(seen, 100ms);
  }
}

int run_list_or_info(dds::Node& node, const TopicCommand& c, std::ostream& out, std::ostream& err)
{
  dds::Graph graph(node);
  const std::string own = dds::Graph::participant_id(node);
  const auto end = Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(c.spin_time));
  if (c.verb == TopicCommand::Verb::kList) {
    sleep_until(end);
  } else {
    // info listens as long as list (it stopped after 0.5 s without news once the topic was known:
    // a publisher discovered later was missing, "Publisher count: 0" where list showed 1), but
    // ends early when the topic's endpoints have not changed for a whole announcement period
    // (1 s is longer than the bundled profiles' 0.5 s) after both kinds were seen.
    auto kinds = [&] {
      bool writer = false, reader = false;
      for (const auto& e : graph.endpoints()) {
        if (e.topic != c.topic || e.participant == own) continue;
        (e.kind == dds::DiscoveredEndpoint::Kind::kWriter ? writer : reader) = true;
      }
      return std::make_pair(writer, reader);
    };
    for (;;) {
      const std::uint64_t seen = graph.generation();
      const auto [writer, reader] = kinds();
      if (Clock::now() >= end || dds::Shutdown::requested()) break;
      if (!graph.wait_for_change(seen, 1s) && writer && reader) break;
    }
  }
  const auto endpoints = graph.endpoints();
  if (c.verb == TopicCommand::Verb::kList) {
    out << format_list(summarize(endpoints, own)) << std::flush;
    return 0;
  }
  const std::string text = format_info(c.topic, endpoints, own);
  if (text.empty()) {
    err << "no publisher or subscriber of " << c.topic << " was discovered in " << c.spin_time << " s" << std::endl;
    return 1;
  }
  out << text << std::flush;
  return 0;
}

int run_echo_or_hz(dds::Node& node, const TopicCommand& c, std::ostream& out, std::ostream& err)
{
  dds::Graph graph(node);
  std::string type;
  std::vector<dds::DiscoveredEndpoint> writers;
  if (!discover_topic(graph, c, type, writers, err)) {
    if (!dds::Shutdown::requested()) err << "no publisher of " << c.topic << " within " << c.timeout << " s" << std::endl;
    return dds::Shutdown::requested() ? 0 : 1;
  }
  const bool echo = c.verb == TopicCommand::Verb::kEcho;
  std::unique_ptr<EchoPrinter> printer;
  if (echo)
    printer = std::make_unique<EchoPrinter>(type, c.csv ? EchoPrinter::Format::kCsv : EchoPrinter::Format::kYaml);

  std::mutex mutex;
  std::condition_variable cv;
  std::uint64_t received = 0;
  bool done = false;
  RateMeter meter(c.window);
  // hz measures the rate of new samples. A transient_local reader is sent the writers' history on
  // matching, a burst that read as ~60 Hz with a 0.000 s minimum on a 50 Hz durable topic; the
  // reader below is volatile, and Fast DDS 2.9 still delivers some of that history now and then
  // (about 3 in 12 tries during a realtime flight). So hz counts only samples written (their
  // source timestamp, the writer's clock) after it saw its reader matched. A writer whose clock is
  // behind this host's by d loses its first d seconds here.
  std::atomic<std::int64_t> counted_from_ns{std::numeric_limits<std::int64_t>::max()};
  double last_written_s = 0.0;
  auto on_message = [&](const dds::RawMessage& m, const dds::MessageInfo& info) {
    std::lock_guard<std::mutex> lock(mutex);
    if (done) return;
    if (!echo && info.source_timestamp_ns < counted_from_ns.load()) return;
    ++received;
    if (echo) {
      try {
        out << printer->print(m.bytes.data(), m.bytes.size()) << std::flush;
      } catch (const std::exception& e) {
        err << "cannot decode a message of " << c.topic << " as " << type << ": " << e.what() << std::endl;
      }
      if (c.count > 0 && received >= c.count) done = true;
    } else {
      // When the writer wrote it: a late delivery of samples (a burst) does not read as a rate.
      const double written_s = static_cast<double>(info.source_timestamp_ns - counted_from_ns.load()) * 1e-9;
      last_written_s = std::max(last_written_s, written_s);  // writers' clocks interleave on a shared topic
      meter.add(last_written_s);
    }
    cv.notify_all();
  };
  dds::QosPreset qos = dds::compatible_reader_qos(writers, 100);
  // --type and no publisher yet: a topic of the contract is read as its services read it (a
  // latched path written later still arrives, a best-effort stream matches).
  if (const dds::topics::TopicSpec* entry = writers.empty() ? dds::topics::find(c.topic, type) : nullptr) {
    qos = entry->qos;
    qos.depth = 100;
  }
  if (!echo) qos.durability = dds::QosPreset::Durability::kVolatile;  // (the history: see counted_from_ns)
  dds::RawSubscription subscription(node, c.topic, type, qos, on_message);
  dds::Shutdown::on_shutdown([&] {
    std::lock_guard<std::mutex> lock(mutex);
    done = true;
    cv.notify_all();
  });

  const auto deadline = Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(c.timeout));
  std::unique_lock<std::mutex> lock(mutex);
  auto next_report = Clock::now() + 1s;
  while (!done) {
    if (c.timeout > 0.0 && received == 0 && Clock::now() >= deadline) {
      done = true;
      err << "no message on " << c.topic << " within " << c.timeout << " s" << std::endl;
      return 1;
    }
    const bool counting = counted_from_ns.load() != std::numeric_limits<std::int64_t>::max();
    if (!echo && !counting && subscription.matched_count() > 0)
      counted_from_ns =
          std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::system_clock::now().time_since_epoch())
              .count();
    cv.wait_until(lock, echo || !counting ? std::min(Clock::now() + 100ms, next_report) : next_report);
    if (!echo && Clock::now() >= next_report) {
      next_report += 1s;
      const RateMeter::Stats s = meter.stats();
      if (s.periods > 0) out << format_rate(s) << std::flush;
    }
  }
  done = true;
  return 0;
}

}  // namespace

int run_topic(dds::Node& node, const TopicCommand& command, std::ostream& out, std::ostream& err)
{
  switch (command.verb) {
    case TopicCommand::Verb::kList:
    case TopicCommand::Verb::kInfo: return run_list_or_info(node, command, out, err);
    case TopicCommand::Verb::kEcho:
    case TopicCommand::Verb::kHz: return run_echo_or_hz(node, command, out, err);
    case TopicCommand::Verb::kContract:
      out << dds::topics::markdown_table() << std::flush;
      return 0;
  }
  return 1;
}

}  // namespace curvetrack::topic
