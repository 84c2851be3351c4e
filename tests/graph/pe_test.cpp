// PE connectivity: exact window integrals against an independent dense computation.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>

#include "core/linalg.hpp"

#include "graph/pe.hpp"
#include "graph/spectral.hpp"
#include "tests/graph/test_util.hpp"

namespace rescue::graph {
namespace {

core::EdgeList edges_of(const std::string& id) {
  const auto doc = testing::public_graphs();
  for (const auto& ref : doc["graphs"])
    if (ref["id"] == id) return testing::graph_from_json_edges(ref["N"], ref["edges"]).edges;
  ADD_FAILURE() << "no graph " << id;
  return {};
}

// Example 1: modes 1 and 2 alternate with 0.5 s dwell over [0, horizon); DoS
// windows (no links) cut pieces short.
std::vector<Piece> example1(double horizon, const std::vector<std::pair<double, double>>& dos) {
  const core::EdgeList m[2] = {edges_of("rescue_exp1_mode1"), edges_of("rescue_exp1_mode2")};
  std::vector<Piece> pieces;
  for (int k = 0; 0.5 * k < horizon - 1e-12; ++k) {
    double a = 0.5 * k;
    const double b = 0.5 * (k + 1);
    for (const auto& [d0, d1] : dos) {
      if (d0 >= b || d1 <= a) continue;
      if (d0 > a) pieces.push_back({a, d0, m[k % 2]});
      a = std::max(a, d1);
    }
    if (a < b) pieces.push_back({a, b, m[k % 2]});
  }
  return pieces;
}

// The independent truth: midpoint Riemann sum of L(tau) over [t, t + T), L looked
// up from the pieces at each sample, on a step that divides every boundary.
Eigen::MatrixXd riemann_laplacian(int n, const std::vector<Piece>& pieces, double t, double T,
                                  const std::vector<char>& gone, int steps) {
  Eigen::MatrixXd L = Eigen::MatrixXd::Zero(n, n);
  const double h = T / steps;
  for (int k = 0; k < steps; ++k) {
    const double tau = t + (k + 0.5) * h;
    for (const auto& p : pieces) {
      if (tau < p.start || tau >= p.end) continue;
      for (const auto& e : p.edges) {
        if (gone[e.i] || gone[e.j]) continue;
        L(e.i, e.j) -= h / T, L(e.j, e.i) -= h / T, L(e.i, e.i) += h / T, L(e.j, e.j) += h / T;
      }
    }
  }
  return L;
}

double dense_lambda2(Eigen::MatrixXd L, const std::vector<char>& gone) {
  std::vector<int> keep;
  for (int v = 0; v < L.rows(); ++v)
    if (!gone[v]) keep.push_back(v);
  Eigen::MatrixXd S(keep.size(), keep.size());
  for (std::size_t a = 0; a < keep.size(); ++a)
    for (std::size_t b = 0; b < keep.size(); ++b) S(a, b) = L(keep[a], keep[b]);
  return rescue::core::symmetric_eigen(S, /*vectors=*/true).values(1);
}

TEST(Pe, Example1IntegralLaplacianIsHalfTheOverlay) {
  const auto pieces = example1(10.0, {});
  const SwitchingSignal s(8, pieces, 10.0);
  const Graph overlay{8, edges_of("rescue_exp1_overlay")};
  const Eigen::MatrixXd half = laplacian(overlay) / 2;
  for (double t = 0; t <= 9.0; t += 0.0137) EXPECT_EQ(s.integral_laplacian(t, 1.0), half) << t;
  for (long long t : s.candidate_starts(1.0))
    EXPECT_EQ(s.integral_laplacian(to_seconds(t), 1.0), half);
  const auto mu = pe_mu(s, 1.0);
  EXPECT_DOUBLE_EQ(mu.mu, algebraic_connectivity(overlay) / 2);
  const auto pe = pe_edge_set(s, 1.0, 0.5);
  EXPECT_EQ(pe.size(), 18u);
  for (const auto& e : pe) EXPECT_EQ(e.min_weight, 0.5);
  EXPECT_TRUE(pe_edge_set(s, 1.0, 0.51).empty());
}

TEST(Pe, MuMatchesDenseComputationWithDos) {
  const std::vector<std::pair<double, double>> dos{{2.1, 2.4}, {5.0, 5.3}, {5.4, 5.6}};
  const auto pieces = example1(10.0, dos);
  const SwitchingSignal s(8, pieces, 10.0);
  const double T = 1.0;
  const std::vector<char> none(8, 0), adv{0, 0, 0, 0, 1, 1, 0, 0};
  // Dense: every t on a 0.01 grid (all boundaries and boundaries - T lie on it).
  double dense_mu = 1e300, dense_mu_bar = 1e300;
  std::vector<double> grid;
  for (int k = 0; k <= 900; ++k) grid.push_back(k * 0.01);
  const auto on_grid = mu_on_grid(s, T, grid);
  const core::EdgeList overlay = edges_of("rescue_exp1_overlay");
  std::vector<double> dense_min_weight(overlay.size(), 1e300);
  for (std::size_t k = 0; k < grid.size(); ++k) {
    const Eigen::MatrixXd L = riemann_laplacian(8, pieces, grid[k], T, none, 1000);
    const double mu_t = dense_lambda2(L, none);
    EXPECT_NEAR(on_grid[k].second, mu_t, 1e-9) << grid[k];
    dense_mu = std::min(dense_mu, mu_t);
    dense_mu_bar = std::min(
        dense_mu_bar, dense_lambda2(riemann_laplacian(8, pieces, grid[k], T, adv, 1000), adv));
    for (std::size_t e = 0; e < overlay.size(); ++e)
      dense_min_weight[e] = std::min(dense_min_weight[e], -L(overlay[e].i, overlay[e].j));
  }
  const auto mu = pe_mu(s, T);
  EXPECT_NEAR(mu.mu, dense_mu, 1e-9);
  EXPECT_LT(mu.mu, algebraic_connectivity(Graph{8, overlay}) / 2 - 0.05);  // DoS matters
  EXPECT_GT(mu.candidates, 10);
  const auto report = pe_analysis(8, pieces, 10.0, T, 0.15, {4, 5}, {0.0, 4.5});
  EXPECT_NEAR(report.mu_bar.mu, dense_mu_bar, 1e-9);
  EXPECT_TRUE(report.disconnection_bound_holds);
  EXPECT_LE(report.mu.mu, report.mu_bar.mu + 2 + 1e-12);
  // PE edges: min over windows of the time-average weight, against the dense minimum.
  std::size_t expected_pe = 0;
  for (std::size_t e = 0; e < overlay.size(); ++e)
    expected_pe += dense_min_weight[e] >= 0.15 - 1e-9;
  EXPECT_EQ(report.pe_edges.size(), expected_pe);
  for (const auto& pe : report.pe_edges) {
    const auto at = std::find(overlay.begin(), overlay.end(), pe.edge) - overlay.begin();
    EXPECT_NEAR(pe.min_weight, dense_min_weight[at], 1e-9);
  }
  EXPECT_GT(expected_pe, 0u);
  EXPECT_LT(expected_pe, overlay.size());
  // Metrics of the unweighted PE graph, its induced graph without A.
  EXPECT_EQ(report.pe_metrics.nodes, 8);
  EXPECT_EQ(report.pe_metrics.edges, static_cast<long long>(expected_pe));
  EXPECT_NEAR(*report.pe_metrics.lambda2, algebraic_connectivity(report.pe_graph), 1e-12);
  EXPECT_TRUE(report.pe_graph_bounds_hold);
  EXPECT_EQ(report.induced_graph.nodes, 6);
  EXPECT_EQ(report.induced_ids, (std::vector<int>{0, 1, 2, 3, 6, 7}));
  ASSERT_EQ(report.mu_t.size(), 2u);
  EXPECT_NEAR(report.mu_t[1].second, on_grid[450].second, 1e-12);
}

TEST(Pe, SingleEdgeByHand) {
  // Edge (0, 1) present on [0, 0.3) of [0, 1); window 0.5: weight(t) = (0.3 - t)/0.5
  // for t <= 0.3, then 0; mu(t) = 2 weight(t); the infimum 0 is first reached at 0.3.
  const SwitchingSignal s(2, {{0.0, 0.3, {{0, 1}}}}, 1.0);
  EXPECT_DOUBLE_EQ(s.window_weights(0.1, 0.5)[0], 0.4);
  const auto mu = pe_mu(s, 0.5);
  EXPECT_NEAR(mu.mu, 0.0, 1e-15);
  EXPECT_NEAR(mu.argmin, 0.3, 1e-12);
  EXPECT_NEAR(mu_on_grid(s, 0.5, {0.0})[0].second, 2 * 0.6, 1e-12);
  EXPECT_TRUE(pe_edge_set(s, 0.5, 0.1).empty());
}

TEST(Pe, RejectsBadSignals) {
  EXPECT_THROW(SwitchingSignal(3, {{0.0, 0.5, {{0, 1}}}, {0.4, 1.0, {}}}, 1.0),
               std::invalid_argument);
  EXPECT_THROW(SwitchingSignal(3, {{0.5, 0.5, {}}}, 1.0), std::invalid_argument);
  EXPECT_THROW(SwitchingSignal(3, {{0.0, 1.5, {}}}, 1.0), std::invalid_argument);
  EXPECT_THROW(SwitchingSignal(3, {{0.0, 1.0, {{0, 3}}}}, 1.0), std::invalid_argument);
  const SwitchingSignal s(3, {{0.0, 1.0, {{0, 1}}}}, 1.0);
  EXPECT_THROW(pe_mu(s, 1.5), std::invalid_argument);
  EXPECT_THROW(pe_edge_set(s, 0.5, 0.0), std::invalid_argument);
  EXPECT_THROW(mu_on_grid(s, 0.5, {0.7}), std::invalid_argument);
  EXPECT_THROW(pe_analysis(3, {}, 1.0, 0.5, 0.5, {3}, {}), std::invalid_argument);
}

}  // namespace
}  // namespace rescue::graph
