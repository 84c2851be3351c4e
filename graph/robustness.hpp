#pragma once
// Exact r-robustness (LeBlanc, Zhang, Koutsoukos & Sundaram, IEEE JSAC 2013).
//
// reach(S) = max_{i in S} |N(i) \ S|. G is r-robust if for every pair of disjoint
// nonempty S1, S2 at least one has reach >= r, so
//     r(G) = min over such pairs of max(reach(S1), reach(S2)).
// Graphs with fewer than 2 vertices have no such pair; by convention r = 0 there.
#include <optional>
#include <vector>

#include "graph/graph.hpp"

namespace rescue::graph {

struct WitnessPair {
  std::vector<int> S1, S2;  // disjoint, nonempty, ascending
};

// Two implementations of the same search (robustness_search.hpp): incremental
// counts on adjacency lists (any size), and bit sets (up to 256 vertices; much
// faster on dense graphs, slower on sparse ones). automatic picks bit sets for
// N <= 256 with edge density >= 1/8, counts otherwise.
enum class SearchEngine { automatic, counting, bitset };

struct RobustnessOptions {
  SearchEngine engine = SearchEngine::automatic;
  double time_limit = 0.0;  // seconds of wall time; 0 means no limit
  // lambda2 of g if already known; otherwise computed for N <= 400 only (the
  // spectral lower bound and the Fiedler sweep need dense eigenvectors).
  std::optional<double> lambda2;
  // kappa(g) if known: tightens the reported upper bound when the time limit hits
  // (never computed here: N max-flows cost more than the search on large sparse graphs).
  std::optional<int> kappa;
};

struct Robustness {
  std::optional<int> value;  // r(G), set iff exact
  bool exact = false;
  int lower = 0, upper = 0;  // certified: lower <= r(G) <= upper (equal when exact)
  // A pair attaining `witness_value` = max(reach(S1), reach(S2)) >= upper; equal to
  // r(G) when exact. Empty for graphs with fewer than 2 vertices.
  WitnessPair witness;
  int witness_value = 0;
  long long search_nodes = 0;  // branch-and-bound nodes explored
};

// max_{i in S} |N(i) \ S| (0 for empty S). S: distinct vertex ids.
int reach(const Graph& g, const std::vector<int>& S);

// r(G) with a witness pair and certified bounds. Bounds:
//   max(ceil(lambda2/2 - 1e-9), [G connected]) <= r <= min(kappa, delta, ceil(N/2)),
// (kappa only when given in options),
// witnesses from heuristics, then a branch-and-bound (robustness_search.hpp)
// deciding "is G not r-robust?" from the best witness value down. With
// options.time_limit > 0 that gets two thirds of the limit; if it runs out, the
// rest goes to proving levels bottom-up (raising the lower bound), and the result
// is exact = false with the bounds reached when the limit expires.
Robustness r_robustness(const Graph& g, const RobustnessOptions& options = {});

// True iff G is r-robust (r >= 0); exhaustive, no time limit.
bool is_r_robust(const Graph& g, int r);

}  // namespace rescue::graph
