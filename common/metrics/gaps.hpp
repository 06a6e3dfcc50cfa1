// Where a series of timestamps lost data: the intervals between consecutive stamps much longer than
// the series' usual one (its median). The report finds the steps a recording misses in sim time
// (docs/recording.md: curvetrack-report), curvetrack-mcap-info --gaps what a cut or lossy link did
// to a recording's receive times ("Gaps").
#pragma once

#include <cstddef>
#include <vector>

namespace curvetrack::metrics {

struct GapRule {
  double factor = 1.5;   // a gap is longer than factor x the median interval ...
  double min_gap = 0.0;  // ... and than this [s] (so jitter on a fast topic is no gap)
};

// The rule for a recording's receive (log) times, where discovery, scheduling and a link's
// queueing jitter the intervals: a gap is five median intervals and at least 0.25 s, so a lost
// sample or two on a 50 Hz topic is none, and a cut link's silence is one
// (curvetrack-mcap-info --gaps, and the link-fault tests that read its figures).
inline constexpr GapRule kRecordingGapRule{5.0, 0.25};

struct Gaps {
  std::size_t samples = 0;
  std::size_t gaps = 0;
  std::size_t missing = 0;     // samples the gaps would have held, at the median interval
  double step = 0.0;           // the median interval between distinct stamps [s]; 0 with fewer than 2
  double gap_time = 0.0;       // the gaps' total length [s]
  double longest = 0.0;        // the longest interval of all [s]
  double longest_start = 0.0;  // the stamp it starts at [s]
};

// The gaps of the stamps t [s], in any order (repeated stamps are one).
Gaps find_gaps(std::vector<double> t, const GapRule& rule = {});

// Whether an interval dt [s] is a gap of a series with g's median interval.
bool is_gap(const Gaps& g, double dt, const GapRule& rule = {});

}  // namespace curvetrack::metrics
