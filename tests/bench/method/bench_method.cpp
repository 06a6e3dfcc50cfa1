// The method's hot paths: one policy evaluation (the controller's per-step work), one least-squares
// policy evaluation of 200 samples (the learner's per-iteration work), one offline episode of
// 60 s at 50 Hz.
#include <benchmark/benchmark.h>

#include "learning/closed_loop.hpp"
#include "learning/policy_evaluation.hpp"
#include "learning/policy_iteration.hpp"
#include "path/path_file.hpp"

namespace {

using namespace curvetrack;

const path::PathFile& training_path()
{
  static const path::PathFile f = path::load_path_file(std::string(CURVETRACK_SOURCE_DIR) + "/deploy/paths/training.yaml");
  return f;
}

control::CriticPolicy policy(const std::string& basis)
{
  control::CriticPolicy p;
  p.basis = basis == "trig9" ? control::make_basis("trig9", {50.0}) : control::make_basis(basis);
  p.weights = learning::lqr_initial_weights(*p.basis, 19.0, p.cost);
  return p;
}

void BM_PolicyCommand(benchmark::State& state, const std::string& basis)
{
  const control::CriticPolicy p = policy(basis);
  Eigen::Vector3d e(12.0, -30.0, 1.2);
  for (auto _ : state) {
    const control::PolicyCommand c = p.command(e, 19.0, 0.002);
    benchmark::DoNotOptimize(c);
    e.x() += 1e-9;
  }
}
BENCHMARK_CAPTURE(BM_PolicyCommand, paper9, std::string("paper9"));
BENCHMARK_CAPTURE(BM_PolicyCommand, trig9, std::string("trig9"));

void BM_LeastSquares200(benchmark::State& state)
{
  std::shared_ptr<const control::CriticBasis> basis = control::make_basis("trig9", {50.0});
  learning::PolicyIterationSettings s;
  s.batch_size = 200;
  const learning::PolicyIteration pi(training_path().path, basis, s);
  learning::StartSampler sampler(training_path().path, s.starts, 1);
  const Eigen::VectorXd W = learning::lqr_initial_weights(*basis, 19.0, s.cost);
  const auto batch = pi.collect(W, 0, sampler, nullptr, nullptr);
  for (auto _ : state) {
    const learning::EvaluationResult r = learning::evaluate_least_squares(*basis, W, batch, learning::LeastSquaresParams{});
    benchmark::DoNotOptimize(r.weights.data());
  }
}
BENCHMARK(BM_LeastSquares200);

void BM_Episode60s50Hz(benchmark::State& state)
{
  const learning::EpisodeRunner runner(training_path().path);
  control::IrlController c(policy("trig9"));
  learning::EpisodeSettings s;
  s.duration = 60.0;
  s.dt = 0.02;
  s.e0 = {20.0, -30.0, 2.0};
  s.s0 = 200.0;
  for (auto _ : state) {
    const learning::EpisodeResult r = runner.run(c, s);
    benchmark::DoNotOptimize(r.cost);
  }
}
BENCHMARK(BM_Episode60s50Hz)->Unit(benchmark::kMillisecond);

}  // namespace
