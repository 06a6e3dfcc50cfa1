// Chi-square distribution helpers for innovation gating and NEES checks.
#pragma once

namespace curvetrack::estimation {

// P(X <= x) for X ~ chi-square with `dof` degrees of freedom (regularised lower incomplete gamma).
double chi_square_cdf(double x, int dof);
// The p-quantile (0 < p < 1); throws std::invalid_argument otherwise.
double chi_square_quantile(double p, int dof);

}  // namespace curvetrack::estimation
