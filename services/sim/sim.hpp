// The sim's logic, no DDS: several independent vehicles stepped on one time grid t_k = k dt,
// their sensors, sim commands (validated, applied at the next step boundary) and the counters the
// run summary reports. The node (sim_node.hpp) maps DDS samples to these plain types and back.
//
// One step of the loop (docs/design/services.md, "Lockstep"):
//   auto out = sim.begin_step();            // applies queued commands at t_k; outputs at t_k
//   ... publish out, wait for commands ...
//   sim.set_command(i, u_v, u_w);            // per vehicle: zero-order hold over [t_k, t_k+1]
//   sim.end_step();                          // every running vehicle advances one dt
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "aircraft/sensors.hpp"
#include "aircraft/simulated_vehicle.hpp"
#include "path/path.hpp"
#include "sim/sim_params.hpp"

namespace curvetrack::sim {

enum class CommandKind : std::uint8_t { kResetPose = 0, kResetFrenet = 1, kPause = 2, kResume = 3, kSetWind = 4 };

// The fields of idl/SimCommand.idl.
struct SimCommandData {
  std::uint8_t kind = 0;
  std::string vehicle;  // "" = the vehicle whose sim/command topic it came on
  std::uint32_t episode = 0;
  double x = 0.0, y = 0.0, psi = 0.0, airspeed = 0.0;  // airspeed 0: the default (initial pose / path v_d)
  std::uint32_t path_id = 0;                            // 0: the vehicle's current path
  double s0 = 0.0, x_e = 0.0, y_e = 0.0, psi_e = 0.0;
  double wind_x = 0.0, wind_y = 0.0;
  std::uint8_t gusts = 0;
  std::uint32_t seed = 0;
};

// The fields of idl/EpisodeStart.idl.
struct EpisodeStartData {
  std::int64_t stamp_ns = 0;
  std::string vehicle;
  std::uint32_t episode = 0;
  std::uint8_t kind = 0;
  std::uint32_t path_id = 0;
  double s0 = 0.0, x = 0.0, y = 0.0, psi = 0.0, x_e = 0.0, y_e = 0.0, psi_e = 0.0;
};

struct VehicleOutputs {
  std::size_t vehicle = 0;
  bool running = true;  // false while paused or crashed: not stepped, no command awaited
  // The vehicle reached the floor in the last step: `truth` (crashed = true) is published once.
  bool crashed_now = false;
  std::optional<EpisodeStartData> episode_start;  // a reset took effect at this boundary
  std::vector<aircraft::GnssSample> gnss;         // released by t_k (stamp + latency <= t_k)
  std::vector<aircraft::ImuSample> imu;
  std::vector<aircraft::AirspeedSample> airspeed;
  aircraft::TruthState truth;  // time = t_k [s]
  std::uint64_t step = 0;      // steps since the last reset
  std::uint32_t episode = 0;
};

struct VehicleCounters {
  std::uint64_t steps = 0;
  std::uint64_t resets = 0;
  std::uint64_t clipped_commands = 0;      // outside the actuator box (clipped, then flown)
  std::uint64_t non_finite_commands = 0;   // replaced by the last valid one
  std::uint64_t rejected_sim_commands = 0;
  std::uint64_t unflyable_commands = 0;    // inside the box but outside what the airframe can hold
  std::uint64_t crashes = 0;               // times the vehicle reached floor_altitude
  std::uint64_t lockstep_timeouts = 0;     // bumped by the node
  std::uint64_t ignored_commands = 0;      // other stamp/episode (node)
};

// Where a vehicle is with respect to the ground.
struct GroundState {
  bool crashed = false;     // reached floor_altitude; stays until a reset
  double crash_time = 0.0;  // sim time of the crash [s]
  double crash_x = 0.0, crash_y = 0.0, crash_z = 0.0;
  double min_z = 0.0;  // lowest altitude of the run [m] (since start, over every episode)
};

class Simulator {
 public:
  // params.validate() is called; throws std::invalid_argument.
  explicit Simulator(SimParams params);
  ~Simulator();

  std::size_t vehicle_count() const { return vehicles_.size(); }
  const std::string& vehicle_name(std::size_t i) const;
  std::optional<std::size_t> find_vehicle(const std::string& ns) const;
  const SimParams& params() const { return params_; }

  // Validates cmd (arrived on `topic_vehicle`'s sim/command) and queues it for the next boundary.
  // Returns "" when accepted, else why it was rejected (counted; nothing changes).
  std::string submit(const SimCommandData& cmd, std::size_t topic_vehicle);
  // The vehicle's mission path (for RESET_FRENET). v_d: default airspeed of a Frenet reset.
  void set_path(std::size_t vehicle, std::uint32_t path_id, double v_d, path::Path path);

  std::vector<VehicleOutputs> begin_step();
  void set_command(std::size_t vehicle, double u_v, double u_w);
  void end_step();

  std::uint64_t step_index() const { return k_; }
  std::int64_t time_ns() const { return static_cast<std::int64_t>(k_) * dt_ns_; }
  bool running(std::size_t vehicle) const;
  std::uint32_t episode(std::size_t vehicle) const;
  aircraft::TruthState truth(std::size_t vehicle) const;
  const GroundState& ground(std::size_t vehicle) const;
  // The altitude the vehicle holds (every reset starts level at params().altitude).
  double altitude_command() const { return params_.altitude; }
  // Every vehicle crashed and its crash was reported (by the begin_step() after it).
  bool all_crashed() const;
  VehicleCounters& counters(std::size_t vehicle);
  const VehicleCounters& counters(std::size_t vehicle) const;
  // The first unflyable command's text ("" until one), for the node's log.
  const std::string& first_unflyable() const { return first_unflyable_; }
  // Rejections by reason ("non-finite field", "unknown vehicle", ...), over all vehicles.
  const std::map<std::string, std::uint64_t>& rejections() const { return rejections_; }

 private:
  struct Vehicle;
  std::string validate(const SimCommandData& cmd, const Vehicle& v) const;
  void apply(Vehicle& v, const SimCommandData& cmd, std::vector<VehicleOutputs>& out);
  void reset_vehicle(Vehicle& v, const aircraft::ResetState& state);
  std::unique_ptr<aircraft::SimulatedVehicle> make_vehicle(std::size_t index, GustLevel gusts, std::uint32_t seed) const;

  SimParams params_;
  std::int64_t dt_ns_;
  std::uint64_t k_ = 0;
  std::vector<std::unique_ptr<Vehicle>> vehicles_;
  std::map<std::string, std::uint64_t> rejections_;
  std::string first_unflyable_;
};

}  // namespace curvetrack::sim
