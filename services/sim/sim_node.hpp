// The sim's DDS wiring: per vehicle sensors/*, sim/truth, state (publish_state), sim/episode out,
// control/command, sim/command, mission/path in; /clock and diagnostics; the realtime and
// lockstep loops of docs/design/services.md; the run summary at exit.
#pragma once

#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <utility>
#include <vector>

// Before the Fast DDS headers: included after them, Eigen 3.4 fails on the Vector2d brace
// initialisation in path/bspline.hpp.
#include "sim/loop_timing.hpp"
#include "sim/sim.hpp"
#include "sim/sim_messages.hpp"

#include "curvetrack_msgs/ControlCommand.h"
#include "curvetrack_msgs/TrackingStatus.h"
#include "dds/node.hpp"
#include "service/diagnostics.hpp"
#include "sim/lockstep_barrier.hpp"
#include "sim/run_summary.hpp"

namespace curvetrack::sim {

class SimNode {
 public:
  SimNode(dds::Node& node, SimParams params);
  ~SimNode();

  // Runs until max_steps / duration / shutdown; prints (and writes) the summary. Returns the exit code.
  int run();
  std::string summary() const;
  // One line per vehicle, "summary: /uav1: ...": tracking error (from control/tracking), min z,
  // commands outside the box, crashed or not. The launcher repeats these lines last.
  std::string summary_lines() const;

 private:
  struct VehicleIo;
  // arrival_ns: the sample's DDS reception timestamp (realtime: the loop's latency, LoopTiming).
  void on_command(std::size_t vehicle, const curvetrack_msgs::msg::ControlCommand& msg, std::int64_t arrival_ns);
  void on_sim_command(std::size_t vehicle, const curvetrack_msgs::msg::SimCommand& msg);
  void on_path(std::size_t vehicle, const curvetrack_msgs::msg::Path& msg);
  void wait_for_peers();
  void wait_for_recorder(const std::chrono::steady_clock::time_point& deadline);
  void on_tracking(std::size_t vehicle, const curvetrack_msgs::msg::TrackingStatus& msg);
  using StepCommands = LockstepBarrier::StepCommands;
  int run_lockstep();
  void run_realtime();
  // Lockstep transitions, run by whichever thread completes a step: the command callback that
  // delivers its last awaited command (no hand-over to another thread: one wake-up less per
  // step), or the main thread on a timeout or a step that awaits nobody.
  void finish_step(const StepCommands& commands);
  void open_step();
  bool run_complete() const;  // max_steps or duration reached (sim_mutex_ held)
  // One sample to write; a full keep_all history makes write() fail (QosPreset::keep_all).
  struct Publication {
    dds::WriterEndpoint* writer = nullptr;
    std::function<bool()> write;
  };
  void publish(const std::vector<VehicleOutputs>& out, std::int64_t t_ns);
  // Writes in order. Lockstep: on a receive thread the first refused write and the rest go to the
  // main thread (pending_publications_), which waits for acknowledgments and retries: a lagging
  // reliable reader throttles the loop, nothing is dropped. Realtime: a refused write is dropped
  // and counted (the wall clock does not wait).
  void deliver(std::vector<Publication> publications);
  void deliver_pending(std::deque<Publication> publications);  // main thread
  void log_crash(const VehicleOutputs& o);
  void flush_writers();
  void warn_of_unread_truth() const;  // a reader of sim/truth that came late or left: its record lacks steps  // waits
                                      // (bounded) until reliable readers acknowledged every sample
  void update_diagnostics();
  RunFigures figures() const;  // for the summary (takes the tracking mutexes, not sim_mutex_)

  dds::Node& node_;
  SimParams params_;
  mutable std::mutex sim_mutex_;  // guards sim_ (callbacks submit commands and paths)
  Simulator sim_;
  std::vector<std::unique_ptr<VehicleIo>> io_;
  std::unique_ptr<dds::Publisher<curvetrack_msgs::msg::Clock>> clock_pub_;
  std::unique_ptr<service::Diagnostics> diagnostics_;

  // The lockstep barrier and the realtime command slots, guarded by command_mutex_.
  std::mutex command_mutex_;
  std::condition_variable command_cv_;
  LockstepBarrier barrier_;
  std::atomic<std::uint64_t> rejected_paths_{0};
  std::deque<Publication> pending_publications_;   // command_mutex_: handed to the main thread
  std::atomic<std::uint64_t> throttled_steps_{0};  // steps whose outputs waited for a reader
  std::atomic<std::uint64_t> unpublished_{0};      // samples given up (realtime, or shutdown)
  std::atomic<std::uint64_t> unread_truth_steps_{0};  // vehicle steps whose sim/truth had no reader
  LoopTiming loop_timing_;                            // realtime: latency and missed periods
  double wall_seconds_ = 0.0;
};

}  // namespace curvetrack::sim
