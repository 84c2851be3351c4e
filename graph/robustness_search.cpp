#include "graph/robustness_search.hpp"

#include "graph/robustness_bitset.hpp"

#include <cstdint>
#include <vector>

namespace rescue::graph {
namespace {

// Domains and incremental counts. For side s in {0, 1} (S1, S2):
//   in[s][v]  : s is still in D(v)   (v in A_s)
//   out[s][v] : neighbours u of v with !in[s][u]   (|N(v) \ A_s|)
//   fixed[v]  : -1, or the side v was fixed to (D(v) = {s})
// Every change goes on a trail so a backtrack undoes it exactly.
class Search {
 public:
  Search(const Graph& g, int r) : n_(g.nodes), r_(r) {
    const auto adj = neighbours(g);
    start_.assign(n_ + 1, 0);
    for (int v = 0; v < n_; ++v) start_[v + 1] = start_[v] + static_cast<int>(adj[v].size());
    nbr_.reserve(start_[n_]);
    for (const auto& a : adj) nbr_.insert(nbr_.end(), a.begin(), a.end());
    for (int s = 0; s < 2; ++s) {
      in_[s].assign(n_, 1);
      out_[s].assign(n_, 0);
      count_[s] = n_;
    }
    fixed_.assign(n_, -1);
    both_ = n_;
  }

  SearchOutcome run(std::optional<std::chrono::steady_clock::time_point> deadline) {
    SearchOutcome res{SearchOutcome::Status::proved_robust, {}, 0};
    const bool ok = true;  // A_1 = A_2 = V satisfies every rule (r >= 1)
    struct Frame {
      int v, side, stage;
      std::size_t mark;
      bool symmetric;
    };
    std::vector<Frame> stack;
    bool descend = ok;
    for (;;) {
      if (descend) {
        ++res.nodes;
        if ((res.nodes & 1023) == 0 && deadline && std::chrono::steady_clock::now() > *deadline) {
          res.status = SearchOutcome::Status::timed_out;
          return res;
        }
        const int state = node_state();
        if (state == kSolved) {
          res.status = SearchOutcome::Status::found;
          for (int v = 0; v < n_; ++v) {
            if (in_[0][v]) res.witness.S1.push_back(v);
            if (in_[1][v]) res.witness.S2.push_back(v);
          }
          return res;
        }
        if (state == kOpen) {
          const auto [v, side] = choose();
          const bool symmetric = nfixed_ == 0;
          stack.push_back({v, side, 0, trail_.size(), symmetric});
          descend = settle(fix(v, symmetric ? 0 : side));
          continue;
        }
      }
      // backtrack
      for (;;) {
        if (stack.empty()) return res;  // exhausted: G is r-robust
        Frame& f = stack.back();
        undo(f.mark);
        if (f.stage == 0) {
          f.stage = 1;
          if (f.symmetric)  // v in neither set (v in S2 is the mirror image of v in S1)
            descend = settle(remove(f.v, 0) && remove(f.v, 1));
          else
            descend = settle(remove(f.v, f.side));
          break;
        }
        stack.pop_back();
      }
    }
  }

 private:
  static constexpr int kFailed = 0, kSolved = 1, kOpen = 2;

  int node_state() const {
    if (count_[0] == 0 || count_[1] == 0) return kFailed;
    return both_ == 0 ? kSolved : kOpen;
  }

  // Branch on an undecided vertex (in both A_1 and A_2): most neighbours already
  // excluded from a side first (fail first); fix it to the side with more
  // exclusions first (that branch fails fastest; the other removes that side).
  std::pair<int, int> choose() const {
    int best = -1;
    long best_score = -1;
    for (int v = 0; v < n_; ++v) {
      if (!(in_[0][v] && in_[1][v])) continue;
      const long score = 4L * (out_[0][v] + out_[1][v]) + (start_[v + 1] - start_[v]);
      if (score > best_score) best_score = score, best = v;
    }
    return {best, out_[0][best] <= out_[1][best] ? 1 : 0};
  }

  // Removes side s from D(v). False on conflict (v was fixed to s).
  bool remove(int v, int s) {
    if (!in_[s][v]) return true;
    if (fixed_[v] == s) return false;
    in_[s][v] = 0;
    --count_[s];
    if (in_[1 - s][v]) --both_;
    trail_.push_back({kRemove, v, s});
    for (int k = start_[v]; k < start_[v + 1]; ++k) {
      const int w = nbr_[k];
      ++out_[s][w];
      queue_.push_back(w);
    }
    return true;
  }

  // D(v) = {s}. False on conflict.
  bool fix(int v, int s) {
    if (!in_[s][v]) return false;
    if (fixed_[v] == s) return true;
    fixed_[v] = s;
    ++nfixed_;
    trail_.push_back({kFix, v, s});
    queue_.push_back(v);
    return remove(v, 1 - s);
  }

  // Local rules at v; false on conflict.
  bool check(int v) {
    for (int s = 0; s < 2; ++s) {
      if (!in_[s][v]) continue;
      if (out_[s][v] >= r_) {  // v cannot be in an F_r-subset of A_s
        if (!remove(v, s)) return false;
      } else if (fixed_[v] == s && out_[s][v] == r_ - 1) {  // tight: keep every neighbour
        for (int k = start_[v]; k < start_[v + 1]; ++k)
          if (in_[s][nbr_[k]] && !fix(nbr_[k], s)) return false;
      }
    }
    return true;
  }

  // Propagates after a decision that returned ok; clears pending work on conflict.
  bool settle(bool ok) {
    if (ok) return propagate();
    queue_.clear();
    return false;
  }

  bool propagate() {
    while (!queue_.empty()) {
      const int v = queue_.back();
      queue_.pop_back();
      if (!check(v)) {
        queue_.clear();
        return false;
      }
    }
    return true;
  }

  void undo(std::size_t mark) {
    while (trail_.size() > mark) {
      const Change c = trail_.back();
      trail_.pop_back();
      if (c.kind == kFix) {
        fixed_[c.v] = -1;
        --nfixed_;
        continue;
      }
      in_[c.s][c.v] = 1;
      ++count_[c.s];
      if (in_[1 - c.s][c.v]) ++both_;
      for (int k = start_[c.v]; k < start_[c.v + 1]; ++k) --out_[c.s][nbr_[k]];
    }
  }

  enum Kind : std::uint8_t { kRemove, kFix };
  struct Change {
    Kind kind;
    int v, s;
  };

  int n_, r_;
  std::vector<int> start_, nbr_;
  std::vector<std::uint8_t> in_[2];
  std::vector<int> out_[2];
  std::vector<int> fixed_;
  int count_[2] = {0, 0};
  int both_ = 0, nfixed_ = 0;
  std::vector<Change> trail_;
  std::vector<int> queue_;
};

}  // namespace

SearchOutcome find_non_robust_pair(const Graph& g, int r,
                                   std::optional<std::chrono::steady_clock::time_point> deadline,
                                   SearchEngine engine) {
  if (engine == SearchEngine::automatic)
    engine = g.nodes <= 256 ? SearchEngine::bitset : SearchEngine::counting;
  if (engine == SearchEngine::bitset) {
    if (g.nodes <= 64) return detail::BitsetSearch<1>(g, r).run(deadline);
    if (g.nodes <= 128) return detail::BitsetSearch<2>(g, r).run(deadline);
    if (g.nodes <= 256) return detail::BitsetSearch<4>(g, r).run(deadline);
  }
  return Search(g, r).run(deadline);
}

}  // namespace rescue::graph
