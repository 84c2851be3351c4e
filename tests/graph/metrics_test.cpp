// lambda2, kappa, edge connectivity, min degree, connectedness.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "graph/connectivity.hpp"
#include "graph/generators.hpp"
#include "graph/metrics.hpp"
#include "graph/spectral.hpp"
#include "tests/graph/test_util.hpp"

namespace rescue::graph {
namespace {

using std::numbers::pi;

TEST(Spectral, ClosedForms) {
  for (int n = 2; n <= 12; ++n) {
    EXPECT_NEAR(algebraic_connectivity(path(n)), 2 - 2 * std::cos(pi / n), 1e-10) << n;
    EXPECT_NEAR(algebraic_connectivity(complete(n)), n, 1e-10) << n;
    if (n >= 3) {  // star(2) is K_2
      EXPECT_NEAR(algebraic_connectivity(star(n)), 1, 1e-10) << n;
      EXPECT_NEAR(algebraic_connectivity(cycle(n)), 2 - 2 * std::cos(2 * pi / n), 1e-10) << n;
    }
  }
  EXPECT_NEAR(algebraic_connectivity(complete_bipartite(3, 5)), 3, 1e-10);
  EXPECT_NEAR(algebraic_connectivity(Graph{5, {{0, 1}, {2, 3}}}), 0, 1e-12);
}

TEST(Spectral, WeightedLaplacianScales) {
  const Graph g = cycle(7);
  const auto L = laplacian(g, std::vector<double>(g.edges.size(), 0.25));
  EXPECT_NEAR(algebraic_connectivity(L), 0.25 * (2 - 2 * std::cos(2 * pi / 7)), 1e-12);
  EXPECT_THROW(laplacian(g, {1.0}), std::invalid_argument);
}

TEST(Connectivity, Families) {
  for (int n = 2; n <= 12; ++n) {
    EXPECT_EQ(vertex_connectivity(complete(n)), n - 1);
    EXPECT_EQ(edge_connectivity(complete(n)), n - 1);
    EXPECT_EQ(vertex_connectivity(path(n)), 1);
    EXPECT_EQ(edge_connectivity(path(n)), 1);
    EXPECT_EQ(vertex_connectivity(star(n)), 1);
    if (n >= 3) {
      EXPECT_EQ(vertex_connectivity(cycle(n)), 2);
      EXPECT_EQ(edge_connectivity(cycle(n)), 2);
    }
  }
  for (int a = 1; a <= 5; ++a)
    for (int b = a; b <= 6; ++b) {
      EXPECT_EQ(vertex_connectivity(complete_bipartite(a, b)), a) << a << "," << b;
      EXPECT_EQ(edge_connectivity(complete_bipartite(a, b)), a) << a << "," << b;
    }
  for (int n = 5; n <= 14; ++n)  // Harary graphs H_{2k,n}
    for (int k = 1; 2 * k + 1 < n; ++k) {
      EXPECT_EQ(vertex_connectivity(circulant(n, k)), 2 * k) << n << "," << k;
      EXPECT_EQ(edge_connectivity(circulant(n, k)), 2 * k) << n << "," << k;
    }
  EXPECT_EQ(vertex_connectivity(Graph{4, {{0, 1}, {2, 3}}}), 0);
  EXPECT_EQ(vertex_connectivity(Graph{1, {}}), 0);
  EXPECT_EQ(edge_connectivity(Graph{3, {{0, 1}}}), 0);
}

TEST(Connectivity, LocalConnectivity) {
  const Graph g = circulant(10, 2);
  EXPECT_EQ(local_vertex_connectivity(g, 0, 5), 4);
  EXPECT_THROW(local_vertex_connectivity(g, 0, 1), std::invalid_argument);
  EXPECT_THROW(local_vertex_connectivity(g, 3, 3), std::invalid_argument);
}

TEST(Connectivity, MatchesBruteForceOnCorpus) {
  const auto corpus = testing::small_corpus();
  ASSERT_GE(corpus.size(), 200u);
  for (const auto& g : corpus) {
    const int kappa = vertex_connectivity(g);
    EXPECT_EQ(kappa, testing::brute_kappa(g))
        << g.nodes << " nodes, " << g.edges.size() << " edges";
    EXPECT_EQ(edge_connectivity(g), testing::brute_edge_connectivity(g));
    EXPECT_EQ(is_connected(g), testing::brute_kappa(g) > 0 || g.nodes <= 1);
    EXPECT_LE(kappa, edge_connectivity(g));
    EXPECT_LE(edge_connectivity(g), min_degree(g));
    const double l2 = algebraic_connectivity(g);
    if (!is_complete(g)) {
      EXPECT_LE(l2, kappa + 1e-9);  // Fiedler 1973
    }
  }
}

TEST(Metrics, PublicReferenceGraphs) {
  const auto doc = testing::public_graphs();
  ASSERT_EQ(doc["graphs"].size(), 4u);
  for (const auto& ref : doc["graphs"]) {
    const Graph g = testing::graph_from_json_edges(ref["N"], ref["edges"]);
    SCOPED_TRACE(ref["id"].get<std::string>());
    EXPECT_EQ(static_cast<int>(g.edges.size()), ref["M"].get<int>());
    const Metrics m = graph_metrics(g);
    EXPECT_NEAR(*m.lambda2, ref["lambda2"].get<double>(), 1e-9);
    EXPECT_EQ(m.vertex_connectivity, ref["kappa"].get<int>());
    EXPECT_EQ(m.edge_connectivity, ref["edge_connectivity"].get<int>());
    EXPECT_EQ(m.min_degree, ref["min_degree"].get<int>());
    EXPECT_EQ(m.connected, ref["connected"].get<bool>());
    ASSERT_TRUE(m.robustness.exact);
    EXPECT_EQ(*m.robustness.value, ref["r"].get<int>());
    EXPECT_TRUE(graph_bounds_hold(m, is_complete(g)));
  }
}

TEST(Graph, RemoveVerticesAndOverlay) {
  std::vector<int> kept;
  const Graph h = remove_vertices(cycle(6), {0, 3}, &kept);
  EXPECT_EQ(h.nodes, 4);
  EXPECT_EQ(kept, (std::vector<int>{1, 2, 4, 5}));
  EXPECT_EQ(h.edges, (core::EdgeList{{0, 1}, {2, 3}}));
  const Graph u = overlay({path(4), Graph{4, {{0, 3}}}});
  EXPECT_EQ(u.edges, cycle(4).edges);
  EXPECT_TRUE(is_simple(u));
  EXPECT_FALSE(is_simple(Graph{3, {{1, 2}, {0, 1}}}));  // not sorted
  EXPECT_FALSE(is_simple(Graph{3, {{1, 1}}}));
  EXPECT_THROW(make_graph(3, {{0, 3}}), std::invalid_argument);
}

}  // namespace
}  // namespace rescue::graph
