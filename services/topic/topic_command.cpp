#include "topic/topic_command.hpp"

#include <cmath>

#include "core/input_error.hpp"
#include "curvetrack_msgs/type_names.hpp"
#include "names/names.hpp"

namespace curvetrack::topic {

config::Schema topic_schema()
{
  return config::Schema("topic",
                        "Inspects the DDS graph like `ros2 topic`:\n"
                        "  list              topics, types, publisher and subscriber counts\n"
                        "  echo TOPIC        print each message's fields (YAML; --csv; --once)\n"
                        "  hz TOPIC          rate of the samples received, min/max/std dev of the period between\n"
                        "                    their source timestamps (when written; delivery bursts do not count)\n"
                        "  info TOPIC        type, and node and QoS of each endpoint\n"
                        "  contract          the topic contract: every topic of the system, its type, QoS,\n"
                        "                    writers and readers (a Markdown table, docs/design/services.md)");
}

config::CommandLine TopicFlags::command_line()
{
  config::CommandLine cl;
  cl.allow_positional("COMMAND [TOPIC]", "list | echo TOPIC | hz TOPIC | info TOPIC | contract", &positional, 1, 2);
  cl.add_switch("--once", "echo: print one message, then exit", &once);
  cl.add_switch("--csv", "echo: one CSV line per message (a header line first)", &csv);
  cl.add_option("--count", "N", "echo: exit after N messages", &count);
  cl.add_option("--type", "TYPE",
                "echo/hz: the topic's type, e.g. curvetrack_msgs/msg/Path (else learnt from its publishers)", &type);
  cl.add_option("--timeout", "S", "echo/hz: exit 1 if no message arrives within S seconds (default: wait)", &timeout);
  cl.add_option("--spin-time", "S", "list: how long to listen to discovery; info: at most (default 3)", &spin_time);
  cl.add_option("--window", "N", "hz: periods in the sliding window (default 10000)", &window);
  return cl;
}

namespace {

const std::string kWhere = "<command line>";

double number(const std::string& flag, const std::string& text, double min)
{
  try {
    std::size_t used = 0;
    const double v = std::stod(text, &used);
    if (used != text.size() || !std::isfinite(v) || v < min) throw std::invalid_argument(text);
    return v;
  } catch (const std::exception&) {
    throw InputError(kWhere, flag, 0, "needs a number >= " + std::to_string(min).substr(0, 3) + ", got '" + text + "'");
  }
}

std::uint64_t integer(const std::string& flag, const std::string& text, std::uint64_t min)
{
  try {
    std::size_t used = 0;
    if (text.empty() || text[0] == '-') throw std::invalid_argument(text);
    const unsigned long long v = std::stoull(text, &used);
    if (used != text.size() || v < min) throw std::invalid_argument(text);
    return v;
  } catch (const std::exception&) {
    throw InputError(kWhere, flag, 0, "needs an integer >= " + std::to_string(min) + ", got '" + text + "'");
  }
}

}  // namespace

TopicCommand TopicFlags::command(const std::string& ns) const
{
  TopicCommand c;
  const std::string& verb = positional.at(0);
  if (verb == "list") c.verb = TopicCommand::Verb::kList;
  else if (verb == "echo") c.verb = TopicCommand::Verb::kEcho;
  else if (verb == "hz") c.verb = TopicCommand::Verb::kHz;
  else if (verb == "info") c.verb = TopicCommand::Verb::kInfo;
  else if (verb == "contract")
    c.verb = TopicCommand::Verb::kContract;
  else
    throw InputError(kWhere, "COMMAND", 0, "unknown command '" + verb + "' (list, echo, hz, info, contract)");
  const bool wants_topic = c.verb != TopicCommand::Verb::kList && c.verb != TopicCommand::Verb::kContract;
  if (wants_topic && positional.size() < 2) throw InputError(kWhere, "TOPIC", 0, verb + " needs a TOPIC");
  if (!wants_topic && positional.size() > 1) throw InputError(kWhere, "TOPIC", 0, verb + " takes no TOPIC");
  if (wants_topic) {
    try {
      c.topic = names::resolve_topic_name(positional[1], ns, "topic");
    } catch (const names::NameError& e) {
      throw InputError(kWhere, "TOPIC", 0, "'" + positional[1] + "': " + e.what());
    }
  }
  // Any spelling (curvetrack_msgs/msg/Path, curvetrack_msgs::msg::Path): endpoints match by the DDS name.
  c.type_name = curvetrack_msgs::dds_type_name(type);
  c.csv = csv;
  if (!count.empty()) c.count = integer("--count", count, 1);
  if (once) {
    if (c.count > 1) throw InputError(kWhere, "--once", 0, "conflicts with --count " + count);
    c.count = 1;
  }
  if (!timeout.empty()) c.timeout = number("--timeout", timeout, 0.0);
  if (!spin_time.empty()) c.spin_time = number("--spin-time", spin_time, 0.0);
  if (!window.empty()) c.window = static_cast<std::size_t>(integer("--window", window, 1));
  if ((csv || once || !count.empty()) && c.verb != TopicCommand::Verb::kEcho)
    throw InputError(kWhere, csv ? "--csv" : once ? "--once" : "--count", 0, "applies to echo only");
  return c;
}

}  // namespace curvetrack::topic
