#include "events/proximity.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <numeric>
#include <string>

#include "core/crossings.hpp"
#include "events/crossing_search.hpp"
#include "events/pair_crossings.hpp"

namespace rescue::events {
namespace {

// Where each agent is at the start of a step, and how far it can be from there during it.
struct Reach {
  std::vector<double> x;       // true position at the step's start
  std::vector<double> spread;  // bound on |x_i(s) - x_i(0)| over the step
};

Reach agent_reach(const Context& c, const core::LinearTaylor& taylor, double h, int axis = 0) {
  const int n = c.spec().agents();
  const double remainder = taylor.remainder(h);
  Reach r{std::vector<double>(n), std::vector<double>(n)};
  for (int i = 0; i < n; ++i) {
    const int p = c.layout().position(i);
    const double bound = remainder * taylor.scale(p);
    r.x[i] = taylor.coefficient(0, p) + c.spec().formation[c.spec().coordinate(i, axis)];
    double moved = 0, scale = std::abs(r.x[i]), hk = 1;
    for (int k = 1; k < taylor.order(); ++k) {
      hk *= h;
      const double term = std::abs(taylor.coefficient(k, p)) * hk;
      moved += term;
      scale += term;
    }
    r.spread[i] = moved + bound + core::kRoundingMargin * scale;
  }
  return r;
}

// The earliest link change found so far in a step and every pair changing then; only
// instants up to it can matter to the pairs still to be examined.
struct EarliestChange {
  std::optional<Time> first;
  core::EdgeList links;
  Time limit(Time at, Time steps) const { return first ? *first - at : steps; }
  void offer(Time when, const core::Edge& e) {
    if (first && when > *first) return;
    if (!first || when < *first) links.clear();
    first = when;
    links.push_back(e);
  }
  ProximityChange change() {
    core::normalize(links);
    return ProximityChange{*first, std::move(links)};
  }
};

// The largest scale of the positions in the balanced norm: the step's target is for it.
double widest_position_scale(const Context& c, const core::LogNormScaling& scaling) {
  double widest = 0;
  for (int i = 0; i < c.spec().agents(); ++i)
    widest = std::max(widest, scaling.d[c.layout().position(i)]);
  return widest;
}

}  // namespace

// In R^d a pair is linked while ||p_i - p_j||^2 < radius^2: the function the crossing
// search follows (first_change_in_space), so both agree on every instant.
core::EdgeList links_within_radius(const Context& c) {
  const int n = c.spec().agents(), dims = c.dimension();
  const double radius = c.spec().topology.radius;
  const auto& formation = c.spec().formation;
  core::EdgeList edges;
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j) {
      if (dims == 1) {
        if (std::abs(c.position(i) + formation[i] - c.position(j) - formation[j]) < radius)
          edges.emplace_back(i, j);
        continue;
      }
      double s = 0;
      for (int a = 0; a < dims; ++a) {
        const double x = c.position(j, a) + formation[c.spec().coordinate(j, a)] -
                         c.position(i, a) - formation[c.spec().coordinate(i, a)];
        s += x * x;
      }
      if (s < radius * radius) edges.emplace_back(i, j);
    }
  return edges;
}

namespace {

// Proximity's witness on one step: every pair whose distance can reach the radius within
// the step (by a bound on how far each agent can move), and the first instant at which one
// of them changes its link; on a line the signed difference against +-radius, in R^d the
// squared distance against radius^2. The earliest change and every pair changing then are
// kept for the caller.
class ProximityWitness final : public CrossingWitness {
 public:
  ProximityWitness(const Context& c, const core::LogNormScaling& scaling,
                   const core::EdgeList& just_changed)
      : c_(c),
        just_changed_(just_changed),
        radius_(c.spec().topology.radius),
        // Each agent's remainder is a quarter of the tolerance: a pair's is then half of it,
        // and an excursion deeper than twice a pair's error is found.
        tolerance_target_(c.spec().topology.crossing_tolerance * radius_ / 4),
        // The positions' remainders are scale(p) * remainder(h): the step's target is for
        // the largest of those scales.
        widest_scale_(widest_position_scale(c, scaling)),
        target_(tolerance_target_ / std::max(widest_scale_, 1e-300)),
        n_(c.spec().agents()),
        order_(n_),
        sorted_(n_),
        moved_(n_) {}

