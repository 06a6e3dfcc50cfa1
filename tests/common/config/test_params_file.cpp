#include <gtest/gtest.h>

#include <cmath>

#include "config/params_file.hpp"
#include "temp_file.hpp"

using namespace curvetrack::config;
using curvetrack::InputError;

namespace {

Schema schema()
{
  Schema s("controller");
  s.add_double("control_rate", 50.0, "Hz", "control loop rate").range(1.0, 1000.0);
  s.add_int("horizon", 10, "steps", "lookahead").min(1);
  s.add_string("kind", "tanh", "controller law").one_of({"tanh", "pid"});
  s.add_string("frame_id", "map", "frame");
  s.add_double_list("q_diag", {1.0, 1.0, 1.0}, "1", "Q diagonal").size(3).min(0.0);
  s.add_string_list("topics", {}, "inputs");
  s.add_double("gains.k_psi", 1.5, "1/s", "heading gain");
  s.add_double("gains.k_y", 0.5, "1/m", "cross-track gain");
  s.add_bool("verbose", false, "log more");
  return s;
}

const char* kNode = "/uav1/controller";

// Applies yaml and returns the error it must raise.
InputError error_of(const std::string& yaml, const std::string& node = kNode)
{
  ParameterSet p(schema());
  try {
    apply_params_yaml(yaml, "test.yaml", node, p);
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "no error for:\n" << yaml;
  return InputError("", "", 0, "");
}

ParameterSet load(const std::string& yaml, const std::string& node = kNode)
{
  ParameterSet p(schema());
  apply_params_yaml(yaml, "test.yaml", node, p);
  return p;
}

}  // namespace

TEST(ParamsFile, LoadsTypedValuesAndFlattensNestedMaps)
{
  const ParameterSet p = load(
      "controller:\n"
      "  ros__parameters:\n"
      "    control_rate: 100\n"  // an int for a double
      "    horizon: 20\n"
      "    kind: pid\n"
      "    frame_id: \"50\"\n"  // quoted: a string
      "    q_diag: [1, 2.5, 1e-3]\n"
      "    topics: [state, path]\n"
      "    gains:\n"
      "      k_psi: 2.0\n"
      "    gains.k_y: 0.25\n"
      "    verbose: yes\n");
  EXPECT_DOUBLE_EQ(p.get_double("control_rate"), 100.0);
  EXPECT_EQ(p.get_int("horizon"), 20);
  EXPECT_EQ(p.get_string("kind"), "pid");
  EXPECT_EQ(p.get_string("frame_id"), "50");
  EXPECT_EQ(p.get_double_list("q_diag"), (std::vector<double>{1.0, 2.5, 1e-3}));
  EXPECT_EQ(p.get_string_list("topics"), (std::vector<std::string>{"state", "path"}));
  EXPECT_DOUBLE_EQ(p.get_double("gains.k_psi"), 2.0);
  EXPECT_DOUBLE_EQ(p.get_double("gains.k_y"), 0.25);
  EXPECT_TRUE(p.get_bool("verbose"));
  EXPECT_EQ(p.origin("horizon").file, "test.yaml");
  EXPECT_EQ(p.origin("horizon").line, 4);
  EXPECT_EQ(p.origin("gains.k_psi").line, 10);
  EXPECT_TRUE(p.is_default("use_sim_time"));
}

TEST(ParamsFile, NodeKeysWildcardsAndNamespacesInDocumentOrder)
{
  const ParameterSet p = load(
      "/**:\n"
      "  ros__parameters: {use_sim_time: true, horizon: 2}\n"
      "/uav1/controller:\n"
      "  ros__parameters: {horizon: 3}\n"
      "/uav2/controller:\n"
      "  ros__parameters: {horizon: 999, not_a_key: 1}\n"  // another node's block: ignored
      "learner:\n"
      "  ros__parameters: {whatever: 1}\n"
      "uav1:\n"
      "  controller:\n"
      "    ros__parameters: {kind: pid}\n");
  EXPECT_TRUE(p.get_bool("use_sim_time"));
  EXPECT_EQ(p.get_int("horizon"), 3);
  EXPECT_EQ(p.get_string("kind"), "pid");
}

TEST(ParamsFile, NodeKeyMatching)
{
  EXPECT_TRUE(node_key_matches("/**", "/uav1/controller"));
  EXPECT_TRUE(node_key_matches("/**", "/sim"));
  EXPECT_TRUE(node_key_matches("controller", "/uav1/controller"));
  EXPECT_TRUE(node_key_matches("controller", "/controller"));
  EXPECT_TRUE(node_key_matches("/controller", "/controller"));
  EXPECT_FALSE(node_key_matches("/controller", "/uav1/controller"));
  EXPECT_TRUE(node_key_matches("/uav1/controller", "/uav1/controller"));
  EXPECT_FALSE(node_key_matches("/uav2/controller", "/uav1/controller"));
  EXPECT_TRUE(node_key_matches("/*/controller", "/uav1/controller"));
  EXPECT_FALSE(node_key_matches("/*/controller", "/a/b/controller"));
  EXPECT_TRUE(node_key_matches("/**/controller", "/a/b/controller"));
  EXPECT_FALSE(node_key_matches("learner", "/uav1/controller"));
  EXPECT_TRUE(node_key_matches("uav1/controller", "/fleet/uav1/controller"));
}

TEST(ParamsFile, MalformedYamlNamesFileAndLine)
{
  const InputError e = error_of("controller:\n  ros__parameters:\n    horizon: [1, 2\n    kind: pid\n");
  EXPECT_EQ(e.file(), "test.yaml");
  EXPECT_GT(e.line(), 2);
  EXPECT_NE(e.detail().find("malformed YAML"), std::string::npos);
  const InputError indent = error_of("controller:\n  ros__parameters:\n    horizon: 1\n   kind: pid\n");
  EXPECT_EQ(indent.line(), 4);
}

TEST(ParamsFile, UnknownKeyNamesKeyLineAndSuggestion)
{
  const InputError e = error_of("controller:\n  ros__parameters:\n    horizon: 3\n    control_rat: 40.0\n");
  EXPECT_EQ(e.file(), "test.yaml");
  EXPECT_EQ(e.key(), "control_rat");
  EXPECT_EQ(e.line(), 4);
  EXPECT_NE(e.detail().find("did you mean 'control_rate'"), std::string::npos);
  const InputError nested = error_of("controller:\n  ros__parameters:\n    gains:\n      k_x: 1.0\n");
  EXPECT_EQ(nested.key(), "gains.k_x");
  EXPECT_EQ(nested.line(), 4);
  // Unknown keys in a wildcard block are errors too: they apply to this node.
  EXPECT_EQ(error_of("/**:\n  ros__parameters:\n    bogus: 1\n").key(), "bogus");
}

TEST(ParamsFile, WrongTypesNameKeyAndLine)
{
  struct Case {
    const char* yaml_params;
    const char* key;
    const char* expect;
  };
  for (const Case& c : std::vector<Case>{{"horizon: 2.5", "horizon", "expected int, got double 2.5"},
                                         {"horizon: ten", "horizon", "expected int, got string ten"},
                                         {"control_rate: fast", "control_rate", "expected double, got string"},
                                         {"verbose: 1", "verbose", "expected bool, got int"},
                                         {"frame_id: 50", "frame_id", "quote it"},
                                         {"kind: [pid]", "kind", "got a list"},
                                         {"q_diag: 1.0", "q_diag", "expected double[], got double"},
                                         {"q_diag: [1.0, x, 2.0]", "q_diag", "element 1: expected double"},
                                         {"topics: [a, 3]", "topics", "element 1: expected string"},
                                         {"horizon:", "horizon", "has no value"},
                                         {"horizon: 99999999999999999999", "horizon", "expected int, got double"}}) {
    const InputError e = error_of(std::string("# header\ncontroller:\n  ros__parameters:\n    ") + c.yaml_params + "\n");
    EXPECT_EQ(e.file(), "test.yaml") << c.yaml_params;
    EXPECT_EQ(e.key(), c.key) << c.yaml_params;
    EXPECT_EQ(e.line(), 4) << c.yaml_params;
    EXPECT_NE(e.detail().find(c.expect), std::string::npos) << c.yaml_params << " -> " << e.what();
  }
}

TEST(ParamsFile, TopLevelScalarIsAnError)
{
  const InputError e = error_of("xx: 0\n");
  EXPECT_EQ(e.key(), "xx");
  EXPECT_EQ(e.line(), 1);
}

TEST(ParamsFile, OutOfRangeAndBadEnumNameKeyAndLine)
{
  InputError e = error_of("controller:\n  ros__parameters:\n    control_rate: 0.5\n");
  EXPECT_EQ(e.key(), "control_rate");
  EXPECT_EQ(e.line(), 3);
  EXPECT_NE(e.detail().find("out of range [1.0, 1000.0]"), std::string::npos);
  e = error_of("controller:\n  ros__parameters:\n    horizon: 0\n");
  EXPECT_EQ(e.key(), "horizon");
  EXPECT_NE(e.detail().find("0 is out of range (must be >= 1.0)"), std::string::npos);
  e = error_of("controller:\n  ros__parameters:\n\n    q_diag: [1.0, -1.0, 1.0]\n");
  EXPECT_EQ(e.key(), "q_diag");
  EXPECT_EQ(e.line(), 4);
  e = error_of("controller:\n  ros__parameters:\n    q_diag: [1.0, 1.0]\n");
  EXPECT_NE(e.detail().find("expected 3 elements"), std::string::npos);
  e = error_of("controller:\n  ros__parameters:\n    control_rate: .nan\n");
  EXPECT_EQ(e.key(), "control_rate");
  e = error_of("controller:\n  ros__parameters:\n    verbose: true\n    kind: mpc\n");
  EXPECT_EQ(e.key(), "kind");
  EXPECT_EQ(e.line(), 4);
  EXPECT_NE(e.detail().find("'mpc' is not one of {tanh, pid}"), std::string::npos);
}

TEST(ParamsFile, StructureErrors)
{
  EXPECT_NE(error_of("- a\n- b\n").detail().find("expected a map of node names"), std::string::npos);
  InputError e = error_of("ros__parameters:\n  horizon: 3\n");
  EXPECT_EQ(e.line(), 1);
  e = error_of("controller:\n  ros__parameters: 5\n");
  EXPECT_EQ(e.line(), 2);
  e = error_of("controller:\n  ros__parameters:\n    horizon: 3\n    horizon: 4\n");
  EXPECT_EQ(e.key(), "horizon");
  EXPECT_EQ(e.line(), 4);
  EXPECT_NE(e.detail().find("twice"), std::string::npos);
  // No block for this node (e.g. a misspelt service name) is an error, not silence.
  e = error_of("controler:\n  ros__parameters:\n    horizon: 3\n");
  EXPECT_NE(e.detail().find("no block for node '/uav1/controller'"), std::string::npos);
  EXPECT_NE(error_of("").detail().find("no block"), std::string::npos);
}

TEST(ParamsFile, MissingFileAndDirectory)
{
  ParameterSet p(schema());
  try {
    apply_params_file("/nonexistent/params.yaml", kNode, p);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "/nonexistent/params.yaml");
    EXPECT_NE(e.detail().find("not found"), std::string::npos);
  }
  EXPECT_THROW(apply_params_file(testing::TempDir(), kNode, p), InputError);
  const std::string path = write_temp_file("ok.yaml", "controller:\n  ros__parameters:\n    horizon: 7\n");
  apply_params_file(path, kNode, p);
  EXPECT_EQ(p.get_int("horizon"), 7);
  EXPECT_EQ(p.origin("horizon").file, path);
}

