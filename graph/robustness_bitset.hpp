#pragma once
// The search of robustness_search.hpp on bit sets, for graphs of at most 64*W
// vertices: a node's whole state is four sets (A_1, A_2 and the vertices fixed to
// each side), copied on descent, and every count is a popcount. Same rules and
// same answers as the counting engine; much less work per node on dense graphs.
#include <algorithm>
#include <array>
#include <bit>
#include <chrono>
#include <cstdint>
#include <optional>

#include "graph/robustness_search.hpp"

namespace rescue::graph::detail {

template <int W>
struct Bits {
  std::array<std::uint64_t, W> w{};
  void set(int v) { w[v >> 6] |= 1ull << (v & 63); }
  void reset(int v) { w[v >> 6] &= ~(1ull << (v & 63)); }
  bool test(int v) const { return w[v >> 6] >> (v & 63) & 1; }
  bool any() const {
    for (auto x : w)
      if (x) return true;
    return false;
  }
  int count() const {
    int c = 0;
    for (auto x : w) c += std::popcount(x);
    return c;
  }
  // |this & ~b|
  int count_minus(const Bits& b) const {
    int c = 0;
    for (int k = 0; k < W; ++k) c += std::popcount(w[k] & ~b.w[k]);
    return c;
  }
  int count_and(const Bits& b) const {
    int c = 0;
    for (int k = 0; k < W; ++k) c += std::popcount(w[k] & b.w[k]);
    return c;
  }
  Bits operator&(const Bits& b) const {
    Bits r;
    for (int k = 0; k < W; ++k) r.w[k] = w[k] & b.w[k];
    return r;
  }
  Bits minus(const Bits& b) const {
    Bits r;
    for (int k = 0; k < W; ++k) r.w[k] = w[k] & ~b.w[k];
    return r;
  }
  Bits& operator|=(const Bits& b) {
    for (int k = 0; k < W; ++k) w[k] |= b.w[k];
    return *this;
  }
  Bits& remove(const Bits& b) {
    for (int k = 0; k < W; ++k) w[k] &= ~b.w[k];
    return *this;
  }
  template <typename F>
  void for_each(F f) const {
    for (int k = 0; k < W; ++k)
      for (std::uint64_t x = w[k]; x; x &= x - 1) f(64 * k + std::countr_zero(x));
  }
};

template <int W>
class BitsetSearch {
  using Set = Bits<W>;
  struct State {
    Set A[2], F[2];  // F[s] subset of A[s]; F[s] disjoint from A[1-s]
  };

 public:
  BitsetSearch(const Graph& g, int r) : n_(g.nodes), r_(r), adj_(g.nodes) {
    for (const auto& e : g.edges) adj_[e.i].set(e.j), adj_[e.j].set(e.i);
  }

  SearchOutcome run(std::optional<std::chrono::steady_clock::time_point> deadline) {
    deadline_ = deadline;
    State s;
    for (int v = 0; v < n_; ++v) s.A[0].set(v), s.A[1].set(v);
    const int res = search(s);
    SearchOutcome out{SearchOutcome::Status::proved_robust, {}, nodes_};
    if (res == kFound) {
      out.status = SearchOutcome::Status::found;
      found_.A[0].for_each([&](int v) { out.witness.S1.push_back(v); });
      found_.A[1].for_each([&](int v) { out.witness.S2.push_back(v); });
    } else if (res == kTimeout) {
      out.status = SearchOutcome::Status::timed_out;
    }
    return out;
  }

 private:
  static constexpr int kNone = 0, kFound = 1, kTimeout = 2;

