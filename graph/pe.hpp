#pragma once
// (mu, T)-PE connectivity of a switching signal (paper Section III,
// def:comm_capability; eq. PE_cond_alt_edge; thm:robustness-to-disconection).
//
// The signal is piecewise constant: pieces [start, end) with their edge sets, not
// overlapping, inside [0, horizon); time not covered by a piece has no edges. All
// times are rounded to whole nanoseconds (as the simulator keeps time), so window
// integrals are exact integer sums: the weight of an edge over the window
// [t, t+T) is (nanoseconds present) / (T in nanoseconds).
//
// mu(t) = lambda2((1/T) int_t^{t+T} L_sigma) is concave between the instants where t
// or t+T crosses a piece boundary (lambda2 of an affine matrix family is a minimum
// of affine functions), so inf over t in [0, horizon - T] is attained at one of
// those candidate instants (plus 0 and horizon - T): it is computed there exactly,
// not on a grid. The time-average weight of each edge is piecewise linear in t with
// the same breakpoints, so its minimum over windows is also taken there.
#include <optional>
#include <utility>
#include <vector>

#include "core/graph_types.hpp"
#include "graph/graph.hpp"
#include "graph/metrics.hpp"

namespace rescue::graph {

struct Piece {
  double start = 0, end = 0;  // [start, end), seconds
  core::EdgeList edges;       // the graph active on the piece
};

// A switching signal checked once: ns times, pieces sorted, edges interned.
// Throws std::invalid_argument for window <= 0, window > horizon, a piece outside
// [0, horizon), end <= start, overlapping pieces, or a bad edge.
class SwitchingSignal {
 public:
  SwitchingSignal(int nodes, std::vector<Piece> pieces, double horizon);

  int nodes() const { return nodes_; }
  long long horizon_ns() const { return horizon_; }
  const core::EdgeList& edges() const { return edges_; }  // every edge ever present

  // Nanoseconds each edge of edges() is present during [t, t + T), t and T in ns.
  std::vector<long long> presence(long long t, long long T) const;
  // The time-average graph over [t, t + T): edges() with weights presence / T.
  std::vector<double> window_weights(double t, double window) const;
  // (1/T) int_t^{t+T} L dtau, exactly (up to the final division).
  Eigen::MatrixXd integral_laplacian(double t, double window) const;
  // Window starts in [0, horizon - T] where t or t + T is a piece boundary, with
  // 0 and horizon - T; sorted, in ns.
  std::vector<long long> candidate_starts(double window) const;

 private:
  struct Span {
    long long start, end;
    std::vector<int> edges;  // indices into edges_
  };
  int nodes_;
  long long horizon_;
  core::EdgeList edges_;
  std::vector<Span> spans_;  // sorted by start
};

long long to_ns(double seconds);
double to_seconds(long long ns);

struct MuResult {
  double mu = 0;       // inf_t mu(t)
  double argmin = 0;   // a window start attaining it
  int candidates = 0;  // instants evaluated
};

// inf over t in [0, horizon - window] of mu(t); `removed` vertices are deleted
// first (the induced signal on the others, for mu_bar).
MuResult pe_mu(const SwitchingSignal& s, double window, const std::vector<int>& removed = {});

// mu(t) at each grid instant (each in [0, horizon - window]).
std::vector<std::pair<double, double>> mu_on_grid(const SwitchingSignal& s, double window,
                                                  const std::vector<double>& grid);

struct PeEdge {
  core::Edge edge;
  double min_weight;  // min over windows of the edge's time-average weight
};

// E_T^mu(delta): edges whose time-average weight over every window is >= delta,
// with each one's minimum weight. Precondition 0 < delta <= 1.
std::vector<PeEdge> pe_edge_set(const SwitchingSignal& s, double window, double delta);

struct PeReport {
  double window = 0, delta = 0, horizon = 0;
  MuResult mu;                                  // mu and its minimising window start
  std::vector<std::pair<double, double>> mu_t;  // [t, mu(t)] on the caller's grid
  std::vector<PeEdge> pe_edges;                 // E_T^mu(delta)
  Graph pe_graph;                               // (V, E_T^mu(delta)), unweighted
  Metrics pe_metrics;                           // of pe_graph (lambda2 of the UNWEIGHTED graph)
  bool pe_graph_bounds_hold = false;            // prop:graph_bounds on pe_graph
  std::vector<int> adversaries;                 // A, ascending
  std::vector<int> induced_ids;                 // old id of each vertex of the induced graph
  Graph induced_graph;                          // pe_graph minus A, renumbered
  Metrics induced_metrics;
  MuResult mu_bar;                         // inf_t mu(t) of the signal with A removed
  bool disconnection_bound_holds = false;  // mu <= mu_bar + |A| (+1e-9)
};

// What `rescue graph pe` reports. Preconditions: 0 < window <= horizon,
// 0 < delta <= 1, adversaries distinct ids in [0, nodes), grid instants in
// [0, horizon - window]; throws std::invalid_argument otherwise.
// metrics: options for both graphs' metrics (r-robustness time limit).
PeReport pe_analysis(int nodes, const std::vector<Piece>& pieces, double horizon, double window,
                     double delta, const std::vector<int>& adversaries,
                     const std::vector<double>& grid, const MetricsOptions& metrics = {});

}  // namespace rescue::graph
