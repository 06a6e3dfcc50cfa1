// The contract's DDS type names follow rmw's convention, and the spellings convert both ways.
#include <gtest/gtest.h>
#include <fastdds/dds/topic/TypeSupport.hpp>

#include <set>
#include <string>

#include "curvetrack_msgs/idl_text.hpp"
#include "curvetrack_msgs/type_names.hpp"
#include "dds/endpoint.hpp"
#include "dds/message_types.hpp"

namespace curvetrack::dds {
namespace {

using curvetrack_msgs::dds_type_name;
using curvetrack_msgs::idl_type_name;
using curvetrack_msgs::ros_type_name;

TEST(TypeNames, EveryContractTypeHasRmwsNameAndItsIdl)
{
  std::set<std::string> names;
  for_each_message_type([&](auto tag) {
    using Traits = MessageTraits<typename decltype(tag)::type>;
    const std::string name = Traits::kName;
    EXPECT_EQ(std::string(Traits::kTypeName), "curvetrack_msgs::msg::dds_::" + name + "_");
    EXPECT_EQ(idl_type_name(Traits::kTypeName), Traits::kIdlName);
    EXPECT_EQ(dds_type_name(Traits::kIdlName), Traits::kTypeName);
    EXPECT_EQ(ros_type_name(Traits::kTypeName), Traits::kRosName);
    EXPECT_EQ(dds_type_name(Traits::kRosName), Traits::kTypeName);
    // The DDS name finds the IDL that defines the struct under its IDL name.
    const std::string idl = curvetrack_msgs::self_contained_idl(Traits::kTypeName);
    EXPECT_NE(idl.find("struct " + name + "\n"), std::string::npos) << name;
    EXPECT_EQ(idl, curvetrack_msgs::self_contained_idl(Traits::kIdlName));
    // What is registered with the participant has the DDS name.
    const curvetrack::dds::TypeInfo info = curvetrack::dds::type_info<typename decltype(tag)::type>();
    EXPECT_EQ(info.type_name, Traits::kTypeName);
    eprosima::fastdds::dds::TypeSupport support(info.make());
    EXPECT_EQ(support.get_type_name(), Traits::kTypeName);
    names.insert(Traits::kTypeName);
  });
  EXPECT_EQ(names.size(), 16u);
}

TEST(TypeNames, SpellingsConvertAndForeignNamesStayAsTheyAre)
{
  EXPECT_EQ(idl_type_name("std_msgs/msg/Header"), "std_msgs::msg::Header");
  EXPECT_EQ(dds_type_name("example_interfaces::srv::AddTwoInts"), "example_interfaces::srv::dds_::AddTwoInts_");
  EXPECT_EQ(ros_type_name("a::action::dds_::Fly_"), "a/action/Fly");
  EXPECT_EQ(idl_type_name("p::msg::dds_::Name__"), "p::msg::Name_") << "only the one trailing _ is rmw's";
  for (const char* foreign : {"Greeting", "HelloWorld", "a::b::C", "p::msg::dds_::NoUnderscore", "p::msg::dds_::_",
                              "p/msg/", "p::msg::T::U", "/msg/T", "p/msg/T-1", ""}) {
    EXPECT_EQ(idl_type_name(foreign), foreign);
    EXPECT_EQ(dds_type_name(foreign), foreign);
    EXPECT_EQ(ros_type_name(foreign), foreign);
  }
  EXPECT_TRUE(curvetrack_msgs::self_contained_idl("other_msgs::msg::dds_::Path_").empty()) << "not our package";
  EXPECT_TRUE(curvetrack_msgs::self_contained_idl("Path").empty());
}

}  // namespace
}  // namespace curvetrack::dds
