// The tanh policy is the minimiser of the Hamiltonian H(u) = grad V' (f_e + g_e u) + E + U(u - u_bar)
// for the same grad V: checked against brute-force minimisation over the box.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "control/cost.hpp"
#include "control/frenet.hpp"
#include "control/tanh_policy.hpp"

namespace curvetrack::control {
namespace {

double hamiltonian(const Eigen::Vector3d& e, const Eigen::Vector3d& grad_v, double v_d, double kappa, const Eigen::Vector2d& u,
                   const FeedbackBounds& b, const Eigen::Vector2d& r)
{
  const Eigen::Vector2d u_bar = feedforward(v_d, kappa);
  return grad_v.dot(error_rate(e, v_d, kappa, u)) + state_cost(e, Eigen::Matrix3d::Identity()) + input_cost(u - u_bar, b, r);
}

TEST(Hamiltonian, TanhPolicyIsItsMinimiser)
{
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> uni(-1.0, 1.0);
  const InputBox box{14.0, 24.0, 0.6};
  for (int i = 0; i < 300; ++i) {
    const double v_d = 19.0, kappa = 0.03 * uni(rng);
    const Eigen::Vector3d e(50 * uni(rng), 50 * uni(rng), 3 * uni(rng));
    const Eigen::Vector3d grad_v(20 * uni(rng), 20 * uni(rng), 5 * uni(rng));
    const Eigen::Vector2d r(0.5 + std::abs(uni(rng)), 0.5 + std::abs(uni(rng)));
    const Eigen::Vector2d u_bar = feedforward(v_d, kappa);
    const FeedbackBounds b = feedback_bounds(u_bar, box);
    const PolicyCommand p = tanh_policy(value_gradient_projection(e, grad_v), u_bar, b, r);
    // Brute force: H is separable in (u_v, u_w); minimise each by a dense scan then golden section,
    // holding the other at the policy's value (H evaluated in full, not the separated terms).
    Eigen::Vector2d best = p.u;
    for (int j = 0; j < 2; ++j) {
      const double lo = box.u_min(j), hi = box.u_max(j);
      auto H = [&](double uj) {
        Eigen::Vector2d u = best;
        u[j] = uj;
        return hamiltonian(e, grad_v, v_d, kappa, u, b, r);
      };
      double arg = lo, val = INFINITY;
      const int n = 2000;
      for (int k = 0; k <= n; ++k) {
        const double uj = lo + (hi - lo) * k / n;
        const double h = H(uj);
        if (h < val) val = h, arg = uj;
      }
      double a = std::max(lo, arg - (hi - lo) / n), c = std::min(hi, arg + (hi - lo) / n);
      const double g = (std::sqrt(5.0) - 1.0) / 2.0;
      for (int k = 0; k < 100; ++k) {
        const double x1 = c - g * (c - a), x2 = a + g * (c - a);
        (H(x1) < H(x2) ? c : a) = (H(x1) < H(x2) ? x2 : x1);
      }
      best[j] = 0.5 * (a + c);
    }
    for (int j = 0; j < 2; ++j)
      EXPECT_NEAR(p.u[j], best[j], 1e-5 * (box.u_max(j) - box.u_min(j))) << "case " << i << " input " << j;
    EXPECT_LE(hamiltonian(e, grad_v, v_d, kappa, p.u, b, r), hamiltonian(e, grad_v, v_d, kappa, best, b, r) + 1e-9);
  }
}

}  // namespace
}  // namespace curvetrack::control
