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

CURVETRACK_TYPE_INFO(Airspeed)
CURVETRACK_TYPE_INFO(Clock)
CURVETRACK_TYPE_INFO(ControlCommand)
CURVETRACK_TYPE_INFO(Diagnostics)
CURVETRACK_TYPE_INFO(EpisodeStart)
CURVETRACK_TYPE_INFO(Gnss)
CURVETRACK_TYPE_INFO(Imu)
CURVETRACK_TYPE_INFO(IrlSample)
CURVETRACK_TYPE_INFO(LearnerStatus)
CURVETRACK_TYPE_INFO(MissionRequest)
CURVETRACK_TYPE_INFO(Path)
CURVETRACK_TYPE_INFO(Policy)
CURVETRACK_TYPE_INFO(SimCommand)
CURVETRACK_TYPE_INFO(SimTruth)
CURVETRACK_TYPE_INFO(TrackingStatus)
CURVETRACK_TYPE_INFO(VehicleState)

#undef CURVETRACK_TYPE_INFO

}  // namespace curvetrack::dds
