// curvetrack-scripted-commander: a stand-in controller for the vehicle-side integration tests and
// the lockstep benchmark. It answers every `state` with a command stamped for it (lockstep key:
// state_stamp + episode), flying an open-loop script of time (so the truth stream depends only on
// the sim's seed, never on the estimate), and records sim/truth and state to CSV files.
//
//   curvetrack-scripted-commander [--ns NS] [--truth-csv FILE] [--state-csv FILE]
//       [--bad-sim-commands] [--clip-at-step N] [--clip-steps K] [--constant]
//
// --bad-sim-commands: at state step 25 publishes four bad sim/commands (non-finite, unknown vehicle,
// off the map, Frenet reset without a path), at step 50 a good RESET_POSE (episode 1, x=100, y=50).
// --clip-at-step N: the command for step N has u_v = 40 m/s (outside any sane box); with
//   --clip-steps K, the commands for steps N .. N+K-1 (realtime: the sim samples the latest command,
//   so a single one can be superseded before a step uses it).
// --constant: u = (19, 0) always (the trivial responder of the benchmark).
// --airspeed V: u = (V, 0) always (e.g. below stall: the vehicle sinks to the ground).
// Prints "commander: ready" once its state reader matched and its command writer exists, and at
// exit the last `diagnostics` of the sim ("commander: sim diagnostics level L name=value ...").
#include <atomic>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <limits>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>

#include "curvetrack_msgs/ControlCommand.h"
#include "curvetrack_msgs/Diagnostics.h"
#include "curvetrack_msgs/EpisodeStart.h"
#include "curvetrack_msgs/SimCommand.h"
#include "curvetrack_msgs/SimTruth.h"
#include "curvetrack_msgs/VehicleState.h"
#include "dds/node.hpp"
#include "dds/shutdown.hpp"
#include "time/time_point.hpp"

namespace dds = curvetrack::dds;
namespace msg = curvetrack_msgs::msg;
using namespace std::chrono_literals;

namespace {

struct Options {
  std::string ns = "/uav1";
  std::string truth_csv, state_csv;
  bool bad_sim_commands = false;
  long clip_at_step = -1;
  long clip_steps = 1;
  bool constant = false;
  double airspeed = 0.0;  // > 0: u = (airspeed, 0)
};

[[noreturn]] void usage(const std::string& why)
{
  std::cerr << "curvetrack-scripted-commander: " << why << "\n";
  std::exit(2);
}

Options parse(int argc, char** argv)
{
  Options o;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) usage(a + " needs a value");
      return argv[++i];
    };
    if (a == "--help" || a == "-h") {
      std::cout
          << "usage: curvetrack-scripted-commander [--ns NS] [--truth-csv FILE] [--state-csv FILE] "
             "[--bad-sim-commands]\n"
             "       [--clip-at-step N] [--clip-steps K] [--constant] [--airspeed V]   (see the source's header)\n";
      std::exit(0);
    }
    if (a == "--ns") o.ns = value();
    else if (a == "--truth-csv") o.truth_csv = value();
    else if (a == "--state-csv") o.state_csv = value();
    else if (a == "--bad-sim-commands") o.bad_sim_commands = true;
    else if (a == "--clip-at-step") o.clip_at_step = std::stol(value());
    else if (a == "--clip-steps") o.clip_steps = std::stol(value());
    else if (a == "--constant") o.constant = true;
    else if (a == "--airspeed")
      o.airspeed = std::stod(value());
    else usage("unknown argument '" + a + "'");
  }
  return o;
}

