#include "core/propagator.hpp"

#include <bit>
#include <cstdio>
#include <cstring>
#include <list>
#include <unordered_map>

#include "core/cascade_operator.hpp"
#include "core/expm.hpp"
#include "core/input_error.hpp"

namespace rescue::core {

void check_semigroup(const Eigen::MatrixXd& m, double h, const Eigen::MatrixXd& phi) {
  if (!phi.allFinite())
    throw PropagationError("exp(hM) is not finite (h = " + std::to_string(h) + " s)");
  if (h * m.cwiseAbs().colwise().sum().maxCoeff() <= kPadeExactNorm) return;
  const Eigen::MatrixXd third = expm(m, h / 3);
  const double scale = std::max(1.0, phi.cwiseAbs().maxCoeff());
  const double err = (third * third * third - phi).cwiseAbs().maxCoeff() / scale;
  if (!(err <= kSemigroupTolerance)) {
    char msg[200];
    std::snprintf(msg, sizeof msg,
                  "exp(hM) lost accuracy: |exp(hM) - exp(hM/3)^3| / |exp(hM)| = %.3g > %.0e "
                  "(h = %.9g s, %d states)",
                  err, kSemigroupTolerance, h, static_cast<int>(m.rows()));
    throw PropagationError(msg);
  }
}

void Propagator::advance_axes(const CascadeModel& model, std::uint64_t revision, double h,
                              const std::vector<CascadeState>& from,
                              std::vector<CascadeState>& to) {
  to.resize(from.size());
  for (std::size_t a = 0; a < from.size(); ++a) advance(model, revision, h, from[a], to[a]);
}

void Propagator::read_out_axes(const CascadeModel& model, std::uint64_t revision, double h,
                               const std::vector<CascadeState>& from,
                               std::vector<CascadeState>& to) {
  to.resize(from.size());
  for (std::size_t a = 0; a < from.size(); ++a) read_out(model, revision, h, from[a], to[a]);
}

namespace {

std::uint64_t content_hash(const Eigen::MatrixXd& m) {
  std::uint64_t h = 1469598103934665603ull ^ static_cast<std::uint64_t>(m.rows());
  const auto* bytes = reinterpret_cast<const unsigned char*>(m.data());
  for (std::size_t k = 0; k < sizeof(double) * m.size(); ++k) h = (h ^ bytes[k]) * 1099511628211ull;
  return h;
}

class DensePropagator final : public Propagator {
 public:
  explicit DensePropagator(std::size_t budget) : budget_(budget) {}

  void advance(const CascadeModel& model, std::uint64_t revision, double h,
               const CascadeState& from, CascadeState& to) override {
    if (!current_ || revision != revision_) select(model, revision);
    const std::uint64_t key = std::bit_cast<std::uint64_t>(h);
    auto it = current_->phi.find(key);
    if (it == current_->phi.end()) {
      make_room(current_->m.size() * sizeof(double));
      Eigen::MatrixXd phi = expm(current_->m, h);
      check_semigroup(current_->m, h, phi);
      it = current_->phi.emplace(key, std::move(phi)).first;
      bytes_ += current_->m.size() * sizeof(double);
    }
    const Eigen::VectorXd z = pack(model, from);
    to.blocks.resize(model.blocks.size());
    unpack(model, it->second * z, to);
  }
  std::string_view name() const override { return "dense"; }

 private:
  struct Entry {
    Eigen::MatrixXd m;
    std::unordered_map<std::uint64_t, Eigen::MatrixXd> phi;  // by bits of h
  };

  void select(const CascadeModel& model, std::uint64_t revision) {
    const int states = model.dim();
    if (states > kMaxDenseStates)
      throw InputError(
          kCommandLine, "--propagation dense",
          "the joint system has " + std::to_string(states) +
              " states, more than the dense method's limit of " + std::to_string(kMaxDenseStates) +
              " (its exponential alone would take " +
              std::to_string(static_cast<long long>(8.0 * states * states / (1 << 20))) +
              " MiB); use --propagation auto, sparse or cascade");
    Eigen::MatrixXd m = Eigen::MatrixXd(joint_matrix(model));
    const std::uint64_t h = content_hash(m);
    revision_ = revision;
    for (auto range = cache_.equal_range(h); range.first != range.second; ++range.first)
      if (range.first->second.m.rows() == m.rows() && range.first->second.m == m) {
        current_ = &range.first->second;
        return;
      }
    make_room(m.size() * sizeof(double));
    bytes_ += m.size() * sizeof(double);
    current_ = &cache_.emplace(h, Entry{std::move(m), {}})->second;
  }

