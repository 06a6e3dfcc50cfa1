// Path files (YAML, deploy/paths/*.yaml):
//
//   name: hil                       # optional
//   description: Table 2 ...        # optional
//   frame: wgs84                    # enu: waypoints are [x east, y north] in metres
//                                   # wgs84: waypoints are [lat, lon] in degrees (WGS-84, h = 0),
//                                   #   converted to ENU about `origin` (default: the first waypoint)
//   origin: [34.0245, 113.7068]     # optional, wgs84 only
//   closed: true                    # true: periodic B-spline; a last waypoint equal to the first is dropped
//   v_d: 15.0                       # VTP speed [m/s]
//   waypoints: [[34.0245, 113.7068], ...]
//
// Every problem throws curvetrack::InputError naming the file, the key (e.g. "waypoints[3]") and the line.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "core/input_box.hpp"
#include "core/input_error.hpp"
#include "path/path.hpp"

namespace curvetrack::path {

enum class PathFrame { kEnu, kWgs84 };

struct PathFile {
  Path path;
  double v_d = 0.0;                           // [m/s]
  PathFrame frame = PathFrame::kEnu;
  double origin_lat_deg = 0.0;                // ENU origin (wgs84 files; 0 for enu)
  double origin_lon_deg = 0.0;
  std::vector<Eigen::Vector2d> waypoints_enu; // as listed in the file (a closing repeat included) [m]
  std::string name;
  std::string description;
  // Where the values came from, for later errors (validate_for_box).
  std::string source;
  int v_d_line = 0;
  int waypoints_line = 0;
};

// Read and validate a path file. Throws curvetrack::InputError.
PathFile load_path_file(const std::string& file);
// The same from YAML text; `source` names it in errors.
PathFile parse_path_file(const std::string& yaml_text, const std::string& source);

// Assumption 1 for this vehicle's box (see feasibility.hpp): throws std::invalid_argument whose
// message names the offending arc length s and value, e.g.
// "path infeasible at s = 412.3 m: |v_d kappa| = 0.710 rad/s exceeds w_max = 0.6 rad/s ...".
void validate_for_box(const Path& path, double v_d, const InputBox& box);
// The same for a loaded file: throws InputError naming the file and the key (v_d or waypoints) and line.
void validate_for_box(const PathFile& file, const InputBox& box);

}  // namespace curvetrack::path
