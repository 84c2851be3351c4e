#include "graph/generators.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/random.hpp"

namespace rescue::graph {
namespace {

enum class Kind : std::uint64_t { erdos_renyi = 1, geometric = 2, regular = 3, attachment = 4 };

core::RandomStream stream(std::uint64_t seed, Kind kind) {
  return core::RandomStream(seed, {static_cast<std::uint64_t>(core::Stream::generator),
                                   static_cast<std::uint64_t>(kind)});
}

void require(bool ok, const char* what) {
  if (!ok) throw std::invalid_argument(what);
}

// Refuses, before any allocation, a graph expected to hold more than kMaxGeneratedEdges.
void bounded(double expected_edges, int nodes) {
  if (nodes > kMaxGeneratedNodes)
    throw std::invalid_argument("more than " + std::to_string(kMaxGeneratedNodes) + " nodes");
  if (expected_edges > kMaxGeneratedEdges)
    throw std::invalid_argument("would generate about " +
                                std::to_string(static_cast<long long>(expected_edges)) +
                                " edges, more than the limit of " +
                                std::to_string(static_cast<long long>(kMaxGeneratedEdges)));
}

double pairs(int n) {
  return 0.5 * n * (n - 1.0);
}

}  // namespace

Graph erdos_renyi(int n, double p, std::uint64_t seed) {
  require(n >= 0, "erdos_renyi: n must be >= 0");
  require(p >= 0.0 && p <= 1.0, "erdos_renyi: p must be in [0, 1]");
  bounded(p * pairs(n), n);
  Graph g{n, {}};
  if (p == 0.0 || n < 2) return g;
  if (p == 1.0) return complete(n);
  auto rng = stream(seed, Kind::erdos_renyi);
  // Pairs (w, v) with w < v in lexicographic order of (v, w); skip Geometric(p) pairs.
  // The skip is taken in double and the walk ends once it passes the last pair: for a
  // tiny p a skip can exceed every integer type (and all n(n-1)/2 pairs).
  const double log_q = std::log1p(-p);
  long long v = 1, w = -1;
  while (v < n) {
    const double u = 1.0 - rng.uniform();  // (0, 1]
    const double step = 1.0 + std::floor(std::log(u) / log_q);
    const double left = static_cast<double>(v - 1 - w) + pairs(n) - pairs(static_cast<int>(v) + 1);
    if (!(step <= left)) break;
    w += static_cast<long long>(step);
    while (w >= v) w -= v, ++v;
    g.edges.emplace_back(static_cast<int>(w), static_cast<int>(v));
  }
  core::normalize(g.edges);
  return g;
}

Graph random_geometric(int n, double radius, std::uint64_t seed) {
  require(n >= 0, "random_geometric: n must be >= 0");
  require(radius >= 0.0 && std::isfinite(radius), "random_geometric: radius must be >= 0");
  bounded(std::min(1.0, M_PI * radius * radius) * pairs(n), n);
  auto rng = stream(seed, Kind::geometric);
  std::vector<double> x(n), y(n);
  for (int i = 0; i < n; ++i) x[i] = rng.uniform(), y[i] = rng.uniform();
  // Bucket grid with cells of side >= radius: neighbours lie in adjacent cells.
  const int cells = radius > 0 ? std::max(1, static_cast<int>(std::min(1024.0, 1.0 / radius))) : 1;
  std::vector<std::vector<int>> bucket(static_cast<std::size_t>(cells) * cells);
  auto cell = [&](double c) { return std::min(cells - 1, static_cast<int>(c * cells)); };
  for (int i = 0; i < n; ++i) bucket[cell(x[i]) * cells + cell(y[i])].push_back(i);
  Graph g{n, {}};
  const double r2 = radius * radius;
  for (int i = 0; i < n; ++i) {
    const int cx = cell(x[i]), cy = cell(y[i]);
    for (int a = std::max(0, cx - 1); a <= std::min(cells - 1, cx + 1); ++a)
      for (int b = std::max(0, cy - 1); b <= std::min(cells - 1, cy + 1); ++b)
        for (int j : bucket[a * cells + b]) {
          const double dx = x[i] - x[j], dy = y[i] - y[j];
          if (j > i && dx * dx + dy * dy <= r2) g.edges.emplace_back(i, j);
        }
  }
  core::normalize(g.edges);
  return g;
}

Graph random_geometric_torus(int n, double radius, std::uint64_t seed) {
  require(n >= 0, "random_geometric_torus: n must be >= 0");
  require(radius >= 0.0 && radius <= 0.5, "random_geometric_torus: radius must be in [0, 1/2]");
  bounded(M_PI * radius * radius * pairs(n), n);
  auto rng = stream(seed, Kind::geometric);
  std::vector<double> x(n), y(n);
  for (int i = 0; i < n; ++i) x[i] = rng.uniform(), y[i] = rng.uniform();
  const double r2 = radius * radius;
  auto wrap = [](double d) {
    d = std::abs(d);
    return std::min(d, 1.0 - d);
  };
  auto close = [&](int i, int j) {
    const double dx = wrap(x[i] - x[j]), dy = wrap(y[i] - y[j]);
    return dx * dx + dy * dy <= r2;
  };
  Graph g{n, {}};
  // Bucket grid with cells of side >= radius, wrapping; below 3 cells a side every
  // pair is tested (neighbouring cells would repeat).
  const int cells = radius > 0 ? static_cast<int>(std::min(1024.0, 1.0 / radius)) : 1;
  if (cells < 3) {
    for (int i = 0; i < n; ++i)
      for (int j = i + 1; j < n; ++j)
        if (close(i, j)) g.edges.emplace_back(i, j);
    return g;
  }
  std::vector<std::vector<int>> bucket(static_cast<std::size_t>(cells) * cells);
  auto cell = [&](double c) { return std::min(cells - 1, static_cast<int>(c * cells)); };
  for (int i = 0; i < n; ++i) bucket[cell(x[i]) * cells + cell(y[i])].push_back(i);
  for (int i = 0; i < n; ++i) {
    const int cx = cell(x[i]), cy = cell(y[i]);
    for (int a = cx - 1; a <= cx + 1; ++a)
      for (int b = cy - 1; b <= cy + 1; ++b)
        for (int j : bucket[((a + cells) % cells) * cells + (b + cells) % cells])
          if (j > i && close(i, j)) g.edges.emplace_back(i, j);
  }
  core::normalize(g.edges);
  return g;
}

Graph random_regular(int n, int k, std::uint64_t seed) {
  require(n >= 0 && k >= 0 && (k < n || n == 0), "random_regular: need 0 <= k < n");
  require((static_cast<long long>(n) * k) % 2 == 0, "random_regular: n*k must be even");
  bounded(0.5 * n * k, n);
  auto rng = stream(seed, Kind::regular);
  const std::size_t half = static_cast<std::size_t>(n) * k / 2;
  for (int attempt = 0; attempt < 1000; ++attempt) {
    std::vector<int> stubs;
    for (int v = 0; v < n; ++v) stubs.insert(stubs.end(), k, v);
    std::vector<std::vector<int>> adj(n);
    auto linked = [&](int a, int b) {
      return std::find(adj[a].begin(), adj[a].end(), b) != adj[a].end();
    };
    bool stuck = false;
    while (!stubs.empty() && !stuck) {
      bool paired = false;
      for (int tries = 0; tries < 64 && !paired; ++tries) {
        const auto a = rng.below(stubs.size()), b = rng.below(stubs.size());
        const int u = stubs[a], v = stubs[b];
        if (a == b || u == v || linked(u, v)) continue;
        adj[u].push_back(v), adj[v].push_back(u);
        // remove both stubs (larger index first)
        for (auto idx : {std::max(a, b), std::min(a, b)})
          stubs[idx] = stubs.back(), stubs.pop_back();
        paired = true;
      }
      if (paired) continue;
      // Many misses: is any suitable pair left at all?
      stuck = true;
      for (std::size_t a = 0; a < stubs.size() && stuck; ++a)
        for (std::size_t b = a + 1; b < stubs.size() && stuck; ++b)
          if (stubs[a] != stubs[b] && !linked(stubs[a], stubs[b])) stuck = false;
    }
    if (stuck) continue;
    Graph g{n, {}};
    for (int v = 0; v < n; ++v)
      for (int w : adj[v])
        if (v < w) g.edges.emplace_back(v, w);
    core::normalize(g.edges);
    if (g.edges.size() == half) return g;
  }
  throw std::runtime_error("random_regular: no graph after 1000 restarts");
}

Graph preferential_attachment_robust(int n, int r, std::uint64_t seed) {
  require(r >= 1, "preferential_attachment_robust: r must be >= 1");
  require(n >= 2LL * r - 1, "preferential_attachment_robust: need n >= 2r - 1");
  bounded(std::min(pairs(n), pairs(2 * r - 1) + static_cast<double>(n) * r), n);
  auto rng = stream(seed, Kind::attachment);
  Graph g = complete(2 * r - 1);
  g.nodes = n;
  std::vector<int> ends;  // each vertex once per incident edge: degree-proportional draws
  for (const auto& e : g.edges) ends.push_back(e.i), ends.push_back(e.j);
  if (ends.empty()) ends.push_back(0);  // r = 1: K_1, the first newcomer links to vertex 0
  for (int v = 2 * r - 1; v < n; ++v) {
    std::vector<int> chosen;
    while (static_cast<int>(chosen.size()) < r) {
      const int u = ends[rng.below(ends.size())];
      if (std::find(chosen.begin(), chosen.end(), u) == chosen.end()) chosen.push_back(u);
    }
    for (int u : chosen) g.edges.emplace_back(u, v), ends.push_back(u), ends.push_back(v);
  }
  core::normalize(g.edges);
  return g;
}

Graph circulant(int n, int k) {
  require(k >= 1 && 2LL * k < n, "circulant: need 1 <= k and 2k < n");
  bounded(static_cast<double>(n) * k, n);
  Graph g{n, {}};
  for (int i = 0; i < n; ++i)
    for (int d = 1; d <= k; ++d) g.edges.emplace_back(i, (i + d) % n);
  core::normalize(g.edges);
  return g;
}

Graph complete(int n) {
  require(n >= 0, "complete: n must be >= 0");
  bounded(pairs(n), n);
  Graph g{n, {}};
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j) g.edges.emplace_back(i, j);
  return g;
}

