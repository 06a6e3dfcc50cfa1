// Issue 12 point 4: DDS Security (Fast DDS' built-in PKI-DH, Access-Permissions, AES-GCM-GMAC)
// with a keystore of deploy/security/make-keystore.sh, over real processes:
//  - a secure lockstep flight (curvetrack-launch --security) is the plain flight, sample for sample;
//  - during it, a participant without credentials reads no /uav1/state and gets no policy to the
//    controller, while an authenticated reader does read the state;
//  - a valid identity without write permission for control/command cannot write it;
//  - a tampered permissions file (and other bad keystores) stops a service with exit 2 and an
//    error naming the file;
//  - the permissions table (deploy/security/permissions.txt) is the endpoints the services create.
// Skipped where openssl is missing.
#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <set>
#include <sstream>
#include <tuple>

#include "dds/graph.hpp"
#include "dds/node.hpp"
#include "mcap/indexed_reader.hpp"
#include "support/process.hpp"

using curvetrack::test::bin;
using curvetrack::test::ChildProcess;
using namespace std::chrono_literals;

namespace {

const std::string kRepo = CURVETRACK_SOURCE_DIR;
const std::string kLauncher = kRepo + "/deploy/launch/curvetrack-launch";
const std::string kMakeKeystore = kRepo + "/deploy/security/make-keystore.sh";

std::unique_ptr<ChildProcess> start(std::vector<std::string> args)
{
  return std::make_unique<ChildProcess>(std::move(args),
                                        std::map<std::string, std::string>{{"CURVETRACK_BIN_DIR", CURVETRACK_BIN_DIR}});
}

std::string missing_executable(const std::vector<std::string>& names)
{
  for (const auto& n : names)
    if (::access(bin(n).c_str(), X_OK) != 0) return n + " is not built";
  return "";
}

std::string read_file(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  std::ostringstream out;
  out << in.rdbuf();
  return out.str();
}

std::map<std::string, std::vector<std::vector<std::uint8_t>>> payloads(const std::string& file)
{
  std::map<std::string, std::vector<std::vector<std::uint8_t>>> out;
  curvetrack::mcap::IndexedReader reader(file);
  reader.for_each_message(
      [&](const curvetrack::mcap::Message& m, const curvetrack::mcap::Channel& c) { out[c.topic].push_back(m.data); });
  return out;
}

std::string hex(const std::vector<std::vector<std::uint8_t>>& samples, std::size_t i)
{
  if (i >= samples.size()) return "(none)";
  std::string out = std::to_string(samples[i].size()) + " bytes:";
  char byte[4];
  for (std::size_t k = 0; k < samples[i].size() && k < 64; ++k) {
    std::snprintf(byte, sizeof byte, " %02x", samples[i][k]);
    out += byte;
  }
  return out;
}

// The same CDR sample: byte for byte, but for the 0-3 zero bytes that pad a plain sample to a
// multiple of 4 (the secure flight's samples arrive without them: Fast DDS' crypto plugin hands the
// reader the serialized length, the plain path the padded one).
bool same_sample(const std::vector<std::uint8_t>& x, const std::vector<std::uint8_t>& y)
{
  const auto& shorter = x.size() <= y.size() ? x : y;
  const auto& longer = x.size() <= y.size() ? y : x;
  if (longer.size() - shorter.size() > 3 || !std::equal(shorter.begin(), shorter.end(), longer.begin())) return false;
  return std::all_of(longer.begin() + static_cast<std::ptrdiff_t>(shorter.size()), longer.end(),
                     [](std::uint8_t b) { return b == 0; });
}

// The topics among `topics` of which the recorder had no matched writer when the sim started
// (the launcher's output: "[recorder] matched T publishers N" before "curvetrack-sim: running").
std::string recorder_unmatched_at_start(const std::string& output, const std::vector<std::string>& topics)
{
  const std::string before = output.substr(0, output.find("curvetrack-sim: running"));
  std::string late;
  for (const std::string& topic : topics)
    if (before.find("[recorder] matched " + topic + " publishers") == std::string::npos) late += " " + topic;
  return late;
}

// One keystore for the whole test program (made once: key generation is the slow part).
class Security : public ::testing::Test {
 protected:
  static void SetUpTestSuite()
  {
    if (std::system("command -v openssl >/dev/null 2>&1") != 0) {
      skip_ = "needs openssl (deploy/security/make-keystore.sh makes the keys with it)";
      return;
    }
    dir_ = new std::string(curvetrack::test::make_temp_dir("security"));
    keystore_ = new std::string(*dir_ + "/keystore");
    ChildProcess make({kMakeKeystore, *keystore_});
    const auto rc = make.wait_for_exit(120s);
    if (rc != std::optional<int>(0)) made_ = "make-keystore.sh failed: " + make.describe();
  }
  static void TearDownTestSuite()
  {
    if (dir_) std::filesystem::remove_all(*dir_);
    delete dir_;
    delete keystore_;
    dir_ = keystore_ = nullptr;
  }
  void SetUp() override
  {
    if (!skip_.empty()) GTEST_SKIP() << skip_;
    ASSERT_TRUE(made_.empty()) << made_;
  }
  static const std::string& keystore() { return *keystore_; }
  static const std::string& dir() { return *dir_; }