  double target(Time) const override { return target_; }
  std::string uncertifiable(Time at, double remainder, double) const override {
    char msg[320];
    std::snprintf(msg, sizeof msg,
                  "proximity crossings cannot be certified from t = %.9g s: over one nanosecond "
                  "the bound on the positions' Taylor remainder is %.3g, above %.3g (a quarter "
                  "of crossing_tolerance x radius); the dynamics are too fast or badly scaled "
                  "for the 1 ns grid",
                  to_seconds(at), remainder * widest_scale_, tolerance_target_);
    return msg;
  }
  std::optional<std::int64_t> first_zero(const std::vector<core::LinearTaylor>& axes, Time at,
                                         std::int64_t steps, double h) override {
    if (axes.size() == 1)
      on_the_line(axes[0], at, steps, h);
    else
      in_space(axes, at, steps, h);
    if (!earliest_.first) return std::nullopt;
    return *earliest_.first - at;
  }
  ProximityChange change() { return earliest_.change(); }

 private:
  void on_the_line(const core::LinearTaylor& taylor, Time at, std::int64_t steps, double h) {
    const core::EdgeList& base = c_.network().base();
    const Reach reach = agent_reach(c_, taylor, h);
    std::iota(order_.begin(), order_.end(), 0);
    std::sort(order_.begin(), order_.end(), [&](int a, int b) {
      return reach.x[a] != reach.x[b] ? reach.x[a] < reach.x[b] : a < b;
    });
    for (int a = 0; a < n_; ++a) sorted_[a] = reach.x[order_[a]];
    const double widest = n_ > 0 ? *std::max_element(reach.spread.begin(), reach.spread.end()) : 0;
    for (int a = 0; a < n_; ++a) {
      const int i = order_[a];
      const double slack = reach.spread[i] + widest;  // bounds the pair's spread
      const double nearest = reach.x[i] + radius_ - slack;
      int b = a + 1;
      if (radius_ > slack)
        b = std::max(
            b, static_cast<int>(std::lower_bound(sorted_.begin() + a + 1, sorted_.end(), nearest) -
                                sorted_.begin()));
      for (; b < n_ && sorted_[b] - reach.x[i] <= radius_ + slack; ++b) {
        const int j = order_[b];
        const double d0 = reach.x[j] - reach.x[i];
        const double spread = reach.spread[i] + reach.spread[j];
        if (std::abs(d0 - radius_) > spread && d0 + radius_ > spread) continue;  // stays put
        const core::Edge e(std::min(i, j), std::max(i, j));
        const bool up = std::binary_search(base.begin(), base.end(), e);
        const std::array<std::pair<int, double>, 2> weights{
            {{c_.layout().position(j), 1.0}, {c_.layout().position(i), -1.0}}};
        const core::TaylorModel d =
            taylor.model(weights, c_.spec().formation[j] - c_.spec().formation[i], h);
        // Only instants up to the earliest change found so far can matter.
        const auto hit =
            pair_change(d, d0, radius_, up, earliest_.limit(at, steps), just_changed(e));
        if (hit) earliest_.offer(at + *hit, e);
      }
    }
  }

