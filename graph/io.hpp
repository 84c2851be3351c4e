#pragma once
// Graph files, by extension:
//   .json     {"nodes": N, "edges": [[i, j], ...]}  (strict; 0-based, undirected)
//   .graphml  GraphML, read and written with Boost.Graph (read_graphml / write_graphml)
//   .dot .gv  Graphviz DOT, Boost.Graph (read_graphviz / write_graphviz)
//   .npy      square 0/1 adjacency matrix, NumPy format v1/v2 (see io_npy.hpp)
// Every bad input throws core::InputError naming the file, the place (a JSON path
// such as edges[3], an entry [i, j], a byte offset) and what was expected.
// Self-loops and repeated edges are errors in every format.
//
// Vertex ids. DOT: when every node id is a decimal k or "n" followed by k and the
// ids are exactly 0..N-1, node "k" / "nk" is vertex k; otherwise vertices are
// numbered in order of appearance. GraphML: vertices are numbered in document
// order of their <node> elements (Boost's reader does not expose the ids; our
// writer emits n0..n{N-1} in order, so files written here read back unchanged).
// Directed GraphML / DOT graphs are rejected.
#include <cstdint>
#include <string>

#include "graph/graph.hpp"

namespace rescue::graph {

inline constexpr std::uintmax_t kMaxGraphFileBytes = 256ull << 20;  // 256 MiB
inline constexpr int kMaxGraphNodes = 100000;

// Reads a graph file; refuses files over kMaxGraphFileBytes and graphs over
// kMaxGraphNodes vertices.
Graph read_graph_file(const std::string& path);

// Writes g in the format given by the extension, atomically: a temporary file in
// the same directory, then rename(2). On failure nothing is left at `path` (nor a
// temporary). Throws core::InputError for an unknown extension or an unwritable
// path. .npy is written as |u1 (one byte per entry), C order.
void write_graph_file(const std::string& path, const Graph& g);

// Per-format readers and writers (used by the two functions above). `name` is the
// file name used in error messages.
Graph parse_graph_json(const std::string& text, const std::string& name);
std::string format_graph_json(const Graph& g);
Graph parse_graph_npy(const std::string& bytes, const std::string& name);
std::string format_graph_npy(const Graph& g);
Graph parse_graphml(const std::string& text, const std::string& name);
std::string format_graphml(const Graph& g);
Graph parse_dot(const std::string& text, const std::string& name);
std::string format_dot(const Graph& g);

// Shared by the readers: checks one edge (range, self-loop) and adds it to g;
// duplicates are found by finish_edges. `where` names the edge in messages.
void add_checked_edge(Graph& g, long long i, long long j, const std::string& name,
                      const std::string& where);
// Sorts g.edges; throws InputError naming where_of(k) for the first repeated edge.
void finish_edges(Graph& g, const std::string& name, const std::vector<std::string>& where_of_edge);

}  // namespace rescue::graph