  // A copy of the keystore to spoil.
  static std::string copy_keystore(const std::string& name)
  {
    std::string copy = dir() + "/" + name;
    std::filesystem::remove_all(copy);
    std::filesystem::copy(keystore(), copy, std::filesystem::copy_options::recursive);
    return copy;
  }

  static inline std::string skip_;
  static inline std::string made_;
  static inline std::string* dir_ = nullptr;
  static inline std::string* keystore_ = nullptr;
};

}  // namespace

TEST_F(Security, TheKeystoreHasOneSignedIdentityPerServiceAndLeastPrivilege)
{
  for (const char* enclave :
       {"uav1/planner", "uav1/estimator", "uav1/controller", "uav1/sim", "learner", "recorder", "topic"})
    for (const char* file : {"cert.pem", "key.pem", "permissions.xml", "permissions.p7s"})
      EXPECT_TRUE(std::filesystem::is_regular_file(keystore() + "/enclaves/" + enclave + "/" + file))
          << enclave << "/" << file;
  // Signed as S/MIME by the permissions CA: openssl itself accepts the signature.
  const std::string verify = "openssl smime -verify -in " + keystore() +
                             "/enclaves/uav1/controller/permissions.p7s -CAfile " + keystore() +
                             "/public/permissions_ca.cert.pem -out /dev/null 2>/dev/null";
  EXPECT_EQ(std::system(verify.c_str()), 0);
  const std::string controller = read_file(keystore() + "/enclaves/uav1/controller/permissions.xml");
  const std::string publish = controller.substr(0, controller.find("<subscribe>"));
  EXPECT_NE(publish.find("<topic>rt/uav1/control/command</topic>"), std::string::npos) << controller;
  EXPECT_EQ(publish.find("rt/uav1/state"), std::string::npos) << "the controller may not publish the state";
  EXPECT_NE(controller.find("<subject_name>CN=/uav1/controller</subject_name>"), std::string::npos);
  const std::string planner = read_file(keystore() + "/enclaves/uav1/planner/permissions.xml");
  EXPECT_EQ(planner.find("control/command"), std::string::npos) << planner;
  const std::string governance = read_file(keystore() + "/public/governance.xml");
  EXPECT_NE(governance.find("<allow_unauthenticated_participants>false</allow_unauthenticated_participants>"),
            std::string::npos);
  EXPECT_NE(governance.find("<data_protection_kind>ENCRYPT</data_protection_kind>"), std::string::npos);

  // A keystore is made once: the script refuses to overwrite one (exit 2, naming it).
  ChildProcess again({kMakeKeystore, keystore()});
  EXPECT_EQ(again.wait_for_exit(30s), std::optional<int>(2)) << again.describe();
  EXPECT_NE(again.errors().find(keystore()), std::string::npos) << again.describe();
}

