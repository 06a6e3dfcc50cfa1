#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

#include "learning/policy_file.hpp"
#include "learning/training_config.hpp"

namespace curvetrack::learning {
namespace {

const char* const kGood =
    "basis: trig9\n"
    "basis_params: [50.0]\n"
    "weights: [1, 2, 3, 4, 5, 6, 7, 8, 9]\n"
    "Q: [[1,0,0],[0,1,0],[0,0,1]]\n"
    "R: [[1,0],[0,2]]\n"
    "box: {v_min: 14, v_max: 24, w_max: 0.6}\n"
    "v_d: 19\n";

TEST(PolicyFile, RoundTripsExactly)
{
  PolicyFile p = parse_policy_yaml(kGood, "good.yaml");
  EXPECT_EQ(p.policy.basis->name(), "trig9");
  EXPECT_DOUBLE_EQ(p.policy.cost.r[1], 2.0);
  p.policy.weights[0] = 0.1 + 0.2;  // needs all 17 digits
  p.iteration = 7;
  p.converged = true;
  p.residual = 0.25;
  const PolicyFile back = parse_policy_yaml(policy_to_yaml(p, "a comment"), "back.yaml");
  EXPECT_EQ(back.policy.weights, p.policy.weights);
  EXPECT_EQ(back.policy.basis->params(), p.policy.basis->params());
  EXPECT_EQ(back.iteration, 7);
  EXPECT_TRUE(back.converged);
  EXPECT_DOUBLE_EQ(back.residual, 0.25);
  EXPECT_DOUBLE_EQ(back.policy.box.w_max, 0.6);
}

struct BadCase {
  std::string from, to, key;
  int line;
};

TEST(PolicyFile, StrictLoaderNamesFileKeyAndLine)
{
  const std::vector<BadCase> cases = {
      {"v_d: 19\n", "v_d: 19\nextra: 1\n", "extra", 8},
      {"weights: [1, 2, 3, 4, 5, 6, 7, 8, 9]", "weights: [1, 2, 3]", "weights", 3},
      {"basis: trig9", "basis: nine", "basis", 1},
      {"R: [[1,0],[0,2]]", "R: [[1,0.5],[0,2]]", "R", 5},
      {"v_d: 19", "v_d: 30", "v_d", 7},
      {"v_d: 19", "v_d: fast", "v_d", 7},
      {"box: {v_min: 14, v_max: 24, w_max: 0.6}", "box: {v_min: 14, v_max: 24, w_mx: 0.6}", "box.w_max", 6},
      {"weights: [1, 2, 3, 4, 5, 6, 7, 8, 9]", "weights: [1, 2, 3, 4, .nan, 6, 7, 8, 9]", "weights[4]", 3},
      {"Q: [[1,0,0],[0,1,0],[0,0,1]]", "Q: [[1,0,0],[0,-1,0],[0,0,1]]", "Q", 4},
  };
  for (const BadCase& c : cases) {
    std::string text = kGood;
    text.replace(text.find(c.from), c.from.size(), c.to);
    try {
      parse_policy_yaml(text, "bad.yaml");
      ADD_FAILURE() << "accepted: " << c.to;
    } catch (const InputError& e) {
      EXPECT_EQ(e.file(), "bad.yaml");
      EXPECT_EQ(e.key(), c.key) << e.what();
      EXPECT_EQ(e.line(), c.line) << e.what();
    }
  }
  EXPECT_THROW(parse_policy_yaml("basis: [unclosed\n", "s.yaml"), InputError);
  EXPECT_THROW(load_policy_file("/nonexistent/policy.yaml"), InputError);
}

TEST(TrainingConfig, ResolvesPathsAndRefusesUnknownKeys)
{
  const std::string dir = ::testing::TempDir();
  const std::string file = dir + "/method_train.yaml";
  {
    std::ofstream out(file);
    out << "path: paths/p.yaml\nbasis: paper9\ninitial: [0.1, 0.1, 0.5, 0.1, 0.1, 0.1, 0.1, 0.1, 0.5]\nrule: gradient\nalpha: 0.2\n";
  }
  const TrainingConfig c = load_training_config(file);
  EXPECT_EQ(c.path_file, (std::filesystem::path(dir) / "paths/p.yaml").lexically_normal().string());
  EXPECT_FALSE(c.initial_lqr);
  EXPECT_EQ(c.settings.rule, UpdateRule::gradient);
  EXPECT_DOUBLE_EQ(c.settings.gradient.alpha, 0.2);
  {
    std::ofstream out(file);
    out << "path: p.yaml\nbasis: paper9\nbatch_sise: 10\n";
  }
  try {
    load_training_config(file);
    ADD_FAILURE() << "unknown key accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "batch_sise");
    EXPECT_EQ(e.line(), 3);
  }
  {
    std::ofstream out(file);
    out << "path: p.yaml\nbasis: paper9\ninitial: [1, 2]\n";
  }
  EXPECT_THROW(load_training_config(file), InputError);
  std::remove(file.c_str());
}

}  // namespace
}  // namespace curvetrack::learning
