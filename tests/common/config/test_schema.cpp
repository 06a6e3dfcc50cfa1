#include <gtest/gtest.h>

#include <cmath>

#include "config/parameter_set.hpp"
#include "config/schema.hpp"

using namespace curvetrack::config;
using curvetrack::InputError;

namespace {

Schema controller_schema()
{
  Schema s("controller", "test controller");
  s.add_double("control_rate", 50.0, "Hz", "control loop rate").range(1.0, 1000.0);
  s.add_int("horizon", 10, "steps", "lookahead").min(1);
  s.add_string("kind", "tanh", "controller law").one_of({"tanh", "pid"});
  s.add_double_list("q_diag", {1.0, 2.0, 3.0}, "1", "Q diagonal").size(3).min(0.0);
  s.add_string_list("topics", {"state"}, "inputs");
  s.add_double("gains.k_psi", 1.5, "1/s", "heading gain").greater_than(0.0);
  s.add_bool("verbose", false, "log more");
  return s;
}

}  // namespace

TEST(Schema, DeclaresUseSimTimeAndKeepsOrder)
{
  const Schema s = controller_schema();
  ASSERT_GE(s.specs().size(), 8u);
  EXPECT_EQ(s.specs()[0].key(), "use_sim_time");
  EXPECT_EQ(s.specs()[1].key(), "control_rate");
  EXPECT_EQ(s.find("control_rate")->type(), ParamType::Double);
  EXPECT_EQ(s.find("q_diag")->type(), ParamType::DoubleList);
  EXPECT_EQ(s.find("nope"), nullptr);
}

TEST(Schema, AuthorMistakesAreLogicErrors)
{
  Schema s("svc");
  EXPECT_THROW(s.add_double("rate", 0.5, "Hz", "").range(1.0, 10.0), std::logic_error);  // default outside
  EXPECT_THROW(s.add_string("name", "a", "").range(0, 1), std::logic_error);              // range on string
  EXPECT_THROW(s.add_double("x", 1.0, "", "").one_of({"a"}), std::logic_error);            // enum on double
  EXPECT_THROW(s.add_string("k", "c", "").one_of({"a", "b"}), std::logic_error);           // default not allowed
  EXPECT_THROW(s.add_double_list("l", {1.0}, "", "").size(2), std::logic_error);
  EXPECT_THROW(s.add_bool("use_sim_time", true, ""), std::logic_error);                    // twice
  EXPECT_THROW(s.add_int("bad key", 1, "", ""), std::logic_error);
  EXPECT_THROW(s.add_int("a..b", 1, "", ""), std::logic_error);
  s.add_int("gains.k", 1, "", "");
  EXPECT_THROW(s.add_int("gains", 1, "", ""), std::logic_error);  // would be both map and value
}

TEST(Schema, ConstraintText)
{
  const Schema s = controller_schema();
  EXPECT_EQ(s.find("control_rate")->constraint_text(), "[1.0, 1000.0]");
  EXPECT_EQ(s.find("horizon")->constraint_text(), ">= 1.0");
  EXPECT_EQ(s.find("kind")->constraint_text(), "{tanh, pid}");
  EXPECT_EQ(s.find("gains.k_psi")->constraint_text(), "> 0.0");
  EXPECT_EQ(s.find("q_diag")->constraint_text(), ">= 0.0, size 3");
  EXPECT_EQ(s.find("verbose")->constraint_text(), "");
}

TEST(Schema, HelpTableListsEveryKeyWithColumns)
{
  const Schema s = controller_schema();
  const std::string table = s.help_table();
  for (const auto& spec : s.specs()) EXPECT_NE(table.find(spec.key()), std::string::npos) << spec.key();
  EXPECT_NE(table.find("range/enum"), std::string::npos);
  EXPECT_NE(table.find("[1.0, 1000.0]"), std::string::npos);
  EXPECT_NE(table.find("{tanh, pid}"), std::string::npos);
  EXPECT_NE(table.find("control loop rate"), std::string::npos);
  EXPECT_NE(table.find("Hz"), std::string::npos);
  EXPECT_NE(table.find("[1.0, 2.0, 3.0]"), std::string::npos);
  EXPECT_NE(table.find("double[]"), std::string::npos);
}

TEST(Schema, ClosestKeySuggestsTypos)
{
  const Schema s = controller_schema();
  EXPECT_EQ(s.closest_key("control_rat"), "control_rate");
  EXPECT_EQ(s.closest_key("zzzzzzzzzzzz"), "");
}

