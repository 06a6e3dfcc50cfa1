// A typed publisher over one topic of the contract.
#pragma once

#include "dds/endpoint.hpp"
#include "dds/message_types.hpp"

namespace curvetrack::dds {

template <class Msg>
eprosima::fastdds::dds::TypeSupport make_type_support()
{
  MessageTraits<Msg>::register_type_object();
  return eprosima::fastdds::dds::TypeSupport(new typename MessageTraits<Msg>::PubSubType());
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