  void in_space(const std::vector<core::LinearTaylor>& taylor, Time at, std::int64_t steps,
                double h) {
    const core::EdgeList& base = c_.network().base();
    const int dims = static_cast<int>(taylor.size());
    std::vector<Reach> reach;
    for (int a = 0; a < dims; ++a) reach.push_back(agent_reach(c_, taylor[a], h, a));
    for (int i = 0; i < n_; ++i) {  // a bound on ||p_i(s) - p_i(0)|| over the step
      double s = 0;
      for (int a = 0; a < dims; ++a) s += reach[a].spread[i] * reach[a].spread[i];
      moved_[i] = std::sqrt(s);
    }
    const Reach& x = reach[0];
    std::iota(order_.begin(), order_.end(), 0);
    std::sort(order_.begin(), order_.end(),
              [&](int a, int b) { return x.x[a] != x.x[b] ? x.x[a] < x.x[b] : a < b; });
    for (int a = 0; a < n_; ++a) sorted_[a] = x.x[order_[a]];
    const double widest = n_ > 0 ? *std::max_element(moved_.begin(), moved_.end()) : 0;
    const auto& formation = c_.spec().formation;
    for (int a = 0; a < n_; ++a) {
      const int i = order_[a];
      const double slack = moved_[i] + widest;  // bounds the pair's spread
      for (int b = a + 1; b < n_ && sorted_[b] - x.x[i] <= radius_ + slack; ++b) {
        const int j = order_[b];
        double d2 = 0;
        for (int q = 0; q < dims; ++q) {
          const double dq = reach[q].x[j] - reach[q].x[i];
          d2 += dq * dq;
        }
        if (std::abs(std::sqrt(d2) - radius_) > moved_[i] + moved_[j]) continue;  // stays put
        const core::Edge e(std::min(i, j), std::max(i, j));
        const bool up = std::binary_search(base.begin(), base.end(), e);
        const std::array<std::pair<int, double>, 2> weights{
            {{c_.layout().position(j), 1.0}, {c_.layout().position(i), -1.0}}};
        std::vector<core::TaylorModel> d;  // the coordinate differences over the step
        for (int q = 0; q < dims; ++q)
          d.push_back(taylor[q].model(
              weights,
              formation[c_.spec().coordinate(j, q)] - formation[c_.spec().coordinate(i, q)], h));
        const auto hit = pair_change_in_space(d, radius_, up, earliest_.limit(at, steps), 0, steps,
                                              just_changed(e));
        if (hit) earliest_.offer(at + *hit, e);
      }
    }
  }

  bool just_changed(const core::Edge& e) const {
    return std::binary_search(just_changed_.begin(), just_changed_.end(), e);
  }

  const Context& c_;
  const core::EdgeList& just_changed_;  // sorted
  double radius_, tolerance_target_, widest_scale_, target_;
  int n_;
  EarliestChange earliest_;
  std::vector<int> order_;
  std::vector<double> sorted_, moved_;
};

}  // namespace

namespace {

// M e_p == 0 exactly: every row's entries in the position columns sum to zero.
bool translation_invariant(const Context& c, const Eigen::SparseMatrix<double>& m) {
  Eigen::VectorXd e = Eigen::VectorXd::Zero(m.cols());
  for (int i = 0; i < c.spec().agents(); ++i) e[c.layout().position(i)] = 1.0;
  return (m * e).cwiseAbs().maxCoeff() == 0.0;
}

// The midpoint of the positions' range on one axis, where the team is farther from the
// origin than twice its extent (there following relative positions gains a factor of 4
// or more in precision), else 0 (an empty team too).
double far_centre(const Context& c, const Eigen::VectorXd& z) {
  double lo = 0, hi = 0;
  for (int i = 0; i < c.spec().agents(); ++i) {
    const double x = z[c.layout().position(i)];
    lo = i == 0 ? x : std::min(lo, x);
    hi = i == 0 ? x : std::max(hi, x);
  }
  const double mid = lo + (hi - lo) / 2;
  return std::abs(mid) > 2 * (hi - lo) ? mid : 0.0;
}

}  // namespace

std::optional<ProximityChange> first_proximity_change(Context& c, Time t1, ProximityMemo& memo) {
  const core::CascadeModel& model = c.model();
  const Eigen::SparseMatrix<double>& m = *model.plant;
  if (!memo.valid || memo.revision != c.revision()) {
    memo.scaling = core::balanced_log_norm(m);
    memo.translation_invariant = translation_invariant(c, m);
    memo.revision = c.revision();
    memo.valid = true;
  }
  static const core::EdgeList none;
  ProximityWitness witness(c, memo.scaling, memo.changed_at == c.now() ? memo.changed : none);
  std::vector<Eigen::VectorXd> z;
  for (int a = 0; a < c.dimension(); ++a) {
    z.push_back(c.state(a).plant);
    // Relative to the team's centre: the Taylor coefficients and their rounding margin
    // then scale with the team's extent (a pair 1e3 from the origin keeps the precision
    // of a pair at it). The trajectory is the same, translated, since M e_p = 0.
    if (const double shift = memo.translation_invariant ? far_centre(c, z.back()) : 0.0)
      for (int i = 0; i < c.spec().agents(); ++i) z.back()[c.layout().position(i)] -= shift;
  }
  if (!first_crossing(m, memo.scaling, std::move(z), c.now(), t1, witness)) return std::nullopt;
  return witness.change();
}

}  // namespace rescue::events
