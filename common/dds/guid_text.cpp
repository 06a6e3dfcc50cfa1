#include "dds/guid_text.hpp"

#include <cstdio>

namespace curvetrack::dds::detail {

namespace rtps = eprosima::fastrtps::rtps;

std::string guid_prefix_text(const rtps::GuidPrefix_t& prefix)
{
  std::string out;
  char buf[4];
  for (std::size_t i = 0; i < rtps::GuidPrefix_t::size; ++i) {
    std::snprintf(buf, sizeof buf, "%02x", static_cast<unsigned>(prefix.value[i]));
    if (i) out += '.';
    out += buf;
  }
  return out;
}

std::string guid_text(const rtps::GUID_t& guid)
{
  std::string out = guid_prefix_text(guid.guidPrefix) + "|";
  for (std::size_t i = 0; i < rtps::EntityId_t::size; ++i) {
    if (i) out += '.';
    out += std::to_string(static_cast<unsigned>(guid.entityId.value[i]));
  }
  return out;
}

}  // namespace curvetrack::dds::detail
