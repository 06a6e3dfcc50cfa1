// One integral-reinforcement sample (docs/algorithm.md section 7; the IrlSample topic) and the on-policy
// batch assembly: samples carry the policy version that flew them; others are dropped.
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace curvetrack::learning {

struct IrlSample {
  std::uint32_t policy_version = 0;
  Eigen::Vector3d e_start = Eigen::Vector3d::Zero();  // x_e(t)
  Eigen::Vector3d e_end = Eigen::Vector3d::Zero();    // x_e(t + T)
  double rho = 0.0;                                   // int_t^{t+T} E + U dtau
  double interval = 0.0;                              // T [s]
};

// Collects samples of one policy version into batches of batch_size.
class BatchAssembler {
 public:
  explicit BatchAssembler(std::size_t batch_size);  // throws std::invalid_argument for 0

  // Samples of any other version are dropped from now on (and those held are discarded).
  void set_version(std::uint32_t version);
  std::uint32_t version() const { return version_; }

  // False (and counted as dropped) when the sample is of another version or not finite.
  bool add(const IrlSample& sample);
  bool ready() const { return held_.size() >= batch_size_; }
  std::size_t size() const { return held_.size(); }
  std::size_t dropped() const { return dropped_; }

  // The first batch_size samples held (all if fewer); they leave the assembler.
  std::vector<IrlSample> take();

 private:
  std::size_t batch_size_;
  std::uint32_t version_ = 0;
  std::vector<IrlSample> held_;
  std::size_t dropped_ = 0;
};

// Convenience for a stored stream: the samples of `version`, in order; `dropped` counts the rest.
std::vector<IrlSample> samples_of_version(const std::vector<IrlSample>& all, std::uint32_t version, std::size_t* dropped = nullptr);

}  // namespace curvetrack::learning
