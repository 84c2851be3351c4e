#include "graph/metrics.hpp"

#include <cmath>

#include "graph/connectivity.hpp"
#include "graph/spectral.hpp"

namespace rescue::graph {

Metrics graph_metrics(const Graph& g, const MetricsOptions& options) {
  Metrics m;
  m.nodes = g.nodes;
  m.edges = static_cast<long long>(g.edges.size());
  if (g.nodes <= kMaxDenseSpectralNodes) m.lambda2 = algebraic_connectivity(g);
  m.connected = is_connected(g);
  m.min_degree = min_degree(g);
  m.vertex_connectivity = vertex_connectivity(g);
  m.edge_connectivity = edge_connectivity(g);
  if (options.robustness) {
    RobustnessOptions r;
    r.time_limit = options.time_limit;
    r.lambda2 = m.lambda2;
    r.kappa = m.vertex_connectivity;
    m.robustness = r_robustness(g, r);
  }
  return m;
}

bool graph_bounds_hold(const Metrics& m, bool complete) {
  const auto& r = m.robustness;
  bool ok = !r.exact || *r.value <= m.vertex_connectivity;
  if (m.lambda2) {
    const int lo = static_cast<int>(std::ceil(*m.lambda2 / 2 - 1e-9));
    if (r.exact) ok = ok && lo <= *r.value;
    if (!complete) ok = ok && *m.lambda2 <= m.vertex_connectivity + 1e-9;
  }
  return ok;
}

}  // namespace rescue::graph
