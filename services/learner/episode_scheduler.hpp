// Training episodes (docs/design/services.md, "Episodes"): per vehicle, a RESET_FRENET to a random
// initial error in the training box at a random VTP position (seeded, reproducible); the episode
// runs from the sim's EpisodeStart (t_r) and ends after episode_duration of sim time or when a
// sample shows |x_e| or |y_e| > cut_radius; then the next one starts. A reset that the sim does
// not acknowledge within reset_retry (wall time) is sent again.
//
// With an EpisodeAir, every reset is preceded by a SET_WIND: a steady wind of random direction and
// a speed in [wind_min, wind_max], and a gust level with a seed of that start's own, so the n-th
// episode after restart_starts() flies the same start in the same air for every policy version
// (common random numbers for the safeguarded improvement: learning/safeguarded_improvement.hpp).
//
// Shared starts (fleet training, share_starts()): one sequence of starts for all the vehicles, drawn
// in episode order from the stream the named vehicle alone would fly, each episode to whichever
// vehicle is free next. The n-th episode after restart_starts() then flies the n-th start whatever
// vehicle flies it and however many vehicles there are; every vehicle must fly the same path.
#pragma once

#include <chrono>
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "curvetrack_msgs/EpisodeStart.h"
#include "curvetrack_msgs/Path.h"
#include "curvetrack_msgs/SimCommand.h"
#include "learner/flight_sample.hpp"
#include "learning/tracking_evaluation.hpp"
#include "path/path.hpp"

namespace curvetrack::learner {

// The air of the training episodes (flight learning on the 6-DOF sim).
struct EpisodeAir {
  double wind_min = 0.0;   // [m/s]
  double wind_max = 0.0;   // [m/s]
  std::uint8_t gusts = 0;  // SimCommand.gusts: SimCommand_Constants::GUSTS_*
  void validate() const;   // throws std::invalid_argument
};

class EpisodeScheduler {
 public:
  using WallTime = std::chrono::steady_clock::time_point;

  EpisodeScheduler(learning::StartBox starts, double episode_duration, double cut_radius, std::uint64_t seed, double reset_retry,
                   std::uint32_t first_episode = 1);

  // The vehicle's mission; "" if usable, else why not. A new path id restarts its episodes.
  std::string set_path(const std::string& vehicle, const curvetrack_msgs::msg::Path& path);
  void on_episode_start(const curvetrack_msgs::msg::EpisodeStart& start);
  // Called for every sample of the vehicle: true if it ended the current episode.
  bool on_sample(const std::string& vehicle, const FlightSample& sample);
  // Resets to send now (new episodes, or retries of unacknowledged ones).
  std::vector<curvetrack_msgs::msg::SimCommand> due(WallTime now);
  // Common random numbers: every vehicle starts its sequence of starts again from the seed, with
  // a new episode at once (called when a new policy version is published).
  void restart_starts();
  // Episodes requested from now on last this long (the admissibility probe flies longer ones).
  void set_episode_duration(double seconds) { episode_duration_ = seconds; }
  // Every new episode from now on starts in this air (nullopt: the sim's own, as configured).
  void set_air(std::optional<EpisodeAir> air);
  // While held, due() starts no new episode (the learner waits for the controller to fly a newly
  // published version before restarting the starts: reproducible batches). hold(bool) holds or
  // releases every vehicle; hold(vehicle, bool) one (each vehicle's controller switches on its own).
  void hold(bool held);
  void hold(const std::string& vehicle, bool held);
  // One sequence of starts for all the vehicles, the one `stream_vehicle` would fly alone (its name
  // keys the stream, its path the starts). A vehicle whose path differs gets no episode.
  void share_starts(const std::string& stream_vehicle);
  // The episode is some vehicle's current one and has not ended (false once it ended, or was given
  // up for a new path or restart_starts()).
  bool in_flight(std::uint32_t episode) const;

  std::uint32_t next_episode() const { return next_episode_; }
  std::uint64_t episodes_started() const { return started_; }
  std::uint64_t episodes_cut() const { return cut_; }
  // The current episode of a vehicle (0 if none acknowledged).
  std::uint32_t active_episode(const std::string& vehicle) const;

 private:
  struct Vehicle {
    std::uint32_t path_id = 0;
    std::optional<path::Path> path;
    double v_d = 0.0;
    std::unique_ptr<learning::StartSampler> sampler;
    std::uint32_t requested = 0;  // episode asked for (0: none yet)
    bool acknowledged = false;
    bool want_new = true;         // the next due() starts a new episode
    std::int64_t start_ns = 0;    // t_r of the acknowledged episode
    WallTime sent{};
    std::vector<curvetrack_msgs::msg::SimCommand> commands;  // the episode's SET_WIND (if any) and reset
    std::uint64_t start_index = 0;                           // starts drawn since the last restart (the air's stream)
    std::vector<Eigen::Vector2d> control_points;             // of its path (shared starts: compared with the stream's)
    bool closed = false;
    bool held = false;
  };
  // The stream of starts a vehicle draws from (its own, or the shared one) and that stream's index.
  struct Stream {
    explicit Stream(std::string vehicle) : key(std::move(vehicle)) {}
    std::string key;  // the vehicle name that seeds it
    std::unique_ptr<learning::StartSampler> sampler;
    std::uint64_t index = 0;  // starts drawn since the last restart (the air's stream)
  };
  std::unique_ptr<learning::StartSampler> make_sampler(const std::string& key, const path::Path& path) const;
  // Shared starts: the vehicle flies the stream vehicle's path (else it is given no episode).
  bool flies_stream_path(const Vehicle& v) const;

  learning::StartBox starts_;
  double episode_duration_;
  double cut_radius_;
  std::uint64_t seed_;
  std::chrono::duration<double> reset_retry_;
  std::uint32_t next_episode_;
  std::map<std::string, Vehicle> vehicles_;
  std::uint64_t started_ = 0;
  std::uint64_t cut_ = 0;
  bool held_ = false;  // for vehicles not seen yet
  std::optional<EpisodeAir> air_;
  std::optional<Stream> shared_;
};

}  // namespace curvetrack::learner
