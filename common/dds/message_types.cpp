#include "dds/message_types.hpp"

#include "dds/endpoint.hpp"
#include "dds/message_pubsub_types.hpp"
#include "dds/type_support.hpp"

namespace curvetrack::dds {

#define CURVETRACK_TYPE_INFO(Type)                                                                                   \
  template <>                                                                                                        \
  TypeInfo type_info<curvetrack_msgs::msg::Type>()                                                                   \
  {                                                                                                                  \
    return TypeInfo{MessageTraits<curvetrack_msgs::msg::Type>::kTypeName,                                            \
                    &detail::make_type_support<curvetrack_msgs::msg::Type, curvetrack_msgs::msg::Type##PubSubType>}; \
  }

CURVETRACK_FOR_EACH_MESSAGE_TYPE(CURVETRACK_TYPE_INFO)

#undef CURVETRACK_TYPE_INFO

}  // namespace curvetrack::dds
