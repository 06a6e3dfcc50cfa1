// The generated type supports of every topic type, for code that serialises or deserialises CDR
// itself (raw endpoints, tools, tests); endpoints get theirs through type_info (message_types.hpp).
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

#include "dds/message_types.hpp"
