#pragma once
// Declaration order of the nodes of a DOT graph. Boost's DOT parser keeps nodes
// in a sorted map, so the order in which a file names them is recovered here by
// a scan over the tokens of the DOT language (https://graphviz.org/doc/info/lang.html).
// Syntax is Boost's to judge: callers parse the text with Boost first and only use
// this for the order.
#include <string>
#include <vector>

namespace rescue::graph::detail {

// Every node id, once, in order of first appearance in a node or edge statement
// (attribute names and values, ports, graph and subgraph names are not node ids).
std::vector<std::string> dot_node_order(const std::string& text);

// Whether the graph is declared `strict` (its repeated edges merge into one).
bool dot_is_strict(const std::string& text);

// The deepest nesting of braces and brackets: Boost's parser recurses once per level,
// so a deep enough file would overflow the stack (callers refuse it first).
int dot_nesting_depth(const std::string& text);

}  // namespace rescue::graph::detail
