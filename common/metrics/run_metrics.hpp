// The metrics of one run (one controller flying one path), docs/algorithm.md section 9, from plain
// time series — what the controller reported (control/tracking), what it commanded
// (control/command), the path and its input box, and the sim's clipping counter. No DDS, no files:
// curvetrack-report fills RunData from a recording; tests and other tools fill it directly.
//
// Definitions (t0 = time of the first tracking sample, W = convergence_window):
//   cross_track_rmse       RMS of y_e over t >= t0 + W  (time-weighted, signal_metrics.hpp)
//   cross_track_rmse_all   RMS of y_e over the whole run
//   heading_rmse(_all)     RMS of psi_e, same windows [rad]
//   along_track_rmse(_all) RMS of x_e, same windows [m]
//   max_cross_track_near_curvature_changes
//                          max |y_e| over the samples with t >= t0 + W whose VTP arc length s lies
//                          within corner_half_width of a curvature change point
//                          (curvature_events.hpp); NaN if the path has none or no sample is near one
//   cost                   J = integral of cost_rate dt over the whole run (E(x_e) + U(u_tilde))
//   control_effort         integral of u_tilde' R u_tilde dt with R = I (Table 1), i.e.
//                          effort_v + effort_w = integral u_tilde_v^2 dt + integral u_tilde_w^2 dt,
//                          over the whole run: the feedback the controller added to the feed-forward
//   commands_outside_box   commands with u_v outside [v_min, v_max] or |u_w| > w_max (boundary
//                          values are inside), counted from the commands themselves
//   sim_clipped_commands   what the sim counted as clipped during the run (from SimTruth)
//   min_altitude           lowest true altitude z of the run [m] (from SimTruth; NaN without it)
//   altitude_rmse          RMS of z - the commanded altitude over the whole run [m]
//   crash_time             when the vehicle reached the ground (SimTruth.crashed), relative to t0
//   convergence_time       first time (relative to t0) at which |y_e| < converge_band and stays
//                          there for converge_hold seconds (signal_metrics.hpp); NaN if never
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

#include "core/input_box.hpp"
#include "metrics/curvature_events.hpp"
#include "metrics/signal_metrics.hpp"

namespace curvetrack::metrics {

struct TrackingSample {
  double t = 0.0;          // [s]
  double x_e = 0.0;        // along-track error [m]
  double y_e = 0.0;        // cross-track error [m]
  double psi_e = 0.0;      // heading error [rad]
  double s = 0.0;          // VTP arc length [m]
  double u_tilde_v = 0.0;  // feedback airspeed [m/s]
  double u_tilde_w = 0.0;  // feedback heading rate [rad/s]
  double cost_rate = 0.0;  // E(x_e) + U(u_tilde) [1/s]
};

struct CommandSample {
  double t = 0.0;    // [s]
  double u_v = 0.0;  // [m/s]
  double u_w = 0.0;  // [rad/s]
};

struct AltitudeSample {
  double t = 0.0;          // [s]
  double z = 0.0;          // true altitude [m]
  double z_command = 0.0;  // the altitude it is flown at [m]
};

struct RunData {
  std::vector<TrackingSample> tracking;  // by time
  std::vector<CommandSample> commands;   // by time
  InputBox box;
  PathProfile path;                      // may be empty: no curvature-change metric then
  std::optional<std::uint64_t> sim_clipped_commands;  // empty: no sim truth recorded
  std::vector<AltitudeSample> altitude;               // by time; empty: no sim truth recorded
  std::optional<double> crash_time;                   // [s] the vehicle crashed (SimTruth.crashed)
};

struct MetricsParams {
  double convergence_window = 20.0;  // W [s]: steady-state metrics start at t0 + W
  double converge_band = 2.0;        // [m]
  double converge_hold = 5.0;        // [s]
  double corner_half_width = 50.0;   // L [m] of arc length either side of a curvature change point
  CurvatureEventParams curvature;

  void validate() const;  // throws std::invalid_argument naming the field
};

struct RunMetrics {
  double duration = 0.0;          // t_last - t0 of the tracking samples [s]
  std::size_t tracking_samples = 0;
  double cross_track_rmse = kNotAvailable;
  double cross_track_rmse_all = kNotAvailable;
  double heading_rmse = kNotAvailable;
  double heading_rmse_all = kNotAvailable;
  double along_track_rmse = kNotAvailable;
  double along_track_rmse_all = kNotAvailable;
  double max_cross_track_near_curvature_changes = kNotAvailable;
  std::size_t curvature_change_points = 0;
  double cost = kNotAvailable;
  double control_effort = kNotAvailable;
  double control_effort_v = kNotAvailable;
  double control_effort_w = kNotAvailable;
  std::size_t commands = 0;
  std::size_t commands_outside_box = 0;
  std::optional<std::uint64_t> sim_clipped_commands;
  double convergence_time = kNotAvailable;
  double min_altitude = kNotAvailable;
  double altitude_rmse = kNotAvailable;
  std::optional<double> crash_time;
};

// Commands with u_v outside [v_min, v_max] or |u_w| > w_max (a NaN command counts as outside).
std::size_t count_outside_box(const std::vector<CommandSample>& commands, const InputBox& box);

// Throws std::invalid_argument for invalid params, no tracking sample, or times going backwards.
RunMetrics compute_run_metrics(const RunData& run, const MetricsParams& params = {});

}  // namespace curvetrack::metrics