class Commander {
 public:
  Commander(dds::Node& node, Options o) : node_(node), o_(std::move(o))
  {
    if (!o_.truth_csv.empty()) {
      truth_file_.open(o_.truth_csv);
      truth_file_ << "stamp_ns,step,episode,x,y,z,psi,airspeed,vx,vy,yaw_rate,wind_x,wind_y,u_v,u_w,clipped,crashed\n";
      truth_sub_ = node_.create_subscription<msg::SimTruth>(
          "sim/truth", dds::QosPreset::sensor(), [this](const msg::SimTruth& m, const dds::MessageInfo&) { on_truth(m); });
    }
    if (!o_.state_csv.empty()) {
      state_file_.open(o_.state_csv);
      state_file_ << "stamp_ns,x,y,psi,v,psi_rate,wind_x,wind_y,status,var_x,var_y\n";
    }
    sim_command_pub_ = node_.create_publisher<msg::SimCommand>("sim/command", dds::QosPreset::reliable(10));
    episode_sub_ = node_.create_subscription<msg::EpisodeStart>(
        "sim/episode", dds::QosPreset::latched(),
        [this](const msg::EpisodeStart& m, const dds::MessageInfo&) { on_episode(m); });
    diagnostics_sub_ = node_.create_subscription<msg::Diagnostics>(
        "diagnostics", dds::QosPreset::reliable(10), [this](const msg::Diagnostics& m, const dds::MessageInfo&) {
          std::lock_guard<std::mutex> lock(mutex_);
          if (m.service() == "sim") sim_diagnostics_ = m;
        });
    // Volatile: only live states (a durable writer's history, delivered on matching, would run
    // the script's first steps in a burst; the sim's start-up wait covers the lockstep race).
    state_sub_ = node_.create_subscription<msg::VehicleState>(
        "state", dds::QosPreset::reliable(10),
        [this](const msg::VehicleState& m, const dds::MessageInfo&) { on_state(m); });
  }

  void start()
  {
    // The sim waits for this writer before stepping: create it once our readers see their writers.
    // In short waits, so SIGTERM ends a commander whose sim never showed up.
    for (int i = 0; i < 300 && !dds::Shutdown::requested() && !state_sub_->wait_for_publishers(1, 100ms);) ++i;
    for (int i = 0; truth_sub_ && i < 300 && !dds::Shutdown::requested() && !truth_sub_->wait_for_publishers(1, 100ms);) ++i;
    std::this_thread::sleep_for(200ms);  // let the writers' side of discovery catch up
    // Created outside mutex_: Fast DDS runs on_state() holding the state reader's lock, and creating a
    // writer takes every local reader's lock to pair them. Holding mutex_ here deadlocked (CI, gdb).
    auto command_pub = node_.create_publisher<msg::ControlCommand>("control/command", dds::QosPreset::reliable_durable(10));
    {
      std::lock_guard<std::mutex> lock(mutex_);
      command_pub_ = std::move(command_pub);
    }
    std::cout << "commander: ready" << std::endl;
  }

  void finish()
  {
    std::lock_guard<std::mutex> lock(mutex_);
    truth_file_.flush();
    state_file_.flush();
    std::cout << "commander: answered " << answered_ << " states" << std::endl;
    if (sim_diagnostics_) {
      std::cout << "commander: sim diagnostics level " << static_cast<int>(sim_diagnostics_->level());
      for (const auto& c : sim_diagnostics_->counters()) std::cout << " " << c.name() << "=" << c.value();
      std::cout << std::endl;
    }
  }

 private:
  void on_truth(const msg::SimTruth& m)
  {
    std::lock_guard<std::mutex> lock(mutex_);
    char line[512];
    std::snprintf(line, sizeof line,
                  "%lld,%llu,%u,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%llu,%d\n",
                  static_cast<long long>(curvetrack::time::from_idl(m.header().stamp())),
                  static_cast<unsigned long long>(m.step()), m.episode(), m.x(), m.y(), m.z(), m.psi(), m.airspeed(),
                  m.vx(), m.vy(), m.yaw_rate(), m.wind_x(), m.wind_y(), m.u_v(), m.u_w(),
                  static_cast<unsigned long long>(m.clipped_commands()), m.crashed() ? 1 : 0);
    truth_file_ << line;
  }

  void on_episode(const msg::EpisodeStart& m)
  {
    std::lock_guard<std::mutex> lock(mutex_);
    episode_ = m.episode();
    episode_start_ns_ = curvetrack::time::from_idl(m.header().stamp());
    // A state of the new episode answered with the old episode tag is ignored by the sim: answer again.
    if (have_state_ && last_state_ns_ >= episode_start_ns_ && answered_episode_ != episode_) answer(last_state_ns_);
  }