  // Whole-cache reset when over budget: simple, and a run's recurring configurations
  // are few, so they are quickly rebuilt.
  void make_room(std::size_t need) {
    if (bytes_ + need <= budget_ || cache_.empty()) return;
    Entry keep;
    const bool have = current_ != nullptr;
    if (have) keep.m = current_->m;
    cache_.clear();
    bytes_ = 0;
    current_ = nullptr;
    if (have) {
      const std::uint64_t h = content_hash(keep.m);
      bytes_ += keep.m.size() * sizeof(double);
      current_ = &cache_.emplace(h, std::move(keep))->second;
    }
  }

  std::size_t budget_, bytes_ = 0;
  std::unordered_multimap<std::uint64_t, Entry> cache_;
  Entry* current_ = nullptr;
  std::uint64_t revision_ = 0;
};

// Taylor operators cached by model identity (plant content, block objects), and under
// each its steppers by step length: observers hand out the same block object for the
// same local model, so a configuration that recurs costs no assembly and no bounds,
// and a new step length under a known configuration costs only its plans.
class SparsePropagator final : public Propagator {
 public:
  explicit SparsePropagator(ExecutionSettings execution) : execution_(execution) {}
  void advance(const CascadeModel& model, std::uint64_t revision, double h,
               const CascadeState& from, CascadeState& to) override {
    if (revision != revision_ || !current_) select(model, revision);
    if (h != h_ || !stepper_) {
      h_ = h;
      auto& steps = current_->steps;
      auto it = steps.find(std::bit_cast<std::uint64_t>(h));
      if (it == steps.end()) {
        if (steps.size() >= kMaxSteps) steps.clear();  // one-off lengths pile up
        it = steps
                 .emplace(std::bit_cast<std::uint64_t>(h),
                          CascadeTaylor(current_->op, h, execution_))
                 .first;
      }
      stepper_ = &it->second;
    }
    stepper_->advance(from, to);
  }
  std::string_view name() const override { return "sparse"; }

 private:
  struct Key {
    std::uint64_t plant;
    std::vector<const DrivenBlock*> blocks;
    bool operator==(const Key&) const = default;
  };
  struct KeyHash {
    std::size_t operator()(const Key& k) const {
      std::uint64_t x = k.plant;
      for (const auto* b : k.blocks)
        x = (x ^ reinterpret_cast<std::uintptr_t>(b)) * 1099511628211ull;
      return static_cast<std::size_t>(x);
    }
  };
  struct Entry {
    std::shared_ptr<const CascadeOperator> op;
    std::shared_ptr<const Eigen::SparseMatrix<double>>
        plant;                                             // compared on a hit: no trust in hashes
    std::vector<std::shared_ptr<const DrivenBlock>> keep;  // block objects stay alive while cached
    std::unordered_map<std::uint64_t, CascadeTaylor> steps;  // by the bits of h
  };

  void select(const CascadeModel& model, std::uint64_t revision) {
    revision_ = revision;
    stepper_ = nullptr;
    Key key{plant_hash(*model.plant), {}};
    for (const auto& b : model.blocks) key.blocks.push_back(b.get());
    auto it = cache_.find(key);
    if (it != cache_.end() && !same_matrix(*it->second.plant, *model.plant)) {
      cache_.erase(it);
      it = cache_.end();
    }
    if (it == cache_.end()) {
      if (cache_.size() >= kMaxEntries) cache_.clear();
      it = cache_
               .emplace(std::move(key), Entry{std::make_shared<const CascadeOperator>(model),
                                              model.plant,
                                              model.blocks,
                                              {}})
               .first;
    }
    current_ = &it->second;
  }

  static bool same_matrix(const Eigen::SparseMatrix<double>& a,
                          const Eigen::SparseMatrix<double>& b) {
    if (a.rows() != b.rows() || a.nonZeros() != b.nonZeros()) return false;
    for (int k = 0; k < a.outerSize(); ++k) {
      Eigen::SparseMatrix<double>::InnerIterator x(a, k), y(b, k);
      for (; x && y; ++x, ++y)
        if (x.row() != y.row() || x.value() != y.value()) return false;
      if (x || y) return false;
    }
    return true;
  }

  static std::uint64_t plant_hash(const Eigen::SparseMatrix<double>& p) {
    std::uint64_t x = 1469598103934665603ull ^ static_cast<std::uint64_t>(p.rows());
    for (int k = 0; k < p.outerSize(); ++k)
      for (Eigen::SparseMatrix<double>::InnerIterator it(p, k); it; ++it)
        x = (x ^ (static_cast<std::uint64_t>(it.row()) * 0x9e3779b97f4a7c15ull + it.col() +
                  std::bit_cast<std::uint64_t>(it.value()))) *
            1099511628211ull;
    return x;
  }

