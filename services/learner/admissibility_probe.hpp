// Admissibility probe of the initial policy (docs/algorithm.md section 7: before training, the learner
// flies the initial policy on probe episodes and reports the fraction that converge).
// In training mode the learner first flies `probe.episodes` episodes of `probe.duration` from random
// starts in the training box with the initial policy and classifies each from its IRL samples, with
// the definition of the offline `evaluate` (learning/tracking_evaluation.hpp): converged when
// |y_e| < y_tolerance during the last `hold` seconds of the episode and the error stayed inside the
// compact set (|x_e|, |y_e| <= cut_radius). The probe's samples are not learnt from.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <utility>

#include "learner/flight_sample.hpp"

namespace curvetrack::learner {

struct ProbeSettings {
  int episodes = 10;         // 0: no probe
  double duration = 40.0;    // [s] sim time per probe episode
  double y_tolerance = 2.0;  // [m]
  double hold = 10.0;        // [s] the final stretch that must stay within y_tolerance
  double cut_radius = 300.0; // [m]
  void validate() const;     // throws std::invalid_argument naming the field
};

struct ProbeResult {
  int probed = 0;     // episodes classified
  int converged = 0;
  int bounded = 0;    // stayed inside the compact set
  double fraction_converged() const { return probed > 0 ? static_cast<double>(converged) / probed : 0.0; }
  std::string describe() const;  // "converged from 9 of 10 starts (90 %), 10 of 10 bounded"
};

class AdmissibilityProbe {
 public:
  explicit AdmissibilityProbe(ProbeSettings settings);

  // A sample of a probe episode (ignored once that episode was classified).
  void add(const std::string& vehicle, const FlightSample& sample);
  // The episode ended (duration reached, or cut beyond the compact set): classify it. An episode
  // without samples is not counted (another one is flown instead).
  void finish(const std::string& vehicle, std::uint32_t episode, bool cut);

  bool done() const { return result_.probed >= settings_.episodes; }
  const ProbeResult& result() const { return result_; }
  const ProbeSettings& settings() const { return settings_; }

 private:
  struct Track {
    double first_start = 0.0;  // interval start of the first sample [s]
    double last_end = 0.0;     // end of the last sample [s]
    double last_off = -1e300;  // last time |y_e| >= y_tolerance [s]
    double max_abs = 0.0;      // max |x_e|, |y_e| [m]
    int samples = 0;
    bool finished = false;
  };
  ProbeSettings settings_;
  std::map<std::pair<std::string, std::uint32_t>, Track> tracks_;
  ProbeResult result_;
};

}  // namespace curvetrack::learner
