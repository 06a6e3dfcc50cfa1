// Parameters of curvetrack-sim (ROS 2 layout, block `sim:`), validated at load.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "aircraft/aircraft_params.hpp"
#include "aircraft/sensors.hpp"
#include "config/parameter_set.hpp"
#include "config/schema.hpp"
#include "core/input_box.hpp"

namespace curvetrack::sim {

enum class SimMode { kRealtime, kLockstep };
enum class VehicleModel { kKinematic, kFixedWing };
// Dryden gust level, as SimCommand.gusts encodes it.
enum class GustLevel : std::uint8_t { kNone = 0, kLight = 1, kModerate = 2 };

struct InitialPose {
  PlanarPose pose;
  double airspeed = 19.0;  // [m/s]
};

struct SimParams {
  SimMode mode = SimMode::kRealtime;
  VehicleModel model = VehicleModel::kKinematic;
  double dt = 0.02;                            // sim step [s]
  std::vector<std::string> vehicles;           // namespaces; empty: the node's namespace
  std::uint64_t seed = 1;
  std::uint64_t max_steps = 0;                 // 0: unlimited
  double duration = 0.0;                       // sim seconds; 0: unlimited
  double lockstep_timeout = 1.0;               // wall seconds per step
  double startup_timeout = 10.0;               // wall seconds to wait for peers (lockstep)
  double realtime_factor = 1.0;
  double realtime_loop_from = 0.0;  // realtime: sim time the realtime_loop figures start at [s]
  bool publish_state = false;
  bool wait_for_truth_reader = false;         // lockstep start: also wait for a sim/truth reader
  bool publish_sensors = true;
  std::vector<InitialPose> initial_poses{InitialPose{}};  // one for all, or one per vehicle
  double altitude = 100.0;                     // [m]
  InputBox box;
  Eigen::Vector2d steady_wind = Eigen::Vector2d::Zero();  // ENU [m/s]
  GustLevel gusts = GustLevel::kNone;
  double heading_rate_lag = 0.0;               // kinematic: tau_r of the flown heading rate [s], 0 = none
  double airspeed_lag = 0.0;                   // kinematic: tau_v of the flown airspeed [s], 0 = none
  double integration_step = 0.01;              // fixed_wing RK4 step [s]
  // fixed_wing airframe variant: 0 keeps the published Aerosonde mass (13.5 kg); another mass
  // scales the inertia with it (same shape, lighter build) so slower speeds can be flown.
  double mass = 0.0;                           // [kg]
  double airspeed_min = 16.0;                  // autopilot stall protection floor [m/s]
  double airspeed_max = 30.0;                  // autopilot's highest airspeed command [m/s]
  double design_airspeed = 19.0;               // trim point the autopilot gains are designed at [m/s]
  aircraft::GnssParams gnss;
  aircraft::ImuParams imu;
  aircraft::AirspeedParams airspeed;
  // The ground: a vehicle at or below this altitude has crashed (stops, reported, ERROR).
  double floor_altitude = 0.0;        // [m]; the terrain is z = 0
  bool stop_when_all_crashed = true;  // end the run once every vehicle has crashed
  // Lockstep start: also wait until this node (a recorder) reads every loop topic it records
  // (the sim's own: its reader matched; the others: its reader exists).
  std::string wait_for_recorder;  // node name, e.g. "recorder"; "" = do not wait
  std::vector<std::string> recorder_topics{"sim/truth",       "sim/episode",      "state",
                                           "control/command", "control/tracking", "mission/path"};
  double map_radius = 100000.0;                // resets beyond |x| or |y| > this are refused [m]
  double max_wind = 40.0;                      // SET_WIND beyond this speed is refused [m/s]
  std::string summary_file;                    // "" = print only

  static config::Schema schema();
  static SimParams from(const config::ParameterSet& p);

  std::int64_t dt_ns() const;
  const InitialPose& initial_pose(std::size_t vehicle) const
  {
    return initial_poses.size() == 1 ? initial_poses[0] : initial_poses.at(vehicle);
  }
  // Throws std::invalid_argument (for structs built in code, e.g. tests and benchmarks).
  void validate() const;
  // The airspeeds the model flies as commanded: [airspeed_min, airspeed_max] for the fixed wing
  // (its autopilot flies others at the nearest limit), everything for the kinematic model.
  bool airframe_holds(double airspeed) const
  {
    return model != VehicleModel::kFixedWing || (airspeed >= airspeed_min && airspeed <= airspeed_max);
  }
  // The fixed wing's airframe: the published Aerosonde, at `mass` if set (inertia scaled with it).
  aircraft::AircraftParams airframe() const;
  // The airframe's slowest level trim [m/s, to 0.1] when airspeed_min lies below it: the autopilot
  // then flies commands it can only sink at. nullopt when it does not (or for the kinematic model).
  std::optional<double> slowest_level_trim_above_min() const;
};

const char* to_string(SimMode m);
const char* to_string(VehicleModel m);

}  // namespace curvetrack::sim
