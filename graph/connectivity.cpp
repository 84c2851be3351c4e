#include "graph/connectivity.hpp"

#include <algorithm>
// GCC 12 reports a false -Wmaybe-uninitialized inside Boost's edge iterator.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include <boost/graph/adjacency_list.hpp>
#include <boost/graph/boykov_kolmogorov_max_flow.hpp>
#include <boost/graph/stoer_wagner_min_cut.hpp>
#include <boost/property_map/property_map.hpp>
#pragma GCC diagnostic pop
#include <limits>
#include <stdexcept>

namespace rescue::graph {

bool is_connected(const Graph& g) {
  if (g.nodes <= 1) return true;
  const auto adj = neighbours(g);
  std::vector<char> seen(g.nodes, 0);
  std::vector<int> stack{0};
  seen[0] = 1;
  int reached = 1;
  while (!stack.empty()) {
    const int v = stack.back();
    stack.pop_back();
    for (int w : adj[v])
      if (!seen[w]) seen[w] = 1, ++reached, stack.push_back(w);
  }
  return reached == g.nodes;
}

int min_degree(const Graph& g) {
  const auto d = degrees(g);
  return d.empty() ? 0 : *std::min_element(d.begin(), d.end());
}

namespace {

// Vertex-split digraph: v_in = 2v, v_out = 2v + 1, arc v_in -> v_out of capacity 1,
// each undirected edge {u, w} as u_out -> w_in and w_out -> u_in of capacity N.
// Built once, reused for every (s, t): the max-flow routine resets residuals.
class SplitDigraph {
  using Traits = boost::adjacency_list_traits<boost::vecS, boost::vecS, boost::directedS>;
  using Digraph = boost::adjacency_list<
      boost::vecS, boost::vecS, boost::directedS,
      boost::property<boost::vertex_index_t, long,
                      boost::property<boost::vertex_color_t, boost::default_color_type,
                                      boost::property<boost::vertex_distance_t, long,
                                                      boost::property<boost::vertex_predecessor_t,
                                                                      Traits::edge_descriptor>>>>,
      boost::property<
          boost::edge_capacity_t, long,
          boost::property<boost::edge_residual_capacity_t, long,
                          boost::property<boost::edge_reverse_t, Traits::edge_descriptor>>>>;

 public:
  explicit SplitDigraph(const Graph& g) : d_(2 * g.nodes) {
    const long big = g.nodes;
    for (int v = 0; v < g.nodes; ++v) arc(2 * v, 2 * v + 1, 1);
    for (const auto& e : g.edges) {
      arc(2 * e.i + 1, 2 * e.j, big);
      arc(2 * e.j + 1, 2 * e.i, big);
    }
  }
  // Number of internally vertex-disjoint s-t paths (s, t distinct, non-adjacent).
  int flow(int s, int t) {
    return static_cast<int>(boost::boykov_kolmogorov_max_flow(d_, 2 * s + 1, 2 * t));
  }

 private:
  void arc(int u, int w, long cap) {
    auto cap_map = get(boost::edge_capacity, d_);
    auto rev = get(boost::edge_reverse, d_);
    const auto a = add_edge(u, w, d_).first, b = add_edge(w, u, d_).first;
    cap_map[a] = cap;
    cap_map[b] = 0;
    rev[a] = b;
    rev[b] = a;
  }
  Digraph d_;
};

bool adjacent(const std::vector<std::vector<int>>& adj, int a, int b) {
  return std::binary_search(adj[a].begin(), adj[a].end(), b);
}

}  // namespace

int local_vertex_connectivity(const Graph& g, int s, int t) {
  if (s < 0 || t < 0 || s >= g.nodes || t >= g.nodes || s == t)
    throw std::invalid_argument("local_vertex_connectivity: need distinct vertices");
  if (adjacent(neighbours(g), s, t))
    throw std::invalid_argument("local_vertex_connectivity: vertices are adjacent");
  return SplitDigraph(g).flow(s, t);
}

int vertex_connectivity(const Graph& g) {
  if (g.nodes <= 1 || !is_connected(g)) return 0;
  if (is_complete(g)) return g.nodes - 1;
  const auto adj = neighbours(g);
  const auto deg = degrees(g);
  const int v = static_cast<int>(std::min_element(deg.begin(), deg.end()) - deg.begin());
  SplitDigraph d(g);
  int best = deg[v];  // removing N(v) isolates v (v has a non-neighbour: G not complete)
  // G is connected, so kappa >= 1: stop as soon as a cut of size 1 is found.
  for (int w = 0; w < g.nodes && best > 1; ++w)
    if (w != v && !adjacent(adj, v, w)) best = std::min(best, d.flow(v, w));
  const auto& nv = adj[v];
  for (std::size_t a = 0; a < nv.size() && best > 1; ++a)
    for (std::size_t b = a + 1; b < nv.size() && best > 1; ++b)
      if (!adjacent(adj, nv[a], nv[b])) best = std::min(best, d.flow(nv[a], nv[b]));
  return best;
}

int edge_connectivity(const Graph& g) {
  if (g.nodes <= 1 || !is_connected(g)) return 0;
  using U = boost::adjacency_list<boost::vecS, boost::vecS, boost::undirectedS, boost::no_property,
                                  boost::property<boost::edge_weight_t, int>>;
  U u(g.nodes);
  for (const auto& e : g.edges) add_edge(e.i, e.j, 1, u);
  return boost::stoer_wagner_min_cut(u, get(boost::edge_weight, u));
}

}  // namespace rescue::graph