TEST(ParameterSet, DefaultsTypedReadsAndOrigins)
{
  ParameterSet p(controller_schema());
  EXPECT_DOUBLE_EQ(p.get_double("control_rate"), 50.0);
  EXPECT_EQ(p.get_int("horizon"), 10);
  EXPECT_EQ(p.get_string("kind"), "tanh");
  EXPECT_EQ(p.get_double_list("q_diag"), (std::vector<double>{1, 2, 3}));
  EXPECT_EQ(p.get_string_list("topics"), (std::vector<std::string>{"state"}));
  EXPECT_FALSE(p.get_bool("use_sim_time"));
  EXPECT_TRUE(p.is_default("kind"));
  p.set("kind", std::string("pid"), Origin{"a.yaml", 7});
  EXPECT_EQ(p.get_string("kind"), "pid");
  EXPECT_FALSE(p.is_default("kind"));
  EXPECT_EQ(p.origin("kind").file, "a.yaml");
  EXPECT_EQ(p.origin("kind").line, 7);
  p.set("control_rate", std::int64_t{20}, Origin{"a.yaml", 8});  // an int for a double key
  EXPECT_DOUBLE_EQ(p.get_double("control_rate"), 20.0);
}

TEST(ParameterSet, ReadingWrongTypeOrUndeclaredIsLogicError)
{
  ParameterSet p(controller_schema());
  EXPECT_THROW(p.get_int("control_rate"), std::logic_error);
  EXPECT_THROW(p.get_double("undeclared"), std::logic_error);
}

TEST(ParameterSet, SetValidatesAndNamesOrigin)
{
  ParameterSet p(controller_schema());
  try {
    p.set("control_rate", 5000.0, Origin{"f.yaml", 3});
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "f.yaml");
    EXPECT_EQ(e.key(), "control_rate");
    EXPECT_EQ(e.line(), 3);
    EXPECT_NE(e.detail().find("out of range"), std::string::npos);
  }
  EXPECT_THROW(p.set("horizon", 2.5, Origin{"f.yaml", 1}), InputError);
  EXPECT_THROW(p.set("kind", std::string("mpc"), Origin{"f.yaml", 1}), InputError);
  EXPECT_THROW(p.set("q_diag", std::vector<double>{1, 2}, Origin{"f.yaml", 1}), InputError);
  EXPECT_THROW(p.set("q_diag", std::vector<double>{1, -2, 3}, Origin{"f.yaml", 1}), InputError);
  EXPECT_THROW(p.set("gains.k_psi", 0.0, Origin{"f.yaml", 1}), InputError);  // exclusive bound
  EXPECT_THROW(p.set("control_rate", std::nan(""), Origin{"f.yaml", 1}), InputError);
  EXPECT_DOUBLE_EQ(p.get_double("control_rate"), 50.0);  // failed sets change nothing
}

TEST(ParameterSet, ErrorForCrossKeyChecksPointsAtOrigin)
{
  ParameterSet p(controller_schema());
  p.set("horizon", std::int64_t{3}, Origin{"g.yaml", 12});
  const InputError e = p.error("horizon", "must exceed something");
  EXPECT_EQ(e.file(), "g.yaml");
  EXPECT_EQ(e.line(), 12);
  EXPECT_EQ(e.key(), "horizon");
  EXPECT_EQ(p.error("kind", "x").file(), "<default>");
}

TEST(ParameterSet, ToYamlRoundTripsFormatting)
{
  ParameterSet p(controller_schema());
  const std::string yaml = p.to_yaml("/uav1/controller");
  EXPECT_NE(yaml.find("/uav1/controller:\n  ros__parameters:\n"), std::string::npos);
  EXPECT_NE(yaml.find("control_rate: 50.0  # default"), std::string::npos);
  EXPECT_NE(yaml.find("q_diag: [1.0, 2.0, 3.0]"), std::string::npos);
}

TEST(Value, FormatQuotesAmbiguousStrings)
{
  EXPECT_EQ(format_value(Value{std::string("map")}), "map");
  EXPECT_EQ(format_value(Value{std::string("50")}), "\"50\"");
  EXPECT_EQ(format_value(Value{std::string("")}), "\"\"");
  EXPECT_EQ(format_value(Value{std::string("true")}), "\"true\"");
  EXPECT_EQ(format_value(Value{0.1}), "0.1");
  EXPECT_EQ(format_value(Value{std::int64_t{-3}}), "-3");
  EXPECT_EQ(format_value(Value{std::vector<std::string>{"a", "b c"}}), "[a, b c]");
}
