// Exact r-robustness against brute force by the definition, closed forms, bounds.
#include <gtest/gtest.h>

#include <cmath>

#include "graph/connectivity.hpp"
#include "graph/generators.hpp"
#include "graph/robustness.hpp"
#include "graph/spectral.hpp"
#include "tests/graph/test_util.hpp"

namespace rescue::graph {
namespace {

// The witness must be a valid pair attaining the reported value.
void expect_valid_witness(const Graph& g, const Robustness& r) {
  const auto& w = r.witness;
  ASSERT_FALSE(w.S1.empty());
  ASSERT_FALSE(w.S2.empty());
  std::vector<int> seen(g.nodes, 0);
  for (int v : w.S1) ++seen.at(v);
  for (int v : w.S2) ++seen.at(v);
  for (int c : seen) EXPECT_LE(c, 1) << "S1 and S2 overlap";
  EXPECT_EQ(std::max(reach(g, w.S1), reach(g, w.S2)), r.witness_value);
  EXPECT_GE(r.witness_value, r.upper);
}

int exact_r(const Graph& g) {
  const auto r = r_robustness(g);
  EXPECT_TRUE(r.exact);
  EXPECT_EQ(r.lower, r.upper);
  if (g.nodes >= 2) expect_valid_witness(g, r);
  return r.value.value_or(-1);
}

TEST(Robustness, Reach) {
  const Graph g = star(5);
  EXPECT_EQ(reach(g, {0}), 4);
  EXPECT_EQ(reach(g, {1, 2}), 1);
  EXPECT_EQ(reach(g, {0, 1, 2, 3, 4}), 0);
  EXPECT_EQ(reach(g, {}), 0);
}

TEST(Robustness, CompleteGraphsAreHalfRobust) {
  for (int n = 2; n <= 16; ++n) EXPECT_EQ(exact_r(complete(n)), (n + 1) / 2) << n;
}

// Cycles: a single vertex has reach 2, any proper arc of >= 2 vertices reach 1, so
// two disjoint arcs (n >= 4) give r = 1; C_3 = K_3 gives 2. Paths and stars: a
// leaf against the rest gives 1, and they are connected.
TEST(Robustness, CyclesPathsStars) {
  EXPECT_EQ(exact_r(cycle(3)), 2);
  for (int n = 4; n <= 10; ++n) {
    EXPECT_EQ(testing::brute_r(cycle(n)), 1);
    EXPECT_EQ(exact_r(cycle(n)), 1);
  }
  for (int n = 2; n <= 10; ++n) {
    EXPECT_EQ(exact_r(path(n)), 1);
    EXPECT_EQ(exact_r(star(n)), 1);
    EXPECT_EQ(testing::brute_r(path(n)), 1);
  }
  EXPECT_EQ(exact_r(cycle(40)), 1);
  EXPECT_EQ(exact_r(path(300)), 1);
}

// K_{a,b}, a <= b: one vertex of the b side against the rest gives a; splitting
// both sides gives max(ceil(a/2), ceil(b/2)); so r <= min(a, ceil(b/2)) -- and
// brute force says this is exact.
TEST(Robustness, CompleteBipartite) {
  for (int a = 1; a <= 5; ++a)
    for (int b = a; a + b <= 11; ++b) {
      const Graph g = complete_bipartite(a, b);
      const int expected = std::min(a, (b + 1) / 2);
      EXPECT_EQ(testing::brute_r(g), expected) << a << "," << b;
      EXPECT_EQ(exact_r(g), expected) << a << "," << b;
    }
}

TEST(Robustness, CirculantsMatchBruteForce) {
  for (int n = 3; n <= 13; ++n)
    for (int k = 1; 2 * k < n; ++k)
      EXPECT_EQ(exact_r(circulant(n, k)), testing::brute_r(circulant(n, k)));
}

TEST(Robustness, CorpusMatchesBruteForceAndBounds) {
  const auto corpus = testing::small_corpus();
  ASSERT_GE(corpus.size(), 200u);
  int nontrivial = 0;
  for (const auto& g : corpus) {
    SCOPED_TRACE(::testing::Message() << g.nodes << " nodes, " << g.edges.size() << " edges");
    const int r = exact_r(g);
    EXPECT_EQ(r, testing::brute_r(g));
    const int kappa = vertex_connectivity(g);
    const double l2 = algebraic_connectivity(g);
    EXPECT_LE(static_cast<int>(std::ceil(l2 / 2 - 1e-9)), r);
    EXPECT_LE(r, kappa);
    EXPECT_LE(r, min_degree(g));
    EXPECT_LE(r, (g.nodes + 1) / 2);
    EXPECT_EQ(is_r_robust(g, r), true);
    EXPECT_EQ(is_r_robust(g, r + 1), false);
    nontrivial += r >= 2;
  }
  EXPECT_GT(nontrivial, 50);  // the corpus is not all trees
}

// The two search engines (counting, bit sets) must give the same decisions; the
// bit-set one has word-count variants for N <= 64, 128, 256.
TEST(Robustness, EnginesAgree) {
  auto r_with = [](const Graph& g, SearchEngine e) {
    RobustnessOptions o;
    o.engine = e;
    const auto r = r_robustness(g, o);
    EXPECT_TRUE(r.exact);
    return r.value.value_or(-1);
  };
  for (const auto& g : testing::small_corpus()) {
    const int r = r_with(g, SearchEngine::counting);
    EXPECT_EQ(r, testing::brute_r(g));
    EXPECT_EQ(r, r_with(g, SearchEngine::bitset));
  }
  std::vector<Graph> mid = {random_regular(70, 4, 1),  random_geometric(120, 0.16, 2),
                            erdos_renyi(150, 0.05, 3), preferential_attachment_robust(200, 3, 4),
                            circulant(90, 3),          erdos_renyi(24, 0.5, 5)};
  for (const auto& g : mid)
    EXPECT_EQ(r_with(g, SearchEngine::counting), r_with(g, SearchEngine::bitset)) << g.nodes;
}

TEST(Robustness, LeBlancFig6) {
  const Graph g = leblanc2013_fig6();
  EXPECT_EQ(exact_r(g), 2);
  EXPECT_EQ(testing::brute_r(g), 2);
}

TEST(Robustness, Example2GraphIsTwoRobust) {
  const auto doc = nlohmann::json::parse(
      std::ifstream(testing::source_path("tests/data/reference/example2_adj84.json")));
  const Graph g = testing::graph_from_json_edges(doc["nodes"], doc["edges"]);
  ASSERT_EQ(g.nodes, 84);
  ASSERT_EQ(g.edges.size(), 232u);
  EXPECT_EQ(exact_r(g), 2);
}

TEST(Robustness, PreferentialAttachmentIsRRobust) {
  for (int r = 1; r <= 4; ++r)
    for (std::uint64_t seed = 1; seed <= 3; ++seed) {
      const Graph g = preferential_attachment_robust(14, r, seed);
      EXPECT_GE(testing::brute_r(g), r) << r << " seed " << seed;
      EXPECT_TRUE(is_r_robust(g, r));
    }
}

TEST(Robustness, TinyAndDisconnected) {
  EXPECT_EQ(exact_r(Graph{0, {}}), 0);
  EXPECT_EQ(exact_r(Graph{1, {}}), 0);
  EXPECT_EQ(exact_r(Graph{2, {}}), 0);
  EXPECT_EQ(exact_r(Graph{6, {{0, 1}, {1, 2}, {3, 4}, {4, 5}}}), 0);
}

TEST(Robustness, TimeLimitGivesCertifiedBounds) {
  const Graph g = erdos_renyi(64, 0.5, 4);  // far from settled in 0.05 s
  RobustnessOptions options;
  options.time_limit = 0.05;
  const auto r = r_robustness(g, options);
  ASSERT_FALSE(r.exact);
  EXPECT_FALSE(r.value.has_value());
  EXPECT_LE(r.lower, r.upper);
  EXPECT_LE(r.upper, vertex_connectivity(g));
  EXPECT_GE(r.lower, static_cast<int>(std::ceil(algebraic_connectivity(g) / 2 - 1e-9)));
  expect_valid_witness(g, r);
}

}  // namespace
}  // namespace rescue::graph
