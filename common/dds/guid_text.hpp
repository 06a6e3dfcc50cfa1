// GUIDs as text, one format for every part of this layer: the graph's endpoint and participant
// ids and an endpoint's matched participants compare equal as strings.
#pragma once

#include <fastdds/rtps/common/Guid.h>

#include <string>

namespace curvetrack::dds::detail {

// "01.0f.a3.4c.5d.6e.00.00.01.00.00.00": the 12 bytes of the prefix in hex.
std::string guid_prefix_text(const eprosima::fastrtps::rtps::GuidPrefix_t& prefix);
// "<prefix>|0.0.1.3": the prefix, then the entity id's four bytes in decimal.
std::string guid_text(const eprosima::fastrtps::rtps::GUID_t& guid);

}  // namespace curvetrack::dds::detail
