// The GraphML reader, on expat: a conforming, streaming XML parser, so malformed XML (a
// repeated attribute, a second root element, a tag left open) is refused with its line,
// and the GraphML rules and the limits are checked at each element as it is parsed: the
// reader stops at the first offending element, whatever follows it. The handlers record
// the first error and stop the parser (an exception must not cross expat's C frames).
#include <expat.h>

#include <exception>
#include <istream>
#include <map>
#include <memory>
#include <optional>
#include <sstream>
#include <unordered_map>

#include "core/input_error.hpp"
#include "graph/io.hpp"
#include "graph/io_rules.hpp"

namespace rescue::graph {
using core::InputError;

namespace {

constexpr int kMaxElementDepth = 256;

// What an open element is to the reader. `ignored`: content that cannot change the
// graph (a <desc>, a <data> other than an edge's weight, elements outside the graph).
enum class Open { graphml, key, key_default, graph, node, port, edge, weight, ignored };

struct Key {
  std::string id, domain, name;  // domain: the "for" attribute ("all" when absent)
  std::optional<std::string> default_value;
  unsigned long line = 0;
};

class GraphmlReader {
 public:
  GraphmlReader(const std::string& name, XML_Parser parser)
      : name_(name), parser_(parser), edges_(name, [this](std::size_t k) { return edge_at(k); }) {}

  void start(const char* tag, const char** attributes) {
    std::map<std::string, std::string> a;
    for (const char** p = attributes; *p; p += 2) a[p[0]] = p[1];
    const std::string t = tag;
    if (stack_.size() >= static_cast<std::size_t>(kMaxElementDepth))
      fail("", "XML elements nested more than " + std::to_string(kMaxElementDepth) + " deep");
    stack_.push_back(child(t, a));
  }

  void end() {
    const Open closing = stack_.back();
    stack_.pop_back();
    if (closing == Open::key) declare_key();
    if (closing == Open::key_default) {
      if (key_.default_value) fail("key \"" + key_.id + "\"", "a second <default>");
      key_.default_value = text_;
    }
    if (closing == Open::weight) {
      if (weight_) fail(edge_at(edges_.size()), "a second weight <data> in one edge");
      weight_ = text_;
    }
    if (closing == Open::edge) finish_edge();
  }

  void text(const char* s, int len) {
    if (!stack_.empty() && (stack_.back() == Open::key_default || stack_.back() == Open::weight))
      text_.append(s, static_cast<std::size_t>(len));
  }

  [[noreturn]] void entity(const char* name) const {
    fail("", std::string("an entity declaration (<!ENTITY ") + name +
                 ">): not supported (GraphML needs none)");
  }

  // Rethrows what a handler recorded.
  void rethrow() const {
    if (error_) std::rethrow_exception(error_);
  }
  bool failed() const { return error_ != nullptr; }
  void record(std::exception_ptr e) {
    if (!error_) error_ = std::move(e);
    XML_StopParser(parser_, XML_FALSE);
  }

  Graph finish() {
    if (!seen_graph_) fail("", "no <graph> element");
    for (std::size_t k = 0; k < edges_.size(); ++k)  // an edge naming a node no <node> declares
      for (const int end : {edges_.edges()[k].i, edges_.edges()[k].j})
        if (declared_as_[end] < 0)
          throw InputError(name_, edge_at(k),
                           "edge names node \"" + names_[end] + "\", which is not declared");
    const std::vector<int> by_declaration = detail::vertex_numbers(declared_, name_);
    std::vector<int> vertex(names_.size());
    for (std::size_t v = 0; v < names_.size(); ++v) vertex[v] = by_declaration[declared_as_[v]];
    edges_.set_nodes(static_cast<long long>(declared_.size()));
    return edges_.finish(&vertex);
  }

 private:
  [[noreturn]] void fail(const std::string& where, const std::string& what) const {
    const std::string line = "line " + std::to_string(XML_GetCurrentLineNumber(parser_));
    throw InputError(name_, where.empty() ? line : line + ", " + where, what);
  }

  // The element `t` opened inside the innermost open one.
  Open child(const std::string& t, const std::map<std::string, std::string>& a) {
    auto get = [&](const char* k) {
      const auto it = a.find(k);
      return it == a.end() ? std::string() : it->second;
    };
    if (stack_.empty()) {
      if (t != "graphml")
        fail("", "invalid GraphML: the root element is <" + t + ">, expected <graphml>");
      return Open::graphml;
    }
    switch (stack_.back()) {
      case Open::graphml:
        if (t == "key") {
          key_ = {get("id"), a.count("for") ? get("for") : "all", get("attr.name"), std::nullopt,
                  XML_GetCurrentLineNumber(parser_)};
          return Open::key;
        }
        if (t != "graph") return Open::ignored;
        if (seen_graph_) fail("graphml", "more than one <graph> (expected one)");
        seen_graph_ = true;
        if (get("edgedefault") == "directed")
          fail("graphml/graph", "directed GraphML graph (expected undirected)");
        return Open::graph;
      case Open::key:
        return t == "default" ? (text_.clear(), Open::key_default) : Open::ignored;
      case Open::graph:
        return graph_child(t, get);
      case Open::node:
      case Open::port:
        if (t == "port") return Open::port;
        [[fallthrough]];
      case Open::edge:
        return inside_node_or_edge(t, get);
      default:
        return Open::ignored;
    }
  }