TEST(Overrides, YamlTypedValues)
{
  ParameterSet p(schema());
  apply_override("control_rate:=50", p);
  apply_override("horizon:=4", p);
  apply_override("topics:=[a,b]", p);
  apply_override("q_diag:=[0, 1, 2]", p);
  apply_override("verbose:=true", p);
  apply_override("gains.k_psi:=3.5", p);
  apply_override("frame_id:='7'", p);
  apply_override("kind:=pid", p);
  EXPECT_DOUBLE_EQ(p.get_double("control_rate"), 50.0);
  EXPECT_EQ(p.get_int("horizon"), 4);
  EXPECT_EQ(p.get_string_list("topics"), (std::vector<std::string>{"a", "b"}));
  EXPECT_EQ(p.get_double_list("q_diag"), (std::vector<double>{0, 1, 2}));
  EXPECT_TRUE(p.get_bool("verbose"));
  EXPECT_DOUBLE_EQ(p.get_double("gains.k_psi"), 3.5);
  EXPECT_EQ(p.get_string("frame_id"), "7");
  EXPECT_EQ(p.get_string("kind"), "pid");
  EXPECT_EQ(p.origin("horizon").file, kCommandLine);
}

TEST(Overrides, BadOverridesNameTheOverride)
{
  struct Case {
    const char* text;
    const char* key;
    const char* expect;
  };
  for (const Case& c : std::vector<Case>{{"horizon=3", "", "expected KEY:=VALUE"},
                                         {":=3", "", "empty key"},
                                         {"horizn:=3", "horizn", "did you mean 'horizon'"},
                                         {"horizon:=abc", "horizon", "expected int"},
                                         {"horizon:=[1,", "horizon", "malformed YAML"},
                                         {"control_rate:=1e9", "control_rate", "out of range"},
                                         {"kind:=mpc", "kind", "not one of"},
                                         {"gains:={k_psi: 1}", "gains", ""},
                                         {"horizon:=", "horizon", "no value"}}) {
    ParameterSet p(schema());
    try {
      apply_override(c.text, p);
      ADD_FAILURE() << c.text;
    } catch (const InputError& e) {
      EXPECT_EQ(e.file(), kCommandLine) << c.text;
      EXPECT_EQ(e.key(), c.key) << c.text;
      EXPECT_EQ(e.line(), 0) << c.text;
      EXPECT_NE(e.detail().find(c.expect), std::string::npos) << c.text << " -> " << e.what();
      EXPECT_NE(std::string(e.what()).find(c.text), std::string::npos) << e.what();
    }
  }
}

