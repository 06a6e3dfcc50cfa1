// A typed publisher over one topic of the contract.
#pragma once

#include "dds/endpoint.hpp"
#include "dds/message_types.hpp"

namespace curvetrack::dds {

// Our endpoints announce no type information (TypeObject, TypeIdentifier, TypeInformation):
// Fast DDS 2.9's crashes other Fast DDS 2.9 participants and Cyclone DDS refuses it. The type is
// known by its name; tools read its layout from the IDL (docs/design/services.md).
inline void announce_no_type_information(eprosima::fastdds::dds::TopicDataType& type)
{
  type.auto_fill_type_object(false);
  type.auto_fill_type_information(false);
}

template <class Msg>
eprosima::fastdds::dds::TypeSupport make_type_support()
{
  auto* type = new typename MessageTraits<Msg>::PubSubType();
  // fastddsgen names the type after the IDL struct; on the wire it has rmw's name.
  type->setName(MessageTraits<Msg>::kTypeName);
  announce_no_type_information(*type);
  return eprosima::fastdds::dds::TypeSupport(type);
}

template <class Msg>
TypeInfo type_info()
{
  return TypeInfo{MessageTraits<Msg>::kTypeName, &make_type_support<Msg>};
}

template <class Msg>
class Publisher : public WriterEndpoint {
 public:
  // Thread-safe. False if the middleware refused the sample (e.g. out of resources).
  bool publish(const Msg& msg) { return write_untyped(const_cast<Msg*>(&msg)); }

 private:
  friend class Node;
  Publisher(std::shared_ptr<NodeCore> core, std::string topic, const QosPreset& qos)
      : WriterEndpoint(std::move(core), std::move(topic), type_info<Msg>(), qos)
  {
  }
};

}  // namespace curvetrack::dds
