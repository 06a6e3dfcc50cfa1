#include "mission_planner/mission_planner.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "path/feasibility.hpp"
#include "path/geodesy.hpp"
#include "path/path_file.hpp"

namespace curvetrack::mission_planner {

MissionPlanner::MissionPlanner(InputBox box, double default_v_d, AirframeLimits airframe, SettingSources sources)
    : box_(box), default_v_d_(default_v_d), airframe_(airframe), sources_(std::move(sources))
{
  if (!(airframe_.airspeed_min >= 0.0) || !(airframe_.airspeed_max >= 0.0) ||
      (airframe_.airspeed_max > 0.0 && airframe_.airspeed_max <= airframe_.airspeed_min))
    throw std::invalid_argument("planner: airframe airspeed limits must satisfy 0 <= min < max");
  if (const std::string why = box_.validation_error(); !why.empty()) throw std::invalid_argument("planner: " + why);
  if (!(default_v_d_ >= 0.0) || !std::isfinite(default_v_d_)) throw std::invalid_argument("planner: v_d must be >= 0");
}

Outcome MissionPlanner::refuse(std::string why)
{
  ++refused_;
  return Outcome{false, std::move(why)};
}

Outcome MissionPlanner::accept(path::Path path, double v_d, const InputBox& box, double lat, double lon, std::string source)
{
  Mission m{next_id_++, std::move(path), v_d, box, lat, lon, std::move(source)};
  current_ = std::move(m);
  ++accepted_;
  return Outcome{true, ""};
}

namespace {
std::string number(double v)
{
  std::ostringstream out;
  out << v;
  return out.str();
}
}  // namespace

std::string MissionPlanner::airframe_problem(const InputBox& box) const
{
  if (!airframe_.known()) return "";
  const bool too_slow = box.v_min < airframe_.airspeed_min;
  const bool too_fast = airframe_.airspeed_max > 0.0 && box.v_max > airframe_.airspeed_max;
  if (!too_slow && !too_fast) return "";
  std::string why = "the airframe cannot fly this box: it holds airspeeds " + number(airframe_.airspeed_min) + " to " +
                    (airframe_.airspeed_max > 0.0 ? number(airframe_.airspeed_max) : std::string("any")) +
                    " m/s (fixed_wing.airspeed_min: " + sources_.airframe + "), the box asks for " + number(box.v_min) +
                    " <= u_v <= " + number(box.v_max) + " m/s";
  why += too_slow ? "; its autopilot would fly every command below " + number(airframe_.airspeed_min) + " m/s at " +
                        number(airframe_.airspeed_min)
                  : "; its autopilot would fly every command above " + number(airframe_.airspeed_max) + " m/s at " +
                        number(airframe_.airspeed_max);
  return why + " (a lighter airframe variant or a narrower box: docs/aircraft.md)";
}

Outcome MissionPlanner::load_file(const std::string& file)
{
  try {
    path::PathFile pf = path::load_path_file(file);
    if (const std::string why = airframe_problem(box_); !why.empty())
      return refuse("box (" + sources_.box + "): " + why);
    if (default_v_d_ > 0.0) {
      // v_d is the planner's setting, not the file's: the error names where it was set.
      pf.v_d = default_v_d_;
      try {
        path::validate_for_box(pf.path, pf.v_d, box_);
      } catch (const std::invalid_argument& e) {
        return refuse(sources_.v_d + ": " + e.what() + " (path " + file + ", box: " + sources_.box + ")");
      }
    } else {
      path::validate_for_box(pf, box_);  // InputError naming the file, key and arc length s
    }
    return accept(pf.path, pf.v_d, box_, pf.origin_lat_deg, pf.origin_lon_deg, file);
  } catch (const std::exception& e) {  // InputError or std::invalid_argument: both are bad input
    return refuse(e.what());
  }
}

Outcome MissionPlanner::request(const curvetrack_msgs::msg::MissionRequest& r)
{
  const std::string where = "mission/request: ";
  InputBox box{r.box().v_min(), r.box().v_max(), r.box().w_max()};
  if (const std::string why = box.validation_error(); !why.empty()) return refuse(where + "box: " + why);
  if (const std::string why = airframe_problem(box); !why.empty()) return refuse(where + "box: " + why);
  if (r.frame() != "enu" && r.frame() != "wgs84") return refuse(where + "frame: unknown frame '" + r.frame() + "' (expected enu or wgs84)");
  try {
    std::vector<Eigen::Vector2d> waypoints;
    double lat0 = 0.0, lon0 = 0.0;
    if (r.frame() == "wgs84") {
      if (r.waypoints().empty()) return refuse(where + "waypoints: empty");
      lat0 = r.waypoints()[0].x();
      lon0 = r.waypoints()[0].y();
      const path::LocalEnu enu(lat0, lon0);
      for (const auto& w : r.waypoints()) waypoints.push_back(enu.to_east_north(w.x(), w.y()));
    } else {
      for (const auto& w : r.waypoints()) waypoints.emplace_back(w.x(), w.y());
    }
    path::Path p(waypoints, r.closed());
    const double v_d = r.v_d() > 0.0 ? r.v_d() : default_v_d_;
    if (!(v_d > 0.0)) return refuse(where + "v_d: must be > 0 (got " + std::to_string(r.v_d()) + ")");
    path::validate_for_box(p, v_d, box);  // names the arc length s of a violation
    return accept(std::move(p), v_d, box, lat0, lon0, "mission/request");
  } catch (const std::exception& e) {
    return refuse(where + e.what());
  }
}

curvetrack_msgs::msg::Path to_path_message(const Mission& m, double sample_spacing)
{
  curvetrack_msgs::msg::Path msg;
  msg.header().frame_id("enu");
  msg.path_id(m.path_id);
  msg.closed(m.path.closed());
  msg.v_d(m.v_d);
  msg.length(m.path.length());
  msg.origin_lat(m.origin_lat_deg);
  msg.origin_lon(m.origin_lon_deg);
  msg.box().v_min(m.box.v_min);
  msg.box().v_max(m.box.v_max);
  msg.box().w_max(m.box.w_max);
  for (const Eigen::Vector2d& c : m.path.control_points()) {
    curvetrack_msgs::msg::Point2 p;
    p.x(c.x());
    p.y(c.y());
    msg.control_points().push_back(p);
  }
  for (const path::PathPoint& q : m.path.sample(sample_spacing)) {
    curvetrack_msgs::msg::PathSample s;
    s.s(q.s);
    s.x(q.x);
    s.y(q.y);
    s.psi(q.psi);
    s.kappa(q.kappa);
    msg.samples().push_back(s);
  }
  return msg;
}

}  // namespace curvetrack::mission_planner
