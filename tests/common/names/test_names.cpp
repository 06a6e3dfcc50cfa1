#include <gtest/gtest.h>

#include "names/names.hpp"

namespace names = curvetrack::names;

TEST(Names, ValidNamespaces)
{
  for (const char* ns : {"/", "/uav1", "/fleet/uav_2", "/_a/b9"}) EXPECT_EQ(names::namespace_error(ns), "") << ns;
}

TEST(Names, InvalidNamespacesSayWhy)
{
  EXPECT_NE(names::namespace_error("").find("empty"), std::string::npos);
  EXPECT_NE(names::namespace_error("uav1").find("absolute"), std::string::npos);
  EXPECT_NE(names::namespace_error("/uav1/").find("end with '/'"), std::string::npos);
  EXPECT_NE(names::namespace_error("/a//b").find("'//'"), std::string::npos);
  EXPECT_NE(names::namespace_error("/1uav").find("digit"), std::string::npos);
  EXPECT_NE(names::namespace_error("/uav-1").find("'-'"), std::string::npos);
  EXPECT_NE(names::namespace_error("/uav 1").find("' '"), std::string::npos);
  EXPECT_NE(names::namespace_error("/" + std::string(300, 'a')).find("longer"), std::string::npos);
  EXPECT_THROW(names::validate_namespace("/a/"), names::NameError);
  EXPECT_THROW(names::validate_namespace("/a/"), std::invalid_argument);
}

TEST(Names, NodeNames)
{
  EXPECT_EQ(names::node_name_error("controller"), "");
  EXPECT_EQ(names::node_name_error("_x9"), "");
  EXPECT_NE(names::node_name_error(""), "");
  EXPECT_NE(names::node_name_error("9x").find("digit"), std::string::npos);
  EXPECT_NE(names::node_name_error("uav1/controller").find("'/'"), std::string::npos);
  EXPECT_NE(names::node_name_error("ctl.x"), "");
  EXPECT_NO_THROW(names::validate_node_name("sim"));
  EXPECT_THROW(names::validate_node_name("s~m"), names::NameError);
}

TEST(Names, TopicNames)
{
  for (const char* t : {"/clock", "state", "mission/path", "/uav1/sensors/gnss", "~", "~/status", "_x"})
    EXPECT_EQ(names::topic_name_error(t), "") << t;
  for (const char* t : {"", "/", "state/", "/a//b", "//a", "1state", "/uav1/2x", "a-b", "a~", "~x", "~/", "a/~/b", "a b"})
    EXPECT_NE(names::topic_name_error(t), "") << t;
  EXPECT_NE(names::topic_name_error("/uav1/2x").find("'2x'"), std::string::npos);
}

TEST(Names, NormalizeNamespaceMakesAbsolute)
{
  EXPECT_EQ(names::normalize_namespace(""), "/");
  EXPECT_EQ(names::normalize_namespace("uav1"), "/uav1");
  EXPECT_EQ(names::normalize_namespace("/uav1"), "/uav1");
  EXPECT_THROW(names::normalize_namespace("uav1/"), names::NameError);
}

TEST(Names, FullyQualifiedNodeName)
{
  EXPECT_EQ(names::fully_qualified_node_name("/", "sim"), "/sim");
  EXPECT_EQ(names::fully_qualified_node_name("/uav1", "controller"), "/uav1/controller");
  EXPECT_THROW(names::fully_qualified_node_name("uav1", "controller"), names::NameError);
}

TEST(Names, ResolvesRelativeAgainstNamespace)
{
  EXPECT_EQ(names::resolve_topic_name("state", "/uav1", "controller"), "/uav1/state");
  EXPECT_EQ(names::resolve_topic_name("mission/path", "/fleet/uav2", "x"), "/fleet/uav2/mission/path");
  EXPECT_EQ(names::resolve_topic_name("state", "/", "controller"), "/state");
  EXPECT_EQ(names::resolve_topic_name("/clock", "/uav1", "controller"), "/clock");
  EXPECT_EQ(names::resolve_topic_name("~", "/uav1", "controller"), "/uav1/controller");
  EXPECT_EQ(names::resolve_topic_name("~/status", "/uav1", "controller"), "/uav1/controller/status");
  EXPECT_EQ(names::resolve_topic_name("~/status", "/", "sim"), "/sim/status");
  EXPECT_THROW(names::resolve_topic_name("state/", "/uav1", "controller"), names::NameError);
  EXPECT_THROW(names::resolve_topic_name("state", "/uav1/", "controller"), names::NameError);
  EXPECT_THROW(names::resolve_topic_name("~/s", "/uav1", "9c"), names::NameError);
  EXPECT_THROW(names::resolve_topic_name("tt", "/" + std::string(244, 'a'), "c"), names::NameError);
}

TEST(Names, DdsMappingAddsRtPrefix)
{
  EXPECT_EQ(names::to_dds_topic_name("/uav1/state"), "rt/uav1/state");
  EXPECT_EQ(names::to_dds_topic_name("/clock"), "rt/clock");
  EXPECT_THROW(names::to_dds_topic_name("state"), names::NameError);  // relative: resolve first
  EXPECT_THROW(names::to_dds_topic_name("/a//b"), names::NameError);
  EXPECT_EQ(names::from_dds_topic_name("rt/uav1/state"), "/uav1/state");
  EXPECT_THROW(names::from_dds_topic_name("rq/uav1/srvRequest"), names::NameError);
  EXPECT_THROW(names::from_dds_topic_name("rt/"), names::NameError);
  EXPECT_EQ(names::from_dds_topic_name(names::to_dds_topic_name("/a/b_c")), "/a/b_c");
}
