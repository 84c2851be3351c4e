// Exact propagation that keeps the cascade structure: the plant P drives each
// observer block F_k one way, so exp(h M) = [[Phi_pp, 0], [Phi_kp, Phi_kk]] with
// Phi_kk = exp(h F_k) block diagonal. Per (configuration, step) this costs one
// expm action on [I; 0] (Phi_pp and every Phi_kp at once) and small per-block
// exponentials (cached by content: most blocks recur).
//
// Steps of one length under one configuration are taken K at a time: the plant
// recursion first, then every block's coupling term for all K steps as one
// matrix-matrix product, then the small block recursions. The lookahead is used
// only while the caller's state is exactly the one it predicted; anything that
// changed the state in between (a reset, a held input) discards it.
#include <algorithm>
#include <bit>
#include <unordered_map>

#include "core/expm.hpp"
#include "core/propagator.hpp"

namespace rescue::core {
namespace {

std::uint64_t mix(std::uint64_t h, std::uint64_t x) {
  return (h ^ x) * 1099511628211ull;
}

std::uint64_t hash_bytes(std::uint64_t h, const void* data, std::size_t n) {
  const auto* b = static_cast<const unsigned char*>(data);
  for (std::size_t k = 0; k < n; ++k) h = mix(h, b[k]);
  return h;
}

std::uint64_t hash_sparse(const Eigen::SparseMatrix<double>& m) {
  std::uint64_t h = mix(1469598103934665603ull, static_cast<std::uint64_t>(m.rows()));
  const auto nnz = static_cast<std::size_t>(m.nonZeros());
  h = hash_bytes(h, m.outerIndexPtr(), sizeof(int) * (m.outerSize() + 1));
  h = hash_bytes(h, m.innerIndexPtr(), sizeof(int) * nnz);
  return hash_bytes(h, m.valuePtr(), sizeof(double) * nnz);
}

// Exact equality of two compressed sparse matrices (structure and values).
bool same(const Eigen::SparseMatrix<double>& a, const Eigen::SparseMatrix<double>& b) {
  if (a.rows() != b.rows() || a.cols() != b.cols() || a.nonZeros() != b.nonZeros()) return false;
  const auto nnz = static_cast<std::size_t>(a.nonZeros());
  return std::equal(a.outerIndexPtr(), a.outerIndexPtr() + a.outerSize() + 1, b.outerIndexPtr()) &&
         std::equal(a.innerIndexPtr(), a.innerIndexPtr() + nnz, b.innerIndexPtr()) &&
         std::equal(a.valuePtr(), a.valuePtr() + nnz, b.valuePtr());
}

constexpr int kMaxLookahead = 64;

class CascadePropagator final : public Propagator {
 public:
  explicit CascadePropagator(std::size_t budget) : budget_(budget) {}

  void advance(const CascadeModel& model, std::uint64_t revision, double h,
               const CascadeState& from, CascadeState& to) override {
    Step* step = prepare(model, revision, h);
    if (!step) {
      unpack(model, expmv(config_->joint, h, pack(model, from)), to);
      return;
    }
    advance_track(tracks_[0], model, revision, h, *step, from, to);
  }
  // Every axis takes the same path (expm action or the cached products), decided once.
  void advance_axes(const CascadeModel& model, std::uint64_t revision, double h,
                    const std::vector<CascadeState>& from, std::vector<CascadeState>& to) override {
    to.resize(from.size());
    for (auto& x : to) x.blocks.resize(model.blocks.size());
    if (tracks_.size() < from.size()) tracks_.resize(from.size());
    Step* step = prepare(model, revision, h);
    for (std::size_t a = 0; a < from.size(); ++a) {
      if (!step)
        unpack(model, expmv(config_->joint, h, pack(model, from[a])), to[a]);
      else
        advance_track(tracks_[a], model, revision, h, *step, from[a], to[a]);
    }
  }
  void read_out(const CascadeModel& model, std::uint64_t revision, double h,
                const CascadeState& from, CascadeState& to) override {
    if (!config_ || revision != revision_) select(model, revision);
    to.blocks.resize(model.blocks.size());
    // Nothing advance() counts or caches is touched: a readout must not decide which
    // path (expm action or cached products, with different roundings) a later step takes.
    const auto found = config_->steps.find(std::bit_cast<std::uint64_t>(h));
    if (found == config_->steps.end() || !found->second.ready) {
      unpack(model, expmv(config_->joint, h, pack(model, from)), to);
      return;
    }
    const Step& step = found->second;
    // One step of the products look_ahead() makes, from `from`; the lookahead is untouched.
    to.plant.noalias() = step.plant * from.plant;
    const Eigen::VectorXd coupled = step.coupling * from.plant;
    int at = 0, k = 0;
    for (std::size_t b = 0; b < model.blocks.size(); ++b) {
      if (!model.blocks[b]) continue;
      const int d = model.blocks[b]->dim();
      to.blocks[b] = coupled.segment(at, d);
      to.blocks[b].noalias() += *step.blocks[k++] * from.blocks[b];
      at += d;
    }
  }
  std::string_view name() const override { return "cascade"; }

