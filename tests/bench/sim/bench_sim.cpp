// In-process sim steps/s per model: one Simulator step (outputs at t_k incl. sensors, command,
// advance) for one vehicle, dt = 0.02 s.
#include <benchmark/benchmark.h>

#include <cmath>

#include "sim/sim.hpp"

namespace {

void run(benchmark::State& state, curvetrack::sim::VehicleModel model, curvetrack::sim::GustLevel gusts)
{
  curvetrack::sim::SimParams p;
  p.model = model;
  p.gusts = gusts;
  p.vehicles = {"/uav1"};
  curvetrack::sim::Simulator sim(p);
  double t = 0.0;
  for (auto _ : state) {
    auto out = sim.begin_step();
    benchmark::DoNotOptimize(out);
    sim.set_command(0, 19.0 + std::sin(0.3 * t), 0.2 * std::sin(0.25 * t));
    sim.end_step();
    t += p.dt;
  }
  state.counters["steps/s"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

void BM_SimStep_Kinematic(benchmark::State& s) { run(s, curvetrack::sim::VehicleModel::kKinematic, curvetrack::sim::GustLevel::kNone); }
void BM_SimStep_KinematicModerateGusts(benchmark::State& s) { run(s, curvetrack::sim::VehicleModel::kKinematic, curvetrack::sim::GustLevel::kModerate); }
void BM_SimStep_FixedWing(benchmark::State& s) { run(s, curvetrack::sim::VehicleModel::kFixedWing, curvetrack::sim::GustLevel::kNone); }
void BM_SimStep_FixedWingModerateGusts(benchmark::State& s) { run(s, curvetrack::sim::VehicleModel::kFixedWing, curvetrack::sim::GustLevel::kModerate); }

}  // namespace

BENCHMARK(BM_SimStep_Kinematic);
BENCHMARK(BM_SimStep_KinematicModerateGusts);
BENCHMARK(BM_SimStep_FixedWing);
BENCHMARK(BM_SimStep_FixedWingModerateGusts);
