// The sim's lockstep barrier, without DDS (docs/design/services.md, the lockstep loop).
//
// A step is opened with its stamp and, per vehicle, whether a command is awaited (the vehicle is
// stepped: not paused, not crashed) and the vehicle's current episode. Its outputs then go out; the
// step is released once
//   * every awaited command arrived and the outputs are delivered (all written), or
//   * the step timed out: `timeout` of wall time (the first step: first_step_timeout, if set)
//     passed without the step being released, counted
//     from when it was opened, delivered after a throttled write, or seen advanced by the main
//     thread (restart_timeout / poll); each awaited vehicle without a command is counted once as
//     a timeout and keeps its last command, or
//   * the run is stopping (a shutdown): released as it is, no timeout counted.
// A command is accepted for the open step only: its stamp is the step's stamp, its episode the
// vehicle's episode, the vehicle is awaited and has not answered yet. Anything else (a late reply
// to an earlier step, a duplicate, a command of an old episode, a vehicle not awaited, a command
// between steps) is ignored and counted; it never releases or changes a step.
//
// What it guarantees: no step is lost or released twice (each opened step is claimed exactly once,
// by whichever caller is told to release it), and without timeouts the commands a step flies are
// exactly the replies to that step, whatever the arrival order and thread: runs with the same
// inputs are the same bit for bit.
//
// Not thread-safe: the node calls it under one mutex (its command callbacks and its main thread).
// The counters may be read from any thread.
#pragma once

#include <atomic>
#include <chrono>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <utility>
#include <vector>

namespace curvetrack::sim {

class LockstepBarrier {
 public:
  using Clock = std::chrono::steady_clock;
  // Per vehicle, the (u_v, u_w) a step flies; none: the vehicle keeps its last command.
  using StepCommands = std::vector<std::optional<std::pair<double, double>>>;

  // What a step waits for from one vehicle.
  struct Expectation {
    bool awaited = false;  // the vehicle is stepped: its command is awaited
    std::uint32_t episode = 0;
  };

  enum class Reply {
    kIgnored,             // not an answer to the open step (counted)
    kAccepted,            // an answer; others are still awaited
    kLast,                // the last awaited answer, outputs delivered: the caller releases the step
    kLastWhileDelivering  // the last awaited answer, outputs still going out: the deliverer releases it
  };

  enum class Verdict {
    kWait,            // nothing to do yet
    kRelease,         // complete (or stopping): claim it
    kReleaseTimedOut  // timed out: claim it; missing() lists who did not answer (already counted)
  };

  LockstepBarrier(std::size_t vehicles, Clock::duration timeout);
  // The first step's timeout (before the first open()): its command can come later than the
  // others', from a controller still getting its mission.
  void set_first_step_timeout(Clock::duration timeout) { first_timeout_ = timeout; }
  // The timeout of the open step (of the first one, of the others).
  Clock::duration step_timeout() const { return serial_ <= 1 ? first_timeout_ : timeout_; }

  // A new step, its outputs not written yet. expectations: one per vehicle.
  void open(std::int64_t stamp_ns, const std::vector<Expectation>& expectations);
  // The run is over: no step will open again.
  void finish() { finished_ = true; }
  // The open step's outputs are all written. True if the step is now complete (every awaited
  // command came during the writes, or none is awaited): someone must release it.
  bool delivered();
  // A command from `vehicle` answering the state stamped stamp_ns of episode `episode`.
  Reply offer(std::size_t vehicle, std::int64_t stamp_ns, std::uint32_t episode, double u_v, double u_w);
  // Closes the open step: the commands it flies.
  StepCommands claim();

  // Main thread: the open step's timeout runs from `now` (after it released a step, after a
  // throttled delivery).
  void restart_timeout(Clock::time_point now);
  // Main thread, after each wake-up: whether the open step is to be released now. A step opened
  // by another thread since the last call gets its timeout from `now`.
  Verdict poll(Clock::time_point now, bool stopping);
  // The awaited vehicles that have not answered the open step.
  std::vector<std::size_t> missing() const;

  bool finished() const { return finished_; }
  bool is_open() const { return step_open_; }
  bool delivering() const { return delivering_; }
  // Open, delivered and every awaited command in: ready to be released.
  bool releasable() const { return step_open_ && !delivering_ && awaiting_ == 0; }
  std::int64_t stamp_ns() const { return stamp_ns_; }
  std::uint64_t steps_opened() const { return serial_; }
  std::size_t vehicle_count() const { return vehicles_.size(); }
  std::uint64_t timeouts(std::size_t vehicle) const { return vehicles_[vehicle].timeouts.load(); }
  std::uint64_t ignored(std::size_t vehicle) const { return vehicles_[vehicle].ignored.load(); }

 private:
  struct Slot {
    std::uint32_t episode = 0;
    bool awaited = false;
    bool ready = false;
    double u_v = 0.0, u_w = 0.0;
    std::atomic<std::uint64_t> timeouts{0};
    std::atomic<std::uint64_t> ignored{0};
  };
  std::vector<Slot> vehicles_;
  Clock::duration timeout_;
  Clock::duration first_timeout_;
  std::int64_t stamp_ns_ = -1;
  bool step_open_ = false;
  bool delivering_ = false;  // the open step's outputs are being written: no command releases it yet
  bool finished_ = false;
  std::size_t awaiting_ = 0;
  std::uint64_t serial_ = 0;   // steps opened
  std::uint64_t watched_ = 0;  // the step whose timeout runs
  Clock::time_point deadline_{};
};

}  // namespace curvetrack::sim
