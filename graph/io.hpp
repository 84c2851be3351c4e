#pragma once
// Graph files, by extension:
//   .json     {"nodes": N, "edges": [[i, j], ...]}  (strict; 0-based, undirected)
//   .graphml  GraphML, read with expat (io_graphml.cpp), written with Boost.Graph
//   .dot .gv  Graphviz DOT, read by our parser (io_dot.cpp), written with Boost.Graph
//   .npy      square 0/1 adjacency matrix, NumPy format v1/v2 (see io_npy.hpp)
// Every bad input throws core::InputError naming the file, the place (a JSON path
// such as edges[3], an entry [i, j], a line) and what was expected.
// Self-loops and repeated edges are errors in every format.
//
// Limits and edge rules are checked while reading, at the first element that breaks
// them (graph/io_rules.hpp). GraphML and DOT keep the ids they declare: numeric ids "k"
// or "nk" must be exactly 0..N-1 and node k is vertex k; named nodes are numbered
// in declaration order. Mixed or gapped ids, nodes declared twice, edges naming an
// undeclared GraphML node, hyperedges, nested graphs and edge weights other than 1
// are refused. Our writers emit 0..N-1 ("n0".. in GraphML), so files read back
// unchanged.
// Directed GraphML / DOT graphs are rejected.
#include <cstdint>
#include <iosfwd>
#include <string>

#include "graph/graph.hpp"
#include "graph/io_rules.hpp"

namespace rescue::graph {

inline constexpr std::uintmax_t kMaxGraphFileBytes = 256ull << 20;  // 256 MiB

// Reads a graph file; refuses files over kMaxGraphFileBytes, and graphs over
// kMaxGraphNodes vertices or kMaxGraphEdges edges (graph/io_rules.hpp).
Graph read_graph_file(const std::string& path);
// The graph in `bytes`, in the format of path's extension: read_graph_file without the
// reading (a campaign parses the bytes it read once; `path` names the file in errors).
Graph parse_graph_file(const std::string& bytes, const std::string& path);

// Writes g in the format given by the extension, through core::OutputFile (whole
// or not at all). Throws core::InputError for an unknown extension or an
// unwritable path. .npy is written as |u1 (one byte per entry), C order.
void write_graph_file(const std::string& path, const Graph& g);
// The bytes write_graph_file writes, and the extension check it starts with
// (InputError naming `option`), for callers that open the file themselves.
std::string format_graph_file(const std::string& path, const Graph& g);
void require_graph_extension(const std::string& path, const std::string& option);

// Per-format readers and writers (used by the two functions above). `name` is the
// file name used in error messages. The stream readers read only as far as the first
// error; parse_* read a text the same way.
Graph read_graph_json(std::istream& in, const std::string& name);
Graph read_graphml(std::istream& in, const std::string& name);
Graph read_dot(std::istream& in, const std::string& name);
Graph parse_graph_json(const std::string& text, const std::string& name);
std::string format_graph_json(const Graph& g);
Graph parse_graph_npy(const std::string& bytes, const std::string& name);
std::string format_graph_npy(const Graph& g);
Graph parse_graphml(const std::string& text, const std::string& name);
std::string format_graphml(const Graph& g);
Graph parse_dot(const std::string& text, const std::string& name);
std::string format_dot(const Graph& g);

}  // namespace rescue::graph
