// curvetrack-topic's DDS side: a discovery Graph for list/info, a raw subscription (QoS matched
// to the topic's publishers) for echo/hz.
#pragma once

#include <iosfwd>

#include "dds/node.hpp"
#include "topic/topic_command.hpp"

namespace curvetrack::topic {

// Runs the command until it is done or dds::Shutdown; returns the exit code (0 ok, 1 nothing
// found / no message within the timeout).
int run_topic(dds::Node& node, const TopicCommand& command, std::ostream& out, std::ostream& err);

}  // namespace curvetrack::topic
