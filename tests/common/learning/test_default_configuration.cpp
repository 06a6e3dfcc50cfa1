// The default configuration (deploy/training/default.yaml) on the paper's protocol: it converges
// within 30 iterations, and its policy brings >= 95% of 200 random starts in the training box to
// |y_e| < 2 m within 60 s with a mean cost J below both its initial policy's and the paper's W(23)'s
// on the same starts.
#include <gtest/gtest.h>

#include <iostream>

#include "learning/policy_iteration.hpp"
#include "learning/training_config.hpp"
#include "path/path_file.hpp"

namespace curvetrack::learning {
namespace {

TEST(DefaultConfiguration, ConvergesAndBeatsItsInitialPolicyAndThePapersW23)
{
  TrainingConfig cfg = load_training_config(std::string(CURVETRACK_SOURCE_DIR) + "/deploy/training/default.yaml");
  const path::PathFile pf = path::load_path_file(cfg.path_file);
  if (!cfg.v_d_given) cfg.settings.v_d = pf.v_d;
  ASSERT_LE(cfg.settings.max_iterations, 30);
  const PolicyIteration pi(pf.path, cfg.basis, cfg.settings);
  const Eigen::VectorXd W0 = cfg.initial_lqr ? lqr_initial_weights(*cfg.basis, cfg.settings.v_d, cfg.settings.cost) : cfg.initial_weights;
  const TrainingResult trained = pi.run(W0);
  ASSERT_TRUE(trained.converged) << "after " << trained.iterations << " iterations";
  EXPECT_LE(trained.iterations, 30);

  TrackingSettings ts;
  ts.starts = 200;
  ts.seed = 2024;  // not the training seed
  ts.box = StartBox{50.0, 50.0, 3.14159265358979323846};
  ts.v_d = cfg.settings.v_d;
  ts.cost = cfg.settings.cost;
  const EpisodeRunner runner(pf.path);
  const auto starts = random_starts(pf.path, ts);

  control::IrlController learned(pi.policy(trained.weights));
  control::IrlController initial(pi.policy(W0));
  control::CriticPolicy paper = pi.policy(Eigen::VectorXd());
  paper.basis = control::make_basis("paper9");
  paper.weights.resize(9);
  paper.weights << 0.329, 0.002, 0.574, 0.102, 0.074, 0.120, 0.100, 0.103, 3.204;
  control::IrlController w23(paper);

  const TrackingSummary l = evaluate_tracking(runner, learned, starts, ts);
  const TrackingSummary i = evaluate_tracking(runner, initial, starts, ts);
  const TrackingSummary p = evaluate_tracking(runner, w23, starts, ts);
  EXPECT_GE(l.fraction_converged, 0.95);
  EXPECT_LT(l.mean_cost, i.mean_cost);
  EXPECT_LT(l.mean_cost, p.mean_cost);
  EXPECT_EQ(l.outside_box, 0);
  std::cout << "learned: converged " << l.fraction_converged << " J " << l.mean_cost << " | initial: " << i.fraction_converged << " J " << i.mean_cost
            << " | W(23): " << p.fraction_converged << " J " << p.mean_cost << "\n";
}

}  // namespace
}  // namespace curvetrack::learning
