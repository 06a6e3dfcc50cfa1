#include "control/critic_basis.hpp"

#include <cmath>
#include <functional>
#include <sstream>
#include <stdexcept>

namespace curvetrack::control {

namespace {

// (48): [x, y, psi, x y, x psi, y psi, x^2, y^2, psi^2] on the raw error (psi wrapped, so V
// jumps across psi_e = +-pi — kept as printed).
class Paper9 final : public CriticBasis {
 public:
  std::string name() const override { return "paper9"; }
  std::vector<double> params() const override { return {}; }
  int size() const override { return 9; }
  std::vector<std::string> feature_names() const override
  {
    return {"x", "y", "psi", "x*y", "x*psi", "y*psi", "x^2", "y^2", "psi^2"};
  }
  Eigen::VectorXd features(const Eigen::Vector3d& e) const override
  {
    const double x = e.x(), y = e.y(), p = e.z();
    Eigen::VectorXd s(9);
    s << x, y, p, x * y, x * p, y * p, x * x, y * y, p * p;
    return s;
  }
  Eigen::MatrixXd jacobian(const Eigen::Vector3d& e) const override
  {
    const double x = e.x(), y = e.y(), p = e.z();
    Eigen::MatrixXd j(9, 3);
    j << 1, 0, 0,  //
        0, 1, 0,   //
        0, 0, 1,   //
        y, x, 0,   //
        p, 0, x,   //
        0, p, y,   //
        2 * x, 0, 0, 0, 2 * y, 0, 0, 0, 2 * p;
    return j;
  }
  Eigen::VectorXd weights_from_quadratic(const Eigen::Matrix3d& P) const override
  {
    Eigen::VectorXd w(9);
    w << 0, 0, 0, 2 * P(0, 1), 2 * P(0, 2), 2 * P(1, 2), P(0, 0), P(1, 1), P(2, 2);
    return w;
  }
};

// The six quadratic terms of (48) only: no linear terms, so grad V = 0 at x_e = 0.
class Quadratic6 final : public CriticBasis {
 public:
  std::string name() const override { return "quadratic6"; }
  std::vector<double> params() const override { return {}; }
  int size() const override { return 6; }
  std::vector<std::string> feature_names() const override { return {"x*y", "x*psi", "y*psi", "x^2", "y^2", "psi^2"}; }
  Eigen::VectorXd features(const Eigen::Vector3d& e) const override
  {
    const double x = e.x(), y = e.y(), p = e.z();
    Eigen::VectorXd s(6);
    s << x * y, x * p, y * p, x * x, y * y, p * p;
    return s;
  }
  Eigen::MatrixXd jacobian(const Eigen::Vector3d& e) const override
  {
    const double x = e.x(), y = e.y(), p = e.z();
    Eigen::MatrixXd j(6, 3);
    j << y, x, 0, p, 0, x, 0, p, y, 2 * x, 0, 0, 0, 2 * y, 0, 0, 0, 2 * p;
    return j;
  }
  Eigen::VectorXd weights_from_quadratic(const Eigen::Matrix3d& P) const override
  {
    Eigen::VectorXd w(6);
    w << 2 * P(0, 1), 2 * P(0, 2), 2 * P(1, 2), P(0, 0), P(1, 1), P(2, 2);
    return w;
  }
};

// Heading-periodic basis: with X = x_e / L, Y = y_e / L (L a position scale [m]) and
// c = 1 - cos(psi_e), s = sin(psi_e):
//   [X^2, Y^2, X Y, c, s^2, Y s, X s, X c, Y c]
// Continuous (and smooth) across psi_e = +-pi, no linear terms (so grad V = 0 on the path and no
// steady offset), and the scaling puts position and heading features on one metric.
// trig9: heading-periodic, position-scaled; trig10 adds (1 - cos psi)^3, a heading term that is
// flat near psi = 0 (psi^6 / 8) and large at +-pi: the value of a policy grows far faster towards
// a reversed heading than a quadratic can follow, and without this term the fit buys that growth
// with a steep near-field heading curvature (a switching law on a lagged airframe; docs/method.md).
class TrigBasis final : public CriticBasis {
 public:
  TrigBasis(double scale, bool cubed_heading) : L_(scale), cubed_(cubed_heading) {}
  std::string name() const override { return cubed_ ? "trig10" : "trig9"; }
  std::vector<double> params() const override { return {L_}; }
  int size() const override { return cubed_ ? 10 : 9; }
  std::vector<std::string> feature_names() const override
  {
    std::vector<std::string> n = {"X^2",           "Y^2",        "X*Y",        "1-cos(psi)",
                                  "sin(psi)^2",    "Y*sin(psi)", "X*sin(psi)", "X*(1-cos(psi))",
                                  "Y*(1-cos(psi))"};
    if (cubed_) n.push_back("(1-cos(psi))^3");
    return n;
  }
  Eigen::VectorXd features(const Eigen::Vector3d& e) const override
  {
    const double X = e.x() / L_, Y = e.y() / L_, c = 1.0 - std::cos(e.z()), s = std::sin(e.z());
    Eigen::VectorXd f(size());
    f.head<9>() << X * X, Y * Y, X * Y, c, s * s, Y * s, X * s, X * c, Y * c;
    if (cubed_) f[9] = c * c * c;
    return f;
  }
  Eigen::MatrixXd jacobian(const Eigen::Vector3d& e) const override
  {
    const double X = e.x() / L_, Y = e.y() / L_, c = 1.0 - std::cos(e.z()), s = std::sin(e.z()), co = std::cos(e.z());
    const double k = 1.0 / L_;
    Eigen::MatrixXd j(size(), 3);
    j.topRows<9>() << 2 * X * k, 0, 0,  //
        0, 2 * Y * k, 0,                //
        Y * k, X * k, 0,                //
        0, 0, s,                        //
        0, 0, 2 * s * co,               //
        0, s * k, Y * co,               //
        s * k, 0, X * co,               //
        c * k, 0, X * s,                //
        0, c * k, Y * s;
    if (cubed_) j.row(9) << 0, 0, 3 * c * c * s;
    return j;
  }
  Eigen::VectorXd weights_from_quadratic(const Eigen::Matrix3d& P) const override
  {
    // Second order at 0: c ~ psi^2 / 2, s ~ psi, s^2 ~ psi^2; X c, Y c, c^3 are of higher order.
    Eigen::VectorXd w = Eigen::VectorXd::Zero(size());
    w[0] = P(0, 0) * L_ * L_;
    w[1] = P(1, 1) * L_ * L_;
    w[2] = 2 * P(0, 1) * L_ * L_;
    w[3] = 2 * P(2, 2);  // psi^2 carried by 1 - cos (keeps V bounded in psi)
    w[5] = 2 * P(1, 2) * L_;
    w[6] = 2 * P(0, 2) * L_;
    return w;
  }

