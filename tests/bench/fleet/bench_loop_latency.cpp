// bench_loop_latency: the onboard loop's latency in a realtime flight, from a recording of it
// (curvetrack-recorder with NS/state and NS/control/command of every vehicle, and optionally one
// vehicle's NS/sim/truth). Not run by ctest: it prints figures (docs/performance.md).
//
//   bench_loop_latency FILE.mcap [--from NS] [--to NS] [--skip S] [--period S] [--timeline]
//
// Per state sample (publish_time = the estimator's write, its DDS source timestamp) it finds the
// first non-watchdog command answering it (state_stamp == the state's header stamp) and takes
//   arrival: the command's log_time (its reception by the recorder, a reader of the command on
//            the same host beside the sim) - the state's publish_time;
//   written: the command's publish_time (the controller's write) - the state's publish_time.
// A state is "late" when no answer arrived within one control period (--period, default 0.02 s)
// of its publication: the realtime sim flies it a step later than it could, or never (also
// counted apart as "unanswered"). Watchdog commands (controller "safe": the state was stale) are
// counted. With a sim/truth topic: the sim's lateness behind its own 50 Hz schedule (the truth's
// publish_time - its stamp, less the smallest such offset), and "step": the command's arrival -
// the truth's publish_time of the same step (sim outputs -> estimator -> controller -> sim).
// Only states (and truth samples) published in [--from, --to] (wall ns, the DDS clock) count, and
// not those of the recording's first --skip seconds (from its first state: the loop's start-up).
// --timeline adds, per second of the recording, the sim's largest lateness and the states that
// were late (where in the run the time went). Prints YAML. Exit 2 on bad arguments or a file that
// cannot be read.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <iostream>
#include <limits>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "curvetrack_msgs/ControlCommandPubSubTypes.h"
#include "curvetrack_msgs/SimTruthPubSubTypes.h"
#include "curvetrack_msgs/VehicleStatePubSubTypes.h"
#include "mcap/stream_reader.hpp"
#include "report/cdr_codec.hpp"

namespace msg = curvetrack_msgs::msg;
namespace mcap = curvetrack::mcap;
using curvetrack::report::decode_cdr;

