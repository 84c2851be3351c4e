#include "detectors/local_model.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>

namespace rescue::detectors {
namespace {

bool contains(const std::vector<int>& sorted, int x) {
  return std::binary_search(sorted.begin(), sorted.end(), x);
}

}  // namespace

LocalModel two_hop_model(int i, const std::vector<std::vector<int>>& adj) {
  LocalModel m;
  m.nodes.push_back(i);
  const std::vector<int>& one = adj[i];
  m.nodes.insert(m.nodes.end(), one.begin(), one.end());
  m.one_hop = static_cast<int>(one.size());
  std::vector<int> two;
  for (int j : one)
    for (int k : adj[j])
      if (k != i && !contains(one, k)) two.push_back(k);
  std::sort(two.begin(), two.end());
  two.erase(std::unique(two.begin(), two.end()), two.end());
  m.nodes.insert(m.nodes.end(), two.begin(), two.end());
  // Links with at least one end in {i} u N_i and the other in I_i: this excludes
  // exactly the links among 2-hop neighbours.
  for (int j : m.nodes)
    if (j == i || contains(one, j))
      for (int k : adj[j])
        if (k == i || contains(one, k) || contains(two, k)) m.edges.emplace_back(j, k);
  core::normalize(m.edges);
  return m;
}

LocalModel one_hop_model(int i, const std::vector<std::vector<int>>& adj) {
  LocalModel m;
  m.nodes.push_back(i);
  m.nodes.insert(m.nodes.end(), adj[i].begin(), adj[i].end());
  m.one_hop = static_cast<int>(adj[i].size());
  for (int j : adj[i]) m.edges.emplace_back(i, j);
  core::normalize(m.edges);
  return m;
}

std::shared_ptr<core::DrivenBlock> observer_block(const LocalModel& model,
                                                  const core::Protocol& protocol, double hv) {
  const int n = static_cast<int>(model.nodes.size());
  const double alpha = protocol.alpha, gamma = protocol.gamma;
  auto local = [&](int agent) {
    return static_cast<int>(std::find(model.nodes.begin(), model.nodes.end(), agent) -
                            model.nodes.begin());
  };
  Eigen::MatrixXd lap = Eigen::MatrixXd::Zero(n, n);
  for (const auto& e : model.edges) {
    const int a = local(e.i), b = local(e.j);
    lap(a, a) += 1;
    lap(b, b) += 1;
    lap(a, b) -= 1;
    lap(b, a) -= 1;
  }
  const double max_degree = n > 0 ? lap.diagonal().maxCoeff() : 0.0;
  const Eigen::VectorXd gain =
      alpha * ((max_degree + hv) * Eigen::VectorXd::Ones(n) - lap.diagonal());

  auto block = std::make_shared<core::DrivenBlock>();
  block->F = Eigen::MatrixXd::Zero(2 * n, 2 * n);
  block->F.topRightCorner(n, n).setIdentity();
  block->F.bottomLeftCorner(n, n) = -alpha * lap;
  block->F.bottomLeftCorner(n, n).diagonal() -= gain;
  block->F.bottomRightCorner(n, n).diagonal().setConstant(-gamma);
  block->F(n, n) -= hv;  // h e1 on the agent's own velocity
  const core::PlantLayout layout(protocol, {});
  for (int k = 0; k < n; ++k)
    if (gain[k] != 0) block->input.emplace_back(n + k, layout.position(model.nodes[k]), gain[k]);
  if (hv != 0) block->input.emplace_back(n, layout.velocity(model.nodes[0]), hv);
  return block;
}

double spectral_abscissa(const Eigen::MatrixXd& m) {
  if (m.rows() == 0) return -INFINITY;
  Eigen::EigenSolver<Eigen::MatrixXd> es(m, /*computeEigenvectors=*/false);
  return es.eigenvalues().real().maxCoeff();
}

}  // namespace rescue::detectors
