// The ros2msg schemas built from the embedded .msg files: every contract type has one, laid out
// as the MCAP registry and rosbag2 do (the type's text, then each type it uses once, after a line
// of 80 '=' and "MSG: <package>/<Type>"), and a type that is not there gives none.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "curvetrack_msgs/msg_text.hpp"
#include "dds/message_types.hpp"

namespace curvetrack::dds {
namespace {

using curvetrack_msgs::msg_dependencies;
using curvetrack_msgs::msg_files;
using curvetrack_msgs::ros2msg_schema;

const std::string kSeparator = "\n" + std::string(80, '=') + "\n";

std::size_t count(const std::string& text, const std::string& part)
{
  std::size_t n = 0;
  for (std::size_t at = text.find(part); at != std::string::npos; at = text.find(part, at + 1)) ++n;
  return n;
}

TEST(MsgText, EveryContractTypeHasASchemaThatStartsWithItsOwnMsg)
{
  for_each_message_type([&](auto tag) {
    using Traits = MessageTraits<typename decltype(tag)::type>;
    const std::string schema = ros2msg_schema(Traits::kTypeName);
    ASSERT_FALSE(schema.empty()) << Traits::kName;
    EXPECT_EQ(schema, ros2msg_schema(Traits::kRosName)) << "any spelling of the name";
    EXPECT_EQ(schema, ros2msg_schema(Traits::kIdlName));
    const std::string& own = msg_files().at(Traits::kRosName);
    EXPECT_EQ(schema.compare(0, own.size(), own), 0) << "the type's own text comes first, with no delimiter";
    // Every contract type but Clock has a header, and every one a stamp: each follows once.
    const bool clock = std::string(Traits::kName) == "Clock";
    EXPECT_EQ(count(schema, kSeparator + "MSG: std_msgs/Header\n"), clock ? 0u : 1u) << schema;
    EXPECT_EQ(count(schema, kSeparator + "MSG: builtin_interfaces/Time\n"), 1u) << schema;
    EXPECT_EQ(count(schema, kSeparator), count(schema, "\nMSG: ")) << "each delimiter names its type";
  });
}

TEST(MsgText, DependenciesFollowDepthFirstInSortedOrderOnce)
{
  const auto& files = msg_files();
  const std::string schema = ros2msg_schema("curvetrack_msgs/msg/Path");
  const std::string expected = files.at("curvetrack_msgs/msg/Path") + kSeparator + "MSG: curvetrack_msgs/InputBox\n" +
                               files.at("curvetrack_msgs/msg/InputBox") + kSeparator +
                               "MSG: curvetrack_msgs/PathSample\n" + files.at("curvetrack_msgs/msg/PathSample") +
                               kSeparator + "MSG: curvetrack_msgs/Point2\n" + files.at("curvetrack_msgs/msg/Point2") +
                               kSeparator + "MSG: std_msgs/Header\n" + files.at("std_msgs/msg/Header") + kSeparator +
                               "MSG: builtin_interfaces/Time\n" + files.at("builtin_interfaces/msg/Time");
  EXPECT_EQ(schema, expected);
  // Clock uses Time directly: no Header.
  EXPECT_EQ(ros2msg_schema("curvetrack_msgs/msg/Clock"), files.at("curvetrack_msgs/msg/Clock") + kSeparator +
                                                             "MSG: builtin_interfaces/Time\n" +
                                                             files.at("builtin_interfaces/msg/Time"));
}

TEST(MsgText, DependenciesOfAText)
{
  const std::string text =
      "# Point2 in a comment is not a field\n"
      "uint8 KIND_A=0  # a constant\n"
      "std_msgs/Header header\n"
      "  Point2[] points\n"
      "Point2[3] three\n"
      "InputBox[<=4] boxes\n"
      "string<=10 name\n"
      "float64[] values\n"
      "other_msgs/msg/Thing thing\n";
  EXPECT_EQ(msg_dependencies(text, "pkg"),
            (std::vector<std::string>{"other_msgs/msg/Thing", "pkg/InputBox", "pkg/Point2", "std_msgs/Header"}));
}

TEST(MsgText, UnknownTypesHaveNoSchema)
{
  EXPECT_TRUE(ros2msg_schema("curvetrack_msgs/msg/Nothing").empty());
  EXPECT_TRUE(ros2msg_schema("std_msgs/msg/String").empty());
  EXPECT_TRUE(ros2msg_schema("Path").empty());
  EXPECT_TRUE(ros2msg_schema("").empty());
  // The dependencies are there to complete our schemas, and have one themselves.
  EXPECT_EQ(ros2msg_schema("std_msgs/msg/Header"), msg_files().at("std_msgs/msg/Header") + kSeparator +
                                                       "MSG: builtin_interfaces/Time\n" +
                                                       msg_files().at("builtin_interfaces/msg/Time"));
}

}  // namespace
}  // namespace curvetrack::dds