Graph complete_bipartite(int a, int b) {
  require(a >= 0 && b >= 0, "complete_bipartite: part sizes must be >= 0");
  require(static_cast<long long>(a) + b <= kMaxGeneratedNodes,
          "complete_bipartite: more than the node limit");
  bounded(static_cast<double>(a) * b, a + b);
  Graph g{a + b, {}};
  for (int i = 0; i < a; ++i)
    for (int j = a; j < a + b; ++j) g.edges.emplace_back(i, j);
  return g;
}

Graph path(int n) {
  require(n >= 0, "path: n must be >= 0");
  bounded(n, n);
  Graph g{n, {}};
  for (int i = 0; i + 1 < n; ++i) g.edges.emplace_back(i, i + 1);
  return g;
}

Graph cycle(int n) {
  require(n >= 3, "cycle: n must be >= 3");
  Graph g = path(n);
  g.edges.emplace_back(0, n - 1);
  core::normalize(g.edges);
  return g;
}

Graph star(int n) {
  require(n >= 1, "star: n must be >= 1");
  bounded(n, n);
  Graph g{n, {}};
  for (int i = 1; i < n; ++i) g.edges.emplace_back(0, i);
  return g;
}

Graph leblanc2013_fig6() {
  static const int e[][2] = {{0, 1},   {0, 10},  {0, 11}, {1, 2},  {1, 11}, {2, 3},  {2, 12},
                             {2, 13},  {3, 4},   {3, 12}, {3, 13}, {4, 5},  {4, 6},  {4, 7},
                             {4, 13},  {5, 7},   {6, 7},  {6, 8},  {6, 13}, {7, 8},  {7, 13},
                             {8, 9},   {8, 12},  {8, 13}, {9, 10}, {9, 12}, {9, 13}, {10, 11},
                             {10, 12}, {11, 12}, {12, 13}};
  Graph g{14, {}};
  for (const auto& p : e) g.edges.emplace_back(p[0], p[1]);
  core::normalize(g.edges);
  return g;
}

}  // namespace rescue::graph