// The secure flight against the plain one, with a stranger (no credentials) on the domain all along.
TEST_F(Security, SecureLockstepFlightIsThePlainFlightAndStrangersGetNothing)
{
  if (const auto why =
          missing_executable({"curvetrack-planner", "curvetrack-estimator", "curvetrack-controller", "curvetrack-sim",
                              "curvetrack-recorder", "curvetrack-topic", "curvetrack-dds-probe"});
      !why.empty())
    GTEST_SKIP() << why;
  const std::string flight = kRepo + "/deploy/launch/fly_fixed_wing.yaml";
  // A reader of /uav1/state that does not wait for discovery: any state it gets is a MISMATCH
  // line. On the plain domain it reads the flight's states.
  const auto state_reader = [] {
    return start({bin("curvetrack-dds-probe"), "listen", "--types", "VehicleState", "--topic", "state", "--ns", "/uav1",
                  "--qos", "durable", "--timeout-ms", "600000"});
  };
  auto plain_reader = state_reader();
  ASSERT_TRUE(plain_reader->wait_for_output("listening", 30s)) << plain_reader->describe();
  auto plain = start({kLauncher, flight, "duration:=10", "record:=" + dir() + "/plain.mcap"});
  ASSERT_EQ(plain->wait_for_exit(180s), std::optional<int>(0)) << plain->describe();
  EXPECT_EQ(plain_reader->wait_for_exit(60s), std::optional<int>(1)) << plain_reader->describe();
  EXPECT_NE(plain_reader->output().find("MISMATCH VehicleState"), std::string::npos) << plain_reader->describe();

  // Strangers without credentials: two readers of /uav1/state (the probe's, and curvetrack-topic's
  // with the type given, as discovery tells it nothing) and a writer of a latched policy for the
  // controller. And an authenticated reader.
  auto stranger_reader = state_reader();
  ASSERT_TRUE(stranger_reader->wait_for_output("listening", 30s)) << stranger_reader->describe();
  auto stranger_echo =
      start({bin("curvetrack-topic"), "echo", "/uav1/state", "--type", "curvetrack_msgs/msg/VehicleState"});
  auto stranger_policy = start({bin("curvetrack-dds-probe"), "talk", "--types", "Policy", "--topic", "learning/policy",
                                "--ns", "/uav1", "--qos", "latched", "--stay"});
  auto operator_echo =
      start({bin("curvetrack-topic"), "echo", "/uav1/state", "--count", "1", "--security", keystore()});
  ASSERT_TRUE(stranger_policy->wait_for_output("published Policy", 30s)) << stranger_policy->describe();

  // Fast DDS 2.9.1 can leave one pair of secure participants unmatched for seconds (a handshake
  // or crypto token exchange that lags; seen about once in 12 runs with the strangers about): the
  // sim sees the recorder's readers but cannot see whether they matched the other writers. A
  // flight that started with a loop topic unmatched at the recorder is flown once more.
  const std::vector<std::string> durable_topics{"/uav1/state", "/uav1/control/command", "/uav1/mission/path"};
  std::unique_ptr<ChildProcess> secure;
  for (int attempt = 1;; ++attempt) {
    secure = start({kLauncher, "--security", keystore(), flight, "duration:=10", "record:=" + dir() + "/secure.mcap"});
    ASSERT_EQ(secure->wait_for_exit(240s), std::optional<int>(0)) << secure->describe();
    const std::string late = recorder_unmatched_at_start(
        secure->output(), {"/uav1/sim/truth", "/uav1/state", "/uav1/control/command", "/uav1/mission/path"});
    const auto plain_recorded = payloads(dir() + "/plain.mcap"), secure_recorded = payloads(dir() + "/secure.mcap");
    const bool complete = std::all_of(durable_topics.begin(), durable_topics.end(), [&](const std::string& t) {
      return secure_recorded.count(t) && plain_recorded.count(t) &&
             secure_recorded.at(t).size() == plain_recorded.at(t).size();
    });
    if (complete || late.empty() || attempt == 2) break;
    std::cout << "[ note ] the recorder had not matched" << late
              << " when the secure flight started, and its recording is short: flown again\n";
  }
  EXPECT_NE(secure->output().find("--security " + keystore()), std::string::npos) << secure->output();

  // The authenticated reader got a state during the flight; the stranger, started before it, none.
  ASSERT_EQ(operator_echo->wait_for_exit(60s), std::optional<int>(0)) << operator_echo->describe();
  EXPECT_NE(operator_echo->output().find("header:"), std::string::npos) << operator_echo->describe();
  ASSERT_TRUE(stranger_reader->running()) << stranger_reader->describe();
  EXPECT_EQ(stranger_reader->output().find("VehicleState"), std::string::npos)
      << "a participant without credentials read /uav1/state:\n"
      << stranger_reader->describe();
  ASSERT_TRUE(stranger_echo->running()) << stranger_echo->describe();
  stranger_echo->signal(SIGINT);
  stranger_echo->wait_for_exit(10s);
  EXPECT_EQ(stranger_echo->output().find("header:"), std::string::npos)
      << "a participant without credentials read /uav1/state:\n"
      << stranger_echo->describe();
  // The controller never heard of the stranger's policy (it logs every policy it is offered).
  for (const std::string& out : {secure->output(), secure->errors()})
    EXPECT_EQ(out.find("learning/policy rejected"), std::string::npos) << out;
  const auto policy_lines = [](const std::string& out) {
    std::string lines;
    std::istringstream in(out);
    for (std::string line; std::getline(in, line);)
      if (line.find("[controller]") != std::string::npos && line.find("policy") != std::string::npos)
        lines += line + "\n";
    return lines;
  };
  EXPECT_EQ(policy_lines(secure->output() + secure->errors()), policy_lines(plain->output() + plain->errors()));

  // Identical results: the summary line, the final state to the last digit, and every sample of
  // the loop.
  const auto line_of = [](const std::string& out, const std::string& key) {
    const auto at = out.find(key);
    return at == std::string::npos ? std::string() : out.substr(at, out.find('\n', at) - at);
  };
  for (const char* key : {"summary (sim", "final: {"}) {
    EXPECT_FALSE(line_of(plain->output(), key).empty()) << plain->output();
    EXPECT_EQ(line_of(secure->output(), key), line_of(plain->output(), key));
  }
  const auto a = payloads(dir() + "/plain.mcap");
  const auto b = payloads(dir() + "/secure.mcap");
  for (const char* topic :
       {"/uav1/sim/truth", "/uav1/state", "/uav1/control/command", "/uav1/control/tracking", "/uav1/mission/path"}) {
    ASSERT_TRUE(a.count(topic)) << topic;
    ASSERT_TRUE(b.count(topic)) << topic;
    const auto& plain_samples = a.at(topic);
    const auto& secure_samples = b.at(topic);
    const bool volatile_stream =
        std::string(topic) == "/uav1/sim/truth" || std::string(topic) == "/uav1/control/tracking";
    if (std::string(topic) != "/uav1/control/tracking" && std::string(topic) != "/uav1/mission/path") {
      EXPECT_EQ(plain_samples.size(), 500u) << topic;
    }
    // The sim starts once its Graph participant sees the recorder's readers. With security each
    // writer's match with the recorder completes after its own handshake with it, so a volatile
    // stream's first samples can be written before that (seen once in about 20 loaded runs): the
    // secure recording then starts later on that topic, and what it holds must be the plain
    // flight's samples from there on. Durable streams (state, command, path) are complete.
    ASSERT_LE(secure_samples.size(), plain_samples.size()) << topic;
    const std::size_t skipped = plain_samples.size() - secure_samples.size();
    if (!volatile_stream) {
      EXPECT_EQ(skipped, 0u) << topic;
    } else {
      EXPECT_LT(skipped, plain_samples.size() / 2) << topic;
      if (skipped > 0)
        std::cout << "[ note ] " << topic << ": the secure recording starts " << skipped << " samples later\n";
    }
    std::size_t first = 0;
    while (first < secure_samples.size() && same_sample(plain_samples[skipped + first], secure_samples[first])) ++first;
    EXPECT_EQ(first, secure_samples.size())
        << topic << ": the secure flight's samples differ from the plain flight's from sample " << skipped + first
        << ": " << hex(plain_samples, skipped + first) << " vs " << hex(secure_samples, first);
  }
  // The recorder records what is on the domain: no policy but the controller's own reached it.
  EXPECT_EQ(b.count("/uav1/learning/policy"), 0u);
}

