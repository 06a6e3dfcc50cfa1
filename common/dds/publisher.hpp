// A typed publisher over one topic of the contract.
#pragma once

#include "dds/endpoint.hpp"
#include "dds/message_types.hpp"

namespace curvetrack::dds {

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