  // Peeling and forcing to a fixpoint; false on conflict.
  bool propagate(State& s) const {
    for (bool changed = true; changed;) {
      changed = false;
      for (int side = 0; side < 2; ++side) {
        Set& A = s.A[side];
        Set& F = s.F[side];
        bool conflict = false;
        A.for_each([&](int v) {
          if (conflict || adj_[v].count_minus(A) < r_) return;
          if (F.test(v)) conflict = true;
          A.reset(v);
          changed = true;
        });
        if (conflict) return false;
        F.for_each([&](int v) {
          if (adj_[v].count_minus(A) != r_ - 1) return;
          const Set keep = (adj_[v] & A).minus(F);
          if (!keep.any()) return;
          F |= keep;
          s.A[1 - side].remove(keep);
          changed = true;
        });
        if (!A.any()) return false;
      }
    }
    return true;
  }

  // Counting bound. An undecided vertex u ends outside S1 or outside S2 (or both),
  // adding one to the outside count of every neighbour of u fixed to that side. Take
  // P_t, Q_t = the vertices fixed to side 1, 2 with slack (r-1 - outside count) <= t:
  // their total slack must cover sum over undecided u of min(|N(u) & P_t|, |N(u) & Q_t|).
  bool over_budget(const State& s, const Set& U) const {
    // Fixed vertices by slack: bucket[side][t] = those of slack exactly t.
    std::array<std::array<Set, kMaxSlack + 1>, 2> bucket{};
    std::array<long, kMaxSlack + 1> supply_at{};
    int top = 0;
    for (int side = 0; side < 2; ++side)
      s.F[side].for_each([&](int i) {
        const int slack = r_ - 1 - adj_[i].count_minus(s.A[side]);
        if (slack < 1 || slack > kMaxSlack) return;  // slack 0: forcing already acted
        bucket[side][slack].set(i);
        supply_at[slack] += slack;
        top = std::max(top, slack);
      });
    std::array<Set, 2> P{};
    long supply = 0;
    for (int t = 1; t <= top; ++t) {
      if (supply_at[t] == 0) continue;  // P_t unchanged
      P[0] |= bucket[0][t];
      P[1] |= bucket[1][t];
      supply += supply_at[t];
      if (!P[0].any() || !P[1].any()) continue;
      long demand = 0;
      U.for_each(
          [&](int u) { demand += std::min(adj_[u].count_and(P[0]), adj_[u].count_and(P[1])); });
      if (demand > supply) return true;
    }
    return false;
  }
  static constexpr int kMaxSlack = 31;  // thresholds beyond this are not tried

  bool fix(State& s, int v, int side) const {
    if (!s.A[side].test(v)) return false;
    s.F[side].set(v);
    s.A[1 - side].reset(v);
    return propagate(s);
  }

  int search(const State& s) {
    if ((++nodes_ & 4095) == 0 && deadline_ && std::chrono::steady_clock::now() > *deadline_)
      return kTimeout;
    if (!s.A[0].any() || !s.A[1].any()) return kNone;
    const Set U = s.A[0] & s.A[1];
    if (!U.any()) {
      found_ = s;
      return kFound;
    }
    if (over_budget(s, U)) return kNone;
    // Fail first: the undecided vertex with the most neighbours excluded from a
    // side, fixed first to the side with more exclusions (measured: 10-30x fewer
    // nodes on G(34, 0.5) than the other side first).
    int v = -1, best = -1, side = 0;
    U.for_each([&](int u) {
      const int o0 = adj_[u].count_minus(s.A[0]), o1 = adj_[u].count_minus(s.A[1]);
      const int score = 4 * (o0 + o1) + adj_[u].count();
      if (score > best) best = score, v = u, side = o0 <= o1 ? 1 : 0;
    });
    const bool symmetric = !s.F[0].any() && !s.F[1].any();
    if (symmetric) side = 0;  // v in S2 mirrors v in S1
    State a = s;
    if (fix(a, v, side))
      if (const int res = search(a); res != kNone) return res;
    State b = s;
    b.A[side].reset(v);
    if (symmetric) b.A[1 - side].reset(v);  // v in neither set
    if (propagate(b)) return search(b);
    return kNone;
  }

  int n_, r_;
  std::vector<Set> adj_;
  std::optional<std::chrono::steady_clock::time_point> deadline_;
  long long nodes_ = 0;
  State found_;
};

}  // namespace rescue::graph::detail
