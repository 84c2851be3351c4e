#pragma once
// The undirected simple graph every graph/ algorithm works on, and small helpers.
#include <string>
#include <vector>

#include "core/graph_types.hpp"

namespace rescue::graph {

// Undirected simple graph on vertices 0..nodes-1. Invariant (checked by is_simple):
// edges sorted and unique (core::normalize), every edge i < j with 0 <= i, j < nodes.
struct Graph {
  int nodes = 0;
  core::EdgeList edges;
};

// Builds a Graph from any edge list: normalizes it (sorts, drops duplicates).
// Precondition: nodes >= 0, every endpoint in [0, nodes), no self-loops
// (throws std::invalid_argument otherwise).
Graph make_graph(int nodes, core::EdgeList edges);

// Empty string if g satisfies the Graph invariant, else what is wrong.
std::string simple_graph_problem(const Graph& g);
inline bool is_simple(const Graph& g) {
  return simple_graph_problem(g).empty();
}

std::vector<int> degrees(const Graph& g);
inline std::vector<std::vector<int>> neighbours(const Graph& g) {
  return core::adjacency(g.nodes, g.edges);
}
bool is_complete(const Graph& g);

// The subgraph induced on V \ removed, vertices renumbered in increasing order of
// their old ids; kept[k] is the old id of new vertex k (if kept is non-null).
Graph remove_vertices(const Graph& g, const std::vector<int>& removed,
                      std::vector<int>* kept = nullptr);

// Union of the edge sets of graphs on the same vertex set.
Graph overlay(const std::vector<Graph>& graphs);

}  // namespace rescue::graph
