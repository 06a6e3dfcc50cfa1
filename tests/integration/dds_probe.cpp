// curvetrack-dds-probe: a test and demo peer that publishes or receives deterministic samples of
// every topic type over Fast DDS, so integration tests can prove cross-process traffic.
//
//   curvetrack-dds-probe talk   [options]   publish samples of the chosen types
//   curvetrack-dds-probe listen [options]   receive them and compare field for field
//   curvetrack-dds-probe fuzz   [options]   publish malformed samples (tests/support/hostile_samples.hpp)
//                                           --target TYPE:TOPIC[:READERS] (repeatable): --count samples
//                                           of TYPE on TOPIC, once READERS readers (default 1) matched;
//                                           one target after the other. Prints, per target,
//                                           "fuzzed TYPE TOPIC N defect=n ..." and exits 0.
// Options: --types all|Name,Name  --qos sensor|reliable|latched|samples|durable  --seed N  --count N
//          --ns NS  --wait-subscribers N  --wait-publishers N  --go-file FILE  --timeout-ms N
//          --expect-incompatible  --stay
//          --dds-profile FILE  --security KEYSTORE --enclave NAME (DDS Security with that identity)
//          --topic NAME (one type: publish on / listen to NAME instead of the type's name; a
//                        listener prints MISMATCH for any other participant's sample there)
//          talk only: --stamp-nanosec N (header.stamp.nanosec of every sample: N >= 1e9 makes a
//                     malformed sample, as a hostile participant could send)
//                     --absurd position|code|oversized (finite but absurd values: x = 1e300, an
//                     undefined status/kind/level code, 20000 waypoints/control points/weights)
// Prints one line per event ("published Path 0", "equal Path 0", "incompatible Path RELIABILITY")
// and exits 0 on success, 1 on a mismatch or timeout, 2 on bad arguments.
#include <array>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <mutex>
#include <set>
#include <sstream>
#include <string>
#include <thread>
#include <type_traits>
#include <vector>

#include "core/input_error.hpp"
#include "dds/node.hpp"
#include "dds/shutdown.hpp"
#include "support/hostile_samples.hpp"
#include "support/sample_messages.hpp"

namespace dds = curvetrack::dds;
using namespace std::chrono_literals;

