// The sim's run summary, without DDS: the YAML written at exit (stdout and summary_file) and the
// one line per vehicle the launcher repeats last. Built from the Simulator and the figures the node
// collected (lockstep counters, the controller's tracking error, samples written per topic).
#pragma once

#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "sim/sim.hpp"
#include "sim/sim_params.hpp"

namespace curvetrack::sim {

struct VehicleRunFigures {
  std::uint64_t lockstep_timeouts = 0;
  std::uint64_t ignored_commands = 0;
  std::uint64_t missed_periods = 0;  // realtime (LoopTiming)
  std::size_t tracking_samples = 0;  // control/tracking samples received
  double y_e_rmse = std::numeric_limits<double>::quiet_NaN();
  double y_e_rmse_late = std::numeric_limits<double>::quiet_NaN();  // after the first 20 s
  // Samples written per topic (relative name), in the order printed; unpublished topics absent.
  std::vector<std::pair<std::string, std::uint64_t>> published;
};

// Realtime: a step's outputs written -> the first command answering it arrives (LoopTiming).
struct RealtimeLoopFigures {
  std::uint64_t samples = 0;
  double p50_ms = std::numeric_limits<double>::quiet_NaN();
  double p99_ms = std::numeric_limits<double>::quiet_NaN();
  double max_ms = std::numeric_limits<double>::quiet_NaN();
  std::uint64_t missed_periods = 0;
};

struct RunFigures {
  double wall_seconds = 0.0;
  std::uint64_t rejected_paths = 0;
  std::uint64_t throttled_steps = 0;
  std::uint64_t unpublished_samples = 0;
  std::uint64_t clock_published = 0;
  std::optional<RealtimeLoopFigures> realtime_loop;  // realtime mode only
  std::vector<VehicleRunFigures> vehicles;           // one per vehicle of the Simulator
};

// "# curvetrack-sim run summary\n..." (YAML): the final truth to the last digit, so two lockstep
// runs with the same inputs compare equal here.
std::string run_summary(const SimParams& params, const Simulator& sim, const RunFigures& figures);
// "curvetrack-sim: summary: /uav1: N steps (T s), y_e RMSE ..., min z ..., crashed or not\n" per vehicle.
std::string summary_lines(const Simulator& sim, const RunFigures& figures);

}  // namespace curvetrack::sim