// The planner's identity is valid, but its permissions do not let it publish control/command:
// Fast DDS' access control refuses the writer. The controller's identity may.
TEST_F(Security, ValidIdentityWithoutWritePermissionCannotWriteTheCommand)
{
  if (const auto why = missing_executable({"curvetrack-dds-probe"}); !why.empty()) GTEST_SKIP() << why;
  const auto talk = [&](const std::string& enclave) {
    return start({bin("curvetrack-dds-probe"), "talk", "--types", "ControlCommand", "--topic", "control/command",
                  "--ns", "/uav1", "--qos", "durable", "--security", keystore(), "--enclave", enclave});
  };
  auto planner = talk("/uav1/planner");
  const auto rc = planner->wait_for_exit(60s);
  ASSERT_TRUE(rc.has_value()) << planner->describe();
  EXPECT_NE(*rc, 0) << planner->describe();
  EXPECT_NE(planner->errors().find("cannot create a DDS writer on /uav1/control/command"), std::string::npos)
      << planner->describe();
  EXPECT_NE(planner->errors().find("permissions"), std::string::npos) << planner->describe();
  EXPECT_EQ(planner->output().find("published ControlCommand"), std::string::npos) << planner->describe();

  auto controller = talk("/uav1/controller");
  EXPECT_EQ(controller->wait_for_exit(60s), std::optional<int>(0)) << controller->describe();
  EXPECT_NE(controller->output().find("published ControlCommand"), std::string::npos) << controller->describe();
}

