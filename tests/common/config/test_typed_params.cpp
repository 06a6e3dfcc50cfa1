// The pattern every service copies: a typed parameters struct with its schema and a from()
// that reads the validated ParameterSet and does the cross-key checks.
#include <gtest/gtest.h>

#include "config/command_line.hpp"
#include "temp_file.hpp"

using namespace curvetrack::config;
using curvetrack::InputError;

namespace {

struct ControllerParams {
  double control_rate = 50.0;  // [Hz]
  double v_min = 14.0;         // [m/s]
  double v_max = 24.0;         // [m/s]
  std::string kind = "tanh";
  std::vector<double> q_diag;
  bool use_sim_time = false;

  static Schema schema()
  {
    const ControllerParams d;  // defaults live in one place: the struct
    Schema s("controller", "Tracks the mission path.");
    s.add_double("control_rate", d.control_rate, "Hz", "control loop rate").range(1.0, 1000.0);
    s.add_double("limits.v_min", d.v_min, "m/s", "lowest airspeed command").greater_than(0.0);
    s.add_double("limits.v_max", d.v_max, "m/s", "highest airspeed command").greater_than(0.0);
    s.add_string("kind", d.kind, "controller law").one_of({"tanh", "pid"});
    s.add_double_list("q_diag", {1.0, 1.0, 1.0}, "1", "state cost Q diagonal").size(3).min(0.0);
    return s;
  }

  static ControllerParams from(const ParameterSet& p)
  {
    ControllerParams out;
    out.control_rate = p.get_double("control_rate");
    out.v_min = p.get_double("limits.v_min");
    out.v_max = p.get_double("limits.v_max");
    out.kind = p.get_string("kind");
    out.q_diag = p.get_double_list("q_diag");
    out.use_sim_time = p.get_bool("use_sim_time");
    if (!(out.v_max > out.v_min)) throw p.error("limits.v_max", "must be > limits.v_min");
    return out;
  }
};

}  // namespace

TEST(TypedParams, FromReadsValidatedValues)
{
  const std::string f = write_temp_file("typed.yaml",
                                        "controller:\n  ros__parameters:\n    kind: pid\n    limits:\n      v_max: 30.0\n");
  const Parameters args = parse({"--params-file", f, "-p", "use_sim_time:=true"}, ControllerParams::schema());
  const ControllerParams p = ControllerParams::from(args.values);
  EXPECT_EQ(p.kind, "pid");
  EXPECT_DOUBLE_EQ(p.v_max, 30.0);
  EXPECT_DOUBLE_EQ(p.v_min, 14.0);
  EXPECT_TRUE(p.use_sim_time);
  EXPECT_EQ(p.q_diag.size(), 3u);
}

TEST(TypedParams, CrossKeyErrorNamesFileAndLine)
{
  const std::string f = write_temp_file("cross.yaml",
                                        "controller:\n  ros__parameters:\n    limits:\n      v_max: 10.0\n");
  const Parameters args = parse({"--params-file", f}, ControllerParams::schema());
  try {
    ControllerParams::from(args.values);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), f);
    EXPECT_EQ(e.key(), "limits.v_max");
    EXPECT_EQ(e.line(), 4);
  }
}

TEST(TypedParamsDeathTest, TemplateParseOrExitExitsOnCrossKeyError)
{
  const char* argv[] = {"controller", "-p", "limits.v_max:=5.0"};
  EXPECT_EXIT(parse_or_exit<ControllerParams>(3, argv), testing::ExitedWithCode(2), "limits.v_max: must be > limits.v_min");
  const char* ok[] = {"controller", "-p", "control_rate:=25"};
  auto [args, params] = parse_or_exit<ControllerParams>(3, ok);
  EXPECT_DOUBLE_EQ(params.control_rate, 25.0);
  EXPECT_EQ(args.node(), "/controller");
}
