// What the learner's tests share: small parameters, IRL samples flown on the kinematic model with
// the learner's own policy, the training path as a mission/path sample.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "control/irl_controller.hpp"
#include "curvetrack_msgs/Path.h"
#include "learner/flight_sample.hpp"
#include "learner/learner.hpp"
#include "learning/closed_loop.hpp"
#include "path/path_file.hpp"
#include "time/time_point.hpp"

namespace curvetrack::test {

inline const std::string kTrainingPath = std::string(CURVETRACK_SOURCE_DIR) + "/deploy/paths/training.yaml";

inline learner::LearnerParams small_params()
{
  learner::LearnerParams p;
  p.batch_size = 60;
  p.max_iterations = 5;
  return p;
}

// s as the learner's logic receives it: flown in episode, its interval ending at stamp [s].
inline learner::FlightSample flight_sample(const learning::IrlSample& s, std::uint32_t episode = 0, double stamp = 0.0)
{
  learner::FlightSample f;
  f.irl = s;
  f.episode = episode;
  f.end_ns = time::seconds_to_nanoseconds(stamp);
  return f;
}

// On-policy samples of the learner's current policy, flown on the kinematic model.
inline std::vector<learner::FlightSample> fly_samples(const learner::PolicyLearner& l, int episodes, std::uint64_t seed)
{
  const path::Path path = path::load_path_file(kTrainingPath).path;
  control::CriticPolicy policy;
  policy.basis = std::shared_ptr<const control::CriticBasis>(control::make_basis(l.basis().name(), l.basis().params()));
  policy.weights = l.weights();
  control::IrlController controller(policy);
  learning::EpisodeRunner runner(path);
  learning::StartSampler sampler(path, learning::StartBox{}, seed);
  std::vector<learner::FlightSample> out;
  for (int e = 0; e < episodes; ++e) {
    const learning::TrackingStart start = sampler.next(19.0 * 10.0);
    learning::EpisodeSettings es;
    es.duration = 10.0;
    es.s0 = start.s0;
    es.e0 = start.e0;
    es.sample_interval = 0.1;
    es.sample_spacing = 0.5;
    es.policy_version = l.version();
    for (const auto& s : runner.run(controller, es).samples) out.push_back(flight_sample(s));
  }
  return out;
}

inline curvetrack_msgs::msg::Path path_message(std::uint32_t id = 1)
{
  const path::PathFile pf = path::load_path_file(kTrainingPath);
  curvetrack_msgs::msg::Path m;
  m.path_id(id);
  m.closed(false);
  m.v_d(19.0);
  for (const auto& c : pf.path.control_points()) {
    curvetrack_msgs::msg::Point2 p;
    p.x(c.x());
    p.y(c.y());
    m.control_points().push_back(p);
  }
  return m;
}

}  // namespace curvetrack::test
