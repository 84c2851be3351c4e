// The DOT reader: Boost.Graph's DOT parser for the syntax, our rules for the ids.
#include <algorithm>
#include <boost/graph/graphviz.hpp>
#include <set>

#include "core/input_error.hpp"
#include "graph/dot_order.hpp"
#include "graph/io.hpp"
#include "graph/io_rules.hpp"

namespace rescue::graph {
using core::InputError;
namespace dot = boost::read_graphviz_detail;

namespace {

constexpr int kMaxNesting = 256;  // subgraphs and attribute lists within one another

dot::parser_result parse_with_boost(const std::string& text, const std::string& name) {
  if (const int depth = detail::dot_nesting_depth(text); depth > kMaxNesting)
    throw InputError(name, "",
                     "subgraphs nested " + std::to_string(depth) + " deep (limit " +
                         std::to_string(kMaxNesting) + ")");
  dot::parser_result r;
  try {
    dot::parse_graphviz_from_string(text, r, /*want_directed=*/false);
  } catch (const boost::directed_graph_error&) {  // a digraph where we read a graph
    throw InputError(name, "", "directed DOT graph (expected an undirected 'graph')");
  } catch (const std::exception& e) {
    throw InputError(name, "", std::string("invalid DOT: ") + e.what());
  }
  return r;
}

// Every node id once, in the order the file first names it.
std::vector<std::string> declared_nodes(const dot::parser_result& r, const std::string& text,
                                        const std::string& name) {
  std::vector<std::string> order = detail::dot_node_order(text);
  bool same = order.size() == r.nodes.size();
  for (const auto& id : order) same = same && r.nodes.count(id);
  if (!same)
    throw InputError(name, "",
                     "cannot determine the declaration order of the DOT nodes (read " +
                         std::to_string(r.nodes.size()) + " nodes, found " +
                         std::to_string(order.size()) + " in the text)");
  return order;
}

}  // namespace

Graph parse_dot(const std::string& text, const std::string& name) {
  const dot::parser_result r = parse_with_boost(text, name);
  if (r.nodes.size() > static_cast<std::size_t>(kMaxGraphNodes))
    throw InputError(name, "", "too many nodes (limit " + std::to_string(kMaxGraphNodes) + ")");
  const auto vertex = detail::number_nodes(declared_nodes(r, text, name), name);
  Graph g{static_cast<int>(vertex.size()), {}};
  std::vector<std::string> where;
  std::set<std::pair<int, int>> merged;  // a strict graph merges repeated edges
  for (std::size_t k = 0; k < r.edges.size(); ++k) {
    const auto& e = r.edges[k];
    const int a = vertex.at(e.source.name), b = vertex.at(e.target.name);
    if (r.graph_is_strict && a != b && !merged.emplace(std::min(a, b), std::max(a, b)).second)
      continue;
    const std::string at =
        "edge " + std::to_string(k) + " (" + e.source.name + " -- " + e.target.name + ")";
    if (const auto w = e.props.find("weight"); w != e.props.end())
      detail::check_unit_weight(w->second, name, at);
    add_checked_edge(g, a, b, name, at);
    where.push_back(at);
  }
  finish_edges(g, name, where);
  return g;
}

}  // namespace rescue::graph