namespace {

struct Options {
  std::string mode;
  std::set<std::string> types;  // empty: all
  std::string qos = "reliable";
  uint32_t seed = 1;
  int count = 1;
  std::string ns = "/probe";
  int wait_subscribers = 0;
  int wait_publishers = 0;
  std::string go_file;
  int timeout_ms = 10000;
  bool expect_incompatible = false;
  bool stay = false;
  std::string profile;
  std::string keystore;  // DDS Security, as a service's --security KEYSTORE --enclave NAME
  std::string enclave;
  std::string topic;
  long stamp_nanosec = -1;  // -1: as make_sample made it
  std::string absurd;       // "": as make_sample made it
  struct Target {
    std::string type, topic;
    int readers = 1;
  };
  std::vector<Target> targets;  // fuzz
};

const char* const kUsage =
    "usage: curvetrack-dds-probe talk|listen [--types all|A,B] [--qos sensor|reliable|latched|samples|durable] "
    "[--seed N] [--count N] [--ns NS] [--wait-subscribers N] [--wait-publishers N] [--go-file FILE] [--timeout-ms N] "
    "[--expect-incompatible] [--stay] [--dds-profile FILE] [--security KEYSTORE --enclave NAME] [--topic NAME] "
    "[--stamp-nanosec N]\n"
    "[--absurd position|code|oversized]\n"
    "       curvetrack-dds-probe fuzz --target TYPE:TOPIC[:READERS] ... [--seed N] [--count N] [--timeout-ms N]\n";

[[noreturn]] void usage_error(const std::string& why)
{
  std::cerr << "curvetrack-dds-probe: " << why << "\n" << kUsage;
  std::exit(2);
}

Options parse(int argc, char** argv)
{
  Options o;
  for (int i = 1; i < argc; ++i)
    if (std::string(argv[i]) == "--help" || std::string(argv[i]) == "-h") {
      std::cout << kUsage;
      std::exit(0);
    }
  if (argc < 2) usage_error("missing mode");
  o.mode = argv[1];
  if (o.mode != "talk" && o.mode != "listen" && o.mode != "fuzz") usage_error("unknown mode '" + o.mode + "'");
  auto value = [&](int& i) -> std::string {
    if (i + 1 >= argc) usage_error(std::string(argv[i]) + " needs a value");
    return argv[++i];
  };
  auto integer = [&](int& i) -> long {
    const std::string v = value(i);
    try {
      size_t used = 0;
      long n = std::stol(v, &used);
      if (used != v.size() || n < 0) throw std::invalid_argument(v);
      return n;
    } catch (const std::exception&) {
      usage_error(std::string(argv[i - 1]) + " needs a non-negative integer, got '" + v + "'");
    }
  };
  for (int i = 2; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--types") {
      std::stringstream list(value(i));
      for (std::string t; std::getline(list, t, ',');)
        if (t != "all") o.types.insert(t);
    } else if (a == "--qos") o.qos = value(i);
    else if (a == "--seed") o.seed = static_cast<uint32_t>(integer(i));
    else if (a == "--count") o.count = static_cast<int>(integer(i));
    else if (a == "--ns") o.ns = value(i);
    else if (a == "--wait-subscribers") o.wait_subscribers = static_cast<int>(integer(i));
    else if (a == "--wait-publishers") o.wait_publishers = static_cast<int>(integer(i));
    else if (a == "--go-file") o.go_file = value(i);
    else if (a == "--timeout-ms") o.timeout_ms = static_cast<int>(integer(i));
    else if (a == "--expect-incompatible") o.expect_incompatible = true;
    else if (a == "--stay") o.stay = true;
    else if (a == "--dds-profile") o.profile = value(i);
    else if (a == "--security")
      o.keystore = value(i);
    else if (a == "--enclave")
      o.enclave = value(i);
    else if (a == "--topic")
      o.topic = value(i);
    else if (a == "--stamp-nanosec")
      o.stamp_nanosec = integer(i);
    else if (a == "--absurd")
      o.absurd = value(i);
    else if (a == "--target") {
      const std::string t = value(i);
      const std::size_t colon = t.find(':');
      const std::size_t second = colon == std::string::npos ? colon : t.find(':', colon + 1);
      if (colon == std::string::npos || colon == 0 || colon + 1 == t.size())
        usage_error("--target needs TYPE:TOPIC[:READERS], got '" + t + "'");
      Options::Target target{t.substr(0, colon),
                             t.substr(colon + 1, second == std::string::npos ? std::string::npos : second - colon - 1),
                             1};
      if (second != std::string::npos) {
        try {
          target.readers = std::stoi(t.substr(second + 1));
        } catch (const std::exception&) {
          usage_error("--target " + t + ": READERS must be a number");
        }
      }
      o.targets.push_back(target);
    } else
      usage_error("unknown option '" + a + "'");
  }
  if (o.qos != "sensor" && o.qos != "reliable" && o.qos != "latched" && o.qos != "samples" && o.qos != "durable")
    usage_error("--qos must be sensor, reliable, latched, samples or durable, got '" + o.qos + "'");
  if (!o.topic.empty() && o.types.size() != 1) usage_error("--topic needs exactly one type in --types");
  if (!o.absurd.empty() && o.absurd != "position" && o.absurd != "code" && o.absurd != "oversized")
    usage_error("--absurd must be position, code or oversized, got '" + o.absurd + "'");
  return o;
}

dds::QosPreset preset(const std::string& name)
{
  if (name == "sensor") return dds::QosPreset::sensor();
  if (name == "latched") return dds::QosPreset::latched();
  if (name == "samples") return dds::QosPreset::samples();
  if (name == "durable") return dds::QosPreset::reliable_durable(10);  // state, command: a history for late joiners
  return dds::QosPreset::reliable(10);
}

std::mutex out_mutex;
void say(const std::string& line)
{
  std::lock_guard<std::mutex> lock(out_mutex);
  std::cout << line << std::endl;
}

// Sets header.stamp.nanosec of the types that have a header.
template <class Msg>
auto set_stamp_nanosec(Msg& m, std::uint32_t nanosec, int) -> decltype(m.header().stamp().nanosec(nanosec), void())
{
  m.header().stamp().nanosec(nanosec);
}
template <class Msg>
void set_stamp_nanosec(Msg&, std::uint32_t, long)
{}

// Finite but absurd values (dds/sample_rules.hpp refuses them). False if the type has none of that kind.
template <class Msg>
bool make_absurd(Msg& m, const std::string& what)
{
  namespace msg = curvetrack_msgs::msg;
  constexpr std::size_t kOversized = 20000;
  if (what == "position") {
    if constexpr (std::is_same_v<Msg, msg::VehicleState> || std::is_same_v<Msg, msg::SimCommand> ||
                  std::is_same_v<Msg, msg::EpisodeStart> || std::is_same_v<Msg, msg::SimTruth>) {
      m.x(1e300);
      return true;
    } else if constexpr (std::is_same_v<Msg, msg::MissionRequest>) {
      m.waypoints().front().x(1e300);
      return true;
    }
  } else if (what == "code") {
    if constexpr (std::is_same_v<Msg, msg::VehicleState>) {
      m.status(9);
      return true;
    } else if constexpr (std::is_same_v<Msg, msg::SimCommand> || std::is_same_v<Msg, msg::EpisodeStart>) {
      m.kind(9);
      return true;
    } else if constexpr (std::is_same_v<Msg, msg::Diagnostics>) {
      m.level(9);
      return true;
    }
  } else if (what == "oversized") {
    if constexpr (std::is_same_v<Msg, msg::MissionRequest>) {
      m.waypoints().resize(kOversized);
      return true;
    } else if constexpr (std::is_same_v<Msg, msg::Path>) {
      m.control_points().resize(kOversized);
      return true;
    } else if constexpr (std::is_same_v<Msg, msg::Policy>) {
      m.weights().resize(kOversized);
      return true;
    }
  }
  return false;
}

