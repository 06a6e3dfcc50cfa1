// curvetrack-replay's parameters and flags: curvetrack-replay FILE [--rate X | --fast] ...
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "config/command_line.hpp"
#include "config/parameter_set.hpp"
#include "config/schema.hpp"
#include "recorder/topic_selection.hpp"

namespace curvetrack::replay {

struct ReplayParams {
  std::string file;
  double rate = 1.0;                    // 1: original timing; 0: as fast as possible
  recorder::TopicSelection topics;      // which topics, as the recorder's
  std::int64_t wait_subscribers = 0;    // start once every topic has this many subscribers
  double wait_timeout = 10.0;           // [s] for wait_subscribers
  bool stay = false;                    // keep the publishers (latched topics) until SIGINT

  static config::Schema schema();
  static ReplayParams from(const config::ParameterSet& p);
};

struct ReplayFlags {
  std::vector<std::string> positional;  // FILE
  std::string rate;
  bool fast = false;
  recorder::TopicSelectionFlags topics;
  std::string wait_subscribers;
  bool stay = false;
  config::CommandLine command_line();
  // Applies the flags; throws InputError for a bad value.
  void apply(ReplayParams& params) const;
};

}  // namespace curvetrack::replay
