// The learner's checkpoint: where policy iteration stands, written atomically (temporary file in
// the same directory, then rename) so a crash leaves either the old or the new one, never half.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/input_box.hpp"
#include "learning/safeguarded_improvement.hpp"

namespace curvetrack::learner {

struct Checkpoint {
  int iteration = 0;               // policy-iteration index k of `weights`
  std::uint32_t version = 0;       // version they were published with
  std::string basis;
  std::vector<double> basis_params;
  Eigen::VectorXd weights;
  bool converged = false;
  double delta = 0.0;              // last ||dW||
  double residual = 0.0;
  std::uint32_t next_episode = 1;  // episode ids stay unique across restarts
  double v_d = 0.0;
  InputBox box;
  std::vector<double> delta_history;
  std::optional<learning::SafeguardedImprovement::State> safeguard;  // safeguarded improvement
};

// Throws InputError if the file cannot be written.
void save_checkpoint(const Checkpoint& c, const std::string& file);
// nullopt if the file does not exist; InputError (file, key, line) if it is damaged.
std::optional<Checkpoint> load_checkpoint(const std::string& file);
// Writes text to file through a temporary file and rename (throws InputError).
void write_file_atomically(const std::string& file, const std::string& text);

}  // namespace curvetrack::learner