  static constexpr std::size_t kMaxEntries = 64, kMaxSteps = 16;
  ExecutionSettings execution_;
  std::unordered_map<Key, Entry, KeyHash> cache_;
  Entry* current_ = nullptr;
  CascadeTaylor* stepper_ = nullptr;
  std::uint64_t revision_ = ~std::uint64_t{0};
  double h_ = 0;
};

}  // namespace

std::unique_ptr<Propagator> make_dense_propagator(std::size_t cache_bytes) {
  return std::make_unique<DensePropagator>(cache_bytes);
}
std::unique_ptr<Propagator> make_sparse_propagator(ExecutionSettings execution) {
  return std::make_unique<SparsePropagator>(execution);
}

namespace {

// Chooses per configuration by the multiply-adds of one step: the cascade's dense
// products (Phi_pp, and Phi_kk and Phi_kp of each block) against the Taylor series'
// terms (about kTypicalDegree of them per nonzero; the sample steps of both paper
// examples take 9 to 11). Sparse observer graphs make the Taylor series cheaper even
// for small teams (Example 1: 3.1 ms against 3.9 ms a run; Example 2's DoS windows,
// 340 states: 5,600 against 65,000 per step); the cascade keeps small dense systems
// (above kCascadeLimit states it is never taken). The dense joint exponential is
// never the fastest and stays available as the reference method.
class AutomaticPropagator final : public Propagator {
 public:
  explicit AutomaticPropagator(ExecutionSettings execution)
      : sparse_(make_sparse_propagator(execution)) {}
  void advance(const CascadeModel& model, std::uint64_t revision, double h,
               const CascadeState& from, CascadeState& to) override {
    choose(model, revision);
    chosen_->advance(model, revision, h, from, to);
  }
  void read_out(const CascadeModel& model, std::uint64_t revision, double h,
                const CascadeState& from, CascadeState& to) override {
    choose(model, revision);
    chosen_->read_out(model, revision, h, from, to);
  }
  void advance_axes(const CascadeModel& model, std::uint64_t revision, double h,
                    const std::vector<CascadeState>& from, std::vector<CascadeState>& to) override {
    choose(model, revision);
    chosen_->advance_axes(model, revision, h, from, to);
  }
  void read_out_axes(const CascadeModel& model, std::uint64_t revision, double h,
                     const std::vector<CascadeState>& from,
                     std::vector<CascadeState>& to) override {
    choose(model, revision);
    chosen_->read_out_axes(model, revision, h, from, to);
  }
  std::string_view name() const override { return used_sparse_ ? "sparse" : "cascade"; }

 private:
  void choose(const CascadeModel& model, std::uint64_t revision) {
    if (revision == revision_ && chosen_) return;
    revision_ = revision;
    chosen_ = prefers_cascade(model) ? cascade_.get() : sparse_.get();
    used_sparse_ = used_sparse_ || chosen_ == sparse_.get();
  }
  static constexpr double kTypicalDegree = 10;
  static bool prefers_cascade(const CascadeModel& model) {
    if (model.dim() > kCascadeLimit) return false;
    const double np = model.plant_dim();
    double dense = np * np, taylor = static_cast<double>(model.plant->nonZeros());
    for (const auto& b : model.blocks) {
      if (!b) continue;
      dense += b->dim() * (b->dim() + np);
      taylor += static_cast<double>(b->F.nonZeros() + b->input.size());
    }
    return dense <= kTypicalDegree * taylor;
  }

  std::unique_ptr<Propagator> cascade_ = make_cascade_propagator(), sparse_;
  Propagator* chosen_ = nullptr;
  std::uint64_t revision_ = 0;
  bool used_sparse_ = false;
};

}  // namespace

std::unique_ptr<Propagator> make_propagator(PropagationMethod method, ExecutionSettings execution) {
  switch (method) {
    case PropagationMethod::dense:
      return make_piecewise(make_dense_propagator());
    case PropagationMethod::sparse:
      return make_piecewise(make_sparse_propagator(execution));
    case PropagationMethod::cascade:
      return make_piecewise(make_cascade_propagator());
    case PropagationMethod::automatic:
      break;
  }
  return make_piecewise(std::make_unique<AutomaticPropagator>(execution));
}

}  // namespace rescue::core
