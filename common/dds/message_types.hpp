// Every topic type of the contract (idl/), with what the DDS layer needs to know about it:
// its generated PubSubType and its DDS type name.
#pragma once

#include "curvetrack_msgs/AirspeedPubSubTypes.h"
#include "curvetrack_msgs/ClockPubSubTypes.h"
#include "curvetrack_msgs/ControlCommandPubSubTypes.h"
#include "curvetrack_msgs/DiagnosticsPubSubTypes.h"
#include "curvetrack_msgs/EpisodeStartPubSubTypes.h"
#include "curvetrack_msgs/GnssPubSubTypes.h"
#include "curvetrack_msgs/ImuPubSubTypes.h"
#include "curvetrack_msgs/IrlSamplePubSubTypes.h"
#include "curvetrack_msgs/LearnerStatusPubSubTypes.h"
#include "curvetrack_msgs/MissionRequestPubSubTypes.h"
#include "curvetrack_msgs/PathPubSubTypes.h"
#include "curvetrack_msgs/PolicyPubSubTypes.h"
#include "curvetrack_msgs/SimCommandPubSubTypes.h"
#include "curvetrack_msgs/SimTruthPubSubTypes.h"
#include "curvetrack_msgs/TrackingStatusPubSubTypes.h"
#include "curvetrack_msgs/VehicleStatePubSubTypes.h"

namespace curvetrack::dds {

// Specialised below for each topic type; a type without one is not a topic of the contract.
// The one place where the contract's type names are set (spellings: curvetrack_msgs/type_names.hpp):
//   kTypeName  the DDS type name on the wire, rmw's convention: curvetrack_msgs::msg::dds_::Path_
//   kIdlName   the struct in idl/ and the C++ type (the MCAP omgidl schema name): curvetrack_msgs::msg::Path
//   kRosName   the ROS 2 interface (idl/ros2/curvetrack_msgs): curvetrack_msgs/msg/Path
//   kName      the type alone: Path
template <class Msg>
struct MessageTraits;

#define CURVETRACK_DDS_MESSAGE(Type)                                                   \
  template <>                                                                          \
  struct MessageTraits<curvetrack_msgs::msg::Type> {                                   \
    using PubSubType = curvetrack_msgs::msg::Type##PubSubType;                         \
    static constexpr const char* kTypeName = "curvetrack_msgs::msg::dds_::" #Type "_"; \
    static constexpr const char* kIdlName = "curvetrack_msgs::msg::" #Type;            \
    static constexpr const char* kRosName = "curvetrack_msgs/msg/" #Type;              \
    static constexpr const char* kName = #Type;                                        \
    static constexpr const char* kIdlFile = #Type ".idl";                              \
  };

CURVETRACK_DDS_MESSAGE(Airspeed)
CURVETRACK_DDS_MESSAGE(Clock)
CURVETRACK_DDS_MESSAGE(ControlCommand)
CURVETRACK_DDS_MESSAGE(Diagnostics)
CURVETRACK_DDS_MESSAGE(EpisodeStart)
CURVETRACK_DDS_MESSAGE(Gnss)
CURVETRACK_DDS_MESSAGE(Imu)
CURVETRACK_DDS_MESSAGE(IrlSample)
CURVETRACK_DDS_MESSAGE(LearnerStatus)
CURVETRACK_DDS_MESSAGE(MissionRequest)
CURVETRACK_DDS_MESSAGE(Path)
CURVETRACK_DDS_MESSAGE(Policy)
CURVETRACK_DDS_MESSAGE(SimCommand)
CURVETRACK_DDS_MESSAGE(SimTruth)
CURVETRACK_DDS_MESSAGE(TrackingStatus)
CURVETRACK_DDS_MESSAGE(VehicleState)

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
  fn(MessageTag<curvetrack_msgs::msg::Airspeed>{});
  fn(MessageTag<curvetrack_msgs::msg::Clock>{});
  fn(MessageTag<curvetrack_msgs::msg::ControlCommand>{});
  fn(MessageTag<curvetrack_msgs::msg::Diagnostics>{});
  fn(MessageTag<curvetrack_msgs::msg::EpisodeStart>{});
  fn(MessageTag<curvetrack_msgs::msg::Gnss>{});
  fn(MessageTag<curvetrack_msgs::msg::Imu>{});
  fn(MessageTag<curvetrack_msgs::msg::IrlSample>{});
  fn(MessageTag<curvetrack_msgs::msg::LearnerStatus>{});
  fn(MessageTag<curvetrack_msgs::msg::MissionRequest>{});
  fn(MessageTag<curvetrack_msgs::msg::Path>{});
  fn(MessageTag<curvetrack_msgs::msg::Policy>{});
  fn(MessageTag<curvetrack_msgs::msg::SimCommand>{});
  fn(MessageTag<curvetrack_msgs::msg::SimTruth>{});
  fn(MessageTag<curvetrack_msgs::msg::TrackingStatus>{});
  fn(MessageTag<curvetrack_msgs::msg::VehicleState>{});
}

}  // namespace curvetrack::dds
