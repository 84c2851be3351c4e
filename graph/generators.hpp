#pragma once
// Graph generators. Seeded ones draw only from core::RandomStream(seed,
// {Stream::generator, kind}), so a (kind, parameters, seed) triple gives the same
// graph on every platform. Each throws std::invalid_argument on bad parameters, and,
// before allocating, on graphs expected to exceed these sizes (docs/graphs.md):
#include <cstdint>

#include "graph/graph.hpp"

namespace rescue::graph {

inline constexpr int kMaxGeneratedNodes = 100'000;
inline constexpr double kMaxGeneratedEdges = 1e7;  // expected edges

// G(n, p): each pair independently with probability p in [0, 1]. Geometric
// skipping over the pair sequence (Batagelj & Brandes 2005): O(n + m).
Graph erdos_renyi(int n, double p, std::uint64_t seed);

// n points uniform in the unit square, an edge when their distance is <= radius.
Graph random_geometric(int n, double radius, std::uint64_t seed);
// The same points on the unit torus (distances wrap around): no boundary, so every
// node's expected degree is pi radius^2 (n - 1) for radius <= 1/2, whatever n.
Graph random_geometric_torus(int n, double radius, std::uint64_t seed);

// Uniform-ish random k-regular graph: stubs paired at random, unsuitable pairs
// (loops, repeated edges) redrawn, a restart when no suitable pair is left
// (Steger & Wormald 1999). Needs 0 <= k < n and n*k even.
Graph random_regular(int n, int k, std::uint64_t seed);

// Preferential attachment that stays r-robust (LeBlanc et al. 2013, Theorem 5: a
// new node with >= r neighbours in an r-robust graph keeps it r-robust): start from
// K_{2r-1} (r-robust, since r(K_m) = ceil(m/2)), then each new node links to r
// distinct existing nodes drawn with probability proportional to degree.
// Needs r >= 1, n >= 2r - 1.
Graph preferential_attachment_robust(int n, int r, std::uint64_t seed);

// Deterministic families.
Graph circulant(int n, int k);  // C_n(1..k): i ~ i +- 1..k (mod n); 1 <= k, 2k < n
Graph complete(int n);
Graph complete_bipartite(int a, int b);  // parts {0..a-1}, {a..a+b-1}
Graph path(int n);
Graph cycle(int n);  // n >= 3
Graph star(int n);   // centre 0, leaves 1..n-1; n >= 1

// Named fixture: the 14-node graph of LeBlanc et al. 2013, Fig. 6, as shipped with
// the public RESCUE reference (graphs_public.json id leblanc2013_fig6_adj14).
Graph leblanc2013_fig6();

}  // namespace rescue::graph