  template <typename Get>
  Open graph_child(const std::string& t, const Get& get) {
    at_ = "graphml/graph/" + t + "[" + std::to_string(seen_[t]++) + "]";
    if (t == "node") {
      const std::string id = get("id");
      if (id.empty()) fail(at_, "node without an id");
      const int v =
          intern(id, "line " + std::to_string(XML_GetCurrentLineNumber(parser_)) + ", " + at_);
      if (declared_as_[v] >= 0)
        fail(at_, "node \"" + id + "\" declared twice (first at line " +
                      std::to_string(declared_line_[v]) + ")");
      declared_as_[v] = static_cast<int>(declared_.size());
      declared_line_[v] = XML_GetCurrentLineNumber(parser_);
      declared_.push_back(id);
      return Open::node;
    }
    if (t == "edge") {
      source_ = get("source"), target_ = get("target"), weight_.reset();
      line_ = XML_GetCurrentLineNumber(parser_);
      if (get("directed") == "true")
        fail(edge_at(edges_.size()), "directed edge (expected undirected)");
      return Open::edge;
    }
    if (t == "hyperedge") fail(at_, "hyperedge (an edge joins exactly two nodes here)");
    if (t == "graph") fail(at_, "a graph inside the graph (one graph expected)");
    if (t == "data") return data(get("key"), "graph", at_);
    if (t != "desc") fail(at_, "<" + t + "> here (not supported)");
    return Open::ignored;
  }

  // What may appear inside a node, an edge or a port: the elements that cannot change the
  // graph (data, desc, ports of a node). Anything else (a nested graph, a node in a node,
  // an edge in an edge) is refused rather than dropped.
  template <typename Get>
  Open inside_node_or_edge(const std::string& t, const Get& get) {
    const Open parent = stack_.back();
    if (t == "desc") return Open::ignored;
    if (t == "data") {
      const char* domain = parent == Open::edge ? "edge" : parent == Open::port ? "port" : "node";
      const Open d = data(get("key"), domain, at_);
      return parent == Open::edge && weight_key_ && get("key") == weight_key_->id
                 ? (text_.clear(), Open::weight)
                 : d;
    }
    fail(at_, t == "graph" ? std::string("a nested graph (not supported)")
                           : "<" + t + "> here (not supported)");
  }

  // A <data> of an element of `domain`: its key must be declared, before it, for that domain.
  Open data(const std::string& key, const char* domain, const std::string& at) {
    const auto it = keys_.find(key);
    if (it == keys_.end())
      fail(at, "<data key=\"" + key + "\"> names no <key> the file declares before it");
    if (it->second.domain != domain && it->second.domain != "all")
      fail(at, "<data key=\"" + key + "\"> in " + (domain[0] == 'e' ? "an " : "a ") + domain +
                   " names a key declared for=\"" + it->second.domain + "\" (line " +
                   std::to_string(it->second.line) + "; expected a key for " + domain +
                   "s or all)");
    return Open::ignored;
  }

  void declare_key() {
    const std::string where = "key \"" + key_.id + "\"";
    if (key_.id.empty()) fail("<key>", "key without an id");
    if (keys_.count(key_.id))
      fail(where,
           "key id declared twice (first at line " + std::to_string(keys_[key_.id].line) + ")");
    keys_[key_.id] = key_;
    if (key_.name != "weight" || (key_.domain != "edge" && key_.domain != "all")) return;
    if (weight_key_)
      fail(where, "a second key for the edge attribute \"weight\" (the first is \"" +
                      weight_key_->id + "\", line " + std::to_string(weight_key_->line) + ")");
    if (key_.default_value && key_.default_value->find_first_not_of(" \t\r\n") == std::string::npos)
      fail(where, "an empty <default> for the edge weight (expected a value, or no <default>)");
    weight_key_ = key_;
  }

  void finish_edge() {
    const std::string at = edge_at(edges_.size());
    std::optional<std::string> w = weight_;
    if (!w && weight_key_) w = weight_key_->default_value;
    if (w) detail::check_unit_weight(*w, name_, at);
    const int s = intern(source_, at), t = intern(target_, at);
    edges_.add(s, t);
    lines_.push_back(static_cast<std::uint32_t>(line_));
  }

