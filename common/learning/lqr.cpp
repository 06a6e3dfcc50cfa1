#include "learning/lqr.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <cmath>
#include <stdexcept>
#include <vector>

namespace curvetrack::learning {

namespace {

double care_residual(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& Q, const Eigen::MatrixXd& Rinv,
                     const Eigen::MatrixXd& P)
{
  const Eigen::MatrixXd res = A.transpose() * P + P * A - P * B * Rinv * B.transpose() * P + Q;
  return res.norm() / std::max(1.0, Q.norm());
}

}  // namespace

Eigen::MatrixXd solve_lyapunov(const Eigen::MatrixXd& Ac, const Eigen::MatrixXd& M)
{
  const Eigen::Index n = Ac.rows();
  const Eigen::MatrixXd I = Eigen::MatrixXd::Identity(n, n);
  Eigen::MatrixXd K(n * n, n * n);
  // vec(Ac' P + P Ac) = (I kron Ac' + Ac' kron I) vec(P)
  for (Eigen::Index i = 0; i < n; ++i)
    for (Eigen::Index j = 0; j < n; ++j) K.block(i * n, j * n, n, n) = I(i, j) * Ac.transpose() + Ac(j, i) * I;
  const Eigen::VectorXd vecM = Eigen::Map<const Eigen::VectorXd>(M.data(), n * n);
  Eigen::VectorXd vecP = K.fullPivLu().solve(-vecM);
  Eigen::MatrixXd P = Eigen::Map<Eigen::MatrixXd>(vecP.data(), n, n);
  return 0.5 * (P + P.transpose());
}

CareSolution solve_care(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& Q, const Eigen::MatrixXd& R)
{
  const Eigen::Index n = A.rows(), m = B.cols();
  if (A.cols() != n || B.rows() != n || Q.rows() != n || Q.cols() != n || R.rows() != m || R.cols() != m)
    throw std::invalid_argument("solve_care: inconsistent matrix sizes");
  if (!A.allFinite() || !B.allFinite() || !Q.allFinite() || !R.allFinite()) throw std::invalid_argument("solve_care: non-finite input");
  if (!Q.isApprox(Q.transpose()) || !R.isApprox(R.transpose())) throw std::invalid_argument("solve_care: Q and R must be symmetric");
  Eigen::LLT<Eigen::MatrixXd> r_llt(R);
  if (r_llt.info() != Eigen::Success) throw std::invalid_argument("solve_care: R must be positive definite");
  if (Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(Q).eigenvalues().minCoeff() < -1e-12)
    throw std::invalid_argument("solve_care: Q must be positive semi-definite");
  const Eigen::MatrixXd Rinv = r_llt.solve(Eigen::MatrixXd::Identity(m, m));

  // Hamiltonian [[A, -B R^-1 B'], [-Q, -A']]: its n stable eigenvectors [U1; U2] give P = U2 U1^-1.
  Eigen::MatrixXd H(2 * n, 2 * n);
  H << A, -B * Rinv * B.transpose(), -Q, -A.transpose();
  Eigen::ComplexEigenSolver<Eigen::MatrixXd> eig(H);
  if (eig.info() != Eigen::Success) throw std::runtime_error("solve_care: eigen-decomposition of the Hamiltonian failed");
  const double tiny = 1e-9 * std::max(1.0, H.norm());
  std::vector<Eigen::Index> stable;
  for (Eigen::Index i = 0; i < 2 * n; ++i) {
    const double re = eig.eigenvalues()[i].real();
    if (std::abs(re) <= tiny) throw std::runtime_error("solve_care: Hamiltonian has eigenvalues on the imaginary axis (not stabilisable/detectable)");
    if (re < 0.0) stable.push_back(i);
  }
  if (static_cast<Eigen::Index>(stable.size()) != n) throw std::runtime_error("solve_care: no stable invariant subspace of dimension n");
  Eigen::MatrixXcd U(2 * n, n);
  for (Eigen::Index k = 0; k < n; ++k) U.col(k) = eig.eigenvectors().col(stable[static_cast<std::size_t>(k)]);
  const Eigen::MatrixXcd U1 = U.topRows(n), U2 = U.bottomRows(n);
  Eigen::FullPivLU<Eigen::MatrixXcd> lu(U1);
  if (!lu.isInvertible()) throw std::runtime_error("solve_care: stable subspace is not a graph (U1 singular)");
  Eigen::MatrixXd P = (U2 * lu.inverse()).real();
  P = 0.5 * (P + P.transpose());

  // Newton-Kleinman polish: the eigenvector route loses digits when eigenvalues cluster.
  for (int it = 0; it < 20; ++it) {
    const double before = care_residual(A, B, Q, Rinv, P);
    if (before < 1e-13) break;
    const Eigen::MatrixXd K = Rinv * B.transpose() * P;
    const Eigen::MatrixXd Pn = solve_lyapunov(A - B * K, Q + K.transpose() * R * K);
    if (!Pn.allFinite() || care_residual(A, B, Q, Rinv, Pn) >= before) break;
    P = Pn;
  }

  CareSolution out;
  out.P = P;
  out.K = Rinv * B.transpose() * P;
  out.residual = care_residual(A, B, Q, Rinv, P);
  const Eigen::VectorXcd closed = (A - B * out.K).eigenvalues();
  for (Eigen::Index i = 0; i < closed.size(); ++i)
    if (!(closed[i].real() < 0.0)) throw std::runtime_error("solve_care: solution is not stabilising");
  return out;
}

Eigen::Matrix3d linearised_error_A(double v_d)
{
  Eigen::Matrix3d A = Eigen::Matrix3d::Zero();
  A(1, 2) = v_d;
  return A;
}

Eigen::Matrix<double, 3, 2> linearised_error_B()
{
  Eigen::Matrix<double, 3, 2> B = Eigen::Matrix<double, 3, 2>::Zero();
  B(0, 0) = 1.0;
  B(2, 1) = 1.0;
  return B;
}

}  // namespace curvetrack::learning