 private:
  struct Step {
    int uses = 0;
    bool ready = false;
    Eigen::MatrixXd plant;     // Phi_pp
    Eigen::MatrixXd coupling;  // [Phi_0p; Phi_1p; ...] over the present blocks
    std::vector<std::shared_ptr<const Eigen::MatrixXd>> blocks;  // Phi_kk
  };
  struct Config {
    Eigen::SparseMatrix<double> joint;
    std::unordered_map<std::uint64_t, Step> steps;
  };
  struct Lookahead {
    std::uint64_t revision = 0, step = 0;
    int position = 0, length = 0;
    Eigen::MatrixXd plant, blocks;  // column j: the state after j steps
  };
  // An axis's run of same-length steps: its lookahead, the lookahead length, and the
  // steps taken from the current lookahead.
  struct Track {
    Lookahead ahead;
    int length = 1, run = 0;
  };

  // The step's cached products, or null when this step length is to be applied by one
  // expm action (seen once: a step length seen twice is cached).
  Step* prepare(const CascadeModel& model, std::uint64_t revision, double h) {
    if (!config_ || revision != revision_) select(model, revision);
    Step& step = config_->steps[std::bit_cast<std::uint64_t>(h)];
    if (!step.ready && ++step.uses < 2) return nullptr;
    if (!step.ready) build(model, h, step);
    return &step;
  }

  void advance_track(Track& track, const CascadeModel& model, std::uint64_t revision, double h,
                     const Step& step, const CascadeState& from, CascadeState& to) {
    to.blocks.resize(model.blocks.size());
    const std::uint64_t key = std::bit_cast<std::uint64_t>(h);
    if (follows_lookahead(track.ahead, revision, key, from)) {
      ++track.run;
    } else {
      look_ahead(track, revision, key, step, from);
    }
    ++track.ahead.position;
    take(model, track.ahead, track.ahead.position, to);
  }

  void select(const CascadeModel& model, std::uint64_t revision) {
    revision_ = revision;
    Eigen::SparseMatrix<double> joint = joint_matrix(model);
    joint.makeCompressed();
    const std::uint64_t h = hash_sparse(joint);
    for (auto range = configs_.equal_range(h); range.first != range.second; ++range.first)
      if (same(range.first->second.joint, joint)) {
        config_ = &range.first->second;
        return;
      }
    if (bytes_ > budget_) {  // whole-cache reset: recurring configurations are few
      configs_.clear();
      block_exp_.clear();
      bytes_ = 0;
    }
    config_ = &configs_.emplace(h, Config{std::move(joint), {}})->second;
  }

  void build(const CascadeModel& model, double h, Step& step) {
    const int np = model.plant_dim(), dim = static_cast<int>(config_->joint.rows());
    const Eigen::MatrixXd identity = Eigen::MatrixXd::Identity(dim, np);
    const Eigen::MatrixXd columns = expmv(config_->joint, h, identity);
    step.plant = columns.topRows(np);
    step.coupling = columns.bottomRows(dim - np);
    for (const auto& blk : model.blocks)
      if (blk) step.blocks.push_back(block_exponential(Eigen::MatrixXd(blk->F), h));
    step.ready = true;
    bytes_ += sizeof(double) * static_cast<std::size_t>(columns.size());
  }

