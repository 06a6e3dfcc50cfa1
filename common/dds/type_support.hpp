// Fast DDS' type support objects of this layer's endpoints (message_types.cpp, raw_endpoint.cpp).
#pragma once

#include <fastdds/dds/topic/TopicDataType.hpp>

#include "dds/message_types.hpp"

namespace curvetrack::dds::detail {

// Our endpoints announce no type information (TypeObject, TypeIdentifier, TypeInformation):
// Fast DDS 2.9's crashes other Fast DDS 2.9 participants and Cyclone DDS refuses it. The type is
// known by its name; tools read its layout from the IDL (docs/design/services.md).
inline void announce_no_type_information(eprosima::fastdds::dds::TopicDataType& type)
{
  type.auto_fill_type_object(false);
  type.auto_fill_type_information(false);
}

// A new type support object of Msg, named as on the wire (fastddsgen names the type after the IDL
// struct; on the wire it has rmw's name).
template <class Msg, class PubSubType>
eprosima::fastdds::dds::TopicDataType* make_type_support()
{
  auto* type = new PubSubType();
  type->setName(MessageTraits<Msg>::kTypeName);
  announce_no_type_information(*type);
  return type;
}

}  // namespace curvetrack::dds::detail
