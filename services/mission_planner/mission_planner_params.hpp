// Parameters of curvetrack-planner.
#pragma once

#include <string>

#include "config/parameter_set.hpp"
#include "config/schema.hpp"
#include "core/input_box.hpp"
#include "mission_planner/mission_planner.hpp"

namespace curvetrack::mission_planner {

struct MissionPlannerParams {
  std::string path_file;       // a path file (deploy/paths/*.yaml), resolved
  double v_d = 0.0;            // VTP speed; 0: the path file's v_d
  InputBox box;                // the vehicle's input constraints
  double sample_spacing = 5.0; // arc length between published samples [m]
  AirframeLimits airframe;     // the airspeeds the vehicle can hold (unknown: no check)
  SettingSources sources;      // where v_d, the box and the airframe limits were set

  static config::Schema schema();
  static MissionPlannerParams from(const config::ParameterSet& p);
};

}  // namespace curvetrack::mission_planner
