// .json graph files: {"nodes": N, "edges": [[i, j], ...]}, nothing else. Read by a SAX
// handler, so each edge is checked as it is parsed (graph/io_rules.hpp) and a file over a
// limit is refused at the offending element without building the document.
#include <istream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "core/input_error.hpp"
#include "graph/io.hpp"

namespace rescue::graph {
using core::InputError;
using nlohmann::json;

namespace {

class GraphJsonReader {
 public:
  explicit GraphJsonReader(const std::string& name)
      : name_(name),
        edges_(name, [](std::size_t k) { return "edges[" + std::to_string(k) + "]"; }) {}

  Graph finish() {
    if (!keys_.count("nodes")) throw InputError(name_, "nodes", "missing required key");
    if (!keys_.count("edges")) throw InputError(name_, "edges", "missing required key");
    return edges_.finish();
  }

  bool null() { return wrong(depth_); }
  bool boolean(bool) { return wrong(depth_); }
  bool number_integer(json::number_integer_t v) { return integer(v); }
  bool number_unsigned(json::number_unsigned_t v) {
    if (v > (1ull << 62)) throw InputError(name_, place(), "integer too large");
    return integer(static_cast<long long>(v));
  }
  bool number_float(json::number_float_t, const std::string&) { return wrong(depth_); }
  bool string(std::string&) { return wrong(depth_); }
  bool binary(json::binary_t&) { return wrong(depth_); }
  bool start_object(std::size_t) {
    if (depth_ != 0) wrong(depth_);
    return ++depth_, true;
  }
  bool key(std::string& k) {
    if (k != "nodes" && k != "edges")
      throw InputError(name_, k, "unknown key (expected only \"nodes\" and \"edges\")");
    if (!keys_.insert(k).second) throw InputError(name_, k, "repeated key");
    key_ = k;
    return true;
  }
  bool end_object() { return --depth_, true; }
  bool start_array(std::size_t) {
    if (!(depth_ == 1 && key_ == "edges") && depth_ != 2) wrong(depth_);
    pair_.clear();
    return ++depth_, true;
  }
  bool end_array() {
    if (--depth_ == 2) {
      if (pair_.size() != 2) throw InputError(name_, edge(), "expected a pair [i, j]");
      edges_.add(pair_[0], pair_[1]);
    }
    return true;
  }
  bool parse_error(std::size_t, const std::string&, const nlohmann::detail::exception& e) {
    if (const auto* p = dynamic_cast<const json::parse_error*>(&e))
      throw InputError(name_, "byte " + std::to_string(p->byte), "invalid JSON");
    if (dynamic_cast<const json::out_of_range*>(&e))  // 1e400: no double holds it
      throw InputError(name_, "", "invalid JSON: a number out of range (numbers must be finite)");
    throw InputError(name_, "", std::string("invalid JSON: ") + e.what());
  }

 private:
  std::string edge() const { return "edges[" + std::to_string(edges_.size()) + "]"; }
  std::string place() const {  // of the value being read
    if (depth_ <= 1) return key_;
    if (depth_ == 2) return edge();
    return edge() + "[" + std::to_string(pair_.size()) + "]";
  }
  // A value of the wrong kind inside `containers` open arrays and objects.
  [[noreturn]] bool wrong(int containers) const {
    if (containers == 0)
      throw InputError(name_, "", "expected an object {\"nodes\": N, \"edges\": [...]}");
    if (containers == 1 && key_ == "nodes")
      throw InputError(name_, "nodes", "expected a non-negative integer");
    if (containers == 1) throw InputError(name_, "edges", "expected an array of [i, j] pairs");
    if (containers == 2) throw InputError(name_, edge(), "expected a pair [i, j]");
    throw InputError(name_, place(), "expected an integer vertex id");
  }
  bool integer(long long v) {
    if (depth_ == 1 && key_ == "nodes") {
      if (v < 0) throw InputError(name_, "nodes", "expected a non-negative integer");
      check_node_count(v, name_, "nodes");
      edges_.set_nodes(v);
      return true;
    }
    if (depth_ == 3 && pair_.size() < 2) return pair_.push_back(v), true;
    if (depth_ == 3) throw InputError(name_, edge(), "expected a pair [i, j]");
    return wrong(depth_);
  }

  const std::string& name_;
  EdgeCollector edges_;
  std::set<std::string> keys_;
  std::string key_;  // the top-level key being read
  int depth_ = 0;    // 1: in the object, 2: in "edges", 3: in a pair
  std::vector<long long> pair_;
};

}  // namespace

Graph read_graph_json(std::istream& in, const std::string& name) {
  GraphJsonReader reader(name);
  json::sax_parse(in, &reader, json::input_format_t::json, /*strict=*/true,
                  /*ignore_comments=*/false);
  if (in.bad()) throw InputError(name, "", "read failed");
  return reader.finish();
}

Graph parse_graph_json(const std::string& text, const std::string& name) {
  std::istringstream in(text);
  return read_graph_json(in, name);
}

std::string format_graph_json(const Graph& g) {
  json edges = json::array();
  for (const auto& e : g.edges) edges.push_back({e.i, e.j});
  return json{{"nodes", g.nodes}, {"edges", edges}}.dump() + "\n";
}

}  // namespace rescue::graph
