#include "experiments/reach/proximity_set.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "events/crossing_search.hpp"

namespace rescue::experiments::reach {
namespace {

constexpr double kGrid = 1e-9;  // the run's grid: what happens between two instants is no event

// Bounds on |value| of each axis of a pair's difference over a piece of the step: the
// nominal axes, then the shadow columns.
struct AbsBounds {
  std::vector<double> upper, lower;  // upper[a] >= |value_a| >= lower[a] on the piece
};

// Whether the set decides the link over the piece, from bounds that only widen the range
// of the distance: its maximum over the set grows with every |nominal_a| and |linear_k|, its
// minimum with |nominal_a| and falls with |linear_k| (ball and box alike, core/initial_set).
// `low` is scratch.
bool decided(const core::SetGeometry& set, const AbsBounds& b, bool up, double radius,
             std::vector<double>& low) {
  const int d = set.dimension();
  if (up) return set.max(b.upper.data(), b.upper.data() + d) < radius;
  low.assign(b.lower.begin(), b.lower.begin() + d);
  low.insert(low.end(), b.upper.begin() + d, b.upper.end());
  return set.min(low.data(), low.data() + d) >= radius;
}

// A box's half-widths' Euclidean norm, a ball's radius: how far x(0) moves in the set.
double set_extent(const core::InitialSet& s) {
  if (s.kind == core::InitialSet::Kind::ball) return s.radius;
  double e = 0;
  for (double w : s.position_half_width) e += w * w;
  for (double w : s.velocity_half_width) e += w * w;
  return std::sqrt(e);
}

// The crossing engine's witness on one step: the first grid instant at which some pair's
// link is not decided for the set.
class SetLinkSearch final : public events::CrossingWitness {
 public:
  SetLinkSearch(const events::Context& c, const core::SetGeometry& set,
                const core::LogNormScaling& scaling)
      : c_(c),
        set_(set),
        radius_(c.spec().topology.radius),
        n_(c.spec().agents()),
        axes_(c.state_axes()) {
    double widest = 0;
    for (int i = 0; i < n_; ++i) widest = std::max(widest, scaling.d[c.layout().position(i)]);
    // As the plain runs' search (events/proximity.cpp): a pair's error at most half the
    // tolerance, the shadows' share scaled by how far the set reaches.
    const double spread = std::max(1.0, set_extent(set.set()) * std::sqrt(set.columns()));
    tolerance_ = c.spec().topology.crossing_tolerance * radius_ / 4;
    target_ = tolerance_ / std::max(widest, 1e-300) / spread;
    widest_ = widest;
  }
  double target(events::Time) const override { return target_; }
  std::string uncertifiable(events::Time at, double remainder, double) const override {
    char msg[300];
    std::snprintf(msg, sizeof msg,
                  "the proximity links of the set cannot be certified from t = %.9g s: over one "
                  "nanosecond the positions' Taylor remainder bound is %.3g, above %.3g; the "
                  "dynamics are too fast for the 1 ns grid, or the set too wide",
                  events::to_seconds(at), remainder * widest_, target_ * widest_);
    return msg;
  }
  std::optional<std::int64_t> first_zero(const std::vector<core::LinearTaylor>& taylor,
                                         events::Time, std::int64_t steps, double h) override {
    bound_agents(taylor, h);
    const core::EdgeList& base = c_.network().base();
    AbsBounds b{std::vector<double>(axes_), std::vector<double>(axes_)};
    for (int i = 0; i < n_; ++i)
      for (int j = i + 1; j < n_; ++j) {
        for (int a = 0; a < axes_; ++a) {
          const double diff = std::abs(x_[j * axes_ + a] - x_[i * axes_ + a]);
          const double moved = moved_[i * axes_ + a] + moved_[j * axes_ + a];
          b.upper[a] = diff + moved;
          b.lower[a] = std::max(0.0, diff - moved);
        }
        const core::Edge e(i, j);
        const bool up = std::binary_search(base.begin(), base.end(), e);
        if (decided(set_, b, up, radius_, low_)) continue;  // over the whole step
        const std::int64_t limit = first_ ? *first_ : steps;
        if (const auto n = first_undecided(pair_models(taylor, i, j, h), up, limit)) {
          if (!first_ || *n < *first_) first_ = n;
        }
      }
    return first_;
  }

 private:
  // Per agent and axis: the value at the step's start (true positions on the nominal
  // axes) and a bound on how far it moves over the step.
  void bound_agents(const std::vector<core::LinearTaylor>& taylor, double h) {
    x_.assign(static_cast<std::size_t>(n_) * axes_, 0.0);
    moved_.assign(x_.size(), 0.0);
    const int d = c_.dimension();
    for (int i = 0; i < n_; ++i) {
      const int p = c_.layout().position(i);
      for (int a = 0; a < axes_; ++a) {
        const core::LinearTaylor& t = taylor[a];
        const double x =
            t.coefficient(0, p) + (a < d ? c_.spec().formation[c_.spec().coordinate(i, a)] : 0.0);
        double moved = 0, scale = std::abs(x), hk = 1;
        for (int k = 1; k < t.order(); ++k) {
          hk *= h;
          moved += std::abs(t.coefficient(k, p)) * hk;
        }
        scale += moved;
        x_[i * axes_ + a] = x;
        moved_[i * axes_ + a] = moved + t.remainder(h) * t.scale(p) + core::kRoundingMargin * scale;
      }
    }
  }

