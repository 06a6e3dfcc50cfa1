// The figures of one flight (a row of the sweep, docs/results/sweep): what control/tracking,
// control/command and sim/truth carry, reduced by the definitions of common/metrics.
//
//   y_e_rmse_20, psi_e_rmse_20, x_e_rmse_20   RMS of the VTP-frame errors over t >= 20 s [m, rad, m]
//   max_abs_y_e_20                           largest |y_e| over t >= 20 s [m]
//   path_distance_rmse_20                    RMS over t >= 20 s of the true position's distance to
//                                            the nearest point of the path (sim/truth) [m]
//   u_w_saturated_fraction_20                fraction of commands at t >= 20 s with |u_w| >= 0.98 w_max
//   u_w_total_variation_per_s                sum |u_w(k) - u_w(k-1)| / time, over t >= 20 s [rad/s^2]
//   cost_J                                   integral of control/tracking's cost_rate (the yardstick
//                                            of every kind, Table 1 by default) over the run
//   commands_outside_box                     commands outside the path's box
//   converge_time                            first t with |y_e| < 2 m for 5 s [s] (NaN: never)
//   min_z                                    lowest true altitude [m]
// t = 0 at the first tracking sample, as curvetrack-report.
#pragma once

#include <cstddef>
#include <iosfwd>
#include <vector>

#include "core/input_box.hpp"
#include "offline/flight_loop.hpp"
#include "path/path.hpp"

namespace curvetrack::offline {

struct FlightMetrics {
  double y_e_rmse_20 = 0.0, psi_e_rmse_20 = 0.0, x_e_rmse_20 = 0.0, max_abs_y_e_20 = 0.0;
  double path_distance_rmse_20 = 0.0;
  double u_w_saturated_fraction_20 = 0.0, u_w_total_variation_per_s = 0.0;
  double cost_J = 0.0;
  std::size_t commands = 0, commands_outside_box = 0;
  double converge_time = 0.0;
  double min_z = 0.0;
};

class FlightRecorder {
 public:
  FlightRecorder(const path::Path& path, InputBox box, double window = 20.0);
  void add(const FlightStep& step);
  FlightMetrics metrics() const;
  // One row per step with tracking: t, true and estimated pose, errors, commands.
  void write_csv(std::ostream& out) const;

 private:
  struct Row {
    double t, x, y, z, psi, x_e, y_e, psi_e, u_v, u_w, cost_rate, path_distance;
  };
  const path::Path& path_;
  InputBox box_;
  double window_;
  std::vector<Row> rows_;
  double t0_ = 0.0;
  bool started_ = false;
  double s_hint_ = 0.0;
  bool has_hint_ = false;
  double min_z_ = 1e300;
};

}  // namespace curvetrack::offline
