// Realtime: how the onboard loop keeps up, as the sim sees it (the run summary's realtime_loop).
// A step's latency is the arrival here of the first command answering it (state_stamp = the
// step's stamp) less the wall time the sim wrote the step's outputs; both on the system clock,
// the clock of DDS' source and reception timestamps. A missed period is a step a vehicle flew
// with an older command of its episode: the answer came after the step's end (or never).
// Thread-safe (a leaf lock: it calls nothing while holding it).
#pragma once

#include <array>
#include <cstdint>
#include <mutex>
#include <utility>
#include <vector>

namespace curvetrack::sim {

class LoopTiming {
 public:
  explicit LoopTiming(std::size_t vehicles);
  void step_published(std::int64_t stamp_ns, std::int64_t wall_ns);
  // A command for `vehicle` answering the step stamped state_stamp_ns arrived at wall_ns; only the
  // first answer per step counts, and only for one of the last kRememberedSteps steps.
  void command_arrived(std::size_t vehicle, std::int64_t state_stamp_ns, std::int64_t wall_ns);
  // At a step's end: the vehicle flew its answer to that step, or an older command.
  void step_flown(std::size_t vehicle, bool answered);

  std::uint64_t samples() const;
  // Latency percentile p (0..100], in ms; NaN without samples. Resolution kBinNs; beyond the last
  // bin the largest latency seen.
  double percentile_ms(double p) const;
  double max_ms() const;
  std::uint64_t missed(std::size_t vehicle) const;
  std::uint64_t missed() const;

  static constexpr std::int64_t kBinNs = 10000;  // 10 us
  static constexpr std::size_t kBins = 20000;    // up to 200 ms
  static constexpr std::size_t kRememberedSteps = 256;

 private:
  double max_ms_locked() const;

  mutable std::mutex mutex_;
  std::array<std::pair<std::int64_t, std::int64_t>, kRememberedSteps> steps_{};  // (stamp, wall) ring
  std::size_t next_ = 0;
  std::vector<std::int64_t> last_answered_;  // per vehicle: the newest step stamp answered
  std::vector<std::uint64_t> missed_;
  std::vector<std::uint64_t> bins_;
  std::uint64_t samples_ = 0;
  std::int64_t max_ns_ = 0;
};

}  // namespace curvetrack::sim