 private:
  double L_;
  bool cubed_;
};

struct Entry {
  BasisInfo info;
  int param_count;
  std::function<std::unique_ptr<CriticBasis>(const std::vector<double>&)> make;
};

const std::vector<Entry>& registry()
{
  static const std::vector<Entry> table = {
      {{"paper9", "the paper's (48): 3 linear + 6 quadratic terms of the raw error; no parameters"},
       0,
       [](const std::vector<double>&) { return std::make_unique<Paper9>(); }},
      {{"quadratic6", "the 6 quadratic terms of (48); no parameters"},
       0,
       [](const std::vector<double>&) { return std::make_unique<Quadratic6>(); }},
      {{"trig9",
        "heading-periodic, position-scaled: [X^2,Y^2,XY,1-cos,sin^2,Y sin,X sin,X(1-cos),Y(1-cos)]; params [L > 0, "
        "metres]"},
       1,
       [](const std::vector<double>& p) {
         if (!(p[0] > 0.0) || !std::isfinite(p[0]))
           throw std::invalid_argument("basis trig9: scale L must be finite and > 0");
         return std::make_unique<TrigBasis>(p[0], false);
       }},
      {{"trig10", "trig9 plus (1-cos)^3 (flat near psi = 0, large towards a reversed heading); params [L > 0, metres]"},
       1,
       [](const std::vector<double>& p) {
         if (!(p[0] > 0.0) || !std::isfinite(p[0]))
           throw std::invalid_argument("basis trig10: scale L must be finite and > 0");
         return std::make_unique<TrigBasis>(p[0], true);
       }},
  };
  return table;
}

}  // namespace

std::unique_ptr<CriticBasis> make_basis(const std::string& name, const std::vector<double>& params)
{
  for (const Entry& e : registry()) {
    if (e.info.name != name) continue;
    if (static_cast<int>(params.size()) != e.param_count) {
      std::ostringstream why;
      why << "basis " << name << " takes " << e.param_count << " parameter(s), got " << params.size() << " (" << e.info.description << ")";
      throw std::invalid_argument(why.str());
    }
    return e.make(params);
  }
  std::ostringstream why;
  why << "unknown critic basis '" << name << "'; known:";
  for (const Entry& e : registry()) why << " " << e.info.name;
  throw std::invalid_argument(why.str());
}

std::vector<BasisInfo> known_bases()
{
  std::vector<BasisInfo> out;
  for (const Entry& e : registry()) out.push_back(e.info);
  return out;
}

}  // namespace curvetrack::control
