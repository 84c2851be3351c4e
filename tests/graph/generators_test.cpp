// Generators: determinism, structure, parameter checks.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "graph/connectivity.hpp"
#include "graph/generators.hpp"
#include "tests/graph/test_util.hpp"

namespace rescue::graph {
namespace {

TEST(Generators, SeededAreReproducibleAndSeedDependent) {
  EXPECT_EQ(erdos_renyi(50, 0.2, 9).edges, erdos_renyi(50, 0.2, 9).edges);
  EXPECT_NE(erdos_renyi(50, 0.2, 9).edges, erdos_renyi(50, 0.2, 10).edges);
  EXPECT_EQ(random_geometric(60, 0.2, 3).edges, random_geometric(60, 0.2, 3).edges);
  EXPECT_EQ(random_regular(30, 4, 3).edges, random_regular(30, 4, 3).edges);
  EXPECT_EQ(preferential_attachment_robust(30, 3, 3).edges,
            preferential_attachment_robust(30, 3, 3).edges);
}

TEST(Generators, ErdosRenyiDensity) {
  // Mean edge count n(n-1)/2 * p = 4950 * 0.1 = 495, sd ~ 21: a 6-sd band.
  long long total = 0;
  for (std::uint64_t s = 1; s <= 20; ++s) {
    const Graph g = erdos_renyi(100, 0.1, s);
    EXPECT_TRUE(is_simple(g));
    total += static_cast<long long>(g.edges.size());
  }
  EXPECT_NEAR(total / 20.0, 495, 30);
  EXPECT_EQ(erdos_renyi(7, 1.0, 1).edges, complete(7).edges);
  EXPECT_TRUE(erdos_renyi(7, 0.0, 1).edges.empty());
  EXPECT_THROW(erdos_renyi(5, 1.5, 1), std::invalid_argument);
}

TEST(Generators, GeometricRadiusExtremes) {
  EXPECT_EQ(random_geometric(20, 1.5, 1).edges, complete(20).edges);
  EXPECT_TRUE(random_geometric(20, 0.0, 1).edges.empty());
  EXPECT_LT(random_geometric(200, 0.05, 2).edges.size(),
            random_geometric(200, 0.1, 2).edges.size());
  for (const auto& e : random_geometric(200, 0.1, 2).edges) EXPECT_LT(e.i, e.j);
}

TEST(Generators, TorusGeometricHasNoBoundary) {
  // Mean degree pi r^2 (n - 1) at every n: 8 +- 4% for n = 2000 (sd ~ 0.06), where the
  // square loses ~5% to its boundary.
  const int n = 2000;
  const double r = std::sqrt(8.0 / (3.14159265358979 * (n - 1)));
  const Graph g = random_geometric_torus(n, r, 5);
  EXPECT_TRUE(is_simple(g));
  EXPECT_NEAR(2.0 * g.edges.size() / n, 8.0, 0.32);
  EXPECT_GT(2.0 * g.edges.size() / n, 2.0 * random_geometric(n, r, 5).edges.size() / n);
  // Radius 0.33 (3 wrapped cells a side) within 0.34 (every pair tested), same points:
  // a subset, and the degree of a surface without boundary (pi 0.33^2 299 = 102.3;
  // without the wrap it would be ~40% lower).
  const Graph bucketed = random_geometric_torus(300, 0.33, 2),
              all = random_geometric_torus(300, 0.34, 2);
  EXPECT_TRUE(std::includes(all.edges.begin(), all.edges.end(), bucketed.edges.begin(),
                            bucketed.edges.end()));
  EXPECT_NEAR(2.0 * bucketed.edges.size() / 300, 102.3, 4.0);
  EXPECT_THROW(random_geometric_torus(10, 0.6, 1), std::invalid_argument);
  EXPECT_EQ(random_geometric_torus(60, 0.2, 3).edges, random_geometric_torus(60, 0.2, 3).edges);
}

TEST(Generators, RegularDegrees) {
  for (int k : {3, 4, 8}) {
    const Graph g = random_regular(40, k, 7);
    EXPECT_TRUE(is_simple(g));
    for (int d : degrees(g)) EXPECT_EQ(d, k);
  }
  EXPECT_THROW(random_regular(5, 3, 1), std::invalid_argument);  // n*k odd
  EXPECT_THROW(random_regular(5, 5, 1), std::invalid_argument);
}

TEST(Generators, DeterministicFamilies) {
  EXPECT_EQ(complete(5).edges.size(), 10u);
  EXPECT_EQ(complete_bipartite(2, 3).edges.size(), 6u);
  EXPECT_EQ(path(5).edges.size(), 4u);
  EXPECT_EQ(cycle(5).edges.size(), 5u);
  EXPECT_EQ(star(5).edges.size(), 4u);
  for (int d : degrees(circulant(11, 3))) EXPECT_EQ(d, 6);
  EXPECT_THROW(circulant(6, 3), std::invalid_argument);
  EXPECT_THROW(cycle(2), std::invalid_argument);
}

TEST(Generators, PreferentialAttachmentShape) {
  const Graph g = preferential_attachment_robust(50, 3, 5);
  EXPECT_TRUE(is_simple(g));
  EXPECT_EQ(g.edges.size(), 10u + 45u * 3);  // K_5, then 3 links per newcomer
  EXPECT_GE(min_degree(g), 3);
}

TEST(Generators, LeBlancFixtureMatchesPublicReference) {
  const auto doc = testing::public_graphs();
  int found = 0;
  for (const auto& ref : doc["graphs"]) {
    if (ref["id"] != "leblanc2013_fig6_adj14") continue;
    ++found;
    EXPECT_EQ(leblanc2013_fig6().edges, testing::graph_from_json_edges(14, ref["edges"]).edges);
  }
  EXPECT_EQ(found, 1);
}

}  // namespace
}  // namespace rescue::graph
