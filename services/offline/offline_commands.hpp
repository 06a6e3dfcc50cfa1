// The commands of curvetrack-offline (one process, no DDS):
//   episode  — one closed-loop episode on the kinematic model, one CSV row per control step;
//   train    — IRL policy iteration from a training config, writes the policy YAML;
//   evaluate — N random starts in the training box: fraction converged, mean and worst cost J.
// Bad arguments or files: a message on err and exit code 2.
#pragma once

#include <iosfwd>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace curvetrack::offline {

// A bad command line (exit code 2).
class UsageError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

// --key value pairs (every option takes a value) after the command word; repeated keys refused.
class Options {
 public:
  Options(const std::vector<std::string>& args, const std::vector<std::string>& known);
  bool has(const std::string& key) const { return values_.count(key) != 0; }
  std::string text(const std::string& key) const;  // required
  std::string text(const std::string& key, const std::string& fallback) const;
  double number(const std::string& key, double fallback) const;
  double number(const std::string& key) const;
  long integer(const std::string& key, long fallback) const;
  std::vector<double> numbers(const std::string& key, std::size_t expected_count = 0) const;  // comma separated

 private:
  std::map<std::string, std::string> values_;
};

int run_offline(int argc, char** argv, std::ostream& out, std::ostream& err);
int run_episode(const Options& options, std::ostream& out);
int run_train(const Options& options, std::ostream& out);
int run_evaluate(const Options& options, std::ostream& out);

std::string usage();
// The full help of one command (its options; train: the configuration keys); "" for an unknown one.
std::string command_help(const std::string& command);

}  // namespace curvetrack::offline
