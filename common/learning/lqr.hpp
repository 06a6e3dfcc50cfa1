// The LQR initial policy (docs/algorithm.md section 7): the continuous algebraic Riccati equation
// A'P + P A - P B R^-1 B' P + Q = 0 solved from the stable invariant subspace of the Hamiltonian,
// polished by Newton-Kleinman steps, and the error dynamics linearised at kappa = 0.
#pragma once

#include <Eigen/Core>

namespace curvetrack::learning {

struct CareSolution {
  Eigen::MatrixXd P;         // stabilising solution, symmetric positive semi-definite
  Eigen::MatrixXd K;         // R^-1 B' P: u = -K x
  double residual = 0.0;     // ||A'P + PA - PBR^-1B'P + Q||_F / max(1, ||Q||_F)
};

// Throws std::invalid_argument for inconsistent sizes, non-symmetric/indefinite Q or R, and
// std::runtime_error when no stabilising solution exists (Hamiltonian eigenvalues on the imaginary
// axis: (A, B) not stabilisable or (A, Q) not detectable).
CareSolution solve_care(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& Q, const Eigen::MatrixXd& R);

// Solve Ac' P + P Ac + M = 0 (Ac Hurwitz; Kronecker form, for the small systems here): the value
// x' P x of the linear policy behind Ac with running cost x' M x.
Eigen::MatrixXd solve_lyapunov(const Eigen::MatrixXd& Ac, const Eigen::MatrixXd& M);

// The error dynamics x_e' = f_e + g_e u_tilde linearised at x_e = 0, kappa = 0:
// A = [[0,0,0],[0,0,v_d],[0,0,0]], B = [[1,0],[0,0],[0,1]].
Eigen::Matrix3d linearised_error_A(double v_d);
Eigen::Matrix<double, 3, 2> linearised_error_B();

}  // namespace curvetrack::learning