  static bool follows_lookahead(const Lookahead& a, std::uint64_t revision, std::uint64_t step,
                                const CascadeState& state) {
    if (a.revision != revision || a.step != step || a.position >= a.length) return false;
    if (state.plant != a.plant.col(a.position)) return false;
    int at = 0;
    for (const auto& x : state.blocks) {
      if (x.size() == 0) continue;
      if (x != a.blocks.col(a.position).segment(at, x.size())) return false;
      at += static_cast<int>(x.size());
    }
    return true;
  }

  static void look_ahead(Track& track, std::uint64_t revision, std::uint64_t key, const Step& step,
                         const CascadeState& state) {
    // Lookahead length: the steps a run of same-length steps lasted last time
    // (doubled when it ran past its end), so few predictions are wasted.
    Lookahead& a = track.ahead;
    int& length = track.length;
    const bool consumed = a.length > 0 && a.position >= a.length;
    if (a.length > 0)
      length = consumed ? std::min(kMaxLookahead, 2 * length) : std::max(1, track.run + 1);
    track.run = 0;
    a.revision = revision;
    a.step = key;
    a.position = 0;
    a.length = length;
    const int np = static_cast<int>(step.plant.rows()), nb = static_cast<int>(step.coupling.rows());
    a.plant.resize(np, length + 1);
    a.plant.col(0) = state.plant;
    for (int j = 0; j < length; ++j) a.plant.col(j + 1).noalias() = step.plant * a.plant.col(j);
    a.blocks.resize(nb, length + 1);
    a.blocks.rightCols(length).noalias() = step.coupling * a.plant.leftCols(length);
    int at = 0, k = 0;
    for (const auto& x : state.blocks) {
      if (x.size() == 0) continue;
      const int d = static_cast<int>(x.size());
      const Eigen::MatrixXd& phi = *step.blocks[k++];
      a.blocks.col(0).segment(at, d) = x;
      for (int j = 0; j < length; ++j)
        a.blocks.col(j + 1).segment(at, d).noalias() += phi * a.blocks.col(j).segment(at, d);
      at += d;
    }
  }

  static void take(const CascadeModel& model, const Lookahead& ahead, int j, CascadeState& state) {
    state.plant = ahead.plant.col(j);
    int at = 0;
    for (std::size_t b = 0; b < model.blocks.size(); ++b) {
      if (!model.blocks[b]) continue;
      const int d = model.blocks[b]->dim();
      state.blocks[b] = ahead.blocks.col(j).segment(at, d);
      at += d;
    }
  }

  std::shared_ptr<const Eigen::MatrixXd> block_exponential(const Eigen::MatrixXd& f, double h) {
    std::uint64_t key =
        hash_bytes(mix(std::bit_cast<std::uint64_t>(h), static_cast<std::uint64_t>(f.rows())),
                   f.data(), sizeof(double) * static_cast<std::size_t>(f.size()));
    auto range = block_exp_.equal_range(key);
    for (auto it = range.first; it != range.second; ++it)
      if (it->second.first == f) return it->second.second;
    Eigen::MatrixXd phi = expm(f, h);
    check_semigroup(f, h, phi);  // once per block content and step: cheap
    auto e = std::make_shared<const Eigen::MatrixXd>(std::move(phi));
    bytes_ += sizeof(double) * 2 * static_cast<std::size_t>(f.size());
    block_exp_.emplace(key, std::make_pair(f, e));
    return e;
  }

  std::size_t budget_, bytes_ = 0;
  std::unordered_multimap<std::uint64_t, Config> configs_;
  std::unordered_multimap<std::uint64_t,
                          std::pair<Eigen::MatrixXd, std::shared_ptr<const Eigen::MatrixXd>>>
      block_exp_;
  Config* config_ = nullptr;
  std::uint64_t revision_ = 0;
  std::vector<Track> tracks_ = std::vector<Track>(1);  // one per axis
};

}  // namespace

std::unique_ptr<Propagator> make_cascade_propagator(std::size_t cache_bytes) {
  return std::make_unique<CascadePropagator>(cache_bytes);
}

}  // namespace rescue::core
