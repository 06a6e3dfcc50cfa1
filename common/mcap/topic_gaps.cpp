#include "mcap/topic_gaps.hpp"

#include <algorithm>

namespace curvetrack::mcap {

GapFinder::GapFinder(GapRule rule) : rule_(rule) {}

void GapFinder::add(const std::string& topic, std::uint64_t log_time) { times_[topic].push_back(log_time); }

std::map<std::string, TopicGaps> GapFinder::result() const
{
  std::map<std::string, TopicGaps> out;
  for (const auto& [topic, unsorted] : times_) {
    std::vector<std::uint64_t> t = unsorted;
    std::sort(t.begin(), t.end());
    TopicGaps& g = out[topic];
    g.messages = t.size();
    if (t.size() < 2) continue;
    std::vector<double> intervals(t.size() - 1);
    for (std::size_t i = 1; i < t.size(); ++i) intervals[i - 1] = static_cast<double>(t[i] - t[i - 1]) * 1e-9;
    std::vector<double> sorted = intervals;
    std::nth_element(sorted.begin(), sorted.begin() + sorted.size() / 2, sorted.end());
    g.median_interval = sorted[sorted.size() / 2];
    const double threshold = std::max(rule_.factor * g.median_interval, rule_.min_gap);
    for (std::size_t i = 0; i < intervals.size(); ++i) {
      if (intervals[i] > g.longest) {
        g.longest = intervals[i];
        g.longest_start = t[i];
      }
      if (intervals[i] > threshold) {
        ++g.gaps;
        g.gap_time += intervals[i];
      }
    }
  }
  return out;
}

}  // namespace curvetrack::mcap
