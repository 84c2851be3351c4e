#pragma once
// All scalar metrics of one graph, as `rescue graph metrics` reports them.
#include <optional>

#include "graph/graph.hpp"
#include "graph/robustness.hpp"
#include "graph/spectral.hpp"

namespace rescue::graph {

struct MetricsOptions {
  double time_limit = 0.0;  // for r-robustness, seconds; 0 = no limit
  bool robustness = true;   // false: skip r (robustness stays default, exact = false)
};

struct Metrics {
  int nodes = 0;
  long long edges = 0;
  std::optional<double> lambda2;  // unset above kMaxDenseSpectralNodes
  int vertex_connectivity = 0, edge_connectivity = 0, min_degree = 0;
  bool connected = false;
  Robustness robustness;
};

Metrics graph_metrics(const Graph& g, const MetricsOptions& options = {});

// prop:graph_bounds for a simple graph: ceil(lambda2/2 - 1e-9) <= r <= kappa, and
// lambda2 <= kappa unless complete (lambda2 compared with a 1e-9 slack). Checks
// only what is known (exact r, or its certified bounds; lambda2 if computed).
bool graph_bounds_hold(const Metrics& m, bool complete);

}  // namespace rescue::graph
