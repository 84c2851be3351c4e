#include "core/linalg.hpp"

#include <algorithm>
#include <functional>
#include <vector>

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

double diameter(const Eigen::MatrixXd& points) {
  const Eigen::Index n = points.rows();
  if (n < 2) return 0;
  const Eigen::RowVectorXd centre = points.colwise().mean();
  std::vector<std::pair<double, Eigen::Index>> far(n);
  for (Eigen::Index i = 0; i < n; ++i) far[i] = {(points.row(i) - centre).norm(), i};
  std::sort(far.begin(), far.end(), std::greater<>());
  double best = 0;
  for (Eigen::Index a = 0; a < n && 2 * far[a].first >= best; ++a)
    for (Eigen::Index b = a + 1; b < n && far[a].first + far[b].first >= best; ++b)
      best = std::max(best, (points.row(far[a].second) - points.row(far[b].second)).norm());
  return best;
}

}  // namespace rescue::core
