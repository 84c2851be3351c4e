// The GraphML reader, on Boost.PropertyTree's XML parser (Boost's read_graphml
// numbers vertices in document order, hides the ids, creates undeclared nodes
// and skips hyperedges without a word; here each of those is decided).
#include <algorithm>
#include <cstring>
#include <map>
#include <optional>
#include <set>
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

// The deepest element nesting, found before parsing: the XML parser recurses once per
// level, so a deep enough file would overflow the stack. Skips comments, CDATA,
// processing instructions and the DOCTYPE; '>' inside attribute values is allowed.
int element_depth(const std::string& s) {
  int depth = 0, deepest = 0;
  for (std::size_t i = s.find('<'); i != std::string::npos; i = s.find('<', i)) {
    auto skip_past = [&](const char* end) {
      const std::size_t at = s.find(end, i);
      i = at == std::string::npos ? s.size() : at + std::strlen(end);
    };
    if (s.compare(i, 4, "<!--") == 0) {
      skip_past("-->");
    } else if (s.compare(i, 9, "<![CDATA[") == 0) {
      skip_past("]]>");
    } else if (s.compare(i, 2, "<?") == 0) {
      skip_past("?>");
    } else if (s.compare(i, 2, "<!") == 0) {  // DOCTYPE, with its [ internal subset ]
      int brackets = 0;
      for (++i; i < s.size() && !(s[i] == '>' && brackets == 0); ++i)
        brackets += s[i] == '[' ? 1 : s[i] == ']' ? -1 : 0;
    } else if (s.compare(i, 2, "</") == 0) {
      --depth;
      skip_past(">");
    } else {
      char quote = 0;
      for (++i; i < s.size() && (quote || s[i] != '>'); ++i)
        if (s[i] == '"' || s[i] == '\'') quote = quote == s[i] ? 0 : quote ? quote : s[i];
      if (i < s.size() && s[i - 1] != '/') deepest = std::max(deepest, ++depth);
    }
  }
  return deepest;
}

constexpr int kMaxElementDepth = 256;

// What may appear inside a node, an edge or a port: the GraphML elements that cannot
// change the graph (data, desc, ports of a node). Anything else (a nested graph, a node
// in a node, an edge in an edge) is refused rather than dropped.
void only_harmless_children(const ptree& element, const std::string& at, bool ports,
                            const std::set<std::string>& keys, const std::string& name) {
  for (const auto& [tag, child] : element) {
    if (tag == "<xmlattr>" || tag == "desc") continue;
    if (tag == "data") {
      if (!keys.count(attribute(child, "key")))
        throw InputError(
            name, at,
            "<data key=\"" + attribute(child, "key") + "\"> names no <key> the file declares");
      continue;
    }
    if (tag == "port" && ports) {
      only_harmless_children(child, at + "/port", true, keys, name);
      continue;
    }
    throw InputError(name, at,
                     tag == "graph" ? std::string("a nested graph (not supported)")
                                    : "<" + tag + "> here (not supported)");
  }
}

}  // namespace

Graph parse_graphml(const std::string& text, const std::string& name) {
  if (const int depth = element_depth(text); depth > kMaxElementDepth)
    throw InputError(name, "",
                     "XML elements nested " + std::to_string(depth) + " deep (limit " +
                         std::to_string(kMaxElementDepth) + ")");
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

  std::set<std::string> keys;
  for (const auto& [tag, key] : *root)
    if (tag == "key") keys.insert(attribute(key, "id"));
  std::vector<std::string> declared;
  std::vector<const ptree*> edge_elements;
  std::map<std::string, std::size_t> seen;  // elements of each tag so far, for messages
  for (const auto& [tag, child] : graph) {
    const std::string at = "graphml/graph/" + tag + "[" + std::to_string(seen[tag]++) + "]";
    if (tag == "node") {
      only_harmless_children(child, at, true, keys, name);
      declared.push_back(attribute(child, "id"));
      if (declared.back().empty()) throw InputError(name, at, "node without an id");
    } else if (tag == "edge") {
      only_harmless_children(child, at, false, keys, name);
      edge_elements.push_back(&child);
    } else if (tag == "hyperedge") {
      throw InputError(name, at, "hyperedge (an edge joins exactly two nodes here)");
    } else if (tag == "graph") {
      throw InputError(name, at, "a graph inside the graph (one graph expected)");
    } else if (tag != "<xmlattr>" && tag != "desc" && tag != "data") {
      throw InputError(name, at, "<" + tag + "> here (not supported)");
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
    std::optional<std::string> w;  // the edge's weight, else the key's default
    if (!weight.default_value.empty()) w = weight.default_value;
    for (const auto& [tag, data] : e)
      if (tag == "data" && !weight.id.empty() && attribute(data, "key") == weight.id)
        w = data.data();
    if (w) detail::check_unit_weight(*w, name, at);
    add_checked_edge(g, vertex.at(s), vertex.at(t), name, at);
    where.push_back(at);
  }
  finish_edges(g, name, where);
  return g;
}

}  // namespace rescue::graph