  // The number of the node named `id` in order of first mention (by a <node> or an edge);
  // `at` names the element in messages.
  int intern(const std::string& id, const std::string& at) {
    const auto [it, added] = number_.emplace(id, static_cast<int>(names_.size()));
    if (added) {
      // Past the node limit, the node (or the edge naming a node that is never declared).
      check_node_count(static_cast<long long>(names_.size()) + 1, name_, at);
      names_.push_back(id);
      declared_as_.push_back(-1);
      declared_line_.push_back(0);
    }
    return it->second;
  }

  // Edge k as messages name it: its line, index and ends (the edge being read when k is
  // the number of edges collected).
  std::string edge_at(std::size_t k) const {
    const bool current = k >= edges_.size();
    const std::string s = current ? source_ : names_[edges_.edges()[k].i];
    const std::string t = current ? target_ : names_[edges_.edges()[k].j];
    return "line " + std::to_string(current ? line_ : lines_[k]) + ", edge " + std::to_string(k) +
           " (" + s + " -- " + t + ")";
  }

  const std::string& name_;
  XML_Parser parser_;
  std::exception_ptr error_;  // the first thrown by a handler
  std::vector<Open> stack_;
  std::string text_;                 // of the <default> or weight <data> being read
  std::map<std::string, Key> keys_;  // declared so far
  Key key_;                          // being read
  std::optional<Key> weight_key_;    // the key of the edge attribute "weight"
  bool seen_graph_ = false;
  std::map<std::string, std::size_t> seen_;  // graph children of each tag so far
  std::string at_;                           // the graph child being read
  std::unordered_map<std::string, int> number_;
  std::vector<std::string> names_;  // by number
  std::vector<int> declared_as_;    // by number: index in declared_, -1 if not (yet)
  std::vector<unsigned long> declared_line_;
  std::vector<std::string> declared_;  // <node> ids in document order
  std::string source_, target_;        // of the edge being read
  unsigned long line_ = 0;
  std::optional<std::string> weight_;
  std::vector<std::uint32_t> lines_;  // of each edge collected
  EdgeCollector edges_;
};

// Expat's callbacks: each runs the reader's handler, recording what it throws instead.
template <typename F>
void guarded(void* user, F f) {
  auto* r = static_cast<GraphmlReader*>(user);
  if (r->failed()) return;
  try {
    f(*r);
  } catch (...) {
    r->record(std::current_exception());
  }
}

void XMLCALL on_start(void* user, const XML_Char* tag, const XML_Char** attributes) {
  guarded(user, [&](GraphmlReader& r) { r.start(tag, attributes); });
}
void XMLCALL on_end(void* user, const XML_Char*) {
  guarded(user, [](GraphmlReader& r) { r.end(); });
}
void XMLCALL on_text(void* user, const XML_Char* s, int len) {
  guarded(user, [&](GraphmlReader& r) { r.text(s, len); });
}

// GraphML needs no entities of its own: declaring one is refused (no expansion bombs).
void XMLCALL on_entity(void* user, const XML_Char* entity, int, const XML_Char*, int,
                       const XML_Char*, const XML_Char*, const XML_Char*, const XML_Char*) {
  guarded(user, [&](GraphmlReader& r) { r.entity(entity); });
}

}  // namespace

Graph read_graphml(std::istream& in, const std::string& name) {
  const std::unique_ptr<XML_ParserStruct, void (*)(XML_Parser)> parser(XML_ParserCreate(nullptr),
                                                                       XML_ParserFree);
  if (!parser) throw std::bad_alloc();
  GraphmlReader reader(name, parser.get());
  XML_SetUserData(parser.get(), &reader);
  XML_SetElementHandler(parser.get(), on_start, on_end);
  XML_SetCharacterDataHandler(parser.get(), on_text);
  XML_SetEntityDeclHandler(parser.get(), on_entity);
  // A block at a time: the file is read only as far as the first error.
  std::vector<char> block(1 << 16);
  for (bool last = false; !last;) {
    in.read(block.data(), static_cast<std::streamsize>(block.size()));
    if (in.bad()) throw InputError(name, "", "read failed");
    last = in.eof();
    const XML_Status status =
        XML_Parse(parser.get(), block.data(), static_cast<int>(in.gcount()), last);
    reader.rethrow();
    if (status == XML_STATUS_OK) continue;
    const XML_Error code = XML_GetErrorCode(parser.get());
    const std::string at = "line " + std::to_string(XML_GetCurrentLineNumber(parser.get())) +
                           ", column " +
                           std::to_string(XML_GetCurrentColumnNumber(parser.get()) + 1);
    const std::string what =
        code == XML_ERROR_JUNK_AFTER_DOC_ELEMENT
            ? "text or a second root element after </graphml> (expected one root element)"
        : code == XML_ERROR_DUPLICATE_ATTRIBUTE
            ? "an attribute given twice in one element (expected each once)"
            : XML_ErrorString(code);
    throw InputError(name, at, "invalid GraphML: " + what);
  }
  return reader.finish();
}

Graph parse_graphml(const std::string& text, const std::string& name) {
  std::istringstream in(text);
  return read_graphml(in, name);
}

}  // namespace rescue::graph
