#pragma once
// Connectedness, minimum degree, vertex and edge connectivity.
#include "graph/graph.hpp"

namespace rescue::graph {

// True for graphs with at most one vertex.
bool is_connected(const Graph& g);

// 0 for the empty graph.
int min_degree(const Graph& g);

// kappa(G): the least number of vertices whose removal disconnects G, N-1 for the
// complete graph K_N (0 for N <= 1 and for disconnected graphs). Max-flow
// (Boost boykov_kolmogorov_max_flow) on the vertex-split digraph from a
// minimum-degree vertex v to each non-neighbour, and between non-adjacent
// neighbours of v (Esfahanian & Hakimi 1984, refining Even 1975): N - delta - 1 +
// O(delta^2) flows instead of all pairs.
int vertex_connectivity(const Graph& g);

// kappa(s, t): the most internally vertex-disjoint s-t paths, for s != t
// non-adjacent (throws std::invalid_argument otherwise).
int local_vertex_connectivity(const Graph& g, int s, int t);

// lambda(G): the least number of edges whose removal disconnects G (0 for N <= 1
// and for disconnected graphs). Boost stoer_wagner_min_cut with unit weights.
int edge_connectivity(const Graph& g);

}  // namespace rescue::graph
