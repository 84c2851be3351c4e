// The DOT reader: Boost.Graph's DOT parser for the syntax, our rules for the ids.
#include <algorithm>
#include <boost/graph/graphviz.hpp>
#include <map>
#include <set>
#include <vector>

#include "core/input_error.hpp"
#include "graph/dot_order.hpp"
#include "graph/io.hpp"
#include "graph/io_rules.hpp"

namespace rescue::graph {
using core::InputError;

namespace {

constexpr int kMaxNesting = 256;  // subgraphs and attribute lists within one another

// What Boost's parser read: the nodes (in Boost's sorted order) and the edges in file
// order with their attributes. Collected through boost::detail::graph::read_graphviz_new,
// the parser's entry point that Debian's shared libboost_graph exports too (the Python
// module links that one), rather than the internal parse_graphviz_from_string.
struct ParsedDot {
  struct Edge {
    std::string source, target;
    std::map<std::string, std::string> props;
  };
  std::set<std::string> nodes;
  std::vector<Edge> edges;
  bool strict = false;
};

class Collector final : public boost::detail::graph::mutate_graph {
 public:
  explicit Collector(ParsedDot& out) : out_(out) {}
  bool is_directed() const override { return false; }
  void do_add_vertex(const boost::detail::graph::node_t& node) override { out_.nodes.insert(node); }
  void do_add_edge(const boost::detail::graph::edge_t& edge,
                   const boost::detail::graph::node_t& source,
                   const boost::detail::graph::node_t& target) override {
    index_.emplace(edge, out_.edges.size());
    out_.edges.push_back({source, target, {}});
  }
  void set_node_property(const boost::detail::graph::id_t&, const boost::detail::graph::node_t&,
                         const boost::detail::graph::id_t&) override {}
  void set_edge_property(const boost::detail::graph::id_t& key,
                         const boost::detail::graph::edge_t& edge,
                         const boost::detail::graph::id_t& value) override {
    out_.edges[index_.at(edge)].props[key] = value;
  }
  void set_graph_property(const boost::detail::graph::id_t&,
                          const boost::detail::graph::id_t&) override {}
  void finish_building_graph() override {}

 private:
  ParsedDot& out_;
  std::map<boost::detail::graph::edge_t, std::size_t> index_;
};

ParsedDot parse_with_boost(const std::string& text, const std::string& name) {
  if (const int depth = detail::dot_nesting_depth(text); depth > kMaxNesting)
    throw InputError(name, "",
                     "subgraphs nested " + std::to_string(depth) + " deep (limit " +
                         std::to_string(kMaxNesting) + ")");
  ParsedDot r;
  Collector collector(r);
  try {
    boost::detail::graph::read_graphviz_new(text, &collector);
  } catch (const boost::directed_graph_error&) {  // a digraph where we read a graph
    throw InputError(name, "", "directed DOT graph (expected an undirected 'graph')");
  } catch (const std::exception& e) {
    throw InputError(name, "", std::string("invalid DOT: ") + e.what());
  }
  r.strict = detail::dot_is_strict(text);
  return r;
}

// Every node id once, in the order the file first names it.
std::vector<std::string> declared_nodes(const ParsedDot& r, const std::string& text,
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
  const ParsedDot r = parse_with_boost(text, name);
  if (r.nodes.size() > static_cast<std::size_t>(kMaxGraphNodes))
    throw InputError(name, "", "too many nodes (limit " + std::to_string(kMaxGraphNodes) + ")");
  const auto vertex = detail::number_nodes(declared_nodes(r, text, name), name);
  Graph g{static_cast<int>(vertex.size()), {}};
  std::vector<std::string> where;
  std::set<std::pair<int, int>> merged;  // a strict graph merges repeated edges
  for (std::size_t k = 0; k < r.edges.size(); ++k) {
    const auto& e = r.edges[k];
    const int a = vertex.at(e.source), b = vertex.at(e.target);
    if (r.strict && a != b && !merged.emplace(std::min(a, b), std::max(a, b)).second) continue;
    const std::string at = "edge " + std::to_string(k) + " (" + e.source + " -- " + e.target + ")";
    if (const auto w = e.props.find("weight"); w != e.props.end())
      detail::check_unit_weight(w->second, name, at);
    add_checked_edge(g, a, b, name, at);
    where.push_back(at);
  }
  finish_edges(g, name, where);
  return g;
}

}  // namespace rescue::graph
