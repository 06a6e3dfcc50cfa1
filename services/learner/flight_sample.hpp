// One IRL sample as the learner's logic sees it: what learning/samples carried, converted once at
// the node's boundary (learner_messages.hpp). The logic classes (PolicyLearner, EpisodeScheduler,
// AdmissibilityProbe, TrainingSupervisor) take this value, never the IDL message.
#pragma once

#include <cstdint>

#include "learning/irl_sample.hpp"

namespace curvetrack::learner {

struct FlightSample {
  learning::IrlSample irl;    // the version that flew it, x_e at both ends, rho, T [s]
  std::uint32_t episode = 0;  // the training episode it was flown in; 0 = none (a mission flight)
  std::int64_t end_ns = 0;    // when its interval ended [ns], in the controller's clock (sim time in lockstep)

  double end_seconds() const { return static_cast<double>(end_ns) * 1e-9; }
  double start_seconds() const { return end_seconds() - irl.interval; }
};

}  // namespace curvetrack::learner
