// Every topic type of the contract (idl/), with what the DDS layer needs to know about it:
// its DDS type names and (declared here, defined in message_types.cpp) its type support.
#pragma once

#include "curvetrack_msgs/Airspeed.h"
#include "curvetrack_msgs/Clock.h"
#include "curvetrack_msgs/ControlCommand.h"
#include "curvetrack_msgs/Diagnostics.h"
#include "curvetrack_msgs/EpisodeStart.h"
#include "curvetrack_msgs/Gnss.h"
#include "curvetrack_msgs/Imu.h"
#include "curvetrack_msgs/IrlSample.h"
#include "curvetrack_msgs/LearnerStatus.h"
#include "curvetrack_msgs/MissionRequest.h"
#include "curvetrack_msgs/Path.h"
#include "curvetrack_msgs/Policy.h"
#include "curvetrack_msgs/SimCommand.h"
#include "curvetrack_msgs/SimTruth.h"
#include "curvetrack_msgs/TrackingStatus.h"
#include "curvetrack_msgs/VehicleState.h"

// The contract's topic types, the one list of them (each X(Name) below stands for one).
#define CURVETRACK_FOR_EACH_MESSAGE_TYPE(X) \
  X(Airspeed)                               \
  X(Clock)                                  \
  X(ControlCommand)                         \
  X(Diagnostics)                            \
  X(EpisodeStart)                           \
  X(Gnss)                                   \
  X(Imu)                                    \
  X(IrlSample)                              \
  X(LearnerStatus)                          \
  X(MissionRequest)                         \
  X(Path)                                   \
  X(Policy)                                 \
  X(SimCommand)                             \
  X(SimTruth)                               \
  X(TrackingStatus)                         \
  X(VehicleState)

// Fast DDS' type support of each (generated), declared only: dds/message_pubsub_types.hpp defines them.
namespace curvetrack_msgs::msg {
#define CURVETRACK_DECLARE_PUBSUB_TYPE(Type) class Type##PubSubType;
CURVETRACK_FOR_EACH_MESSAGE_TYPE(CURVETRACK_DECLARE_PUBSUB_TYPE)
#undef CURVETRACK_DECLARE_PUBSUB_TYPE
}  // namespace curvetrack_msgs::msg

namespace curvetrack::dds {

// Specialised below for each topic type; a type without one is not a topic of the contract.
// The one place where the contract's type names are set (spellings: curvetrack_msgs/type_names.hpp):
//   kTypeName  the DDS type name on the wire, rmw's convention: curvetrack_msgs::msg::dds_::Path_
//   kIdlName   the struct in idl/ and the C++ type (the MCAP omgidl schema name): curvetrack_msgs::msg::Path
//   kRosName   the ROS 2 interface (idl/ros2/curvetrack_msgs): curvetrack_msgs/msg/Path
//   kName      the type alone: Path
template <class Msg>
struct MessageTraits;

// What an endpoint needs of its type (the name, and a factory of Fast DDS' type support object,
// defined in message_types.cpp: this header includes no Fast DDS header).
struct TypeInfo;
template <class Msg>
TypeInfo type_info();

// PubSubType: complete only where dds/message_pubsub_types.hpp is included (code that
// serialises or deserialises CDR itself).
#define CURVETRACK_DDS_MESSAGE(Type)                                                   \
  template <>                                                                          \
  TypeInfo type_info<curvetrack_msgs::msg::Type>();                                    \
  template <>                                                                          \
  struct MessageTraits<curvetrack_msgs::msg::Type> {                                   \
    using PubSubType = curvetrack_msgs::msg::Type##PubSubType;                         \
    static constexpr const char* kTypeName = "curvetrack_msgs::msg::dds_::" #Type "_"; \
    static constexpr const char* kIdlName = "curvetrack_msgs::msg::" #Type;            \
    static constexpr const char* kRosName = "curvetrack_msgs/msg/" #Type;              \
    static constexpr const char* kName = #Type;                                        \
    static constexpr const char* kIdlFile = #Type ".idl";                              \
  };

CURVETRACK_FOR_EACH_MESSAGE_TYPE(CURVETRACK_DDS_MESSAGE)

#undef CURVETRACK_DDS_MESSAGE

template <class Msg>
struct MessageTag {
  using type = Msg;
};

// Calls fn(MessageTag<Msg>{}) for every topic type — for tools that handle all of them
// (recorder, topic CLI, integration tests):
//   for_each_message_type([&](auto tag) { using Msg = typename decltype(tag)::type; ... });
template <class Fn>
void for_each_message_type(Fn&& fn)
{
#define CURVETRACK_CALL_WITH_TAG(Type) fn(MessageTag<curvetrack_msgs::msg::Type>{});
  CURVETRACK_FOR_EACH_MESSAGE_TYPE(CURVETRACK_CALL_WITH_TAG)
#undef CURVETRACK_CALL_WITH_TAG
}

}  // namespace curvetrack::dds
