#include "graph/robustness.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numeric>

#include "core/linalg.hpp"
#include "graph/connectivity.hpp"
#include "graph/robustness_search.hpp"
#include "graph/spectral.hpp"

namespace rescue::graph {

int reach(const Graph& g, const std::vector<int>& S) {
  std::vector<char> in(g.nodes, 0);
  for (int v : S) in[v] = 1;
  std::vector<int> outside(g.nodes, 0);
  for (const auto& e : g.edges) {
    if (in[e.i] && !in[e.j]) ++outside[e.i];
    if (in[e.j] && !in[e.i]) ++outside[e.j];
  }
  int best = 0;
  for (int v : S) best = std::max(best, outside[v]);
  return best;
}

namespace {

// Dense eigenvectors for the Fiedler sweep (and lambda2 when not given) only up to
// this size: above it they cost more than the search they are meant to shorten.
constexpr int kMaxSweepNodes = 400;

int pair_value(const Graph& g, const WitnessPair& w) {
  return std::max(reach(g, w.S1), reach(g, w.S2));
}

// Heuristic witnesses (each a valid pair, so each value is an upper bound on r):
// a minimum-degree vertex against the rest, and the best sweep cut of the order
// given by the Fiedler vector (prefix against suffix).
WitnessPair best_heuristic_pair(const Graph& g, int* value) {
  const auto deg = degrees(g);
  const int v = static_cast<int>(std::min_element(deg.begin(), deg.end()) - deg.begin());
  WitnessPair best{{v}, {}};
  for (int u = 0; u < g.nodes; ++u)
    if (u != v) best.S2.push_back(u);
  *value = pair_value(g, best);
  if (g.nodes > kMaxSweepNodes) return best;  // dense eigenvectors: O(N^3)
  const core::SymmetricEigen es = core::symmetric_eigen(laplacian(g), /*vectors=*/true);
  if (!es.ok) return best;
  const Eigen::VectorXd f = es.vectors.col(1);
  std::vector<int> order(g.nodes);
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return f(a) < f(b); });
  // Sweep: cross[i] = neighbours of i on the other side of the cut.
  const auto adj = neighbours(g);
  std::vector<int> side(g.nodes, 1), cross(g.nodes, 0);
  int best_k = -1;
  for (int k = 0; k + 1 < g.nodes; ++k) {
    const int u = order[k];
    side[u] = 0;
    for (int w : adj[u]) {
      if (side[w] == 0 && w != u) --cross[w];
      if (side[w] == 1) ++cross[w], ++cross[u];
    }
    int r[2] = {0, 0};
    for (int i = 0; i < g.nodes; ++i) r[side[i]] = std::max(r[side[i]], cross[i]);
    if (std::max(r[0], r[1]) < *value) *value = std::max(r[0], r[1]), best_k = k;
  }
  if (best_k >= 0) {
    best = {{order.begin(), order.begin() + best_k + 1}, {order.begin() + best_k + 1, order.end()}};
    std::sort(best.S1.begin(), best.S1.end());
    std::sort(best.S2.begin(), best.S2.end());
  }
  return best;
}

WitnessPair sorted(WitnessPair w) {
  std::sort(w.S1.begin(), w.S1.end());
  std::sort(w.S2.begin(), w.S2.end());
  return w;
}

}  // namespace

Robustness r_robustness(const Graph& g, const RobustnessOptions& options) {
  Robustness res;
  if (g.nodes < 2) {
    res.exact = true;
    res.value = 0;
    return res;
  }
  using Clock = std::chrono::steady_clock;
  std::optional<Clock::time_point> deadline;
  if (options.time_limit > 0)
    deadline = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                  std::chrono::duration<double>(options.time_limit));
  // Lower bounds: r >= 1 iff connected; r >= ceil(lambda2 / 2) (the 1e-9 absorbs
  // rounding: a disconnected graph's lambda2 may come out as 1e-16).
  const bool connected = is_connected(g);
  if (!connected) {
    // Two unions of components: both have reach 0.
    std::vector<int> comp(g.nodes, -1), stack{0};
    const auto adj = neighbours(g);
    comp[0] = 0;
    while (!stack.empty()) {
      const int v = stack.back();
      stack.pop_back();
      for (int w : adj[v])
        if (comp[w] < 0) comp[w] = 0, stack.push_back(w);
    }
    for (int v = 0; v < g.nodes; ++v) (comp[v] == 0 ? res.witness.S1 : res.witness.S2).push_back(v);
    res.exact = true;
    res.value = 0;
    return res;
  }
  std::optional<double> l2 = options.lambda2;
  if (!l2 && g.nodes <= kMaxSweepNodes) l2 = algebraic_connectivity(g);
  res.lower = std::max(1, l2 ? static_cast<int>(std::ceil(*l2 / 2.0 - 1e-9)) : 1);
  res.witness = best_heuristic_pair(g, &res.witness_value);
  const int cap = std::min({options.kappa.value_or(g.nodes), min_degree(g), (g.nodes + 1) / 2});
  // From the best witness down: each pair found lowers it, the first failure
  // proves it. Under a time limit this gets two thirds of it; if that is not
  // enough, the rest goes to certifying levels bottom-up (low levels are cheap to
  // prove), so that a timeout still reports a useful lower bound.
  const auto top_down_end =
      deadline ? std::optional(Clock::now() + (*deadline - Clock::now()) * 2 / 3) : deadline;
  for (;;) {
    res.upper = std::min(res.witness_value, cap);
    if (res.witness_value <= res.lower) break;
    const int r = res.witness_value;
    const auto out = find_non_robust_pair(g, r, top_down_end, options.engine);
    res.search_nodes += out.nodes;
    if (out.status == SearchOutcome::Status::timed_out) break;
    if (out.status == SearchOutcome::Status::proved_robust) {
      res.lower = r;
      break;
    }
    res.witness = sorted(out.witness);
    res.witness_value = pair_value(g, res.witness);
  }
  while (res.lower < res.witness_value) {  // only after a timeout
    const auto out = find_non_robust_pair(g, res.lower + 1, deadline, options.engine);
    res.search_nodes += out.nodes;
    if (out.status == SearchOutcome::Status::timed_out) return res;
    if (out.status == SearchOutcome::Status::proved_robust) {
      ++res.lower;
      continue;
    }
    res.witness = sorted(out.witness);  // reaches <= lower, and r >= lower: r = lower
    res.witness_value = pair_value(g, res.witness);
  }
  res.exact = true;
  res.lower = res.upper = res.witness_value;
  res.value = res.witness_value;
  return res;
}

bool is_r_robust(const Graph& g, int r) {
  if (r <= 0 || g.nodes < 2) return true;
  return find_non_robust_pair(g, r, std::nullopt).status == SearchOutcome::Status::proved_robust;
}

}  // namespace rescue::graph
