#include "graph/spectral.hpp"

#include <stdexcept>

#include "core/linalg.hpp"

namespace rescue::graph {

Eigen::MatrixXd laplacian(const Graph& g) {
  return laplacian(g, std::vector<double>(g.edges.size(), 1.0));
}

Eigen::MatrixXd laplacian(const Graph& g, const std::vector<double>& weights) {
  if (weights.size() != g.edges.size())
    throw std::invalid_argument("laplacian: one weight per edge expected");
  Eigen::MatrixXd L = Eigen::MatrixXd::Zero(g.nodes, g.nodes);
  for (std::size_t k = 0; k < g.edges.size(); ++k) {
    const auto [i, j] = std::pair{g.edges[k].i, g.edges[k].j};
    L(i, j) -= weights[k];
    L(j, i) -= weights[k];
    L(i, i) += weights[k];
    L(j, j) += weights[k];
  }
  return L;
}

double algebraic_connectivity(const Eigen::MatrixXd& L) {
  if (L.rows() != L.cols()) throw std::invalid_argument("algebraic_connectivity: not square");
  if (L.rows() < 2) return 0.0;
  const core::SymmetricEigen es = core::symmetric_eigen(L, /*vectors=*/false);
  if (!es.ok) throw std::runtime_error("algebraic_connectivity: eigensolver failed");
  return es.values(1);  // ascending order
}

double algebraic_connectivity(const Graph& g) {
  return algebraic_connectivity(laplacian(g));
}

}  // namespace rescue::graph