  std::vector<core::TaylorModel> pair_models(const std::vector<core::LinearTaylor>& taylor, int i,
                                             int j, double h) const {
    const int d = c_.dimension();
    const std::array<std::pair<int, double>, 2> weights{
        {{c_.layout().position(j), 1.0}, {c_.layout().position(i), -1.0}}};
    std::vector<core::TaylorModel> f;
    for (int a = 0; a < axes_; ++a) {
      const double offset = a < d ? c_.spec().formation[c_.spec().coordinate(j, a)] -
                                        c_.spec().formation[c_.spec().coordinate(i, a)]
                                  : 0.0;
      f.push_back(taylor[a].model(weights, offset, h));
    }
    return f;
  }

  // Branch and bound over the grid instants (lo, hi]: the first at which the models do
  // not prove the link decided, or none.
  std::optional<std::int64_t> first_undecided(const std::vector<core::TaylorModel>& f, bool up,
                                              std::int64_t end) {
    struct Piece {
      std::int64_t lo, hi;
    };
    std::vector<Piece> stack{{0, end}};
    AbsBounds b{std::vector<double>(axes_), std::vector<double>(axes_)};
    while (!stack.empty()) {
      const Piece p = stack.back();
      stack.pop_back();
      const bool instant = p.hi - p.lo <= 1;
      const double a = static_cast<double>(instant ? p.hi : p.lo) * kGrid;
      const double z = static_cast<double>(p.hi) * kGrid;
      for (int q = 0; q < axes_; ++q) {
        const auto [lo, hi] = f[q].range(a, z);
        b.upper[q] = std::max(std::abs(lo), std::abs(hi)) + f[q].error;
        b.lower[q] = std::max(0.0, (lo > 0 ? lo : hi < 0 ? -hi : 0.0) - f[q].error);
      }
      if (decided(set_, b, up, radius_, low_)) continue;
      if (instant) return p.hi;
      const std::int64_t mid = p.lo + (p.hi - p.lo) / 2;
      stack.push_back({mid, p.hi});  // the later half after the earlier one
      stack.push_back({p.lo, mid});
    }
    return std::nullopt;
  }

  const events::Context& c_;
  const core::SetGeometry& set_;
  double radius_, tolerance_ = 0, target_ = 0, widest_ = 0;
  int n_, axes_;
  std::vector<double> x_, moved_, low_;
  std::optional<std::int64_t> first_;
};

// p_j - p_i now (true positions) on the nominal axes, and on the shadow columns.
void pair_difference(const events::Context& c, int i, int j, std::vector<double>& nominal,
                     std::vector<double>& linear) {
  const int d = c.dimension();
  const auto& f = c.spec().formation;
  for (int a = 0; a < d; ++a)
    nominal[a] = c.position(j, a) + f[c.spec().coordinate(j, a)] - c.position(i, a) -
                 f[c.spec().coordinate(i, a)];
  for (std::size_t k = 0; k < linear.size(); ++k) {
    const int axis = d + static_cast<int>(k);
    linear[k] = c.position(j, axis) - c.position(i, axis);
  }
}

}  // namespace

std::optional<core::Edge> ProximitySetDecisions::undecided_now(const events::Context& c) const {
  const int n = c.spec().agents(), d = c.dimension(), cols = set_.columns();
  const double radius = c.spec().topology.radius;
  const core::EdgeList& base = c.network().base();
  std::vector<double> nominal(d), linear(cols);
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j) {
      pair_difference(c, i, j, nominal, linear);
      const bool up = std::binary_search(base.begin(), base.end(), core::Edge(i, j));
      if (up ? !(set_.max(nominal.data(), linear.data()) < radius)
             : set_.min(nominal.data(), linear.data()) < radius)
        return core::Edge(i, j);
    }
  return std::nullopt;
}

void ProximitySetDecisions::start(events::Context& c) {
  if (undecided_now(c)) stop(c);
}

// After a change of the links the plain run's own search made (the scenario's x(0) is in
// the set, so the set's search stops first, but the two searches' errors differ).
void ProximitySetDecisions::network_changed(events::Context& c) {
  if (undecided_now(c)) stop(c);
}

std::optional<events::Participant::Witness> ProximitySetDecisions::witness(events::Context& c,
                                                                           events::Time t1) {
  const Eigen::SparseMatrix<double>& m = *c.model().plant;
  if (!memo_ || revision_ != c.revision()) {
    scaling_ = core::balanced_log_norm(m);
    revision_ = c.revision();
    memo_ = true;
  }
  std::vector<Eigen::VectorXd> z;
  for (int a = 0; a < c.state_axes(); ++a) z.push_back(c.state(a).plant);
  SetLinkSearch search(c, set_, scaling_);
  const auto at = events::first_crossing(m, scaling_, std::move(z), c.now(), t1, search);
  if (!at) return std::nullopt;
  return Witness{*at, events::make_action(&ProximitySetDecisions::stop, this)};
}

// At the instant the search found, the state itself decides: the models' error may have
// left a pair unproved where its exact distances are on one side (then the run goes on).
void ProximitySetDecisions::stop(events::Context& c) {
  const auto pair = undecided_now(c);
  if (!pair) return;
  const int d = c.dimension(), cols = set_.columns();
  std::vector<double> nominal(d), linear(cols);
  const auto [i, j] = std::pair(pair->i, pair->j);
  pair_difference(c, i, j, nominal, linear);
  const core::Extreme near = set_.argmin(nominal.data(), linear.data());
  const core::Extreme far = set_.argmax(nominal.data(), linear.data());
  out_ = LinkStop{c.now(),    *pair,    c.spec().topology.radius, near.value, far.value,
                  near.delta, far.delta};
  throw DecisionUndecided();
}

}  // namespace rescue::experiments::reach
