// curvetrack-topic's command line: COMMAND [TOPIC] and its flags, checked before any DDS entity.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "config/command_line.hpp"
#include "config/schema.hpp"

namespace curvetrack::topic {

struct TopicCommand {
  enum class Verb { kList, kEcho, kHz, kInfo, kContract };
  Verb verb = Verb::kList;
  std::string topic;        // resolved ROS 2 name (echo, hz, info)
  std::string type_name;    // --type as a DDS type name: skip discovery of the type
  bool csv = false;
  std::uint64_t count = 0;  // echo: stop after this many messages (0: never); --once = 1
  double timeout = 0.0;     // [s] echo/hz: give up without a message (0: wait forever)
  double spin_time = 3.0;   // [s] list: how long to listen to discovery; info: at most
  std::size_t window = 10000;  // hz: periods in the sliding window
};

config::Schema topic_schema();

struct TopicFlags {
  std::vector<std::string> positional;
  bool once = false;
  bool csv = false;
  std::string count, type, timeout, spin_time, window;
  config::CommandLine command_line();
  // Builds the command for namespace ns; throws InputError for a bad verb, topic or value.
  TopicCommand command(const std::string& ns) const;
};

}  // namespace curvetrack::topic
