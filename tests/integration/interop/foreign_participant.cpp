// curvetrack-foreign-participant: a stranger on the domain, written as a user's minimal Fast DDS
// 2.9 application would be: the plain Fast DDS API, one topic of its own type (fastddsgen
// -typeobject, so it announces a TypeObject, as such applications do), none of curvetrack's types.
// Its profile comes from FASTRTPS_DEFAULT_PROFILES_FILE (Fast DDS' own mechanism).
//
//   curvetrack-foreign-participant --seconds S [--domain N]
//
// Prints "discovered participant NAME" and "discovered writer TOPIC [TYPE]" / "discovered reader
// ..." for every remote entity, a "greetings N" line when it has read its own samples, and
// "survived" after S seconds; exits 0 then. The domain defaults to ROS_DOMAIN_ID. A Fast DDS 2.9
// participant that cannot digest what a peer announces ends in SIGSEGV instead.
#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/domain/DomainParticipantListener.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>

#include <chrono>
#include <cstdlib>
#include <iostream>
#include <mutex>
#include <string>
#include <thread>

#include "foreign/GreetingPubSubTypes.h"
#include "foreign/GreetingTypeObject.h"

using namespace eprosima::fastdds::dds;

namespace {

std::mutex out_mutex;
void say(const std::string& line)
{
  std::lock_guard<std::mutex> lock(out_mutex);
  std::cout << line << std::endl;
}

class Listener : public DomainParticipantListener {
 public:
  void on_participant_discovery(DomainParticipant*, eprosima::fastrtps::rtps::ParticipantDiscoveryInfo&& info) override
  {
    using Status = eprosima::fastrtps::rtps::ParticipantDiscoveryInfo;
    if (info.status == Status::DISCOVERED_PARTICIPANT)
      say("discovered participant " + std::string(info.info.m_participantName.c_str()));
    else if (info.status == Status::REMOVED_PARTICIPANT || info.status == Status::DROPPED_PARTICIPANT)
      say("lost participant " + std::string(info.info.m_participantName.c_str()));
  }
  void on_publisher_discovery(DomainParticipant*, eprosima::fastrtps::rtps::WriterDiscoveryInfo&& info) override
  {
    if (info.status == eprosima::fastrtps::rtps::WriterDiscoveryInfo::DISCOVERED_WRITER)
      say("discovered writer " + std::string(info.info.topicName().c_str()) + " [" + info.info.typeName().c_str() +
          "]");
  }
  void on_subscriber_discovery(DomainParticipant*, eprosima::fastrtps::rtps::ReaderDiscoveryInfo&& info) override
  {
    if (info.status == eprosima::fastrtps::rtps::ReaderDiscoveryInfo::DISCOVERED_READER)
      say("discovered reader " + std::string(info.info.topicName().c_str()) + " [" + info.info.typeName().c_str() +
          "]");
  }
};

[[noreturn]] void usage(const std::string& why)
{
  std::cerr << "curvetrack-foreign-participant: " << why
            << "\nusage: curvetrack-foreign-participant --seconds S [--domain N]\n";
  std::exit(2);
}

}  // namespace

int main(int argc, char** argv)
{
  int seconds = -1;
  int domain = -1;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (i + 1 >= argc) usage(a + " needs a value");
    if (a == "--seconds")
      seconds = std::atoi(argv[++i]);
    else if (a == "--domain")
      domain = std::atoi(argv[++i]);
    else
      usage("unknown option '" + a + "'");
  }
  if (seconds <= 0) usage("--seconds needs a positive number");
  if (domain < 0) domain = std::getenv("ROS_DOMAIN_ID") ? std::atoi(std::getenv("ROS_DOMAIN_ID")) : 0;

  registerGreetingTypes();  // its TypeObject: announced with its endpoints
  auto* factory = DomainParticipantFactory::get_instance();
  Listener listener;
  DomainParticipantQos qos = factory->get_default_participant_qos();
  qos.name("foreign_participant");
  DomainParticipant* participant = factory->create_participant(domain, qos, &listener);
  if (!participant) {
    std::cerr << "curvetrack-foreign-participant: cannot create a participant\n";
    return 1;
  }
  TypeSupport type(new foreign::GreetingPubSubType());
  type.register_type(participant);
  Topic* topic = participant->create_topic("rt/foreign/greeting", type.get_type_name(), TOPIC_QOS_DEFAULT);
  DataWriter* writer =
      participant->create_publisher(PUBLISHER_QOS_DEFAULT)->create_datawriter(topic, DATAWRITER_QOS_DEFAULT);
  DataReader* reader =
      participant->create_subscriber(SUBSCRIBER_QOS_DEFAULT)->create_datareader(topic, DATAREADER_QOS_DEFAULT);
  if (!topic || !writer || !reader) {
    std::cerr << "curvetrack-foreign-participant: cannot create its topic, writer or reader\n";
    return 1;
  }
  say("started on domain " + std::to_string(domain));
  const auto end = std::chrono::steady_clock::now() + std::chrono::seconds(seconds);
  foreign::Greeting greeting;
  greeting.text("hello from a stranger");
  unsigned long read = 0;
  while (std::chrono::steady_clock::now() < end) {
    greeting.count(greeting.count() + 1);
    writer->write(&greeting);
    foreign::Greeting in;
    SampleInfo info;
    while (reader->take_next_sample(&in, &info) == ReturnCode_t::RETCODE_OK)
      if (info.valid_data) ++read;
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  say("greetings " + std::to_string(read));
  participant->delete_contained_entities();
  factory->delete_participant(participant);
  say("survived");
  return 0;
}
