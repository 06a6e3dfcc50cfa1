// The mission planner's logic, without DDS: a mission (path + v_d + input box) is validated
// (docs/algorithm.md section 2: the path builds, Assumption 1 holds along it, naming the offending arc
// length) before it replaces the current one; a refused mission leaves the current one in place.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/input_box.hpp"
#include "curvetrack_msgs/MissionRequest.h"
#include "curvetrack_msgs/Path.h"
#include "path/path.hpp"

namespace curvetrack::mission_planner {

struct Mission {
  std::uint32_t path_id = 0;  // 1 for the first accepted mission, +1 for every later one
  path::Path path;
  double v_d = 0.0;
  InputBox box;
  double origin_lat_deg = 0.0;
  double origin_lon_deg = 0.0;
  std::string source;  // file name or "mission/request"
};

// The airspeeds the vehicle's airframe can hold (its autopilot flies a command outside them at the
// nearest limit). Unknown (0, 0) for a planner not given the airframe: no check then.
struct AirframeLimits {
  double airspeed_min = 0.0;  // [m/s]
  double airspeed_max = 0.0;  // [m/s]; 0 = no upper limit known
  bool known() const { return airspeed_min > 0.0 || airspeed_max > 0.0; }
};

// Where the planner's own settings came from ("-p v_d:=19 (command line)", "FILE:LINE"), so a
// refusal names the setting to change, not a line of the path file that did not set it.
struct SettingSources {
  std::string v_d = "v_d";                // e.g. "-p v_d:=19.0 (command line)"
  std::string box = "the planner's box";  // where box.v_min (and box.v_max) were set
  std::string airframe = "the planner's airframe limits";
};

struct Outcome {
  bool accepted = false;
  std::string error;  // why refused (names the file/key or the arc length s)
};

class MissionPlanner {
 public:
  // box: the vehicle's constraints (missions from files use it; requests carry their own);
  // default_v_d: overrides a path file's v_d when > 0; airframe: a mission whose box asks for
  // airspeeds it cannot hold is refused.
  MissionPlanner(InputBox box, double default_v_d = 0.0, AirframeLimits airframe = {}, SettingSources sources = {});

  // Loads and validates a path file; on success it becomes the current mission.
  Outcome load_file(const std::string& file);
  // A mission from the mission/request topic (frame "enu" or "wgs84").
  Outcome request(const curvetrack_msgs::msg::MissionRequest& request);

  const std::optional<Mission>& current() const { return current_; }
  std::uint64_t accepted() const { return accepted_; }
  std::uint64_t refused() const { return refused_; }

 private:
  Outcome accept(path::Path path, double v_d, const InputBox& box, double lat, double lon, std::string source);
  Outcome refuse(std::string why);
  // "" if the airframe can hold every airspeed of box (or is unknown), else why not.
  std::string airframe_problem(const InputBox& box) const;

  InputBox box_;
  double default_v_d_;
  AirframeLimits airframe_;
  SettingSources sources_;
  std::optional<Mission> current_;
  std::uint32_t next_id_ = 1;
  std::uint64_t accepted_ = 0;
  std::uint64_t refused_ = 0;
};

// The mission as the mission/path message: control points (the controller rebuilds the exact
// B-spline from them), samples every sample_spacing metres of arc length, box and v_d.
curvetrack_msgs::msg::Path to_path_message(const Mission& mission, double sample_spacing);

}  // namespace curvetrack::mission_planner
