// The seeded malformed samples of tests/support/hostile_samples.hpp, which the fuzz test
// (tests/integration/interop/test_hostile_samples.cpp) sends to the services over Fast DDS: here,
// without DDS, every one of them is refused by the rules of dds/sample_rules.hpp, future stamps
// included (Policy samples
// with a wrong basis are the controller's check: they must pass the rules and reach it), and
// every defect of every type occurs.
#include <gtest/gtest.h>

#include <array>
#include <map>
#include <string>

#include "dds/message_types.hpp"
#include "dds/sample_rules.hpp"
#include "support/hostile_samples.hpp"

namespace curvetrack::dds {
namespace {

using test::Defect;
constexpr std::uint32_t kSeed = 11;
constexpr std::uint32_t kSamples = 10000;

// What the subscription's guard says of m: the rules, then the stamps against the system clock.
template <class Msg>
std::optional<SampleProblem> refusal(const Msg& m)
{
  std::optional<SampleProblem> problem = sample_problem(m);
  if (!problem) problem = future_stamp_problem(m, system_now_ns());
  return problem;
}

TEST(HostileSampleRules, EveryMalformedSampleOfEveryTypeIsRefusedByARuleOrReachesTheServicesCheck)
{
  for_each_message_type([&](auto tag) {
    using Msg = typename decltype(tag)::type;
    const std::string type = MessageTraits<Msg>::kName;
    std::array<unsigned, test::kDefects> seen{};
    std::map<std::string, unsigned> fields;  // the refused fields' names, without indices
    unsigned refused = 0;
    for (std::uint32_t k = 0; k < kSamples; ++k) {
      const test::HostileSample<Msg> s = test::make_hostile_sample<Msg>(kSeed, k);
      ++seen[static_cast<std::size_t>(s.defect)];
      const std::optional<SampleProblem> problem = refusal(s.msg);
      if (s.defect == Defect::basis) {
        EXPECT_FALSE(problem) << type << " sample " << k << ": " << problem->field << ": " << problem->why;
        continue;
      }
      ASSERT_TRUE(problem) << type << " sample " << k << " (" << test::defect_name(s.defect) << ") passes the rules";
      ++refused;
      std::string field = problem->field;
      for (std::size_t at; (at = field.find('[')) != std::string::npos;) field.erase(at, field.find(']', at) - at + 1);
      ++fields[field];
    }
    // Each defect that the type has a field for occurs.
    EXPECT_GT(seen[static_cast<std::size_t>(Defect::stamp)], 0u) << type;
    if (type != "Clock" && type != "Diagnostics") {  // the two have no number
      for (Defect d : {Defect::non_finite, Defect::huge}) {
        EXPECT_GT(seen[static_cast<std::size_t>(d)], 1000u) << type << " " << test::defect_name(d);
      }
    }
    if (type == "Policy") {
      EXPECT_GT(seen[static_cast<std::size_t>(Defect::basis)], 100u);
    }
    EXPECT_GE(refused + seen[static_cast<std::size_t>(Defect::basis)], kSamples) << type;
    std::string names;
    for (const auto& [f, n] : fields) names += " " + f;
    RecordProperty(type, names);
  });
}

TEST(HostileSampleRules, EveryDefectOccursForTheTypesThatHaveItsField)
{
  std::array<unsigned, test::kDefects> vehicle{}, diagnostics{}, path{}, mission{};
  for (std::uint32_t k = 0; k < kSamples; ++k) {
    ++vehicle[static_cast<std::size_t>(test::make_hostile_sample<curvetrack_msgs::msg::VehicleState>(kSeed, k).defect)];
    ++diagnostics[static_cast<std::size_t>(
        test::make_hostile_sample<curvetrack_msgs::msg::Diagnostics>(kSeed, k).defect)];
    ++mission[static_cast<std::size_t>(
        test::make_hostile_sample<curvetrack_msgs::msg::MissionRequest>(kSeed, k).defect)];
  }
  for (std::uint32_t k = 0; k < 2000; ++k)
    ++path[static_cast<std::size_t>(test::make_hostile_sample<curvetrack_msgs::msg::Path>(kSeed, k).defect)];
  EXPECT_GT(vehicle[static_cast<std::size_t>(Defect::code)], 100u);
  EXPECT_GT(vehicle[static_cast<std::size_t>(Defect::text)], 10u);
  EXPECT_GT(diagnostics[static_cast<std::size_t>(Defect::oversized)], 0u);
  EXPECT_GT(mission[static_cast<std::size_t>(Defect::oversized)], 0u);
  EXPECT_EQ(path[static_cast<std::size_t>(Defect::code)], 0u) << "Path has no code";
}

TEST(HostileSampleRules, TheSequenceIsTheSameForOneSeedAndDiffersForAnother)
{
  for (std::uint32_t k = 0; k < 200; ++k) {
    const auto a = test::make_hostile_sample<curvetrack_msgs::msg::MissionRequest>(kSeed, k);
    const auto b = test::make_hostile_sample<curvetrack_msgs::msg::MissionRequest>(kSeed, k);
    EXPECT_EQ(a.defect, b.defect);
    // NaN != NaN: compare what the rules say.
    ASSERT_TRUE(refusal(a.msg) && refusal(b.msg)) << k;
    EXPECT_EQ(refusal(a.msg)->field, refusal(b.msg)->field) << k;
  }
  unsigned different = 0;
  for (std::uint32_t k = 0; k < 200; ++k)
    different += test::make_hostile_sample<curvetrack_msgs::msg::VehicleState>(kSeed, k).msg.x() !=
                 test::make_hostile_sample<curvetrack_msgs::msg::VehicleState>(kSeed + 1, k).msg.x();
  EXPECT_GT(different, 150u);
}

}  // namespace
}  // namespace curvetrack::dds
