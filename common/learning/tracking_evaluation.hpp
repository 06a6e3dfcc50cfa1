// Closed-loop evaluation from random starts (the offline `evaluate` command, the admissibility
// probe of an initial policy, and the default-configuration test): N initial errors uniform in the
// training box, each from a random VTP position, flown for converge_within + hold seconds.
// A start "converges" when |y_e| < y_tolerance from some t <= converge_within until the end of
// the run (so a trajectory merely crossing the path does not count); J integrates E + U over
// [0, converge_within].
#pragma once

#include <cstdint>
#include <random>
#include <vector>

#include "learning/closed_loop.hpp"

namespace curvetrack::learning {

// Uniform initial errors in |x_e| <= x_e, |y_e| <= y_e, psi_e in [-psi_e, psi_e].
struct StartBox {
  double x_e = 50.0;
  double y_e = 50.0;
  double psi_e = 3.14159265358979323846;
  void validate() const;
};

struct TrackingStart {
  Eigen::Vector3d e0;
  double s0;
};

// Reproducible across platforms (own uniform mapping of mt19937_64, not std::uniform_real_distribution).
class StartSampler {
 public:
  StartSampler(const path::Path& path, StartBox box, std::uint64_t seed);
  // s0 uniform on the path; on open paths in [0, length - reserve] so the VTP does not run out.
  TrackingStart next(double reserve = 0.0);
  double uniform(double lo, double hi);

 private:
  path::Path path_;
  StartBox box_;
  std::mt19937_64 rng_;
};

struct TrackingSettings {
  int starts = 200;
  std::uint64_t seed = 1;
  StartBox box;
  double converge_within = 60.0;  // [s]
  double hold = 10.0;             // extra time the error must stay small [s]
  double y_tolerance = 2.0;       // [m]
  double bounded_radius = 300.0;  // "stays in the compact set": max(|x_e|, |y_e|) <= this [m]
  double dt = 0.02;
  double v_d = 19.0;
  control::CostWeights cost;
  void validate() const;
};

struct StartOutcome {
  TrackingStart start;
  bool converged = false;
  double cost = 0.0;
  double converge_time = 0.0;  // first t after which |y_e| stays < tolerance (meaningful if converged)
  int outside_box = 0;
  bool bounded = false;        // stayed within bounded_radius
};

struct TrackingSummary {
  std::vector<StartOutcome> outcomes;
  int converged = 0;
  int bounded = 0;
  double fraction_bounded = 0.0;
  double fraction_converged = 0.0;
  double mean_cost = 0.0;
  double worst_cost = 0.0;
  std::size_t worst_index = 0;
  double mean_converge_time = 0.0;  // over converged starts
  int outside_box = 0;              // summed over all starts
};

std::vector<TrackingStart> random_starts(const path::Path& path, const TrackingSettings& settings);

// Flies controller from each start (reset() between runs).
TrackingSummary evaluate_tracking(const EpisodeRunner& runner, control::Controller& controller, const std::vector<TrackingStart>& starts,
                                  const TrackingSettings& settings);

}  // namespace curvetrack::learning
