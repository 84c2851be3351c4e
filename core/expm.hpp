#pragma once
// Matrix exponential and its action on a vector.
#include <Eigen/Dense>
#include <Eigen/Sparse>

namespace rescue::core {

// exp(t A) for a dense A: Eigen's MatrixFunctions (Pade scaling and squaring, Higham 2005).
Eigen::MatrixXd expm(const Eigen::MatrixXd& a, double t = 1.0);

// exp(t A) b without forming exp(t A): truncated Taylor series with scaling chosen
// for double precision (Al-Mohy & Higham 2011, "Computing the action of the matrix
// exponential", Algorithm 3.2, with the 1-norm bound in place of the norm estimates).
Eigen::VectorXd expmv(const Eigen::SparseMatrix<double>& a, double t, const Eigen::VectorXd& b);

// Smallest (m, s) cost pair of the algorithm for a given ||t A||_1 (exposed for tests/benchmarks).
struct TaylorPlan {
  int degree = 0, steps = 1;
};
TaylorPlan taylor_plan(double norm1);

}  // namespace rescue::core
