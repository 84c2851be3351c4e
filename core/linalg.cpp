#include "core/linalg.hpp"

#include <Eigen/Eigenvalues>

namespace rescue::core {

Eigen::VectorXcd eigenvalues(const Eigen::MatrixXd& m) {
  Eigen::EigenSolver<Eigen::MatrixXd> es(m, /*computeEigenvectors=*/false);
  return es.eigenvalues();
}

EigenDecomposition eigen_decomposition(const Eigen::MatrixXd& m) {
  Eigen::EigenSolver<Eigen::MatrixXd> es(m);
  EigenDecomposition d;
  d.ok = es.info() == Eigen::Success;
  if (d.ok) {
    d.values = es.eigenvalues();
    d.vectors = es.eigenvectors();
  }
  return d;
}

SymmetricEigen symmetric_eigen(const Eigen::MatrixXd& m, bool vectors) {
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(
      m, vectors ? Eigen::ComputeEigenvectors : Eigen::EigenvaluesOnly);
  SymmetricEigen d;
  d.ok = es.info() == Eigen::Success;
  if (d.ok) {
    d.values = es.eigenvalues();
    if (vectors) d.vectors = es.eigenvectors();
  }
  return d;
}

}  // namespace rescue::core
