#include "sim/sim_messages.hpp"

#include <cmath>
#include <utility>
#include <vector>

#include "estimation/vehicle_state_message.hpp"
#include "time/time_point.hpp"

namespace curvetrack::sim {

namespace msg = curvetrack_msgs::msg;

// The sim's own enums carry the codes of idl/SimCommand.idl.
static_assert(static_cast<std::uint8_t>(CommandKind::kResetPose) == msg::SimCommand_Constants::KIND_RESET_POSE &&
              static_cast<std::uint8_t>(CommandKind::kResetFrenet) == msg::SimCommand_Constants::KIND_RESET_FRENET &&
              static_cast<std::uint8_t>(CommandKind::kPause) == msg::SimCommand_Constants::KIND_PAUSE &&
              static_cast<std::uint8_t>(CommandKind::kResume) == msg::SimCommand_Constants::KIND_RESUME &&
              static_cast<std::uint8_t>(CommandKind::kSetWind) == msg::SimCommand_Constants::KIND_SET_WIND);
static_assert(static_cast<std::uint8_t>(GustLevel::kNone) == msg::SimCommand_Constants::GUSTS_NONE &&
              static_cast<std::uint8_t>(GustLevel::kLight) == msg::SimCommand_Constants::GUSTS_LIGHT &&
              static_cast<std::uint8_t>(GustLevel::kModerate) == msg::SimCommand_Constants::GUSTS_MODERATE);
static_assert(msg::EpisodeStart_Constants::KIND_RESET_POSE == msg::SimCommand_Constants::KIND_RESET_POSE &&
              msg::EpisodeStart_Constants::KIND_RESET_FRENET == msg::SimCommand_Constants::KIND_RESET_FRENET);

std::int64_t seconds_to_stamp_ns(double seconds) { return std::llround(seconds * 1e9); }

namespace {
template <class M>
void stamp(M& m, std::int64_t ns, const char* frame)
{
  time::to_idl(ns, m.header().stamp());
  m.header().frame_id(frame);
}
}  // namespace

SimCommandData from_msg(const msg::SimCommand& m)
{
  SimCommandData c;
  c.kind = m.kind();
  c.vehicle = m.vehicle();
  c.episode = m.episode();
  c.x = m.x();
  c.y = m.y();
  c.psi = m.psi();
  c.airspeed = m.airspeed();
  c.path_id = m.path_id();
  c.s0 = m.s0();
  c.x_e = m.x_e();
  c.y_e = m.y_e();
  c.psi_e = m.psi_e();
  c.wind_x = m.wind_x();
  c.wind_y = m.wind_y();
  c.gusts = m.gusts();
  c.seed = m.seed();
  return c;
}

msg::SimTruth truth_msg(const aircraft::TruthState& t, std::int64_t stamp_ns, std::uint64_t step, std::uint32_t episode,
                        double altitude_command, bool crashed)
{
  msg::SimTruth m;
  stamp(m, stamp_ns, "enu");
  m.step(step);
  m.episode(episode);
  m.x(t.x);
  m.y(t.y);
  m.z(t.z);
  m.psi(t.psi);
  m.roll(t.roll);
  m.pitch(t.pitch);
  m.airspeed(t.airspeed);
  m.vx(t.vx);
  m.vy(t.vy);
  m.yaw_rate(t.yaw_rate);
  m.wind_x(t.wind_x);
  m.wind_y(t.wind_y);
  m.wind_z(t.wind_z);
  m.u_v(t.u_v);
  m.u_w(t.u_w);
  m.clipped_commands(t.clipped_commands);
  m.altitude_command(altitude_command);
  m.crashed(crashed);
  return m;
}

estimation::VehicleEstimate perfect_estimate(const aircraft::TruthState& t, std::int64_t stamp_ns)
{
  estimation::VehicleEstimate e;
  e.stamp_ns = stamp_ns;
  e.pose = PlanarPose{t.x, t.y, t.psi};
  e.v = t.airspeed;
  e.psi_rate = t.yaw_rate;
  e.wind = Eigen::Vector2d(t.wind_x, t.wind_y);
  e.course = std::atan2(t.vy, t.vx);
  e.ground_speed = std::hypot(t.vx, t.vy);
  e.status = estimation::EstimateStatus::kOk;  // covariance: zeros (the truth is exact)
  return e;
}

msg::VehicleState perfect_state_msg(const aircraft::TruthState& t, std::int64_t stamp_ns)
{
  return estimation::to_msg(perfect_estimate(t, stamp_ns));
}

msg::EpisodeStart episode_msg(const EpisodeStartData& e)
{
  msg::EpisodeStart m;
  stamp(m, e.stamp_ns, "enu");
  m.vehicle(e.vehicle);
  m.episode(e.episode);
  m.kind(e.kind);
  m.path_id(e.path_id);
  m.s0(e.s0);
  m.x(e.x);
  m.y(e.y);
  m.psi(e.psi);
  m.x_e(e.x_e);
  m.y_e(e.y_e);
  m.psi_e(e.psi_e);
  return m;
}

msg::Gnss gnss_msg(const aircraft::GnssSample& s)
{
  msg::Gnss m;
  stamp(m, seconds_to_stamp_ns(s.stamp), "enu");
  m.fix(s.fix);
  m.x(s.x);
  m.y(s.y);
  m.z(s.z);
  m.vx(s.vx);
  m.vy(s.vy);
  m.vz(s.vz);
  m.position_std(s.position_std);
  m.velocity_std(s.velocity_std);
  return m;
}

msg::Imu imu_msg(const aircraft::ImuSample& s)
{
  msg::Imu m;
  stamp(m, seconds_to_stamp_ns(s.stamp), "body");
  m.heading(s.heading);
  m.roll(s.roll);
  m.pitch(s.pitch);
  m.yaw_rate(s.yaw_rate);
  m.heading_std(s.heading_std);
  m.yaw_rate_std(s.yaw_rate_std);
  return m;
}

msg::Airspeed airspeed_msg(const aircraft::AirspeedSample& s)
{
  msg::Airspeed m;
  stamp(m, seconds_to_stamp_ns(s.stamp), "body");
  m.airspeed(s.airspeed);
  m.airspeed_std(s.airspeed_std);
  return m;
}

msg::Clock clock_msg(std::int64_t stamp_ns)
{
  msg::Clock c;
  time::to_idl(stamp_ns, c.clock());
  return c;
}

}  // namespace curvetrack::sim
