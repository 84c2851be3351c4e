// Property test over the generators' parameter ranges: for every accepted parameter
// (tiny and denormal p, p = 1, radii from 0 to beyond the square, the node limit, extreme
// degrees) a generator returns a simple graph on 0..N-1, or refuses with
// std::invalid_argument; never an out-of-range, repeated or self-loop edge, and never
// more edges than pairs. The check is written here from the definition, without the
// library's is_simple or normalize.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <string>

#include "graph/generators.hpp"

namespace rescue::graph {
namespace {

// Empty when g is a simple graph on `nodes` vertices with edges i < j in ascending order.
std::string simple_graph_violation(const Graph& g, long long nodes) {
  if (g.nodes != nodes) return "nodes " + std::to_string(g.nodes);
  if (static_cast<double>(g.edges.size()) > 0.5 * nodes * (nodes - 1.0))
    return std::to_string(g.edges.size()) + " edges, more than the pairs";
  for (std::size_t k = 0; k < g.edges.size(); ++k) {
    const auto& e = g.edges[k];
    const std::string at =
        "edge " + std::to_string(k) + " [" + std::to_string(e.i) + ", " + std::to_string(e.j) + "]";
    if (e.i < 0 || e.j >= nodes || e.i >= e.j) return at + " is not i < j within 0..N-1";
    if (k > 0) {
      const auto& f = g.edges[k - 1];
      if (f.i > e.i || (f.i == e.i && f.j >= e.j)) return at + " repeats or is out of order";
    }
  }
  return {};
}

// Either a simple graph or std::invalid_argument; `accepted` says which is expected.
void expect_simple_or_refused(const std::string& what, long long nodes,
                              const std::function<Graph()>& generate, bool accepted = true) {
  SCOPED_TRACE(what);
  if (!accepted) {
    EXPECT_THROW(generate(), std::invalid_argument);
    return;
  }
  Graph g;
  try {
    g = generate();
  } catch (const std::invalid_argument& e) {
    ADD_FAILURE() << "refused: " << e.what();
    return;
  }
  EXPECT_EQ(simple_graph_violation(g, nodes), "");
}

const double kTiny[] = {5e-324, 1e-320, 1e-300, 1e-100, 1e-20, 1e-12, 1e-9};

TEST(GeneratorProperties, ErdosRenyiIsSimpleForEveryProbability) {
  for (int n : {0, 1, 2, 3, 50, 2000, kMaxGeneratedNodes})
    for (double p : kTiny) {
      expect_simple_or_refused("gnp n=" + std::to_string(n) + " p=" + std::to_string(p), n,
                               [&] { return erdos_renyi(n, p, 7); });
    }
  for (int n : {2, 3, 17, 300, 1000})
    for (double p : {0.0, 1e-6, 0.01, 0.5, 0.999999, 1.0 - 1e-16, 1.0})
      expect_simple_or_refused("gnp n=" + std::to_string(n) + " p=" + std::to_string(p), n,
                               [&] { return erdos_renyi(n, p, 11); });
  // At p below 1/pairs an edge is a rare event: none in a few draws at 1e-20 (chance
  // ~ 2e-14 each), where the skip once wrapped to negative ids.
  for (std::uint64_t seed = 1; seed <= 20; ++seed)
    EXPECT_TRUE(erdos_renyi(2000, 1e-20, seed).edges.empty()) << seed;
  // Expected counts near the node limit: 5e9 pairs at p = 1e-9 gives Poisson(5), and at
  // p = 1e-4 about 5e5 edges (sd ~ 707): a 6-sd band.
  const Graph dense = erdos_renyi(kMaxGeneratedNodes, 1e-4, 3);
  EXPECT_NEAR(static_cast<double>(dense.edges.size()), 0.5e-4 * 1e5 * (1e5 - 1), 6 * 707.0);
  EXPECT_EQ(simple_graph_violation(dense, kMaxGeneratedNodes), "");
  EXPECT_EQ(erdos_renyi(1000, 1.0 - 1e-16, 5).edges.size(), 1000u * 999 / 2);
  for (double p : {-1e-300, 1.0 + 1e-15, std::nan(""), std::numeric_limits<double>::infinity()})
    expect_simple_or_refused(
        "gnp p=" + std::to_string(p), 10, [&] { return erdos_renyi(10, p, 1); }, false);
  expect_simple_or_refused(
      "gnp n over the limit", 0, [] { return erdos_renyi(kMaxGeneratedNodes + 1, 1e-9, 1); },
      false);
  expect_simple_or_refused(
      "gnp negative n", 0, [] { return erdos_renyi(-1, 0.5, 1); }, false);
}

TEST(GeneratorProperties, GeometricIsSimpleForEveryRadius) {
  for (int n : {0, 1, 2, 500})
    for (double r : {0.0, 5e-324, 1e-300, 1e-9, 1e-3, 0.02, 0.3, 0.5, 1.0, 1.5, 1e300}) {
      const std::string what = "n=" + std::to_string(n) + " r=" + std::to_string(r);
      expect_simple_or_refused("geometric " + what, n, [&] { return random_geometric(n, r, 3); });
      expect_simple_or_refused(
          "torus " + what, n, [&] { return random_geometric_torus(n, r, 3); }, r <= 0.5);
    }
  expect_simple_or_refused("geometric near the node limit", kMaxGeneratedNodes,
                           [] { return random_geometric(kMaxGeneratedNodes, 1e-4, 1); });
  for (double r : {-1e-300, std::nan(""), std::numeric_limits<double>::infinity()}) {
    expect_simple_or_refused(
        "geometric r=" + std::to_string(r), 5, [&] { return random_geometric(5, r, 1); }, false);
    expect_simple_or_refused(
        "torus r=" + std::to_string(r), 5, [&] { return random_geometric_torus(5, r, 1); }, false);
  }
}

TEST(GeneratorProperties, RegularAttachmentAndFamiliesAreSimpleAtTheirExtremes) {
  for (const auto& pair_ :
       {std::pair{1, 0}, {2, 1}, {5, 4}, {6, 5}, {40, 39}, {1000, 3}, {200, 2}}) {
    const int n = pair_.first, k = pair_.second;
    expect_simple_or_refused("regular n=" + std::to_string(n) + " k=" + std::to_string(k), n,
                             [&] { return random_regular(n, k, 2); });
  }
  for (const auto& pair_ : {std::pair{5, 5}, {5, 3}, {4, -1}, {kMaxGeneratedNodes + 1, 2}}) {
    const int n = pair_.first, k = pair_.second;
    expect_simple_or_refused(
        "regular n=" + std::to_string(n) + " k=" + std::to_string(k), 0,
        [&] { return random_regular(n, k, 2); }, false);
  }
  for (const auto& pair_ : {std::pair{1, 1}, {2, 1}, {5, 3}, {100, 1}, {100, 50}, {3000, 4}}) {
    const int n = pair_.first, r = pair_.second;
    expect_simple_or_refused("pa-robust n=" + std::to_string(n) + " r=" + std::to_string(r), n,
                             [&] { return preferential_attachment_robust(n, r, 4); });
  }
  for (const auto& pair_ : {std::pair{4, 3}, {10, 0}, {10, std::numeric_limits<int>::max()}}) {
    const int n = pair_.first, r = pair_.second;
    expect_simple_or_refused(
        "pa-robust n=" + std::to_string(n) + " r=" + std::to_string(r), 0,
        [&] { return preferential_attachment_robust(n, r, 4); }, false);
  }
  for (const auto& pair_ : {std::pair{3, 1}, {7, 3}, {kMaxGeneratedNodes, 2}}) {
    const int n = pair_.first, k = pair_.second;
    expect_simple_or_refused("circulant", n, [&] { return circulant(n, k); });
  }
  for (const auto& pair_ : {std::pair{6, 3}, {10, std::numeric_limits<int>::max()}, {10, 0}}) {
    const int n = pair_.first, k = pair_.second;
    expect_simple_or_refused(
        "circulant refused", 0, [&] { return circulant(n, k); }, false);
  }
  for (const auto& pair_ : {std::pair{0, 0}, {0, 5}, {3, 4}, {1, kMaxGeneratedNodes - 1}}) {
    const int a = pair_.first, b = pair_.second;
    expect_simple_or_refused("bipartite", static_cast<long long>(a) + b,
                             [&] { return complete_bipartite(a, b); });
  }
  for (const auto& pair_ :
       {std::pair{std::numeric_limits<int>::max(), std::numeric_limits<int>::max()}, {-1, 2}}) {
    const int a = pair_.first, b = pair_.second;
    expect_simple_or_refused(
        "bipartite refused", 0, [&] { return complete_bipartite(a, b); }, false);
  }
  for (int n : {0, 1, 2, 3, kMaxGeneratedNodes}) {
    expect_simple_or_refused("path", n, [&] { return path(n); });
    expect_simple_or_refused(
        "star", n, [&] { return star(n); }, n >= 1);
    expect_simple_or_refused(
        "cycle", n, [&] { return cycle(n); }, n >= 3);
    expect_simple_or_refused(
        "complete", n, [&] { return complete(n); }, n <= 4000);
  }
}

}  // namespace
}  // namespace rescue::graph