namespace {

std::int64_t stamp_ns(const builtin_interfaces::msg::Time& t)
{
  return static_cast<std::int64_t>(t.sec()) * 1000000000LL + t.nanosec();
}

bool ends_with(const std::string& s, const std::string& tail)
{
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

struct Answer {
  std::int64_t arrival = std::numeric_limits<std::int64_t>::max();  // log_time of the first answer
  std::int64_t written = 0;                                         // its publish_time
};

struct Vehicle {
  std::map<std::int64_t, std::int64_t> states;  // header stamp -> publish_time
  std::map<std::int64_t, Answer> answers;       // state_stamp -> first answer
  std::uint64_t safe_commands = 0;
};

// Nearest-rank percentile of a sorted sample, in ms.
double percentile_ms(const std::vector<std::int64_t>& sorted, double p)
{
  if (sorted.empty()) return std::nan("");
  const auto rank = static_cast<std::size_t>(std::ceil(p / 100.0 * static_cast<double>(sorted.size())));
  return static_cast<double>(sorted[std::min(sorted.size(), std::max<std::size_t>(rank, 1)) - 1]) * 1e-6;
}

void print_distribution(const char* name, std::vector<std::int64_t> v)
{
  std::sort(v.begin(), v.end());
  std::printf("%s: {samples: %zu, p50: %.3f, p99: %.3f, max: %.3f}\n", name, v.size(), percentile_ms(v, 50),
              percentile_ms(v, 99), v.empty() ? std::nan("") : static_cast<double>(v.back()) * 1e-6);
}

int usage(const char* why)
{
  std::fprintf(stderr,
               "bench_loop_latency: %s\nusage: bench_loop_latency FILE.mcap [--from NS] [--to NS] [--skip S] [--period "
               "S] [--timeline]\n",
               why);
  return 2;
}

}  // namespace

int main(int argc, char** argv)
{
  std::string file;
  std::int64_t from = std::numeric_limits<std::int64_t>::min();
  std::int64_t to = std::numeric_limits<std::int64_t>::max();
  double period = 0.02;
  double skip = 0.0;
  bool timeline = false;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&]() -> const char* { return i + 1 < argc ? argv[++i] : nullptr; };
    char* end = nullptr;
    if (a == "--from" || a == "--to") {
      const char* v = value();
      if (!v) return usage(("missing value of " + a).c_str());
      const long long n = std::strtoll(v, &end, 10);
      if (*end != '\0') return usage((a + ": expected an integer (ns)").c_str());
      (a == "--from" ? from : to) = n;
    } else if (a == "--timeline") {
      timeline = true;
    } else if (a == "--skip") {
      const char* v = value();
      if (!v) return usage("missing value of --skip");
      skip = std::strtod(v, &end);
      if (*end != '\0' || !(skip >= 0)) return usage("--skip: expected seconds >= 0");
    } else if (a == "--period") {
      const char* v = value();
      if (!v) return usage("missing value of --period");
      period = std::strtod(v, &end);
      if (*end != '\0' || !(period > 0)) return usage("--period: expected seconds > 0");
    } else if (file.empty() && !a.empty() && a[0] != '-') {
      file = a;
    } else {
      return usage(("unexpected argument '" + a + "'").c_str());
    }
  }
  if (file.empty()) return usage("no recording given");

  std::map<std::string, Vehicle> vehicles;     // by namespace
  std::map<std::int64_t, std::int64_t> truth;  // one vehicle's sim/truth: stamp -> publish_time
  std::string truth_topic;
  try {
    mcap::StreamReader reader(file);
    mcap::Message m;
    while (reader.next(m)) {
      const std::string& topic = reader.channel(m.channel_id).topic;
      const auto log_time = static_cast<std::int64_t>(m.log_time);
      const auto publish_time = static_cast<std::int64_t>(m.publish_time);
      if (ends_with(topic, "/control/command")) {
        msg::ControlCommand c;
        if (!decode_cdr<msg::ControlCommandPubSubType>(m.data, c))
          throw std::runtime_error(topic + ": not a ControlCommand");
        Vehicle& v = vehicles[topic.substr(0, topic.size() - 16)];
        if (c.controller() == "safe") {  // the watchdog's, stamped with the clock, not a state
          ++v.safe_commands;
          continue;
        }
        Answer& a = v.answers[stamp_ns(c.state_stamp())];
        if (log_time < a.arrival) a = Answer{log_time, publish_time};
      } else if (ends_with(topic, "/state")) {
        msg::VehicleState s;
        if (!decode_cdr<msg::VehicleStatePubSubType>(m.data, s))
          throw std::runtime_error(topic + ": not a VehicleState");
        vehicles[topic.substr(0, topic.size() - 6)].states.emplace(stamp_ns(s.header().stamp()), publish_time);
      } else if (ends_with(topic, "/sim/truth") && (truth_topic.empty() || topic == truth_topic)) {
        msg::SimTruth t;
        if (!decode_cdr<msg::SimTruthPubSubType>(m.data, t)) throw std::runtime_error(topic + ": not a SimTruth");
        truth_topic = topic;
        truth.emplace(stamp_ns(t.header().stamp()), publish_time);
      }
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_loop_latency: %s: %s\n", file.c_str(), e.what());
    return 2;
  }

  const auto period_ns = static_cast<std::int64_t>(std::llround(period * 1e9));
  std::int64_t first = std::numeric_limits<std::int64_t>::max();
  for (const auto& [ns, v] : vehicles)
    for (const auto& [stamp, published] : v.states) first = std::min(first, published);
  if (!vehicles.empty() && first != std::numeric_limits<std::int64_t>::max())
    from = std::max(from, first + static_cast<std::int64_t>(std::llround(skip * 1e9)));
  std::vector<std::int64_t> arrival, written, step;
  std::map<std::int64_t, std::pair<std::uint64_t, std::uint64_t>> late_by_second;  // second -> (states, late)
  std::uint64_t states = 0, late = 0, unanswered = 0, safe = 0;
  std::printf("file: %s\nvehicles: %zu\n", file.c_str(), vehicles.size());
  std::printf("per_vehicle:\n");
  for (const auto& [ns, v] : vehicles) {
    std::vector<std::int64_t> mine;
    std::uint64_t n = 0, my_late = 0, my_unanswered = 0;
    for (const auto& [stamp, published] : v.states) {
      if (published < from || published > to) continue;
      ++n;
      auto& bucket = late_by_second[(published - from) / 1000000000LL];
      ++bucket.first;
      const auto a = v.answers.find(stamp);
      if (a == v.answers.end()) {
        ++bucket.second;
        ++my_unanswered;
        ++my_late;
        continue;
      }
      const std::int64_t latency = a->second.arrival - published;
      mine.push_back(latency);
      written.push_back(a->second.written - published);
      if (latency > period_ns) {
        ++my_late;
        ++bucket.second;
      }
      const auto t = truth.find(stamp);
      if (t != truth.end()) step.push_back(a->second.arrival - t->second);
    }
    std::sort(mine.begin(), mine.end());
    std::printf("  \"%s\": {states: %llu, late: %llu, unanswered: %llu, safe_commands: %llu, p50: %.3f, p99: %.3f}\n",
                ns.c_str(), static_cast<unsigned long long>(n), static_cast<unsigned long long>(my_late),
                static_cast<unsigned long long>(my_unanswered), static_cast<unsigned long long>(v.safe_commands),
                percentile_ms(mine, 50), percentile_ms(mine, 99));
    states += n;
    late += my_late;
    unanswered += my_unanswered;
    safe += v.safe_commands;
    arrival.insert(arrival.end(), mine.begin(), mine.end());
  }
  std::printf("states: %llu\nlate: %llu  # no answer within %.3f s of the state's publication\n",
              static_cast<unsigned long long>(states), static_cast<unsigned long long>(late), period);
  std::printf("unanswered: %llu\nsafe_commands: %llu  # watchdog commands, whole recording\n",
              static_cast<unsigned long long>(unanswered), static_cast<unsigned long long>(safe));
  std::printf("# [ms]\n");
  print_distribution("state_to_command_arrival", arrival);
  print_distribution("state_to_command_written", written);
  if (!truth.empty()) {
    std::int64_t best = std::numeric_limits<std::int64_t>::max();
    for (const auto& [stamp, published] : truth) best = std::min(best, published - stamp);
    std::vector<std::int64_t> lateness;
    std::uint64_t late_steps = 0;
    for (const auto& [stamp, published] : truth) {
      if (published < from || published > to) continue;
      lateness.push_back(published - stamp - best);
      if (published - stamp - best > period_ns) ++late_steps;
    }
    std::printf("truth_topic: %s\n", truth_topic.c_str());
    print_distribution("step_to_command_arrival", step);
    print_distribution("sim_lateness", lateness);
    std::printf("sim_late_steps: %llu  # steps written more than a period behind the sim's schedule\n",
                static_cast<unsigned long long>(late_steps));
  }
  if (timeline) {
    std::map<std::int64_t, std::int64_t> worst;  // second -> the sim's largest lateness
    if (!truth.empty()) {
      std::int64_t best = std::numeric_limits<std::int64_t>::max();
      for (const auto& [stamp, published] : truth) best = std::min(best, published - stamp);
      for (const auto& [stamp, published] : truth)
        if (published >= from && published <= to) {
          std::int64_t& w = worst[(published - from) / 1000000000LL];
          w = std::max(w, published - stamp - best);
        }
    }
    std::printf(
        "timeline:  # per second from the first state counted: states, late, the sim's largest lateness [ms]\n");
    for (const auto& [second, counts] : late_by_second) {
      const auto w = worst.find(second);
      std::printf("  - [%lld, %llu, %llu, %.1f]\n", static_cast<long long>(second),
                  static_cast<unsigned long long>(counts.first), static_cast<unsigned long long>(counts.second),
                  w == worst.end() ? std::nan("") : static_cast<double>(w->second) * 1e-6);
    }
  }
  return 0;
}
