#pragma once
// What the GraphML and DOT readers share.
//
// Node ids: the one rule by which they become vertex numbers.
//   - Every id is a decimal k (or "n" followed by k, as our GraphML writer and
//     NetworkX emit): node k is vertex k, and the ids must be exactly 0..N-1.
//   - No id is numeric: vertices are numbered 0..N-1 in declaration order (the
//     order in which the file first names each node).
//   - Anything else (numbers mixed with names, a gap, a node declared twice) is
//     refused.
#include <map>
#include <string>
#include <vector>

namespace rescue::graph::detail {

// `declared` lists the node ids in declaration order. Throws
// core::InputError naming `file` and the offending node.
std::map<std::string, int> number_nodes(const std::vector<std::string>& declared,
                                        const std::string& file);

// Our graphs are unweighted: an edge's "weight", when a file gives one, must be 1.
// A weight of 0 (which some tools write for "no edge") or any other value is
// refused rather than read as a plain edge.
void check_unit_weight(const std::string& weight, const std::string& file,
                       const std::string& where);

}  // namespace rescue::graph::detail
