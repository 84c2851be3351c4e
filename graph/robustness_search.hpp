#pragma once
// The decision "is G not r-robust?": is there a pair of disjoint nonempty S1, S2 with
// reach(S1) <= r-1 and reach(S2) <= r-1? Both sets then lie in
//     F_r = {S nonempty : every i in S has at most r-1 neighbours outside S},
// a family closed under union. Branch-and-bound on three-valued domains
// D(v) subset of {1, 2, none} with propagation: A_s = {v : s in D(v)} is kept
// equal to the largest F_r-subset of itself by peeling (a vertex with >= r
// neighbours outside A_s leaves A_s, as in a k-core), and a vertex fixed to side s
// with exactly r-1 neighbours outside A_s forces its neighbours in A_s into side s.
// A node is solved when A_1 and A_2 are nonempty and disjoint (both are in F_r);
// it fails when one is empty or a fixed vertex loses its side. Symmetry S1 <-> S2 is
// broken by fixing the first chosen vertex to side 1 (or to neither).
#include <chrono>
#include <optional>

#include "graph/graph.hpp"
#include "graph/robustness.hpp"

namespace rescue::graph {

struct SearchOutcome {
  enum class Status { found, proved_robust, timed_out } status;
  WitnessPair witness;  // when found: reach of each side <= r-1
  long long nodes = 0;
};

// Precondition: r >= 1, g.nodes >= 2. deadline: nullopt = none.
SearchOutcome find_non_robust_pair(const Graph& g, int r,
                                   std::optional<std::chrono::steady_clock::time_point> deadline,
                                   SearchEngine engine = SearchEngine::automatic);

}  // namespace rescue::graph
