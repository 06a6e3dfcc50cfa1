// Critic bases sigma(x_e) for V(x_e) = W' sigma(x_e) (docs/algorithm.md section 7), behind one
// interface and a registry by name. Adding a basis: derive from CriticBasis in critic_basis.cpp
// and add one line to the registry table there.
#pragma once

#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

namespace curvetrack::control {

class CriticBasis {
 public:
  virtual ~CriticBasis() = default;

  virtual std::string name() const = 0;
  // Basis parameters as stored in a policy file (e.g. state scales); empty if none.
  virtual std::vector<double> params() const = 0;
  virtual int size() const = 0;
  virtual std::vector<std::string> feature_names() const = 0;

  // sigma(x_e), size() entries.
  virtual Eigen::VectorXd features(const Eigen::Vector3d& e) const = 0;
  // d sigma / d x_e, size() x 3.
  virtual Eigen::MatrixXd jacobian(const Eigen::Vector3d& e) const = 0;
  // grad V = (d sigma / d x_e)' W.
  Eigen::Vector3d value_gradient(const Eigen::Vector3d& e, const Eigen::VectorXd& W) const { return jacobian(e).transpose() * W; }
  double value(const Eigen::Vector3d& e, const Eigen::VectorXd& W) const { return features(e).dot(W); }

  // Weights whose V agrees with x_e' P x_e to second order at x_e = 0 (how an LQR value is mapped
  // onto the basis: exact on polynomial bases, a Taylor match on trigonometric ones).
  virtual Eigen::VectorXd weights_from_quadratic(const Eigen::Matrix3d& P) const = 0;
};

// A basis by name; throws std::invalid_argument for an unknown name or wrong parameters
// (the message lists the known names and what each expects).
std::unique_ptr<CriticBasis> make_basis(const std::string& name, const std::vector<double>& params = {});

// Names known to make_basis, with a one-line description each.
struct BasisInfo {
  std::string name;
  std::string description;
};
std::vector<BasisInfo> known_bases();

}  // namespace curvetrack::control
