// The topic contract (common/dds/topics.hpp): the table's own properties, the QoS each entry gives
// its writers and readers, how discovered topics are found in it, and the two documents that
// repeat it — the docs' topic table and the DDS Security grants — which must follow it.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <tuple>

#include "dds/node.hpp"
#include "dds/topics.hpp"
#include "names/names.hpp"
#include "support/process.hpp"

namespace curvetrack::dds::topics {
namespace {

const std::string kRepo = CURVETRACK_SOURCE_DIR;

std::string read_file(const std::string& path)
{
  std::ifstream in(path);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// "/clock" -> "clock", "state" -> "state": an entry's name without namespace.
std::string bare(const std::string& name) { return name[0] == '/' ? name.substr(1) : name; }

TEST(TopicContract, NamesAreUniqueAndValid)
{
  std::set<std::string> names;
  for (const TopicSpec* t : kAll) {
    EXPECT_TRUE(names.insert(bare(t->name)).second) << t->name << " twice";
    for (const std::string ns : {"/", "/uav1", "/fleet/uav12"})
      EXPECT_NO_THROW(names::validate_topic_name(t->scoped(ns))) << t->name << " in " << ns;
  }
}

TEST(TopicContract, EveryTopicTypeOfTheIdlIsUsedAndEveryEntryHasAWriterAndAReader)
{
  std::set<std::string> table_types;
  for (const TopicSpec* t : kAll) {
    table_types.insert(t->type);
    EXPECT_NE(t->writers, 0U) << t->name << " has no writer";
    EXPECT_NE(t->readers, 0U) << t->name << " has no reader";
    EXPECT_EQ(t->writers & ~(kFlightServices | Service::kTools), 0U) << t->name;
    EXPECT_EQ(t->readers & ~(kFlightServices | Service::kTools), 0U) << t->name;
  }
  std::set<std::string> message_types;
  for_each_message_type([&](auto tag) { message_types.insert(MessageTraits<typename decltype(tag)::type>::kName); });
  EXPECT_EQ(table_types, message_types);
  // Every file of idl/ is a topic type of the table, or a type the others include.
  std::set<std::string> included;
  for (const auto& f : std::filesystem::directory_iterator(kRepo + "/idl")) {
    if (f.path().extension() != ".idl") continue;
    const std::string type = f.path().stem().string();
    if (table_types.count(type)) continue;
    included.insert(type);
  }
  EXPECT_EQ(included, (std::set<std::string>{"Header", "Time"}));
  bool header_used = false, time_used = false;
  for (const auto& f : std::filesystem::directory_iterator(kRepo + "/idl")) {
    const std::string text = read_file(f.path().string());
    header_used = header_used || text.find("#include \"Header.idl\"") != std::string::npos;
    time_used = time_used || text.find("#include \"Time.idl\"") != std::string::npos;
  }
  EXPECT_TRUE(header_used && time_used);
}

// Each topic type's IDL file names its topic on its first line ("// /NS/state — ...").
TEST(TopicContract, EveryIdlFileNamesItsTopic)
{
  for (const TopicSpec* t : kAll) {
    const std::string text = read_file(kRepo + "/idl/" + t->type + ".idl");
    const std::string first = text.substr(0, text.find('\n'));
    const std::string expected = std::string("// ") + (t->absolute() ? "" : "/NS/") + t->name + " ";
    EXPECT_EQ(first.rfind(expected, 0), 0U)
        << "idl/" << t->type << ".idl: " << first << "\n(expected '" << expected << "...')";
  }
}

// DDS' request-offered rule: a writer offers at least what the topic's readers request.
TEST(TopicContract, EveryWriterMatchesTheReaders)
{
  for (const TopicSpec* t : kAll)
    for (const Service s : all_services()) {
      if (!t->written_by(s)) continue;
      const QosPreset w = t->writer_qos(s);
      EXPECT_TRUE(w.reliability == QosPreset::Reliability::kReliable || t->qos.reliability == w.reliability)
          << t->name << " " << service_name(s);
      EXPECT_TRUE(w.durability == QosPreset::Durability::kTransientLocal || t->qos.durability == w.durability)
          << t->name << " " << service_name(s);
    }
}

TEST(TopicContract, TheLoopStreamsKeepAllUpToTheirWritersBound)
{
  EXPECT_EQ(kState.writer_qos(Service::kEstimator), QosPreset::durable_stream_writer());
  EXPECT_EQ(kState.writer_qos(Service::kSim), QosPreset::durable_stream_writer(QosPreset::kSimStreamBound));
  EXPECT_EQ(kState.qos, QosPreset::reliable_durable(10));
  EXPECT_EQ(kControlCommand.writer_qos(Service::kController), QosPreset::durable_stream_writer());
  EXPECT_EQ(kTracking.writer_qos(Service::kController), QosPreset::stream_writer(QosPreset::kLoopStreamBound));
  EXPECT_EQ(kTracking.qos, QosPreset::sensor());
  EXPECT_EQ(kImu.writer_qos(Service::kSim), QosPreset::stream_writer());
  EXPECT_EQ(kSimTruth.writer_qos(Service::kSim), QosPreset::stream_writer());
  EXPECT_EQ(kPath.writer_qos(Service::kPlanner), QosPreset::latched());
  EXPECT_EQ(kSamples.writer_qos(Service::kController), QosPreset::samples());
}

TEST(TopicContract, ScopedNames)
{
  EXPECT_EQ(kState.scoped(""), "state");
  EXPECT_EQ(kState.scoped("/"), "/state");
  EXPECT_EQ(kState.scoped("/uav2"), "/uav2/state");
  EXPECT_EQ(kClock.scoped("/uav2"), "/clock");
  EXPECT_EQ(kLearnerStatus.scoped(""), "/learner/status");
}

TEST(TopicContract, FindsDiscoveredTopicsByNameAndType)
{
  EXPECT_EQ(find("/uav1/state", "curvetrack_msgs::msg::dds_::VehicleState_"), &kState);
  EXPECT_EQ(find("/state", "curvetrack_msgs/msg/VehicleState"), &kState);
  EXPECT_EQ(find("/a/b/control/command", "curvetrack_msgs::msg::ControlCommand"), &kControlCommand);
  EXPECT_EQ(find("/clock", "curvetrack_msgs::msg::dds_::Clock_"), &kClock);
  EXPECT_EQ(find("/uav1/diagnostics", "curvetrack_msgs::msg::dds_::Diagnostics_"), &kDiagnostics);
  EXPECT_EQ(find("/diagnostics", "curvetrack_msgs::msg::dds_::Diagnostics_"), &kDiagnostics);
  // Another type on a name of the contract, a name that only ends alike, an absolute name elsewhere.
  EXPECT_EQ(find("/uav1/state", "curvetrack_msgs::msg::dds_::Path_"), nullptr);
  EXPECT_EQ(find("/uav1/mystate", "curvetrack_msgs::msg::dds_::VehicleState_"), nullptr);
  EXPECT_EQ(find("/uav1/clock", "curvetrack_msgs::msg::dds_::Clock_"), nullptr);
  EXPECT_EQ(find("/uav1/state", "std_msgs::msg::dds_::String_"), nullptr);
}

TEST(TopicContract, ServiceNames)
{
  for (const Service s : all_services()) EXPECT_EQ(service_named(service_name(s)), s);
  EXPECT_EQ(service_named("recorder"), std::nullopt);
  EXPECT_EQ(service_list(Service::kController | Service::kSim), "controller, sim");
}

// The docs' table is the code's (printed by `curvetrack-topic contract`): changing one without
// the other fails here.
TEST(TopicContract, TheDocsTableIsTheContract)
{
  const std::string docs = read_file(kRepo + "/docs/design/services.md");
  ASSERT_FALSE(docs.empty());
  const std::string table = markdown_table();
  EXPECT_NE(docs.find(table), std::string::npos)
      << "docs/design/services.md (\"Topics\") does not hold the contract's table; replace it with the output of "
         "`curvetrack-topic contract`:\n"
      << table;
  // Exactly once, and no other row of a topic table next to it.
  const auto at = docs.find(table);
  if (at != std::string::npos) {
    EXPECT_EQ(docs.find(table, at + 1), std::string::npos);
    const std::string after = docs.substr(at + table.size(), 2);
    EXPECT_NE(after.substr(0, 1), "|") << "a row after the contract's table in docs/design/services.md";
  }
}

// deploy/security/permissions.txt grants each flight service exactly the endpoints the contract
// gives it (the read-only tools' wildcards aside); tests/integration/security checks the grants
// against the endpoints of a running flight too.
TEST(TopicContract, ThePermissionsTableIsTheContract)
{
  using Grant = std::tuple<std::string, bool, std::string>;  // (service, publish, bare topic)
  std::set<Grant> granted;
  std::ifstream in(kRepo + "/deploy/security/permissions.txt");
  ASSERT_TRUE(in) << "deploy/security/permissions.txt";
  int n = 0;
  for (std::string line; std::getline(in, line);) {
    ++n;
    std::istringstream words(line);
    std::string enclave, allow, topic;
    if (!(words >> enclave) || enclave.front() == '#') continue;
    words >> allow >> topic;
    ASSERT_TRUE(allow == "publish" || allow == "subscribe") << "permissions.txt:" << n;
    const std::string service = enclave.substr(enclave.rfind('/') + 1);
    if (topic == "/*") {
      EXPECT_TRUE(service == "recorder" || service == "topic") << "permissions.txt:" << n << ": " << enclave;
      EXPECT_EQ(allow, "subscribe") << "permissions.txt:" << n;
      continue;
    }
    ASSERT_TRUE(service_named(service).has_value()) << "permissions.txt:" << n << ": " << enclave;
    if (topic.rfind("NS/", 0) == 0) topic.erase(0, 3);
    if (topic.rfind('/', 0) == 0) topic.erase(0, 1);
    EXPECT_TRUE(granted.emplace(service, allow == "publish", topic).second) << "permissions.txt:" << n << " twice";
  }
  std::set<Grant> contract;
  for (const TopicSpec* t : kAll)
    for (const Service s : all_services()) {
      if (s == Service::kTools) continue;
      if (t->written_by(s)) contract.emplace(service_name(s), true, bare(t->name));
      if (t->read_by(s)) contract.emplace(service_name(s), false, bare(t->name));
    }
  for (const auto& [service, publish, topic] : contract)
    EXPECT_TRUE(granted.count({service, publish, topic}))
        << "deploy/security/permissions.txt does not let " << service << (publish ? " publish " : " subscribe to ")
        << topic << " (common/dds/topics.hpp)";
  for (const auto& [service, publish, topic] : granted)
    EXPECT_TRUE(contract.count({service, publish, topic}))
        << "deploy/security/permissions.txt lets " << service << (publish ? " publish " : " subscribe to ") << topic
        << ", which the contract (common/dds/topics.hpp) does not give it";
}

// A service cannot create an endpoint the contract does not give it.
TEST(TopicContract, NodeRefusesAnEndpointOutsideTheContract)
{
  NodeOptions o;
  o.name = "planner";
  o.ns = "/uav1";
  o.domain_id = test::test_domain_id();
  Node node(o);
  EXPECT_THROW(node.create_publisher(kControlCommand, Service::kPlanner), std::logic_error);
  EXPECT_THROW(node.create_subscription(kState, Service::kPlanner, [](const auto&, const MessageInfo&) {}),
               std::logic_error);
  auto path = node.create_publisher(kPath, Service::kPlanner);
  EXPECT_EQ(path->topic_name(), "/uav1/mission/path");
  EXPECT_EQ(path->qos(), QosPreset::latched());
}

}  // namespace
}  // namespace curvetrack::dds::topics
