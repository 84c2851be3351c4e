// The GraphML reader, on Boost.PropertyTree's XML parser (Boost's read_graphml
// numbers vertices in document order, hides the ids, creates undeclared nodes
// and skips hyperedges without a word; here each of those is decided).
#include <map>
#include <sstream>

#include <boost/property_tree/ptree.hpp>
#include <boost/property_tree/xml_parser.hpp>

#include "core/input_error.hpp"
#include "graph/io.hpp"
#include "graph/io_rules.hpp"

namespace rescue::graph {
using boost::property_tree::ptree;
using core::InputError;

namespace {

std::string attribute(const ptree& element, const char* name) {
  // '/' as the path separator: GraphML attribute names contain dots ("attr.name").
  return element.get<std::string>(ptree::path_type(std::string("<xmlattr>/") + name, '/'), "");
}

// The <key> that declares the edge attribute "weight": its id and its default.
struct WeightKey {
  std::string id, default_value;
};
WeightKey weight_key(const ptree& graphml) {
  for (const auto& [tag, key] : graphml)
    if (tag == "key" && attribute(key, "attr.name") == "weight" &&
        (attribute(key, "for") == "edge" || attribute(key, "for") == "all"))
      return {attribute(key, "id"), key.get<std::string>("default", "")};
  return {};
}

const ptree& the_graph(const ptree& graphml, const std::string& name) {
  const ptree* graph = nullptr;
  for (const auto& [tag, child] : graphml)
    if (tag == "graph") {
      if (graph) throw InputError(name, "graphml", "more than one <graph> (expected one)");
      graph = &child;
    }
  if (!graph) throw InputError(name, "graphml", "no <graph> element");
  if (attribute(*graph, "edgedefault") == "directed")
    throw InputError(name, "graphml/graph", "directed GraphML graph (expected undirected)");
  return *graph;
}

}  // namespace

Graph parse_graphml(const std::string& text, const std::string& name) {
  ptree doc;
  std::istringstream in(text);
  try {
    boost::property_tree::read_xml(in, doc, boost::property_tree::xml_parser::no_comments);
  } catch (const std::exception& e) {
    throw InputError(name, "", std::string("invalid GraphML: ") + e.what());
  }
  const auto root = doc.get_child_optional("graphml");
  if (!root) throw InputError(name, "", "invalid GraphML: no <graphml> root element");
  const ptree& graph = the_graph(*root, name);
  const WeightKey weight = weight_key(*root);

  std::vector<std::string> declared;
  std::vector<const ptree*> edge_elements;
  std::map<std::string, std::size_t> seen;  // elements of each tag so far, for messages
  for (const auto& [tag, child] : graph) {
    const std::string at = "graphml/graph/" + tag + "[" + std::to_string(seen[tag]++) + "]";
    if (tag == "node") {
      if (child.get_child_optional("graph"))
        throw InputError(name, at, "nested graph inside a node (not supported)");
      declared.push_back(attribute(child, "id"));
      if (declared.back().empty()) throw InputError(name, at, "node without an id");
    } else if (tag == "edge") {
      edge_elements.push_back(&child);
    } else if (tag == "hyperedge") {
      throw InputError(name, at, "hyperedge (an edge joins exactly two nodes here)");
    }
    if (declared.size() > static_cast<std::size_t>(kMaxGraphNodes))
      throw InputError(name, "", "too many nodes (limit " + std::to_string(kMaxGraphNodes) + ")");
  }
  const auto vertex = detail::number_nodes(declared, name);

  Graph g{static_cast<int>(declared.size()), {}};
  std::vector<std::string> where;
  for (std::size_t k = 0; k < edge_elements.size(); ++k) {
    const ptree& e = *edge_elements[k];
    const std::string s = attribute(e, "source"), t = attribute(e, "target");
    const std::string at = "edge " + std::to_string(k) + " (" + s + " -- " + t + ")";
    if (attribute(e, "directed") == "true")
      throw InputError(name, at, "directed edge (expected undirected)");
    for (const std::string& end : {s, t})
      if (!vertex.count(end))
        throw InputError(name, at, "edge names node \"" + end + "\", which is not declared");
    std::string w = weight.default_value;
    for (const auto& [tag, data] : e)
      if (tag == "data" && !weight.id.empty() && attribute(data, "key") == weight.id)
        w = data.data();
    if (!weight.id.empty() && !w.empty()) detail::check_unit_weight(w, name, at);
    add_checked_edge(g, vertex.at(s), vertex.at(t), name, at);
    where.push_back(at);
  }
  finish_edges(g, name, where);
  return g;
}

}  // namespace rescue::graph
