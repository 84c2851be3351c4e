#include "graph/pe.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "graph/spectral.hpp"

namespace rescue::graph {
namespace {

void require(bool ok, const char* what) {
  if (!ok) throw std::invalid_argument(what);
}

}  // namespace

long long to_ns(double seconds) {
  require(std::isfinite(seconds) && std::fabs(seconds) < 9e9, "time not finite or too large");
  return std::llround(seconds * 1e9);
}
double to_seconds(long long ns) {
  return static_cast<double>(ns) * 1e-9;
}

SwitchingSignal::SwitchingSignal(int nodes, std::vector<Piece> pieces, double horizon)
    : nodes_(nodes), horizon_(to_ns(horizon)) {
  require(nodes >= 0, "SwitchingSignal: nodes must be >= 0");
  require(horizon_ > 0, "SwitchingSignal: horizon must be > 0");
  for (auto& p : pieces) {
    for (const auto& e : p.edges)
      require(e.i >= 0 && e.j < nodes && e.i != e.j, "SwitchingSignal: bad edge in a piece");
    core::normalize(p.edges);
    edges_.insert(edges_.end(), p.edges.begin(), p.edges.end());
  }
  core::normalize(edges_);
  for (const auto& p : pieces) {
    Span s{to_ns(p.start), to_ns(p.end), {}};
    require(s.start >= 0 && s.end <= horizon_, "SwitchingSignal: piece outside [0, horizon)");
    require(s.start < s.end, "SwitchingSignal: piece with end <= start");
    for (const auto& e : p.edges)
      s.edges.push_back(
          static_cast<int>(std::lower_bound(edges_.begin(), edges_.end(), e) - edges_.begin()));
    spans_.push_back(std::move(s));
  }
  std::sort(spans_.begin(), spans_.end(),
            [](const Span& a, const Span& b) { return a.start < b.start; });
  for (std::size_t k = 1; k < spans_.size(); ++k)
    require(spans_[k - 1].end <= spans_[k].start, "SwitchingSignal: overlapping pieces");
}

std::vector<long long> SwitchingSignal::presence(long long t, long long T) const {
  std::vector<long long> p(edges_.size(), 0);
  const long long a = t, b = t + T;
  // First span that ends after a.
  auto it =
      std::partition_point(spans_.begin(), spans_.end(), [&](const Span& s) { return s.end <= a; });
  for (; it != spans_.end() && it->start < b; ++it) {
    const long long overlap = std::min(b, it->end) - std::max(a, it->start);
    if (overlap > 0)
      for (int k : it->edges) p[k] += overlap;
  }
  return p;
}

std::vector<double> SwitchingSignal::window_weights(double t, double window) const {
  const long long T = to_ns(window);
  require(T > 0, "window must be > 0");
  const auto p = presence(to_ns(t), T);
  std::vector<double> w(p.size());
  for (std::size_t k = 0; k < p.size(); ++k)
    w[k] = static_cast<double>(p[k]) / static_cast<double>(T);
  return w;
}

Eigen::MatrixXd SwitchingSignal::integral_laplacian(double t, double window) const {
  return laplacian(Graph{nodes_, edges_}, window_weights(t, window));
}

std::vector<long long> SwitchingSignal::candidate_starts(double window) const {
  const long long T = to_ns(window);
  require(T > 0 && T <= horizon_, "window must be in (0, horizon]");
  const long long last = horizon_ - T;
  std::vector<long long> c{0, last};
  for (const auto& s : spans_)
    for (long long b : {s.start, s.end})
      for (long long t : {b, b - T})
        if (t >= 0 && t <= last) c.push_back(t);
  std::sort(c.begin(), c.end());
  c.erase(std::unique(c.begin(), c.end()), c.end());
  return c;
}

namespace {

// lambda2 of the window-average Laplacian at start t (ns), vertices in `removed` deleted.
double mu_at(const SwitchingSignal& s, long long t, long long T, const std::vector<char>& gone) {
  const auto p = s.presence(t, T);
  std::vector<int> id(s.nodes(), -1);
  int n = 0;
  for (int v = 0; v < s.nodes(); ++v)
    if (!gone[v]) id[v] = n++;
  Eigen::MatrixXd L = Eigen::MatrixXd::Zero(n, n);
  for (std::size_t k = 0; k < p.size(); ++k) {
    const auto& e = s.edges()[k];
    if (p[k] == 0 || gone[e.i] || gone[e.j]) continue;
    const double w = static_cast<double>(p[k]) / static_cast<double>(T);
    const int i = id[e.i], j = id[e.j];
    L(i, j) -= w, L(j, i) -= w, L(i, i) += w, L(j, j) += w;
  }
  return algebraic_connectivity(L);
}

std::vector<char> removal_mask(int nodes, const std::vector<int>& removed) {
  std::vector<char> gone(nodes, 0);
  for (int v : removed) {
    require(v >= 0 && v < nodes, "vertex id out of range");
    require(!gone[v], "repeated vertex id");
    gone[v] = 1;
  }
  return gone;
}

}  // namespace

MuResult pe_mu(const SwitchingSignal& s, double window, const std::vector<int>& removed) {
  const auto gone = removal_mask(s.nodes(), removed);
  const long long T = to_ns(window);
  const auto cands = s.candidate_starts(window);
  MuResult res{std::numeric_limits<double>::infinity(), 0, static_cast<int>(cands.size())};
  for (long long t : cands) {
    const double mu = mu_at(s, t, T, gone);
    if (mu < res.mu) res.mu = mu, res.argmin = to_seconds(t);
  }
  return res;
}

std::vector<std::pair<double, double>> mu_on_grid(const SwitchingSignal& s, double window,
                                                  const std::vector<double>& grid) {
  const long long T = to_ns(window);
  require(T > 0 && T <= s.horizon_ns(), "window must be in (0, horizon]");
  const std::vector<char> none(s.nodes(), 0);
  std::vector<std::pair<double, double>> out;
  for (double t : grid) {
    const long long tn = to_ns(t);
    require(tn >= 0 && tn + T <= s.horizon_ns(), "grid instant outside [0, horizon - window]");
    out.emplace_back(t, mu_at(s, tn, T, none));
  }
  return out;
}

std::vector<PeEdge> pe_edge_set(const SwitchingSignal& s, double window, double delta) {
  require(delta > 0 && delta <= 1, "delta must be in (0, 1]");
  const long long T = to_ns(window);
  std::vector<long long> low(s.edges().size(), std::numeric_limits<long long>::max());
  for (long long t : s.candidate_starts(window)) {
    const auto p = s.presence(t, T);
    for (std::size_t k = 0; k < p.size(); ++k) low[k] = std::min(low[k], p[k]);
  }
  std::vector<PeEdge> out;
  for (std::size_t k = 0; k < low.size(); ++k) {
    const double w = static_cast<double>(low[k]) / static_cast<double>(T);
    if (w >= delta) out.push_back({s.edges()[k], w});
  }
  return out;
}

PeReport pe_analysis(int nodes, const std::vector<Piece>& pieces, double horizon, double window,
                     double delta, const std::vector<int>& adversaries,
                     const std::vector<double>& grid, const MetricsOptions& metrics) {
  const SwitchingSignal s(nodes, pieces, horizon);
  PeReport r;
  r.window = window, r.delta = delta, r.horizon = horizon;
  r.mu = pe_mu(s, window);
  r.mu_t = mu_on_grid(s, window, grid);
  r.pe_edges = pe_edge_set(s, window, delta);
  r.pe_graph.nodes = nodes;
  for (const auto& e : r.pe_edges) r.pe_graph.edges.push_back(e.edge);
  r.pe_metrics = graph_metrics(r.pe_graph, metrics);
  r.pe_graph_bounds_hold = graph_bounds_hold(r.pe_metrics, is_complete(r.pe_graph));
  r.adversaries = adversaries;
  std::sort(r.adversaries.begin(), r.adversaries.end());
  r.mu_bar = pe_mu(s, window, r.adversaries);
  r.induced_graph = remove_vertices(r.pe_graph, r.adversaries, &r.induced_ids);
  r.induced_metrics = graph_metrics(r.induced_graph, metrics);
  r.disconnection_bound_holds =
      r.mu.mu <= r.mu_bar.mu + static_cast<double>(r.adversaries.size()) + 1e-9;
  return r;
}

}  // namespace rescue::graph
