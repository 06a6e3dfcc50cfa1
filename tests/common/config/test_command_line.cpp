#include <gtest/gtest.h>

#include <filesystem>

#include "config/command_line.hpp"
#include "temp_file.hpp"

using namespace curvetrack::config;
using curvetrack::InputError;

namespace {

Schema schema()
{
  Schema s("controller", "Tracks the path.");
  s.add_double("control_rate", 50.0, "Hz", "control loop rate").range(1.0, 1000.0);
  s.add_int("horizon", 10, "steps", "lookahead").min(1);
  s.add_string("kind", "tanh", "controller law").one_of({"tanh", "pid"});
  s.add_string_list("names", {}, "names");
  return s;
}

InputError error_of(const std::vector<std::string>& args, const CommandLine& extra = {})
{
  try {
    parse(args, schema(), extra);
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "no error";
  return InputError("", "", 0, "");
}

}  // namespace

TEST(CommandLine, DefaultsWithoutArguments)
{
  const Parameters p = parse({}, schema());
  EXPECT_EQ(p.ns, "/");
  EXPECT_EQ(p.name, "controller");
  EXPECT_EQ(p.node(), "/controller");
  EXPECT_EQ(p.dds_profile, "");
  EXPECT_FALSE(p.help);
  EXPECT_DOUBLE_EQ(p.values.get_double("control_rate"), 50.0);
}

TEST(CommandLine, LaterFilesOverrideEarlierAndOverridesWinOverFiles)
{
  const std::string a = write_temp_file("a.yaml",
                                        "controller:\n  ros__parameters:\n    control_rate: 10.0\n    horizon: 5\n    kind: pid\n");
  const std::string b = write_temp_file("b.yaml", "/uav1/controller:\n  ros__parameters:\n    control_rate: 20.0\n");
  // -p given before the files still wins: overrides apply after all files (as in ROS 2).
  const Parameters p = parse({"-p", "horizon:=7", "--ns", "uav1", "--params-file", a, "--params-file=" + b}, schema());
  EXPECT_EQ(p.ns, "/uav1");
  EXPECT_EQ(p.node(), "/uav1/controller");
  EXPECT_DOUBLE_EQ(p.values.get_double("control_rate"), 20.0);
  EXPECT_EQ(p.values.origin("control_rate").file, b);
  EXPECT_EQ(p.values.get_int("horizon"), 7);
  EXPECT_EQ(p.values.get_string("kind"), "pid");
  EXPECT_EQ(p.params_files, (std::vector<std::string>{a, b}));

  const Parameters swapped = parse({"--params-file", b, "--params-file", a, "--ns", "/uav1"}, schema());
  EXPECT_DOUBLE_EQ(swapped.values.get_double("control_rate"), 10.0);

  const Parameters twice = parse({"-p", "horizon:=2", "--param", "horizon:=3", "--param=names:=[a, b]"}, schema());
  EXPECT_EQ(twice.values.get_int("horizon"), 3);
  EXPECT_EQ(twice.values.get_string_list("names"), (std::vector<std::string>{"a", "b"}));
}

TEST(CommandLine, NameAndNamespaceSelectTheBlock)
{
  const std::string f = write_temp_file("names.yaml",
                                        "/uav2/ctl2:\n  ros__parameters: {horizon: 2}\n"
                                        "/uav1/controller:\n  ros__parameters: {horizon: 1}\n");
  EXPECT_EQ(parse({"--ns", "/uav2", "--name", "ctl2", "--params-file", f}, schema()).values.get_int("horizon"), 2);
  EXPECT_EQ(parse({"--ns", "/uav1", "--params-file", f}, schema()).values.get_int("horizon"), 1);
  // ROS 2 spellings.
  const Parameters ros = parse({"--ros-args", "-r", "__ns:=/uav2", "-r", "__node:=ctl2", "--params-file", f, "--"}, schema());
  EXPECT_EQ(ros.node(), "/uav2/ctl2");
  EXPECT_EQ(ros.values.get_int("horizon"), 2);
}

TEST(CommandLine, BadNamesAreInputErrors)
{
  InputError e = error_of({"--ns", "/uav1/"});
  EXPECT_EQ(e.file(), kCommandLine);
  EXPECT_EQ(e.key(), "--ns");
  e = error_of({"--name", "1ctl"});
  EXPECT_EQ(e.key(), "--name");
  EXPECT_NE(e.detail().find("digit"), std::string::npos);
  EXPECT_EQ(error_of({"-r", "state:=/x"}).key(), "-r");
}

TEST(CommandLine, UnknownFlagAndMissingValue)
{
  InputError e = error_of({"--bogus"});
  EXPECT_EQ(e.file(), kCommandLine);
  EXPECT_EQ(e.key(), "--bogus");
  EXPECT_NE(e.detail().find("unknown flag"), std::string::npos);
  e = error_of({"--params-file"});
  EXPECT_EQ(e.key(), "--params-file");
  EXPECT_NE(e.detail().find("needs a value"), std::string::npos);
  e = error_of({"stray"});
  EXPECT_EQ(e.key(), "stray");
}

TEST(CommandLine, ErrorsFromFilesAndOverridesPropagate)
{
  InputError e = error_of({"--params-file", "/no/such/file.yaml"});
  EXPECT_EQ(e.file(), "/no/such/file.yaml");
  e = error_of({"-p", "horizon:=0"});
  EXPECT_EQ(e.file(), kCommandLine);
  EXPECT_EQ(e.key(), "horizon");
  const std::string bad = write_temp_file("bad.yaml", "controller:\n  ros__parameters:\n    kind: mpc\n");
  e = error_of({"--params-file", bad});
  EXPECT_EQ(e.file(), bad);
  EXPECT_EQ(e.key(), "kind");
  EXPECT_EQ(e.line(), 3);
  e = error_of({"--dds-profile", "/no/profile.xml"});
  EXPECT_EQ(e.file(), "/no/profile.xml");
  EXPECT_EQ(e.key(), "--dds-profile");
}

TEST(CommandLine, DdsProfileIsRecorded)
{
  const std::string xml = write_temp_file("profile.xml", "<profiles/>\n");
  EXPECT_EQ(parse({"--dds-profile", xml}, schema()).dds_profile, xml);
}

TEST(CommandLine, SecurityKeystoreAndEnclaveAreRecorded)
{
  const std::string keystore = std::filesystem::path(write_temp_file("keystore.marker", "")).parent_path() / "keystore";
  std::filesystem::create_directories(keystore);
  const Parameters p = parse({"--security", keystore, "--enclave", "/uav1/planner"}, schema());
  EXPECT_EQ(p.security_keystore, keystore);
  EXPECT_EQ(p.security_enclave, "/uav1/planner");
  EXPECT_EQ(parse({}, schema()).security_keystore, "");
  // A keystore that is not there is bad input before any DDS entity exists.
  const InputError e = error_of({"--security", keystore + "/missing"});
  EXPECT_EQ(e.file(), keystore + "/missing");
  EXPECT_EQ(e.key(), "--security");
  EXPECT_NE(std::string(e.what()).find("make-keystore.sh"), std::string::npos) << e.what();
  std::string target;
  EXPECT_THROW(CommandLine().add_option("--security", "K", "", &target), std::logic_error);  // every service's flag
}

TEST(CommandLine, ServiceFlagsAndPositionals)
{
  std::string output = "out.mcap";
  bool once = false;
  std::vector<std::string> topics;
  CommandLine extra;
  extra.add_option("--output", "FILE", "MCAP file to write", &output)
      .add_switch("--once", "exit after one message", &once)
      .allow_positional("TOPIC", "topics to record", &topics, 1, 3);
  const Parameters p = parse({"/uav1/state", "--output=x.mcap", "--once", "/clock", "-p", "horizon:=2"}, schema(), extra);
  EXPECT_EQ(output, "x.mcap");
  EXPECT_TRUE(once);
  EXPECT_EQ(topics, (std::vector<std::string>{"/uav1/state", "/clock"}));
  EXPECT_EQ(p.values.get_int("horizon"), 2);
  EXPECT_EQ(error_of({}, extra).key(), "TOPIC");  // too few
  EXPECT_EQ(error_of({"a", "--once=1"}, extra).key(), "--once");
  EXPECT_THROW(CommandLine().add_switch("--ns", "", &once), std::logic_error);  // reserved
}

TEST(CommandLine, HelpSkipsEverythingElseAndListsEveryKey)
{
  // --help wins even over broken arguments, so a user can always read the table.
  const Parameters p = parse({"--params-file", "/missing.yaml", "--help"}, schema());
  EXPECT_TRUE(p.help);
  std::string output;
  CommandLine extra;
  extra.add_option("--output", "FILE", "MCAP file to write", &output);
  const Schema s = schema();
  const std::string help = help_text("controller", s, extra);
  for (const auto& spec : s.specs()) EXPECT_NE(help.find(spec.key()), std::string::npos) << spec.key();
  for (const char* flag : {"--ns", "--name", "--params-file", "--param", "--dds-profile", "--help", "--output FILE",
                           "Tracks the path.", "control loop rate", "{tanh, pid}"})
    EXPECT_NE(help.find(flag), std::string::npos) << flag;
}

TEST(CommandLineDeathTest, ParseOrExitExitsWithCode2OnBadInputAnd0OnHelp)
{
  const char* bad[] = {"/usr/bin/controller", "-p", "horizon:=0"};
  EXPECT_EXIT(parse_or_exit(3, bad, schema()), testing::ExitedWithCode(2), "controller: error: <command line>: horizon:");
  const char* unknown[] = {"controller", "--frobnicate"};
  EXPECT_EXIT(parse_or_exit(2, unknown, schema()), testing::ExitedWithCode(2), "unknown flag '--frobnicate'");
  const char* help[] = {"controller", "--help"};
  EXPECT_EXIT(
      {
        testing::internal::CaptureStdout();
        parse_or_exit(2, help, schema());
      },
      testing::ExitedWithCode(0), "");
}

TEST(CommandLine, CheckIsASwitchThatStillParsesEverythingElse)
{
  EXPECT_FALSE(parse({}, schema()).check);
  const Parameters p = parse({"--check", "-p", "control_rate:=25"}, schema());
  EXPECT_TRUE(p.check);
  EXPECT_DOUBLE_EQ(p.values.get_double("control_rate"), 25.0);  // checked: parsed, not skipped as --help is
  EXPECT_EQ(error_of({"--check", "-p", "control_rate:=fast"}).key(), "control_rate");
  const InputError e = error_of({"--check=yes"});
  EXPECT_EQ(e.key(), "--check");
  EXPECT_NE(e.detail().find("takes no value"), std::string::npos);
}