TEST(ParamsFile, PathsAreRelativeToTheFileThatSetThem)
{
  Schema s("svc");
  s.add_string("policy_file", "", "policy");
  s.add_string("log_file", "default.log", "log");
  s.add_string("abs_file", "", "absolute");
  ParameterSet p(s);
  apply_params_yaml("svc:\n  ros__parameters:\n    policy_file: ../policies/a.yaml\n    abs_file: /etc/x.yaml\n",
                    "/deploy/params/svc.yaml", "/svc", p);
  EXPECT_EQ(p.get_path("policy_file"), "/deploy/policies/a.yaml");
  EXPECT_EQ(p.get_path("abs_file"), "/etc/x.yaml");
  EXPECT_EQ(p.get_path("log_file"), "default.log");
  apply_override("policy_file:=b.yaml", p);
  EXPECT_EQ(p.get_path("policy_file"), "b.yaml");
  // An empty value is the empty string (how a launch file or ROS 2 user writes "no policy").
  apply_override("policy_file:=", p);
  EXPECT_EQ(p.get_path("policy_file"), "");
  apply_override("log_file:=\"\"", p);
  EXPECT_EQ(p.get_string("log_file"), "");
}

TEST(ParamsFile, AnEmptyOverrideOfANonStringIsStillAnError)
{
  Schema s("svc");
  s.add_double("rate", 50.0, "Hz", "rate");
  s.add_string("kind", "irl", "law").one_of({"irl", "bs"});
  ParameterSet p(s);
  for (const char* bad : {"rate:=", "kind:="}) {
    try {
      apply_override(bad, p);
      ADD_FAILURE() << bad << " was accepted";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(std::string("-p '") + bad + "'"), std::string::npos) << e.what();
    }
  }
}

TEST(ParamsFile, ExplicitTagsAndOddDocumentsNeverCrash)
{
  const ParameterSet p = load("controller:\n  ros__parameters:\n    horizon: !!int 3\n    frame_id: !!str 50\n");
  EXPECT_EQ(p.get_int("horizon"), 3);
  EXPECT_EQ(p.get_string("frame_id"), "50");
  // Each must be an InputError (never a crash or another exception type).
  for (const char* yaml : {"{", "[", ": :", "\t", "controller: [1, 2]", "controller: {ros__parameters: [1]}",
                           "? [a, b]\n: 1\n", "controller:\n  ros__parameters:\n    ? [x]\n    : 1\n",
                           "controller:\n  ros__parameters:\n    q_diag: [[1], 2, 3]\n",
                           "controller:\n  ros__parameters:\n    topics: [{a: 1}]\n", "a: &x {b: 1}\nc: *x\n",
                           "controller:\n  ros__parameters:\n    horizon: 1\n---\nx: 1\n", "\xff\xfe"}) {
    ParameterSet q(schema());
    EXPECT_THROW(apply_params_yaml(yaml, "odd.yaml", kNode, q), InputError) << yaml;
  }
}
