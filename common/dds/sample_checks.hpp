// A service's checks of the fields of a received sample: a sample that fails one is dropped and
// counted as a rejection of its topic (Node::reject_sample), never applied and never thrown on
// the middleware's thread.
#pragma once

#include <string>

#include "dds/node.hpp"
#include "time/time_point.hpp"

namespace curvetrack::dds {

// True if stamp (a builtin_interfaces::msg::Time field, named by field, e.g. "header.stamp") is a
// usable time (time::stamp_problem); otherwise counts the sample as rejected on topic and
// returns false.
template <class IdlTime>
bool accept_stamp(const Node& node, const std::string& topic, const std::string& field, const IdlTime& stamp)
{
  const std::string why = time::idl_stamp_problem(stamp);
  if (why.empty()) return true;
  node.reject_sample(topic, field, why);
  return false;
}

}  // namespace curvetrack::dds