// A permissions document changed after signing (the estimator's grants widened to every topic of
// /uav1): the service refuses to start, exit 2, naming the file. So do other spoiled keystores.
TEST_F(Security, TamperedPermissionsStopTheServiceWithExit2NamingTheFile)
{
  if (const auto why = missing_executable({"curvetrack-estimator"}); !why.empty()) GTEST_SKIP() << why;
  const auto estimator = [](const std::string& ks, std::vector<std::string> more = {}) {
    std::vector<std::string> args{bin("curvetrack-estimator"), "--ns", "/uav1", "--security", ks};
    args.insert(args.end(), more.begin(), more.end());
    return start(args);
  };
  const auto expect_refused = [](ChildProcess& p, const std::string& file, const std::string& why) {
    EXPECT_EQ(p.wait_for_exit(60s), std::optional<int>(2)) << p.describe();
    EXPECT_NE(p.errors().find(file), std::string::npos) << p.describe();
    EXPECT_NE(p.errors().find(why), std::string::npos) << p.describe();
  };

  {
    const std::string ks = copy_keystore("tampered");
    const std::string file = ks + "/enclaves/uav1/estimator/permissions.p7s";
    std::string text = read_file(file);
    const std::string granted = "<topic>rt/uav1/state</topic>";
    ASSERT_NE(text.find(granted), std::string::npos);
    text.replace(text.find(granted), granted.size(), "<topic>rt/uav1/*</topic>");
    std::ofstream(file, std::ios::binary | std::ios::trunc) << text;
    auto p = estimator(ks);
    expect_refused(*p, file, "signature does not verify");
  }
  {
    // Signed by another permissions CA (another keystore's document).
    const std::string ks = copy_keystore("foreign-ca");
    const std::string other = dir() + "/other";
    ChildProcess make({kMakeKeystore, other});
    ASSERT_EQ(make.wait_for_exit(120s), std::optional<int>(0)) << make.describe();
    std::filesystem::copy_file(other + "/enclaves/uav1/estimator/permissions.p7s",
                               ks + "/enclaves/uav1/estimator/permissions.p7s",
                               std::filesystem::copy_options::overwrite_existing);
    auto p = estimator(ks);
    expect_refused(*p, ks + "/enclaves/uav1/estimator/permissions.p7s", "signature does not verify");
    // Another identity's key.
    std::filesystem::copy_file(other + "/enclaves/uav1/estimator/key.pem", ks + "/enclaves/uav1/estimator/key.pem",
                               std::filesystem::copy_options::overwrite_existing);
    auto q = estimator(ks);
    expect_refused(*q, ks + "/enclaves/uav1/estimator/key.pem", "is not the private key of");
  }
  {
    // A validly signed document of another subject: Fast DDS refuses it; the error names the enclave.
    const std::string ks = copy_keystore("swapped");
    std::filesystem::copy_file(ks + "/enclaves/uav1/controller/permissions.p7s",
                               ks + "/enclaves/uav1/estimator/permissions.p7s",
                               std::filesystem::copy_options::overwrite_existing);
    auto p = estimator(ks);
    expect_refused(*p, ks + "/enclaves/uav1/estimator", "Fast DDS refused");
  }
  {
    auto p = estimator(keystore(), {"--enclave", "/uav7/estimator"});
    expect_refused(*p, keystore() + "/enclaves/uav7/estimator", "no enclave /uav7/estimator");
    auto q = estimator(dir() + "/no-such-keystore");
    expect_refused(*q, dir() + "/no-such-keystore", "keystore not found");
  }
}

