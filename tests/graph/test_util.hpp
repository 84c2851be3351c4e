#pragma once
// Independent truths for the graph tests: brute force by the definitions, written
// without the library's algorithms, for graphs with at most 16 vertices.
#include <algorithm>
#include <cstdint>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "graph/generators.hpp"
#include "graph/graph.hpp"

namespace rescue::graph::testing {

inline std::vector<std::uint32_t> masks(const Graph& g) {
  std::vector<std::uint32_t> adj(g.nodes, 0);
  for (const auto& e : g.edges) adj[e.i] |= 1u << e.j, adj[e.j] |= 1u << e.i;
  return adj;
}

// r(G) = min over disjoint nonempty S1, S2 of max(reach(S1), reach(S2)),
// reach(S) = max_{i in S} |N(i) \ S|; 0 when no pair exists (N < 2).
inline int brute_r(const Graph& g) {
  const int n = g.nodes;
  if (n < 2) return 0;
  const auto adj = masks(g);
  const std::uint32_t full = (1u << n) - 1;
  std::vector<int> reach(1u << n, 0);
  for (std::uint32_t S = 1; S <= full; ++S)
    for (int i = 0; i < n; ++i)
      if (S >> i & 1) reach[S] = std::max(reach[S], __builtin_popcount(adj[i] & ~S));
  int best = n;
  for (std::uint32_t S1 = 1; S1 < full; ++S1) {
    const std::uint32_t rest = full & ~S1;
    for (std::uint32_t S2 = rest; S2; S2 = (S2 - 1) & rest)
      best = std::min(best, std::max(reach[S1], reach[S2]));
  }
  return best;
}

inline bool connected_after(const std::vector<std::uint32_t>& adj, int n, std::uint32_t removed) {
  const std::uint32_t alive = ((1u << n) - 1) & ~removed;
  if (__builtin_popcount(alive) <= 1) return true;
  std::uint32_t seen = alive & (~alive + 1), frontier = seen;
  while (frontier) {
    std::uint32_t next = 0;
    for (int i = 0; i < n; ++i)
      if (frontier >> i & 1) next |= adj[i];
    next &= alive & ~seen;
    seen |= next;
    frontier = next;
  }
  return seen == alive;
}

// Smallest vertex set whose removal leaves a disconnected graph; N-1 if none (complete).
inline int brute_kappa(const Graph& g) {
  const int n = g.nodes;
  if (n <= 1) return 0;
  const auto adj = masks(g);
  int best = n - 1;
  for (std::uint32_t C = 0; C < (1u << n); ++C)
    if (__builtin_popcount(C) <= n - 2 && !connected_after(adj, n, C))
      best = std::min(best, __builtin_popcount(C));
  return best;
}

// min over nonempty proper S of the number of edges leaving S.
inline int brute_edge_connectivity(const Graph& g) {
  const int n = g.nodes;
  if (n <= 1) return 0;
  int best = static_cast<int>(g.edges.size());
  for (std::uint32_t S = 1; S + 1 < (1u << n); ++S) {
    int cut = 0;
    for (const auto& e : g.edges) cut += ((S >> e.i) & 1) != ((S >> e.j) & 1);
    best = std::min(best, cut);
  }
  return best;
}

inline std::string source_path(const std::string& rel) {
  return std::string(RESCUE_SOURCE_DIR) + "/" + rel;
}

inline nlohmann::json public_graphs() {
  std::ifstream in(source_path("tests/data/reference/graphs_public.json"));
  return nlohmann::json::parse(in);
}

inline Graph graph_from_json_edges(int n, const nlohmann::json& edges) {
  Graph g{n, {}};
  for (const auto& e : edges) g.edges.emplace_back(e[0].get<int>(), e[1].get<int>());
  core::normalize(g.edges);
  return g;
}

// A seeded corpus of small graphs (N <= 10) from every generator, mixed densities.
inline std::vector<Graph> small_corpus() {
  std::vector<Graph> c;
  std::uint64_t seed = 1;
  for (int n = 2; n <= 10; ++n)
    for (double p : {0.15, 0.3, 0.45, 0.6, 0.75, 0.9}) {
      c.push_back(erdos_renyi(n, p, seed++));
      c.push_back(erdos_renyi(n, p, seed++));
    }
  for (int n = 3; n <= 10; ++n)
    for (double radius : {0.3, 0.5, 0.7}) c.push_back(random_geometric(n, radius, seed++));
  for (int n = 4; n <= 10; ++n)
    for (int k = 2; k < n; ++k)
      if (n * k % 2 == 0) c.push_back(random_regular(n, k, seed++));
  for (int r = 1; r <= 4; ++r)
    for (int n = 2 * r - 1; n <= 10; ++n)
      if (n >= 2) c.push_back(preferential_attachment_robust(n, r, seed++));
  for (int n = 3; n <= 10; ++n)
    for (int k = 1; 2 * k < n; ++k) c.push_back(circulant(n, k));
  return c;
}

}  // namespace rescue::graph::testing
