// The topic contract: every topic of the system, once — its name, its IDL type, its QoS and which
// services write and read it. Services create their endpoints from these entries
// (Node::create_publisher(topics::kState, topics::Service::kEstimator)), so a name, a type or a
// QoS cannot drift apart between writer and reader, and the recorder, curvetrack-topic, the docs'
// topic table (docs/design/services.md, "Topics"; checked by tests/common/dds/test_topics.cpp) and
// the DDS Security grants (deploy/security/permissions.txt, checked by the same test) follow it.
//
// Contract of an entry:
//   name     relative to the vehicle namespace ("state" -> "/uav1/state") or absolute ("/clock")
//   Msg      the IDL type (the template argument): a reader or writer of another type does not compile
//   qos      what the topic's readers request and what recordings note as its depth
//   flow     kLoopStream: a stream of the lockstep loop, whose writers offer reliable keep_all up to
//            a bound (QosPreset::stream_writer) so that a lagging recorder is repaired, never
//            overwritten; the sim's bound, which paces the loop, is below the other writers'
//   writers, readers  the services that create those endpoints (Node checks it); kTools: the
//            recorder, curvetrack-topic, tests and a user's tools
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "dds/message_types.hpp"
#include "dds/qos.hpp"

namespace curvetrack::dds::topics {

enum class Service : std::uint32_t {
  kPlanner = 1U << 0,
  kEstimator = 1U << 1,
  kController = 1U << 2,
  kSim = 1U << 3,
  kLearner = 1U << 4,
  kTools = 1U << 5,  // recorder, curvetrack-topic, tests, a user's tools
};
using Services = std::uint32_t;
constexpr Services operator|(Service a, Service b) { return static_cast<Services>(a) | static_cast<Services>(b); }
constexpr Services operator|(Services a, Service b) { return a | static_cast<Services>(b); }
constexpr Services only(Service s) { return static_cast<Services>(s); }
constexpr Services kFlightServices =
    Service::kPlanner | Service::kEstimator | Service::kController | Service::kSim | Service::kLearner;
// Every Service in the order of the enum.
std::vector<Service> all_services();
// "planner", "estimator", "controller", "sim", "learner", "tools".
const char* service_name(Service service);
// The inverse of service_name; nullopt for another name.
std::optional<Service> service_named(const std::string& name);
// "controller, sim" (the order of the enum).
std::string service_list(Services services);

enum class Flow : std::uint8_t { kMessages, kLoopStream };

// One entry, without its C++ type (for tables: the recorder, the docs, the permissions check).
struct TopicSpec {
  const char* name;
  const char* type;      // the IDL struct alone: "VehicleState"
  const char* dds_type;  // its DDS type name: "curvetrack_msgs::msg::dds_::VehicleState_"
  QosPreset qos;
  Flow flow;
  Services writers;
  Services readers;
  const char* note;  // when an endpoint exists only under a parameter, for the docs

