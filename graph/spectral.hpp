#pragma once
// Laplacians and the algebraic connectivity lambda2 (Fiedler 1973).
#include <Eigen/Dense>

#include "graph/graph.hpp"

namespace rescue::graph {

// Above this many vertices the metrics layer does not compute lambda2 (dense
// eigensolver: O(N^3) time, 8 N^2 bytes).
inline constexpr int kMaxDenseSpectralNodes = 5000;

// Combinatorial Laplacian L = D - A (dense, nodes x nodes).
Eigen::MatrixXd laplacian(const Graph& g);

// Weighted Laplacian: edge k has weight weights[k] (weights.size() == g.edges.size()).
Eigen::MatrixXd laplacian(const Graph& g, const std::vector<double>& weights);

// Second-smallest eigenvalue of a symmetric Laplacian-like matrix (weighted or not).
// Precondition: L square, symmetric. Returns 0 for fewer than 2 rows. Dense
// eigensolver (Eigen::SelfAdjointEigenSolver): O(n^3) time, 8 n^2 bytes.
double algebraic_connectivity(const Eigen::MatrixXd& L);

// lambda2 of the combinatorial Laplacian of g.
double algebraic_connectivity(const Graph& g);

}  // namespace rescue::graph
