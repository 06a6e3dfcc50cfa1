// Which topics a tool works on, as its parameters and flags say: the three lists of a TopicFilter
// (namespaces, allow, deny), with their parameter keys and command-line flags, written once for
// the recorder and the replay.
#pragma once

#include <string>
#include <vector>

#include "config/command_line.hpp"
#include "config/parameter_set.hpp"
#include "config/schema.hpp"
#include "recorder/topic_filter.hpp"

namespace curvetrack::recorder {

struct TopicSelection {
  std::vector<std::string> namespaces;  // {} = all
  std::vector<std::string> allow;       // {} = all
  std::vector<std::string> deny;

  TopicFilter filter() const { return TopicFilter(namespaces, allow, deny); }

  // The keys namespaces, allow and deny, documented with the tool's verb ("record", "replay").
  static void add_keys(config::Schema& s, const std::string& verb);
  // The lists of those keys; a bad entry is the InputError of the key that holds it.
  static TopicSelection from(const config::ParameterSet& p);
};

// The flags --namespaces, --allow and --deny (comma-separated lists); they override the keys.
struct TopicSelectionFlags {
  std::string namespaces;
  std::string allow;
  std::string deny;

  void add_to(config::CommandLine& cl, const std::string& verb, const std::string& allow_example,
              const std::string& deny_example);
  // A bad entry is the InputError of the flag that holds it.
  void apply(TopicSelection& selection) const;
};

}  // namespace curvetrack::recorder
