#include "learner/episode_scheduler.hpp"

#include <cmath>
#include <functional>
#include <stdexcept>

#include "core/angles.hpp"
#include "path/path_message.hpp"

#include "time/time_point.hpp"

namespace curvetrack::learner {

namespace msg = curvetrack_msgs::msg;

namespace {
// splitmix64: the air of start n is a pure function of (seed, n).
std::uint64_t mix(std::uint64_t z)
{
  z += 0x9E3779B97F4A7C15ull;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}
double unit(std::uint64_t z) { return static_cast<double>(mix(z) >> 11) * 0x1.0p-53; }
}  // namespace

void EpisodeAir::validate() const
{
  if (!(std::isfinite(wind_min) && std::isfinite(wind_max) && wind_min >= 0.0 && wind_max >= wind_min &&
        wind_max <= 40.0))
    throw std::invalid_argument("episode air: need 0 <= wind_min <= wind_max <= 40 m/s");
  if (gusts > msg::SimCommand_Constants::GUSTS_MODERATE)
    throw std::invalid_argument("episode air: gusts must be GUSTS_NONE, GUSTS_LIGHT or GUSTS_MODERATE (0, 1, 2)");
}

void EpisodeScheduler::set_air(std::optional<EpisodeAir> air)
{
  if (air) air->validate();
  air_ = air;
}

EpisodeScheduler::EpisodeScheduler(learning::StartBox starts, double episode_duration, double cut_radius, std::uint64_t seed,
                                   double reset_retry, std::uint32_t first_episode)
    : starts_(starts),
      episode_duration_(episode_duration),
      cut_radius_(cut_radius),
      seed_(seed),
      reset_retry_(reset_retry),
      next_episode_(std::max<std::uint32_t>(first_episode, 1))
{
  starts_.validate();
}

std::unique_ptr<learning::StartSampler> EpisodeScheduler::make_sampler(const std::string& key,
                                                                       const path::Path& path) const
{
  // Reproducible from the seed and the vehicle's name.
  const std::uint64_t vehicle_seed = seed_ ^ (std::hash<std::string>{}(key)*0x9E3779B97F4A7C15ull);
  return std::make_unique<learning::StartSampler>(path, starts_, vehicle_seed);
}

void EpisodeScheduler::hold(bool held)
{
  held_ = held;
  for (auto& [name, v] : vehicles_) v.held = held;
}

void EpisodeScheduler::hold(const std::string& vehicle, bool held)
{
  auto it = vehicles_.find(vehicle);
  if (it != vehicles_.end()) it->second.held = held;
}

void EpisodeScheduler::share_starts(const std::string& stream_vehicle)
{
  shared_.emplace(stream_vehicle);
  auto it = vehicles_.find(stream_vehicle);
  if (it != vehicles_.end() && it->second.path) shared_->sampler = make_sampler(stream_vehicle, *it->second.path);
}

bool EpisodeScheduler::flies_stream_path(const Vehicle& v) const
{
  auto it = vehicles_.find(shared_->key);
  if (it == vehicles_.end() || !it->second.path) return false;
  const Vehicle& s = it->second;
  return v.closed == s.closed && v.v_d == s.v_d && v.control_points == s.control_points;
}

bool EpisodeScheduler::in_flight(std::uint32_t episode) const
{
  for (const auto& [name, v] : vehicles_)
    if (v.requested == episode && !v.want_new) return true;
  return false;
}

std::string EpisodeScheduler::set_path(const std::string& vehicle, const msg::Path& m)
{
  const bool fresh = vehicles_.find(vehicle) == vehicles_.end();
  Vehicle& v = vehicles_[vehicle];
  if (fresh) v.held = held_;
  if (m.path_id() == v.path_id && v.path) return "";
  try {
    v.path.emplace(path::path_from_msg(m));
  } catch (const std::exception& e) {
    return e.what();
  }
  v.path_id = m.path_id();
  v.v_d = m.v_d();
  v.control_points = v.path->control_points();
  v.closed = m.closed();
  v.sampler = make_sampler(vehicle, *v.path);
  v.want_new = true;
  v.acknowledged = false;
  if (shared_) {
    if (vehicle == shared_->key) {
      shared_->sampler = make_sampler(vehicle, *v.path);
      shared_->index = 0;
    } else if (vehicles_.count(shared_->key) && vehicles_.at(shared_->key).path && !flies_stream_path(v)) {
      return "shared starts: the path differs from " + shared_->key + "'s (one sequence of starts needs one path)";
    }
  }
  return "";
}

void EpisodeScheduler::on_episode_start(const msg::EpisodeStart& start)
{
  auto it = vehicles_.find(start.vehicle());
  if (it == vehicles_.end()) return;
  Vehicle& v = it->second;
  if (start.episode() != v.requested || v.acknowledged) return;
  v.acknowledged = true;
  v.start_ns = time::from_idl(start.header().stamp());
}

std::uint32_t EpisodeScheduler::active_episode(const std::string& vehicle) const
{
  auto it = vehicles_.find(vehicle);
  return it != vehicles_.end() && it->second.acknowledged ? it->second.requested : 0;
}

bool EpisodeScheduler::on_sample(const std::string& vehicle, const FlightSample& s)
{
  auto it = vehicles_.find(vehicle);
  if (it == vehicles_.end()) return false;
  Vehicle& v = it->second;
  if (!v.acknowledged || v.want_new || s.episode != v.requested) return false;
  const double elapsed = time::to_seconds(s.end_ns - v.start_ns);
  const bool cut = std::abs(s.irl.e_end[0]) > cut_radius_ || std::abs(s.irl.e_end[1]) > cut_radius_;
  if (cut) ++cut_;
  if (cut || elapsed >= episode_duration_) {
    v.want_new = true;
    return true;
  }
  return false;
}

void EpisodeScheduler::restart_starts()
{
  for (auto& [name, v] : vehicles_) {
    if (!v.path) continue;
    v.sampler = make_sampler(name, *v.path);
    v.want_new = true;
    v.start_index = 0;
  }
  if (shared_) {
    auto it = vehicles_.find(shared_->key);
    if (it != vehicles_.end() && it->second.path) shared_->sampler = make_sampler(shared_->key, *it->second.path);
    shared_->index = 0;
  }
}

std::vector<msg::SimCommand> EpisodeScheduler::due(WallTime now)
{
  std::vector<msg::SimCommand> out;
  for (auto& [name, v] : vehicles_) {
    if (!v.path) continue;
    if (v.want_new) {
      if (v.held) continue;
      // The stream this episode's start (and air) comes from: the vehicle's own, or the shared one.
      learning::StartSampler* sampler = v.sampler.get();
      const std::string* key = &name;
      std::uint64_t* index = &v.start_index;
      if (shared_) {
        if (!shared_->sampler || !flies_stream_path(v)) continue;
        sampler = shared_->sampler.get();
        key = &shared_->key;
        index = &shared_->index;
      }
      // Open paths: keep the VTP from running off the end during the episode.
      const learning::TrackingStart start = sampler->next(v.path->closed() ? 0.0 : v.v_d * episode_duration_);
      msg::SimCommand c;
      c.kind(msg::SimCommand_Constants::KIND_RESET_FRENET);
      c.vehicle(name);
      c.episode(next_episode_++);
      c.path_id(v.path_id);
      c.s0(start.s0);
      c.x_e(start.e0.x());
      c.y_e(start.e0.y());
      c.psi_e(start.e0.z());
      c.airspeed(v.v_d);
      v.commands.clear();
      if (air_) {
        // Keyed on the vehicle and the start's index, apart from the starts' own stream.
        const std::uint64_t air_key =
            mix(seed_ ^ (std::hash<std::string>{}(*key) * 0x9E3779B97F4A7C15ull)) + *index * 4;
        const double speed = air_->wind_min + (air_->wind_max - air_->wind_min) * unit(air_key);
        const double direction = 2.0 * kPi * unit(air_key + 1);
        msg::SimCommand w;
        w.kind(msg::SimCommand_Constants::KIND_SET_WIND);  // steady now, gusts of this seed from the reset that follows
        w.vehicle(name);
        w.wind_x(speed * std::cos(direction));
        w.wind_y(speed * std::sin(direction));
        w.gusts(air_->gusts);
        w.seed(static_cast<std::uint32_t>(mix(air_key + 2) | 1u));  // 0 means "the sim's own": never sent
        v.commands.push_back(w);
      }
      ++*index;
      v.commands.push_back(c);
      v.requested = c.episode();
      v.acknowledged = false;
      v.want_new = false;
      v.sent = now;
      ++started_;
      out.insert(out.end(), v.commands.begin(), v.commands.end());
    } else if (!v.acknowledged && now - v.sent >= reset_retry_) {
      v.sent = now;
      out.insert(out.end(), v.commands.begin(), v.commands.end());
    }
  }
  return out;
}

}  // namespace curvetrack::learner
