#pragma once
// Eigen's dense eigen- and singular-value decompositions behind plain functions, compiled
// once (core/linalg.cpp and linalg_svd.cpp, which build in parallel) instead of in every
// file that needs one: each is thousands of lines of templates, and instantiating them
// again per file was a good part of the build. Each function is exactly the named Eigen
// decomposition with the options given, so results are Eigen's, bit for bit.
#include <Eigen/Core>

namespace rescue::core {

// Eigenvalues of a general real matrix (Eigen::EigenSolver, eigenvalues only).
Eigen::VectorXcd eigenvalues(const Eigen::MatrixXd& m);

// Eigenvalues and eigenvectors (Eigen::EigenSolver); ok is false where it did not converge.
struct EigenDecomposition {
  bool ok = false;
  Eigen::VectorXcd values;
  Eigen::MatrixXcd vectors;
};
EigenDecomposition eigen_decomposition(const Eigen::MatrixXd& m);

// Of a symmetric matrix (Eigen::SelfAdjointEigenSolver): ascending eigenvalues, with or
// without the eigenvectors; ok is false where it did not converge.
struct SymmetricEigen {
  bool ok = false;
  Eigen::VectorXd values;
  Eigen::MatrixXd vectors;  // empty unless asked for
};
SymmetricEigen symmetric_eigen(const Eigen::MatrixXd& m, bool vectors);

// Singular values, descending, of a complex matrix: by Eigen::BDCSVD, or by
// Eigen::JacobiSVD (which BDCSVD itself uses below 16 columns).
Eigen::VectorXd singular_values(const Eigen::MatrixXcd& m);
Eigen::VectorXd jacobi_singular_values(const Eigen::MatrixXcd& m);

// The largest Euclidean distance between two rows of `points` (0 for fewer than two):
// exact, with the pairs pruned by their distances to the centroid (|x_i - c| + |x_j - c|
// bounds |x_i - x_j|), so a clustered team costs far fewer than n^2 / 2 distances.
double diameter(const Eigen::MatrixXd& points);

}  // namespace rescue::core
