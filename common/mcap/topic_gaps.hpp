// Where a recording lost data: per topic (all its channels: a writer that comes back after a link
// cut may get a channel of its own), the intervals between consecutive messages (log time, the
// recorder's receive time) that are much longer than the topic's usual one. A lossy or cut radio
// link shows as such gaps in the ground station's recording (docs/recording.md, "Gaps").
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace curvetrack::mcap {

struct GapRule {
  double factor = 5.0;    // a gap is longer than factor x the topic's median interval ...
  double min_gap = 0.25;  // ... and than this [s] (so jitter on a fast topic is no gap)
};

struct TopicGaps {
  std::uint64_t messages = 0;
  double median_interval = 0.0;  // [s]; 0 with fewer than 2 messages
  std::uint64_t gaps = 0;        // intervals the rule calls gaps
  double gap_time = 0.0;         // their total length [s]
  double longest = 0.0;          // the longest interval of all [s]
  std::uint64_t longest_start = 0;  // log time where the longest interval starts [ns]
};

// Accumulates each topic's log times (any order), then applies the rule.
class GapFinder {
 public:
  explicit GapFinder(GapRule rule = {});
  void add(const std::string& topic, std::uint64_t log_time);
  std::map<std::string, TopicGaps> result() const;

 private:
  GapRule rule_;
  std::map<std::string, std::vector<std::uint64_t>> times_;
};

}  // namespace curvetrack::mcap