  void on_state(const msg::VehicleState& m)
  {
    std::lock_guard<std::mutex> lock(mutex_);
    const std::int64_t t = curvetrack::time::from_idl(m.header().stamp());
    if (state_file_.is_open()) {
      char line[400];
      std::snprintf(line, sizeof line, "%lld,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%u,%.17g,%.17g\n",
                    static_cast<long long>(t), m.x(), m.y(), m.psi(), m.v(), m.psi_rate(), m.wind_x(), m.wind_y(),
                    static_cast<unsigned>(m.status()), m.covariance()[0], m.covariance()[8]);
      state_file_ << line;
    }
    if (have_state_ && t <= last_state_ns_) return;  // answer each stamp once
    have_state_ = true;
    last_state_ns_ = t;
    if (t < episode_start_ns_) return;  // before the current episode
    answer(t);
    ++steps_seen_;
    if (o_.bad_sim_commands) script_sim_commands();
  }

  // Called with mutex_ held.
  void answer(std::int64_t t)
  {
    if (!command_pub_) return;
    const double s = static_cast<double>(t - episode_start_ns_) * 1e-9;
    msg::ControlCommand c;
    curvetrack::time::to_idl(t, c.header().stamp());
    curvetrack::time::to_idl(t, c.state_stamp());
    // (19, 0) at s = 0: a startup timeout (the sim holds the start command) changes nothing.
    c.u_v(o_.airspeed > 0.0 ? o_.airspeed : o_.constant ? 19.0 : 19.0 + 2.0 * std::sin(0.3 * s));
    c.u_w(o_.constant || o_.airspeed > 0.0 ? 0.0 : 0.15 * std::sin(0.25 * s));
    if (o_.clip_at_step >= 0 && steps_seen_ >= o_.clip_at_step && steps_seen_ < o_.clip_at_step + o_.clip_steps)
      c.u_v(40.0);
    c.controller("safe");
    c.episode(episode_);
    command_pub_->publish(c);
    answered_episode_ = episode_;
    ++answered_;
  }

  void script_sim_commands()
  {
    auto base = [&](uint8_t kind) {
      msg::SimCommand c;
      c.kind(kind);
      c.vehicle(node_.ns());
      return c;
    };
    if (steps_seen_ == 25) {
      msg::SimCommand nan_pose = base(0);
      nan_pose.x(std::numeric_limits<double>::quiet_NaN());
      nan_pose.episode(9);
      msg::SimCommand unknown = base(0);
      unknown.vehicle("/nobody");
      unknown.episode(9);
      msg::SimCommand off_map = base(0);
      off_map.x(1e6);  // off the map, and within the plausible coordinates of dds/sample_rules.hpp
      off_map.episode(9);
      msg::SimCommand frenet = base(1);
      frenet.episode(9);
      for (const auto* c : {&nan_pose, &unknown, &off_map, &frenet}) sim_command_pub_->publish(*c);
    } else if (steps_seen_ == 50) {
      msg::SimCommand good = base(0);
      good.episode(1);
      good.x(100.0);
      good.y(50.0);
      good.psi(0.5);
      good.airspeed(19.0);
      sim_command_pub_->publish(good);
    }
  }

  dds::Node& node_;
  Options o_;
  std::mutex mutex_;
  std::ofstream truth_file_, state_file_;
  std::unique_ptr<dds::Publisher<msg::ControlCommand>> command_pub_;
  std::unique_ptr<dds::Publisher<msg::SimCommand>> sim_command_pub_;
  std::unique_ptr<dds::Subscription<msg::SimTruth>> truth_sub_;
  std::unique_ptr<dds::Subscription<msg::EpisodeStart>> episode_sub_;
  std::unique_ptr<dds::Subscription<msg::VehicleState>> state_sub_;
  std::unique_ptr<dds::Subscription<msg::Diagnostics>> diagnostics_sub_;
  std::optional<msg::Diagnostics> sim_diagnostics_;
  std::uint32_t episode_ = 0, answered_episode_ = 0;
  std::int64_t episode_start_ns_ = 0;  // episode 0 starts at t = 0
  bool have_state_ = false;
  std::int64_t last_state_ns_ = 0;
  long steps_seen_ = 0;
  std::uint64_t answered_ = 0;
};

}  // namespace

int main(int argc, char** argv)
{
  dds::Shutdown::install();
  const Options o = parse(argc, argv);
  try {
    dds::NodeOptions no;
    no.name = "scripted_commander";
    no.ns = o.ns;
    dds::Node node(no);
    Commander commander(node, o);
    commander.start();
    dds::Shutdown::wait();
    commander.finish();
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "curvetrack-scripted-commander: " << e.what() << std::endl;
    return 1;
  }
}
