// Speed of the path queries that run in the control loop (50 Hz), the sim and the training loops.
#include <benchmark/benchmark.h>

#include <random>
#include <vector>

#include "path/feasibility.hpp"
#include "path/path_file.hpp"

using namespace curvetrack::path;

namespace {

const std::string kHilFile = std::string(CURVETRACK_SOURCE_DIR) + "/deploy/paths/hil.yaml";

const PathFile& hil()
{
  static const PathFile file = load_path_file(kHilFile);
  return file;
}

std::vector<double> random_arc_lengths(double length, size_t count)
{
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> s(0.0, length);
  std::vector<double> values(count);
  for (double& v : values) v = s(rng);
  return values;
}

void BM_PathAt_Random(benchmark::State& state)
{
  const Path& path = hil().path;
  const std::vector<double> s = random_arc_lengths(path.length(), 4096);
  size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(path.at(s[i]));
    i = (i + 1) & 4095;
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_PathAt_Random);

void BM_PathAt_Sequential(benchmark::State& state)
{
  // The VTP at 50 Hz and 15 m/s: 0.3 m per step.
  const Path& path = hil().path;
  double s = 0.0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(path.at(s));
    s += 0.3;
    if (s > path.length()) s -= path.length();
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_PathAt_Sequential);

void BM_Nearest_WithHint(benchmark::State& state)
{
  // A vehicle 8 m off the path, moving 0.3 m per step; hint = last answer, +-50 m window.
  const Path& path = hil().path;
  std::vector<std::pair<double, double>> positions;
  for (double s = 0.0; s < path.length(); s += 0.3) {
    const PathPoint p = path.at(s);
    positions.push_back({p.x - 8.0 * std::sin(p.psi), p.y + 8.0 * std::cos(p.psi)});
  }
  size_t i = 0;
  double hint = 0.0;
  for (auto _ : state) {
    hint = path.nearest(positions[i].first, positions[i].second, hint, 50.0);
    benchmark::DoNotOptimize(hint);
    if (++i == positions.size()) i = 0;
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_Nearest_WithHint);

void BM_Nearest_Global(benchmark::State& state)
{
  const Path& path = hil().path;
  std::mt19937 rng(2);
  std::uniform_real_distribution<double> x(-600.0, 600.0), y(-600.0, 600.0);
  std::vector<std::pair<double, double>> points(1024);
  for (auto& p : points) p = {x(rng), y(rng)};
  size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(path.nearest(points[i].first, points[i].second));
    i = (i + 1) & 1023;
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_Nearest_Global);

void BM_Construct_HilPath(benchmark::State& state)
{
  const std::vector<Eigen::Vector2d> waypoints = hil().waypoints_enu;
  for (auto _ : state) {
    Path path(waypoints, true);
    benchmark::DoNotOptimize(path.length());
  }
}
BENCHMARK(BM_Construct_HilPath)->Unit(benchmark::kMicrosecond);

void BM_Load_HilFile(benchmark::State& state)
{
  for (auto _ : state) benchmark::DoNotOptimize(load_path_file(kHilFile).path.length());
}
BENCHMARK(BM_Load_HilFile)->Unit(benchmark::kMicrosecond);

void BM_Feasibility_Hil(benchmark::State& state)
{
  const Path& path = hil().path;
  for (auto _ : state) benchmark::DoNotOptimize(check_feasibility(path, 15.0, curvetrack::InputBox{10.0, 18.0, 0.6}));
}
BENCHMARK(BM_Feasibility_Hil)->Unit(benchmark::kMicrosecond);

}  // namespace