// Malformed samples (tests/support/hostile_samples.hpp) for each target in turn, once its readers
// matched. Every `kBatch` samples the writer waits (bounded) for its reliable readers to
// acknowledge, so that a loaded machine receives most of them instead of the newest only.
int fuzz(const Options& o, dds::Node& node)
{
  constexpr int kBatch = 500;
  if (o.targets.empty()) usage_error("fuzz needs at least one --target");
  for (const Options::Target& target : o.targets) {
    bool known = false;
    int rc = 0;
    dds::for_each_message_type([&](auto tag) {
      using Msg = typename decltype(tag)::type;
      if (target.type != dds::MessageTraits<Msg>::kName) return;
      known = true;
      // Reliable and transient local: matches every reader preset (sensor, reliable, latched, samples).
      auto pub = node.create_publisher<Msg>(target.topic, dds::QosPreset::reliable_durable(2 * kBatch));
      if (!pub->wait_for_subscribers(static_cast<size_t>(target.readers), std::chrono::milliseconds(o.timeout_ms))) {
        say("timeout waiting for " + std::to_string(target.readers) + " readers on " + pub->topic_name() + " (" +
            std::to_string(pub->matched_count()) + " matched)");
        rc = 1;
        return;
      }
      std::array<unsigned, curvetrack::test::kDefects> defects{};
      int failed = 0;
      const auto began = std::chrono::steady_clock::now();
      for (int k = 0; k < o.count && !dds::Shutdown::requested(); ++k) {
        const auto sample = curvetrack::test::make_hostile_sample<Msg>(o.seed, static_cast<std::uint32_t>(k));
        ++defects[static_cast<std::size_t>(sample.defect)];
        if (!pub->publish(sample.msg)) ++failed;
        if ((k + 1) % kBatch == 0) pub->wait_for_acknowledgments(std::chrono::milliseconds(5000));
      }
      pub->wait_for_acknowledgments(std::chrono::milliseconds(5000));
      std::string line = "fuzzed " + target.type + " " + pub->topic_name() + " " + std::to_string(o.count - failed);
      for (std::size_t d = 0; d < curvetrack::test::kDefects; ++d)
        if (defects[d] > 0)
          line += std::string(" ") + curvetrack::test::defect_name(static_cast<curvetrack::test::Defect>(d)) + "=" +
                  std::to_string(defects[d]);
      say(line + " in " +
          std::to_string(
              std::chrono::duration_cast<std::chrono::milliseconds>(std::chrono::steady_clock::now() - began).count()) +
          " ms");
    });
    if (!known) usage_error("--target " + target.type + ": no such type");
    if (rc != 0) return rc;
  }
  say("done");
  return 0;
}

bool wanted(const Options& o, const std::string& type) { return o.types.empty() || o.types.count(type) > 0; }

int talk(const Options& o, dds::Node& node)
{
  std::vector<std::shared_ptr<dds::WriterEndpoint>> writers;
  std::vector<std::function<void(int)>> publish;
  dds::for_each_message_type([&](auto tag) {
    using Msg = typename decltype(tag)::type;
    const std::string type = std::string(dds::MessageTraits<Msg>::kName);
    if (!wanted(o, type)) return;
    if (!o.absurd.empty()) {
      Msg probe = curvetrack::test::make_sample<Msg>(o.seed);
      if (!make_absurd(probe, o.absurd)) usage_error("--absurd " + o.absurd + " has no value for " + type);
    }
    std::shared_ptr<dds::Publisher<Msg>> pub =
        node.create_publisher<Msg>(o.topic.empty() ? type : o.topic, preset(o.qos));
    writers.push_back(pub);
    publish.push_back([pub, type, &o](int k) {
      Msg sample = curvetrack::test::make_sample<Msg>(o.seed + static_cast<uint32_t>(k));
      if (o.stamp_nanosec >= 0) set_stamp_nanosec(sample, static_cast<std::uint32_t>(o.stamp_nanosec), 0);
      if (!o.absurd.empty()) make_absurd(sample, o.absurd);
      if (!pub->publish(sample))
        say("publish-failed " + type + " " + std::to_string(k));
      else
        say("published " + type + " " + std::to_string(k));
    });
  });
  if (writers.empty()) usage_error("--types selects no known type");
  if (o.wait_subscribers > 0) {
    for (auto& w : writers) {
      if (!w->wait_for_subscribers(static_cast<size_t>(o.wait_subscribers), std::chrono::milliseconds(o.timeout_ms))) {
        say("timeout waiting for subscribers on " + w->topic_name());
        return 1;
      }
    }
    say("matched");
  }
  // Matching is seen by each side on its own: a volatile reader that has not yet matched this
  // writer would miss the samples. With --go-file the test says when the readers are matched.
  if (!o.go_file.empty()) {
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::milliseconds(o.timeout_ms);
    while (!std::ifstream(o.go_file).good()) {
      if (std::chrono::steady_clock::now() > deadline || dds::Shutdown::requested()) {
        say("timeout waiting for " + o.go_file);
        return 1;
      }
      std::this_thread::sleep_for(2ms);
    }
  }
  for (int k = 0; k < o.count; ++k)
    for (auto& p : publish) p(k);
  say("done");
  if (o.stay) dds::Shutdown::wait();
  // Give reliable readers the chance to acknowledge before the writers go away.
  return 0;
}

