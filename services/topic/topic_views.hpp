// The text curvetrack-topic prints, from plain data (no DDS): `list` and `info` from discovered
// endpoints, `hz` from arrival times, `echo` from CDR payloads decoded with the type's IDL.
#pragma once

#include <cstddef>
#include <cstdint>
#include <deque>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "cdr/idl_schema.hpp"
#include "dds/graph.hpp"

namespace curvetrack::topic {

struct TopicSummary {
  std::string topic;               // ROS 2 name
  std::set<std::string> types;     // more than one: a naming conflict
  std::size_t publishers = 0;
  std::size_t subscribers = 0;
};

// One entry per ROS 2 topic (DDS topics without the rt/ prefix are left out), by name; endpoints
// of the participant `exclude` (the tool's own) are not counted. Types by their ROS 2 name
// (curvetrack_msgs/msg/VehicleState, as ros2 topic list -t shows them); a DDS type name outside
// rmw's convention as it is.
std::vector<TopicSummary> summarize(const std::vector<dds::DiscoveredEndpoint>& endpoints, const std::string& exclude = "");

// `list`: "/uav1/state [curvetrack_msgs/msg/VehicleState] 1 publisher, 2 subscribers" per line.
std::string format_list(const std::vector<TopicSummary>& topics);

// `info TOPIC`: type, counts, then each endpoint with its node, GID and QoS. Empty if no
// endpoint of that topic is known.
std::string format_info(const std::string& topic, const std::vector<dds::DiscoveredEndpoint>& endpoints,
                        const std::string& exclude = "");

// `hz`: the rate of arrivals over a sliding window of the last `window` periods.
class RateMeter {
 public:
  explicit RateMeter(std::size_t window = 10000);  // throws std::invalid_argument for 0
  void add(double arrival_s);                      // seconds on any steady clock, non-decreasing
  struct Stats {
    std::size_t periods = 0;  // in the window
    double rate = 0.0;        // [Hz] 1 / mean period
    double min = 0.0, max = 0.0, std_dev = 0.0;  // of the period [s]
  };
  Stats stats() const;  // periods == 0 until two arrivals
 private:
  std::size_t window_;
  bool has_last_ = false;
  double last_ = 0.0;
  std::deque<double> periods_;
};

// "average rate: 50.000\n\tmin: 0.019s max: 0.021s std dev: 0.00041s window: 51\n" (as ros2 topic hz)
std::string format_rate(const RateMeter::Stats& s);

// `echo`: decodes payloads of one type with its IDL and prints them as YAML ("---" after each)
// or CSV (a header line first).
class EchoPrinter {
 public:
  enum class Format { kYaml, kCsv };
  // type_name in any spelling (curvetrack_msgs/type_names.hpp). Throws std::invalid_argument if
  // the type has no IDL in the contract, or its IDL fails to parse.
  EchoPrinter(const std::string& type_name, Format format);
  // The text for one payload (CDR with its encapsulation header); throws cdr::DecodeError.
  std::string print(const std::uint8_t* payload, std::size_t size);

 private:
  std::string type_name_;
  Format format_;
  cdr::IdlSchema schema_;
  bool header_done_ = false;
};

}  // namespace curvetrack::topic