  bool absolute() const { return name[0] == '/'; }
  bool written_by(Service s) const { return (writers & static_cast<Services>(s)) != 0; }
  bool read_by(Service s) const { return (readers & static_cast<Services>(s)) != 0; }
  // What a writer of this topic offers: qos, or for a loop stream reliable keep_all up to the
  // writer's bound (the sim's QosPreset::kSimStreamBound, others' kLoopStreamBound).
  QosPreset writer_qos(Service writer) const;
  // The topic's name under scope: an absolute name stays; "" leaves it relative (the node's
  // namespace resolves it); "/" -> "/state"; "/uav2" -> "/uav2/state".
  std::string scoped(const std::string& scope) const;
  // Whether a resolved name ("/uav1/state") is this topic in some namespace.
  bool matches(const std::string& resolved) const;
};

template <class Msg>
struct Topic : TopicSpec {
  using Message = Msg;
};

template <class Msg>
constexpr Topic<Msg> topic(const char* name, QosPreset qos, Flow flow, Services writers, Services readers,
                           const char* note = "")
{
  return Topic<Msg>{
      {name, MessageTraits<Msg>::kName, MessageTraits<Msg>::kTypeName, qos, flow, writers, readers, note}};
}

namespace msg = curvetrack_msgs::msg;
using S = Service;

// Latched: a late joiner (a service whose reader matched after step 0, a tool) learns the
// current time at once. Only services with use_sim_time read it.
inline constexpr auto kClock =
    topic<msg::Clock>("/clock", QosPreset::latched(), Flow::kMessages, only(S::kSim),
                      S::kEstimator | S::kController | S::kTools, "readers: with use_sim_time");
// Latched: the current mission for whoever joins later.
inline constexpr auto kPath =
    topic<msg::Path>("mission/path", QosPreset::latched(), Flow::kMessages, only(S::kPlanner),
                     S::kController | S::kLearner | S::kSim | S::kTools, "the sim reads it for Frenet resets");
inline constexpr auto kMissionRequest = topic<msg::MissionRequest>("mission/request", QosPreset::reliable(10),
                                                                   Flow::kMessages, only(S::kTools), only(S::kPlanner));
// Readers take the sensors best effort; the sim offers them reliable (QosPreset::sensor_writer:
// one transport with /clock, so a step's sensors arrive before its clock).
inline constexpr auto kGnss = topic<msg::Gnss>("sensors/gnss", QosPreset::sensor(), Flow::kLoopStream, only(S::kSim),
                                               S::kEstimator | S::kTools, "written with publish_sensors");
inline constexpr auto kImu = topic<msg::Imu>("sensors/imu", QosPreset::sensor(), Flow::kLoopStream, only(S::kSim),
                                             S::kEstimator | S::kTools, "written with publish_sensors");
inline constexpr auto kAirspeed =
    topic<msg::Airspeed>("sensors/airspeed", QosPreset::sensor(), Flow::kLoopStream, only(S::kSim),
                         S::kEstimator | S::kTools, "written with publish_sensors");
inline constexpr auto kSimTruth =
    topic<msg::SimTruth>("sim/truth", QosPreset::sensor(), Flow::kLoopStream, only(S::kSim), only(S::kTools));
// The lockstep hops are durable: discovery completes at different moments on the two sides, and
// a sample written in between still arrives.
inline constexpr auto kState =
    topic<msg::VehicleState>("state", QosPreset::reliable_durable(10), Flow::kLoopStream, S::kEstimator | S::kSim,
                             S::kController | S::kTools, "the sim writes it with publish_state (no estimator)");
inline constexpr auto kControlCommand = topic<msg::ControlCommand>(
    "control/command", QosPreset::reliable_durable(10), Flow::kLoopStream, only(S::kController), S::kSim | S::kTools);
// Best effort for the sim: its run summary must never pace the loop.
inline constexpr auto kTracking = topic<msg::TrackingStatus>("control/tracking", QosPreset::sensor(), Flow::kLoopStream,
                                                             only(S::kController), S::kSim | S::kTools);
// A deep history so a slow learner loses nothing.
inline constexpr auto kSamples = topic<msg::IrlSample>("learning/samples", QosPreset::samples(), Flow::kMessages,
                                                       only(S::kController), S::kLearner | S::kTools);
inline constexpr auto kPolicy = topic<msg::Policy>("learning/policy", QosPreset::latched(), Flow::kMessages,
                                                   only(S::kLearner), S::kController | S::kTools);
inline constexpr auto kLearnerStatus = topic<msg::LearnerStatus>("/learner/status", QosPreset::reliable(10),
                                                                 Flow::kMessages, only(S::kLearner), only(S::kTools));
inline constexpr auto kSimCommand = topic<msg::SimCommand>("sim/command", QosPreset::reliable(10), Flow::kMessages,
                                                           S::kLearner | S::kTools, only(S::kSim));
inline constexpr auto kEpisode = topic<msg::EpisodeStart>(
    "sim/episode", QosPreset::latched(), Flow::kMessages, only(S::kSim),
    S::kEstimator | S::kController | S::kLearner | S::kTools, "the estimator reads it with reset_on_episode");
// Every service, at 1 Hz; the learner's is /diagnostics (it has no vehicle namespace).
inline constexpr auto kDiagnostics = topic<msg::Diagnostics>("diagnostics", QosPreset::reliable(10), Flow::kMessages,
                                                             kFlightServices | S::kTools, only(S::kTools));

// Every entry, in the order of the docs' table.
inline constexpr const TopicSpec* kAll[] = {
    &kClock,          &kPath,     &kMissionRequest, &kGnss,   &kImu,           &kAirspeed,   &kSimTruth, &kState,
    &kControlCommand, &kTracking, &kSamples,        &kPolicy, &kLearnerStatus, &kSimCommand, &kEpisode,  &kDiagnostics};

// The entry a discovered topic is, in any namespace: by its resolved name ("/uav1/state") and its
// type (any spelling of curvetrack_msgs/type_names.hpp); nullptr for a topic the contract does
// not have (another name, or another type on one of its names).
const TopicSpec* find(const std::string& resolved, const std::string& type_name);

// The contract as the Markdown table of docs/design/services.md ("Topics"), one row per entry.
std::string markdown_table();

}  // namespace curvetrack::dds::topics