int listen(const Options& o, dds::Node& node)
{
  std::mutex mutex;
  std::condition_variable cv;
  std::map<std::string, int> equal;  // type -> samples received equal
  bool mismatch = false;
  std::vector<std::shared_ptr<dds::ReaderEndpoint>> readers;
  dds::for_each_message_type([&](auto tag) {
    using Msg = typename decltype(tag)::type;
    const std::string type = std::string(dds::MessageTraits<Msg>::kName);
    if (!wanted(o, type)) return;
    equal[type] = 0;
    const std::string topic = o.topic.empty() ? type : o.topic;
    readers.push_back(
        node.create_subscription<Msg>(topic, preset(o.qos), [&, type](const Msg& msg, const dds::MessageInfo&) {
          std::lock_guard<std::mutex> lock(mutex);
          const int k = equal[type];
          if (msg == curvetrack::test::make_sample<Msg>(o.seed + static_cast<uint32_t>(k))) {
            say("equal " + type + " " + std::to_string(k));
            equal[type] = k + 1;
          } else {
            say("MISMATCH " + type + " " + std::to_string(k));
            mismatch = true;
          }
          cv.notify_all();
        }));
  });
  if (readers.empty()) usage_error("--types selects no known type");
  say("listening");
  if (o.wait_publishers > 0) {
    for (auto& r : readers) {
      if (!r->wait_for_publishers(static_cast<size_t>(o.wait_publishers), std::chrono::milliseconds(o.timeout_ms))) {
        say("timeout waiting for publishers on " + r->topic_name());
        return 1;
      }
    }
    say("matched");
  }
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::milliseconds(o.timeout_ms);
  if (o.expect_incompatible) {
    while (std::chrono::steady_clock::now() < deadline && !dds::Shutdown::requested()) {
      for (auto& r : readers) {
        if (r->status().incompatible_qos_count() > 0) {
          say("incompatible " + r->topic_name() + " " + r->status().last_incompatible_policy());
          return 0;
        }
      }
      std::this_thread::sleep_for(10ms);  // polling a status counter, bounded by the deadline
    }
    say("timeout: no incompatible QoS reported");
    return 1;
  }
  std::unique_lock<std::mutex> lock(mutex);
  const bool complete = cv.wait_until(lock, deadline, [&] {
    if (mismatch || dds::Shutdown::requested()) return true;
    for (auto& [type, n] : equal)
      if (n < o.count) return false;
    return true;
  });
  if (mismatch) return 1;
  if (!complete) {
    for (auto& [type, n] : equal)
      if (n < o.count) say("missing " + type + " got " + std::to_string(n) + " of " + std::to_string(o.count));
    return 1;
  }
  say("all-equal");
  lock.unlock();
  if (o.stay) dds::Shutdown::wait();
  return 0;
}

}  // namespace

int main(int argc, char** argv)
{
  dds::Shutdown::install();
  const Options o = parse(argc, argv);
  try {
    dds::Node node(dds::NodeOptions{o.mode == "talk"   ? "talker"
                                    : o.mode == "fuzz" ? "fuzzer"
                                                       : "listener",
                                    o.ns, -1, o.profile, o.keystore, o.enclave});
    const int rc = o.mode == "talk" ? talk(o, node) : o.mode == "fuzz" ? fuzz(o, node) : listen(o, node);
    say("exiting");
    return rc;
  } catch (const curvetrack::InputError& e) {
    std::cerr << "curvetrack-dds-probe: " << e.what() << "\n";
    return curvetrack::InputError::kExitCode;
  } catch (const std::exception& e) {
    std::cerr << "curvetrack-dds-probe: " << e.what() << "\n";
    return 1;
  }
}
