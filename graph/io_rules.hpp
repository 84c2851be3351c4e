#pragma once
// The rules every graph from outside obeys, whoever reads it (the JSON, .npy, GraphML
// and DOT readers, and the graphs handed over from Python): the limits, the edge rules
// and, for GraphML and DOT, the numbering of node ids. Each is checked at the element
// that breaks it, while the file is read, so a file far over a limit is refused at the
// first offending element, in bounded memory.
//
// Node ids (GraphML and DOT): the one rule by which they become vertex numbers.
//   - Every id is a decimal k (or "n" followed by k, as our GraphML writer and
//     NetworkX emit): node k is vertex k, and the ids must be exactly 0..N-1.
//   - No id is numeric: vertices are numbered 0..N-1 in declaration order (the
//     order in which the file first names each node).
//   - Anything else (numbers mixed with names, a gap, a node declared twice) is
//     refused.
#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "graph/graph.hpp"

namespace rescue::graph {

inline constexpr int kMaxGraphNodes = 100000;
inline constexpr std::size_t kMaxGraphEdges = 10'000'000;

// Refuses a node count outside 0..kMaxGraphNodes: InputError(file, where, ...).
void check_node_count(long long nodes, const std::string& file, const std::string& where);
// Refuses the edge at `where` when `before` edges came before it and that is the limit.
void check_edge_count(std::size_t before, const std::string& file, const std::string& where);

// The edges of one graph, collected as a reader meets them. add() refuses, naming the
// edge (where_of(k) for the k-th, 0-based, asked only for a message): a negative id or
// one past the node count (known from set_nodes, else at finish) or past kMaxGraphNodes,
// a self-loop, the edge after the first kMaxGraphEdges, and an edge given before (in
// either direction; the message names both).
class EdgeCollector {
 public:
  using Namer = std::function<std::string(std::size_t k)>;
  EdgeCollector(std::string file, Namer where_of);

  void set_nodes(long long nodes);  // checks the edges so far against it
  void add(long long i, long long j);
  bool has(long long i, long long j) const;  // whether {i, j} was added
  std::size_t size() const { return edges_.size(); }
  const core::EdgeList& edges() const { return edges_; }  // in order of add, each i < j

  // The graph on set_nodes()'s node count, its edges sorted with i < j; with
  // `vertex`, the ids given to add are renumbered: id v is vertex[v].
  Graph finish(const std::vector<int>* vertex = nullptr);

 private:
  void check_range(std::size_t k) const;
  std::uint64_t key(std::size_t k) const;
  // The slot holding the edge of `key`, or the empty slot where it would go.
  std::size_t find(std::uint64_t key) const;
  void grow();
  std::string file_;
  Namer where_of_;
  long long nodes_ = -1;  // unknown yet
  core::EdgeList edges_;
  // Open addressing with linear probing (Knuth, TAOCP vol. 3, 6.4, Algorithm L) over
  // edge indices + 1 (0: empty), keyed by the unordered pair: 4 bytes a slot.
  std::vector<std::uint32_t> slots_;
};

namespace detail {

// The vertex of each node id by the rule above: `declared` lists the ids in
// declaration order, result[k] is declared[k]'s vertex. Throws core::InputError naming
// `file` and the offending node.
std::vector<int> vertex_numbers(const std::vector<std::string>& declared, const std::string& file);

// Our graphs are unweighted: an edge's "weight", when a file gives one, must be 1.
// A weight of 0 (which some tools write for "no edge") or any other value is
// refused rather than read as a plain edge.
void check_unit_weight(const std::string& weight, const std::string& file,
                       const std::string& where);

}  // namespace detail
}  // namespace rescue::graph
