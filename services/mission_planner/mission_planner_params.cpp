#include "mission_planner/mission_planner_params.hpp"


namespace curvetrack::mission_planner {

namespace {
// "-p v_d:=19 (command line)", "deploy/params/planner_hil.yaml:5", "the default".
std::string describe_origin(const config::ParameterSet& p, const std::string& key)
{
  const config::Origin& o = p.origin(key);
  if (o.file.empty()) return "the default";
  if (o.file == config::kCommandLine)
    return "-p " + key + ":=" + config::format_value(p.value(key)) + " (command line)";
  return o.file + (o.line > 0 ? ":" + std::to_string(o.line) : "");
}
}  // namespace

config::Schema MissionPlannerParams::schema()
{
  const MissionPlannerParams d;
  config::Schema s("planner", "Validates a mission (path file + input box) and publishes mission/path latched.");
  s.add_string("path_file", "", "path file (deploy/paths/*.yaml); relative to the params file that sets it");
  s.add_double("v_d", d.v_d, "m/s", "VTP speed; 0 = the path file's v_d").min(0.0);
  s.add_double("box.v_min", d.box.v_min, "m/s", "lowest airspeed command").greater_than(0.0);
  s.add_double("box.v_max", d.box.v_max, "m/s", "highest airspeed command").greater_than(0.0);
  s.add_double("box.w_max", d.box.w_max, "rad/s", "heading-rate command limit |u_w| <= w_max").greater_than(0.0);
  s.add_double("fixed_wing.airspeed_min", d.airframe.airspeed_min, "m/s",
               "the airframe's lowest holdable airspeed, as the sim's key (share deploy/params/airframe_hil.yaml); "
               "a box below it is refused; 0 = unknown")
      .min(0.0);
  s.add_double("fixed_wing.airspeed_max", d.airframe.airspeed_max, "m/s",
               "the airframe's highest holdable airspeed (as the sim's key); 0 = unknown")
      .min(0.0);
  s.add_double("sample_spacing", d.sample_spacing, "m", "arc length between the path samples published for tools")
      .range(0.1, 1000.0);
  return s;
}

MissionPlannerParams MissionPlannerParams::from(const config::ParameterSet& p)
{
  MissionPlannerParams out;
  out.path_file = p.get_path("path_file");
  if (out.path_file.empty()) throw p.error("path_file", "a path file is required (-p path_file:=deploy/paths/training.yaml)");
  out.v_d = p.get_double("v_d");
  out.box.v_min = p.get_double("box.v_min");
  out.box.v_max = p.get_double("box.v_max");
  out.box.w_max = p.get_double("box.w_max");
  if (const std::string why = out.box.validation_error(); !why.empty()) throw p.error("box.v_max", why);
  out.sample_spacing = p.get_double("sample_spacing");
  out.airframe.airspeed_min = p.get_double("fixed_wing.airspeed_min");
  out.airframe.airspeed_max = p.get_double("fixed_wing.airspeed_max");
  if (out.airframe.airspeed_max > 0.0 && out.airframe.airspeed_max <= out.airframe.airspeed_min)
    throw p.error("fixed_wing.airspeed_max", "must be above fixed_wing.airspeed_min");
  out.sources.v_d = describe_origin(p, "v_d");
  out.sources.box = describe_origin(p, "box.v_min");
  if (p.origin("box.v_max").file != p.origin("box.v_min").file)
    out.sources.box += " and " + describe_origin(p, "box.v_max");
  out.sources.airframe = describe_origin(p, "fixed_wing.airspeed_min");
  return out;
}

}  // namespace curvetrack::mission_planner
