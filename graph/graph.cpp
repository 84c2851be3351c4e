#include "graph/graph.hpp"

#include <algorithm>
#include <stdexcept>

namespace rescue::graph {

Graph make_graph(int nodes, core::EdgeList edges) {
  if (nodes < 0) throw std::invalid_argument("make_graph: negative node count");
  for (const auto& e : edges) {
    if (e.i < 0 || e.j >= nodes)
      throw std::invalid_argument("make_graph: edge endpoint out of range");
    if (e.i == e.j) throw std::invalid_argument("make_graph: self-loop");
  }
  core::normalize(edges);
  return Graph{nodes, std::move(edges)};
}

std::string simple_graph_problem(const Graph& g) {
  if (g.nodes < 0) return "negative node count";
  for (std::size_t k = 0; k < g.edges.size(); ++k) {
    const auto& e = g.edges[k];
    if (e.i < 0 || e.j >= g.nodes) return "edge endpoint out of range";
    if (e.i >= e.j) return "edge with i >= j (self-loop or not normalized)";
    if (k > 0 && !(g.edges[k - 1] < e)) return "edges not sorted and unique";
  }
  return {};
}

std::vector<int> degrees(const Graph& g) {
  std::vector<int> d(g.nodes, 0);
  for (const auto& e : g.edges) ++d[e.i], ++d[e.j];
  return d;
}

bool is_complete(const Graph& g) {
  const long long n = g.nodes;
  return static_cast<long long>(g.edges.size()) == n * (n - 1) / 2;
}

Graph remove_vertices(const Graph& g, const std::vector<int>& removed, std::vector<int>* kept) {
  std::vector<int> id(g.nodes, 0);
  for (int v : removed) {
    if (v < 0 || v >= g.nodes) throw std::invalid_argument("remove_vertices: id out of range");
    id[v] = -1;
  }
  std::vector<int> old;
  for (int v = 0; v < g.nodes; ++v)
    if (id[v] == 0) id[v] = static_cast<int>(old.size()), old.push_back(v);
  Graph h{static_cast<int>(old.size()), {}};
  for (const auto& e : g.edges)
    if (id[e.i] >= 0 && id[e.j] >= 0) h.edges.emplace_back(id[e.i], id[e.j]);
  if (kept) *kept = std::move(old);
  return h;  // relabelling is monotone, so edges stay sorted
}

Graph overlay(const std::vector<Graph>& graphs) {
  Graph u;
  for (const auto& g : graphs) {
    u.nodes = std::max(u.nodes, g.nodes);
    u.edges.insert(u.edges.end(), g.edges.begin(), g.edges.end());
  }
  core::normalize(u.edges);
  return u;
}

}  // namespace rescue::graph
