// The GraphML and DOT writers, through Boost.Graph (readers: io_graphml.cpp, io_dot.cpp).
#include <sstream>
#pragma GCC diagnostic push
#if !defined(__clang__)  // GCC only: a false positive inside Boost's graph headers
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif
#include <boost/graph/adjacency_list.hpp>
#include <boost/graph/graphml.hpp>
#include <boost/graph/graphviz.hpp>
#pragma GCC diagnostic pop

#include "graph/io.hpp"

namespace rescue::graph {
namespace {

struct VertexName {
  std::string name;
};
using BoostGraph = boost::adjacency_list<boost::vecS, boost::vecS, boost::undirectedS, VertexName>;

BoostGraph to_boost(const Graph& g) {
  BoostGraph b(g.nodes);
  for (int v = 0; v < g.nodes; ++v) b[v].name = std::to_string(v);
  for (const auto& e : g.edges) add_edge(e.i, e.j, b);
  return b;
}

}  // namespace

std::string format_graphml(const Graph& g) {
  const BoostGraph b = to_boost(g);
  boost::dynamic_properties dp;
  std::ostringstream out;
  boost::write_graphml(out, b, get(boost::vertex_index, b), dp, true);
  return out.str();
}

std::string format_dot(const Graph& g) {
  const BoostGraph b = to_boost(g);
  std::ostringstream out;
  boost::write_graphviz(out, b);
  return out.str();
}

}  // namespace rescue::graph
