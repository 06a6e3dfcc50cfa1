#include "dds/sample_rules.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>

#include "time/time_point.hpp"

namespace curvetrack::dds {

namespace msg = curvetrack_msgs::msg;
namespace lim = sample_limits;

namespace {

std::string number_text(double v)
{
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

// Applies rules in order and keeps the first that is broken.
class Rules {
 public:
  // A finite v with |v| <= limit. NaN and inf are refused here too, so that no field reaches a
  // service unchecked (one that no service reads would otherwise pass through unseen).
  Rules& within(const std::string& field, double v, double limit, const char* unit = "")
  {
    if (problem_) return *this;
    if (!std::isfinite(v))
      fail(field, "non-finite value " + number_text(v));
    else if (std::fabs(v) > limit)
      fail(field, number_text(v) + " is beyond +-" + number_text(limit) + (*unit ? std::string(" ") + unit : ""));
    return *this;
  }
  Rules& coordinate(const std::string& field, double v) { return within(field, v, lim::kCoordinate, "m"); }
  Rules& speed(const std::string& field, double v) { return within(field, v, lim::kSpeed, "m/s"); }
  Rules& angle(const std::string& field, double v) { return within(field, v, lim::kAngle, "rad"); }
  Rules& rate(const std::string& field, double v) { return within(field, v, lim::kRate, "rad/s"); }
  Rules& magnitude(const std::string& field, double v) { return within(field, v, lim::kMagnitude); }
  // A condition number: a magnitude, or +inf for a singular matrix (what the learner reports then).
  Rules& condition(const std::string& field, double v)
  {
    return v == std::numeric_limits<double>::infinity() ? *this : magnitude(field, v);
  }

  // A code of the IDL: 0..highest (the *_Constants of its type).
  Rules& code(const std::string& field, unsigned v, unsigned highest)
  {
    if (!problem_ && v > highest)
      fail(field, "code " + std::to_string(v) + " is not defined (0.." + std::to_string(highest) + ")");
    return *this;
  }
  Rules& size(const std::string& field, std::size_t n, std::size_t limit)
  {
    if (!problem_ && n > limit)
      fail(field, std::to_string(n) + " elements, more than the " + std::to_string(limit) + " allowed");
    return *this;
  }
  Rules& text(const std::string& field, const std::string& s)
  {
    if (!problem_ && s.size() > lim::kStringLength)
      fail(field,
           std::to_string(s.size()) + " bytes, more than the " + std::to_string(lim::kStringLength) + " allowed");
    return *this;
  }
  // A usable time: nanosec < 1e9 and sec >= 0 (time::stamp_problem), so that time::from_idl can
  // convert it.
  Rules& stamp(const std::string& field, const builtin_interfaces::msg::Time& t)
  {
    if (problem_) return *this;
    std::string why = time::idl_stamp_problem(t);
    if (!why.empty()) fail(field, std::move(why));
    return *this;
  }
  Rules& header(const msg::Header& h) { return stamp("header.stamp", h.stamp()).text("header.frame_id", h.frame_id()); }

  // check(rules, element) for each element, with field names relative to the element ("" for a
  // number, "x" for a member); the element's index goes into the name only if a rule breaks, so a
  // passing sequence costs no string building.
  template <class Seq, class Check>
  Rules& each(const std::string& field, const Seq& seq, Check&& check)
  {
    for (std::size_t i = 0; i < seq.size() && !problem_; ++i) {
      Rules element;
      check(element, seq[i]);
      if (element.problem_) {
        const std::string& member = element.problem_->field;
        fail(field + "[" + std::to_string(i) + "]" + (member.empty() ? "" : "." + member), element.problem_->why);
      }
    }
    return *this;
  }

  std::optional<SampleProblem> result() const { return problem_; }

 private:
  void fail(const std::string& field, std::string why) { problem_ = SampleProblem{field, std::move(why)}; }
  std::optional<SampleProblem> problem_;
};

void box(Rules& r, const std::string& field, const msg::InputBox& b)
{
  r.speed(field + ".v_min", b.v_min()).speed(field + ".v_max", b.v_max()).rate(field + ".w_max", b.w_max());
}

}  // namespace

std::optional<SampleProblem> stamp_ahead_problem(const char* field, const builtin_interfaces::msg::Time& t,
                                                 std::int64_t now_ns)
{
  const std::int64_t stamp = std::int64_t{t.sec()} * 1000000000LL + t.nanosec();
  if (stamp - now_ns <= lim::kStampAhead) return std::nullopt;
  return SampleProblem{field, "sec " + std::to_string(t.sec()) + " is more than " +
                                  std::to_string(lim::kStampAhead / 1000000000LL) + " s beyond this host's clock (" +
                                  std::to_string(now_ns / 1000000000LL) + " s)"};
}

std::int64_t system_now_ns()
{
  return std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::system_clock::now().time_since_epoch())
      .count();
}

std::optional<SampleProblem> sample_problem(const msg::Airspeed& m)
{
  Rules r;
  r.header(m.header()).speed("airspeed", m.airspeed()).speed("airspeed_std", m.airspeed_std());
  return r.result();
}

std::optional<SampleProblem> sample_problem(const msg::Clock& m)
{
  Rules r;
  r.stamp("clock", m.clock());
  return r.result();
}

std::optional<SampleProblem> sample_problem(const msg::ControlCommand& m)
{
  Rules r;
  r.header(m.header())
      .stamp("state_stamp", m.state_stamp())
      .speed("u_v", m.u_v())
      .rate("u_w", m.u_w())
      .text("controller", m.controller());
  return r.result();
}

std::optional<SampleProblem> sample_problem(const msg::Diagnostics& m)
{
  Rules r;
  r.header(m.header())
      .text("service", m.service())
      .text("node", m.node())
      .code("level", m.level(), msg::Diagnostics_Constants::LEVEL_STALE)
      .text("message", m.message())
      .size("counters", m.counters().size(), lim::kCounters)
      .each("counters", m.counters(), [](Rules& e, const msg::Counter& c) { e.text("name", c.name()); });
  return r.result();
}

std::optional<SampleProblem> sample_problem(const msg::EpisodeStart& m)
{
  Rules r;
  r.header(m.header())
      .text("vehicle", m.vehicle())
      .code("kind", m.kind(), msg::EpisodeStart_Constants::KIND_RESET_FRENET)
      .coordinate("s0", m.s0())
      .coordinate("x", m.x())
      .coordinate("y", m.y())
      .angle("psi", m.psi())
      .coordinate("x_e", m.x_e())
      .coordinate("y_e", m.y_e())
      .angle("psi_e", m.psi_e());
  return r.result();
}

std::optional<SampleProblem> sample_problem(const msg::Gnss& m)
{
  Rules r;
  r.header(m.header());
  if (!m.fix()) return r.result();  // without a fix the other fields mean nothing and are not used
  r.coordinate("x", m.x())
      .coordinate("y", m.y())
      .coordinate("z", m.z())
      .speed("vx", m.vx())
      .speed("vy", m.vy())
      .speed("vz", m.vz())
      .coordinate("position_std", m.position_std())
      .speed("velocity_std", m.velocity_std());
  return r.result();
}

std::optional<SampleProblem> sample_problem(const msg::Imu& m)
{
  Rules r;
  r.header(m.header())
      .angle("heading", m.heading())
      .angle("roll", m.roll())
      .angle("pitch", m.pitch())
      .rate("yaw_rate", m.yaw_rate())
      .angle("heading_std", m.heading_std())
      .rate("yaw_rate_std", m.yaw_rate_std());
  return r.result();
}

std::optional<SampleProblem> sample_problem(const msg::IrlSample& m)
{
  Rules r;
  r.header(m.header());
  for (const auto& [name, e] : {std::make_pair("e_start", &m.e_start()), std::make_pair("e_end", &m.e_end())})
    r.coordinate(std::string(name) + "[0]", (*e)[0])
        .coordinate(std::string(name) + "[1]", (*e)[1])
        .angle(std::string(name) + "[2]", (*e)[2]);
  r.magnitude("rho", m.rho()).magnitude("interval", m.interval());
  return r.result();
}

std::optional<SampleProblem> sample_problem(const msg::LearnerStatus& m)
{
  Rules r;
  r.header(m.header())
      .text("phase", m.phase())
      .magnitude("delta_w", m.delta_w())
      .condition("condition_number", m.condition_number())
      .magnitude("eta", m.eta());
  return r.result();
}

std::optional<SampleProblem> sample_problem(const msg::MissionRequest& m)
{
  Rules r;
  r.header(m.header()).text("frame", m.frame()).speed("v_d", m.v_d());
  box(r, "box", m.box());
  r.size("waypoints", m.waypoints().size(), lim::kPathPoints)
      .each("waypoints", m.waypoints(),
            [](Rules& e, const msg::Point2& p) { e.coordinate("x", p.x()).coordinate("y", p.y()); });
  return r.result();
}

std::optional<SampleProblem> sample_problem(const msg::Path& m)
{
  Rules r;
  r.header(m.header())
      .speed("v_d", m.v_d())
      .coordinate("length", m.length())
      .angle("origin_lat", m.origin_lat())
      .angle("origin_lon", m.origin_lon());
  box(r, "box", m.box());
  r.size("control_points", m.control_points().size(), lim::kPathPoints)
      .size("samples", m.samples().size(), lim::kPathSamples)
      .each("control_points", m.control_points(),
            [](Rules& e, const msg::Point2& p) { e.coordinate("x", p.x()).coordinate("y", p.y()); })
      .each("samples", m.samples(), [](Rules& e, const msg::PathSample& s) {
        e.coordinate("s", s.s())
            .coordinate("x", s.x())
            .coordinate("y", s.y())
            .angle("psi", s.psi())
            .within("kappa", s.kappa(), lim::kCurvature, "1/m");
      });
  return r.result();
}

std::optional<SampleProblem> sample_problem(const msg::Policy& m)
{
  Rules r;
  r.header(m.header())
      .text("basis", m.basis())
      .size("basis_params", m.basis_params().size(), lim::kPolicySize)
      .size("weights", m.weights().size(), lim::kPolicySize)
      .each("basis_params", m.basis_params(), [](Rules& e, double v) { e.magnitude("", v); })
      .each("weights", m.weights(), [](Rules& e, double v) { e.magnitude("", v); })
      .each("q", m.q(), [](Rules& e, double v) { e.magnitude("", v); })
      .each("r", m.r(), [](Rules& e, double v) { e.magnitude("", v); })
      .magnitude("residual", m.residual());
  return r.result();
}

std::optional<SampleProblem> sample_problem(const msg::SimCommand& m)
{
  Rules r;
  r.header(m.header())
      .code("kind", m.kind(), msg::SimCommand_Constants::KIND_SET_WIND)
      .text("vehicle", m.vehicle())
      .coordinate("x", m.x())
      .coordinate("y", m.y())
      .angle("psi", m.psi())
      .speed("airspeed", m.airspeed())
      .coordinate("s0", m.s0())
      .coordinate("x_e", m.x_e())
      .coordinate("y_e", m.y_e())
      .angle("psi_e", m.psi_e())
      .speed("wind_x", m.wind_x())
      .speed("wind_y", m.wind_y())
      .code("gusts", m.gusts(), msg::SimCommand_Constants::GUSTS_MODERATE);
  return r.result();
}

std::optional<SampleProblem> sample_problem(const msg::SimTruth& m)
{
  Rules r;
  r.header(m.header())
      .coordinate("x", m.x())
      .coordinate("y", m.y())
      .coordinate("z", m.z())
      .angle("psi", m.psi())
      .angle("roll", m.roll())
      .angle("pitch", m.pitch())
      .speed("airspeed", m.airspeed())
      .speed("vx", m.vx())
      .speed("vy", m.vy())
      .rate("yaw_rate", m.yaw_rate())
      .speed("wind_x", m.wind_x())
      .speed("wind_y", m.wind_y())
      .speed("wind_z", m.wind_z())
      .speed("u_v", m.u_v())
      .rate("u_w", m.u_w())
      .coordinate("altitude_command", m.altitude_command());
  return r.result();
}

std::optional<SampleProblem> sample_problem(const msg::TrackingStatus& m)
{
  Rules r;
  r.header(m.header())
      .coordinate("x_e", m.x_e())
      .coordinate("y_e", m.y_e())
      .angle("psi_e", m.psi_e())
      .coordinate("s", m.s())
      .coordinate("x_d", m.x_d())
      .coordinate("y_d", m.y_d())
      .angle("psi_d", m.psi_d())
      .within("kappa_d", m.kappa_d(), lim::kCurvature, "1/m")
      .speed("u_bar_v", m.u_bar_v())
      .rate("u_bar_w", m.u_bar_w())
      .speed("u_tilde_v", m.u_tilde_v())
      .rate("u_tilde_w", m.u_tilde_w())
      .magnitude("cost_rate", m.cost_rate());
  return r.result();
}

std::optional<SampleProblem> sample_problem(const msg::VehicleState& m)
{
  Rules r;
  r.header(m.header())
      .coordinate("x", m.x())
      .coordinate("y", m.y())
      .angle("psi", m.psi())
      .speed("v", m.v())
      .rate("psi_rate", m.psi_rate())
      .speed("wind_x", m.wind_x())
      .speed("wind_y", m.wind_y())
      .angle("course", m.course())
      .speed("ground_speed", m.ground_speed())
      .each("covariance", m.covariance(), [](Rules& e, double v) { e.magnitude("", v); })
      .code("status", m.status(), msg::VehicleState_Constants::STATUS_FAILED);
  return r.result();
}

}  // namespace curvetrack::dds
