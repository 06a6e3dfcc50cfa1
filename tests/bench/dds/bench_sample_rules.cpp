// What the subscription guard's rules (dds/sample_rules.hpp) cost per received sample that passes
// them: a VehicleState (49 covariance entries), a Path as the planner publishes it and one at the
// limit of 100 000 samples.
//   build/bench/bench_sample_rules
#include <benchmark/benchmark.h>

#include "dds/sample_rules.hpp"

namespace {

namespace msg = curvetrack_msgs::msg;
using curvetrack::dds::sample_problem;

void BM_VehicleState(benchmark::State& state)
{
  msg::VehicleState s;
  s.x(1200.0);
  s.y(-300.0);
  s.v(19.0);
  for (std::size_t i = 0; i < s.covariance().size(); ++i) s.covariance()[i] = 0.01 * static_cast<double>(i);
  for (auto _ : state) benchmark::DoNotOptimize(sample_problem(s));
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_VehicleState);

void BM_Path(benchmark::State& state)
{
  msg::Path p;
  p.v_d(19.0);
  p.control_points().resize(5);
  p.samples().resize(static_cast<std::size_t>(state.range(0)));
  for (std::size_t i = 0; i < p.samples().size(); ++i) {
    p.samples()[i].s(5.0 * static_cast<double>(i));
    p.samples()[i].x(5.0 * static_cast<double>(i));
    p.samples()[i].kappa(0.002);
  }
  for (auto _ : state) benchmark::DoNotOptimize(sample_problem(p));
  state.SetItemsProcessed(state.iterations());
}
// 646: the training path (3229 m) at the planner's default 5 m spacing; 100000: the limit.
BENCHMARK(BM_Path)->Arg(646)->Arg(100000);

}  // namespace
