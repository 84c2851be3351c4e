#pragma once
// The one vocabulary type shared by every layer: an undirected link.
#include <compare>
#include <cstdint>
#include <utility>
#include <vector>

namespace rescue::core {

// Undirected edge, always stored with i < j.
struct Edge {
  int i = 0, j = 0;
  Edge() = default;
  Edge(int a, int b) : i(a < b ? a : b), j(a < b ? b : a) {}
  auto operator<=>(const Edge&) const = default;
};

using EdgeList = std::vector<Edge>;  // sorted, unique

// Sorts and removes duplicates.
void normalize(EdgeList& edges);

// Neighbour lists (ascending) of an undirected graph on n vertices.
std::vector<std::vector<int>> adjacency(int n, const EdgeList& edges);

}  // namespace rescue::core