namespace {

struct Grant {
  std::string enclave;
  bool publish = false;
  std::string topic;      // a ROS 2 name or a pattern ("/*")
  std::string only_with;  // the parameter that makes the endpoint exist; "": always
  int line = 0;
};

// deploy/security/permissions.txt with NS = ns, as make-keystore.sh reads it.
std::vector<Grant> permissions_table(const std::string& ns)
{
  std::vector<Grant> out;
  std::ifstream in(kRepo + "/deploy/security/permissions.txt");
  int n = 0;
  for (std::string line; std::getline(in, line);) {
    ++n;
    std::istringstream words(line);
    Grant g;
    std::string allow;
    if (!(words >> g.enclave) || g.enclave.front() == '#') continue;
    words >> allow >> g.topic >> g.only_with;
    g.publish = allow == "publish";
    g.line = n;
    for (std::string* s : {&g.enclave, &g.topic})
      if (s->rfind("NS", 0) == 0) s->replace(0, 2, ns);
    out.push_back(g);
  }
  return out;
}

}  // namespace

// The table against the endpoints the services of a learning flight create (planner, estimator,
// controller, learner, sim, recorder; a plain domain, seen through DDS discovery): each endpoint is
// granted, and each grant of a service is an endpoint it has (but those the table marks as made
// only with a parameter this flight does not set: /clock readers with use_sim_time, the sim's state).
TEST_F(Security, ThePermissionsTableIsTheEndpointsTheServicesCreate)
{
  if (const auto why = missing_executable({"curvetrack-planner", "curvetrack-estimator", "curvetrack-controller",
                                           "curvetrack-sim", "curvetrack-recorder", "curvetrack-learner"});
      !why.empty())
    GTEST_SKIP() << why;
  const std::vector<Grant> table = permissions_table("/uav1");
  ASSERT_GE(table.size(), 40u);  // the file was read
  const std::string params = kRepo + "/deploy/params/";
  std::vector<std::unique_ptr<ChildProcess>> services;
  services.push_back(start({bin("curvetrack-planner"), "--ns", "/uav1", "--params-file", params + "planner_hil.yaml",
                            "--params-file", params + "airframe_hil.yaml"}));
  services.push_back(start({bin("curvetrack-estimator"), "--ns", "/uav1", "--params-file", params + "estimator.yaml"}));
  services.push_back(
      start({bin("curvetrack-controller"), "--ns", "/uav1", "--params-file", params + "controller_flight.yaml"}));
  services.push_back(start({bin("curvetrack-learner"), "--params-file", params + "learner_flight.yaml", "-p",
                            "output_policy:=" + dir() + "/table_policy.yaml", "-p",
                            "checkpoint_file:=" + dir() + "/table_checkpoint.yaml"}));
  services.push_back(start({bin("curvetrack-recorder"), "-o", dir() + "/table.mcap", "--namespaces", "/uav1"}));
  services.push_back(start({bin("curvetrack-sim"), "--ns", "/uav1", "--params-file", params + "airframe_hil.yaml",
                            "--params-file", params + "sim_flight_training.yaml"}));

  curvetrack::dds::Node node(curvetrack::dds::NodeOptions{"table_check", "/", curvetrack::test::test_domain_id(), ""});
  curvetrack::dds::Graph graph(node);
  const std::set<std::string> enclaves = [&] {
    std::set<std::string> s;
    for (const Grant& g : table) s.insert(g.enclave);
    return s;
  }();
  const auto granted = [&](const std::string& enclave, bool publish, const std::string& topic) {
    for (const Grant& g : table)
      if (g.enclave == enclave && g.publish == publish &&
          (g.topic == topic || (g.topic.back() == '*' && topic.rfind(g.topic.substr(0, g.topic.size() - 1), 0) == 0)))
        return true;
    return false;
  };
  // (enclave, publish, topic) of every endpoint of a service of the table.
  std::set<std::tuple<std::string, bool, std::string>> seen;
  std::vector<const Grant*> missing;
  const auto deadline = std::chrono::steady_clock::now() + 90s;
  for (;;) {
    const std::uint64_t generation = graph.generation();
    seen.clear();
    for (const auto& e : graph.endpoints())
      if (enclaves.count(e.node) && !e.topic.empty())
        seen.emplace(e.node, e.kind == curvetrack::dds::DiscoveredEndpoint::Kind::kWriter, e.topic);
    missing.clear();
    for (const Grant& g : table)
      if (g.topic.back() != '*' && g.only_with.empty() && !seen.count({g.enclave, g.publish, g.topic}))
        missing.push_back(&g);
    if (missing.empty() || std::chrono::steady_clock::now() > deadline) break;
    graph.wait_for_change(generation, 1000ms);
  }
  for (const auto& [enclave, publish, topic] : seen)
    EXPECT_TRUE(granted(enclave, publish, topic)) << enclave << (publish ? " publishes " : " subscribes to ") << topic
                                                  << ", which deploy/security/permissions.txt does not grant";
  for (const Grant* g : missing)
    ADD_FAILURE() << "deploy/security/permissions.txt:" << g->line << ": " << g->enclave
                  << (g->publish ? " publish " : " subscribe ") << g->topic << ": the service has no such endpoint";
  for (auto& s : services) s->signal(SIGINT);
}

// The launcher gives every service --security KEYSTORE, from its --security or the file's
// security: key, except a service with security: false; a missing keystore is a bad input.
TEST_F(Security, TheLauncherPassesTheKeystoreToEveryService)
{
  const std::string flight = kRepo + "/deploy/launch/fly_fixed_wing.yaml";
  auto dry = start({kLauncher, "--dry-run", "--security", keystore(), flight, "record:=x.mcap"});
  ASSERT_EQ(dry->wait_for_exit(60s), std::optional<int>(0)) << dry->describe();
  int services = 0;
  std::istringstream lines(dry->output());
  for (std::string line; std::getline(lines, line);)
    if (line.find("curvetrack-") != std::string::npos) {
      ++services;
      EXPECT_NE(line.find(" --security " + keystore()), std::string::npos) << line;
    }
  EXPECT_EQ(services, 5) << dry->output();  // planner, estimator, controller, recorder, sim

  const std::string file = dir() + "/secure_launch.yaml";
  std::ofstream(file)
      << "security: keystore\n"
         "services:\n"
         "  - {name: planner, executable: curvetrack-planner, namespace: /uav1}\n"
         "  - {name: other, executable: curvetrack-estimator, namespace: /uav1, security: false}\n"
         "  - {name: probe, executable: curvetrack-controller, namespace: /uav1, enclave: /uav1/planner}\n";
  auto from_file = start({kLauncher, "--dry-run", file});
  ASSERT_EQ(from_file->wait_for_exit(60s), std::optional<int>(0)) << from_file->describe();
  const std::string out = from_file->output();
  EXPECT_NE(out.find("curvetrack-planner --ns /uav1 --security " + keystore() + "\n"), std::string::npos) << out;
  EXPECT_NE(out.find("curvetrack-estimator --ns /uav1\n"), std::string::npos) << out;
  EXPECT_NE(out.find("--security " + keystore() + " --enclave /uav1/planner"), std::string::npos) << out;

  auto missing = start({kLauncher, "--dry-run", "--security", dir() + "/none", flight});
  EXPECT_EQ(missing->wait_for_exit(60s), std::optional<int>(2)) << missing->describe();
  EXPECT_NE(missing->errors().find("no keystore " + dir() + "/none"), std::string::npos) << missing->describe();
}
