#pragma once
// exp(h M) z for the cascade M = [[P, 0], [G, F]] by truncated Taylor series, one per
// block: block k's rows are those of the closed subsystem M_k = [[P, 0], [G_k, F_k]]
// (the plant and that block alone), so each block gets the degree its own M_k needs
// (Al-Mohy & Higham 2011, Algorithm 3.2 applied to M_k) instead of the degree of the
// whole cascade, whose 1-norm sums every observer a plant column feeds. The plant's
// Taylor terms are computed once and shared; blocks are independent, so they are
// spread over threads (OpenMP). Each row's dot product has a fixed order, so results
// are bit-identical whatever the thread count.
#include <array>
#include <memory>
#include <vector>

#include "core/cascade.hpp"
#include "core/expm.hpp"

namespace rescue::core {

// Compressed sparse rows.
struct Csr {
  int rows = 0, cols = 0;
  std::vector<int> outer, inner;
  std::vector<double> value;
  // y[r] = ((A - shift I) x)[r] for rows r in [first, last).
  void multiply_rows(const Eigen::VectorXd& x, double shift, int first, int last,
                     Eigen::VectorXd& y) const;
  double trace() const;
  // || |A - shift I|^p ||_1 for p = 1..9 (upper bounds of ||(A - shift I)^p||_1).
  std::array<double, 10> abs_power_norms(double shift) const;
};

// The whole cascade in CSR over [plant; present blocks], rows in order.
Csr assemble_csr(const CascadeModel& model);

// Upper bounds N[p] >= || |M_k - mu I|^p ||_1 (p = 1..9) of a block's subsystem from
// the plant's own bounds U[p] = || |P - mu I|^p ||_1 and the block's rows: the block
// columns' sums are computed exactly, the plant columns' bounded by
// U[p] + sum_{k<p} || w_k |G| ||_inf U[p-1-k], w_k = 1' |F - mu I|^k.
// `rows`: the block's rows in CSR; columns below `plant_dim` are plant columns, the
// others are the block's own (local index + plant_dim).
std::array<double, 10> block_power_bounds(const Csr& rows, int plant_dim, double mu,
                                          const std::array<double, 10>& plant_bounds);

// One configuration's cascade laid out for Taylor steps (per-block rows, shift,
// power bounds): built once, shared by every step length taken under it.
class CascadeOperator {
 public:
  explicit CascadeOperator(const CascadeModel& model);
  int rows() const { return rows_; }

 private:
  friend class CascadeTaylor;
  struct Block {
    int slot = 0;   // index in CascadeModel::blocks
    int first = 0;  // its first row in outer_
    int rows = 0;   // its dimension
  };
  Csr plant_;  // the plant's rows, unshifted
  // Every block row: plant entries in [outer_[r], split_[r]), own entries (local
  // columns, the shift folded into the diagonal) in [split_[r], outer_[r + 1]).
  std::vector<int> outer_, split_, inner_;
  std::vector<double> value_;
  std::vector<Block> blocks_;
  std::vector<int> absent_;  // slots without a block
  int rows_ = 0, slots_ = 0;
  double mu_ = 0;  // the shift, trace / rows
  // power_roots of || |P - mu I|^p ||_1 and of each block's block_power_bounds (capped
  // by the whole cascade's, which bound every principal subsystem too).
  std::array<double, 10> plant_roots_{};
  std::vector<std::array<double, 10>> roots_;
};

// exp(h M) for one configuration and step length: the plans (one number of substeps,
// a degree per block and for the plant) computed once.
class CascadeTaylor {
 public:
  CascadeTaylor(std::shared_ptr<const CascadeOperator> op, double h);
  CascadeTaylor(const CascadeModel& model, double h)
      : CascadeTaylor(std::make_shared<const CascadeOperator>(model), h) {}
  void advance(const CascadeState& from, CascadeState& to);
  // The common number of substeps and the largest degree used by any block or the plant.
  const TaylorPlan& plan() const { return plan_; }
  int plant_degree() const { return plant_degree_; }
  int block_degree(int k) const { return degrees_[k]; }  // k-th present block
  // Multiply-adds of one advance (terms times nonzeros over the plant and every block).
  double products() const { return products_; }

 private:
  void advance_block(int k, const Eigen::VectorXd& from, Eigen::VectorXd& to,
                     std::vector<double>& term, std::vector<double>& next) const;
  std::shared_ptr<const CascadeOperator> op_;
  double h_;
  int plant_degree_ = 0;
  double products_ = 0;
  std::vector<int> degrees_;
  TaylorPlan plan_;
  Eigen::VectorXd plant_f_;      // the plant's result being accumulated
  Eigen::MatrixXd plant_terms_;  // column j: the plant's j-th term of the current substep
};

// The number of threads products are spread over (default 1; the command line sets it).
void set_block_threads(int threads);
int block_threads();
// Systems with at most this many rows run on one thread (default 16384: on this 2-core
// VM a parallel region per step costs ~50 us of thread wake-up, which the 5,000-row
// N = 125 scale scenario loses (1.97 s on one thread, 2.49 s on two) and the 21,000-row
// N = 500 one wins (11.0 s, 9.7 s)). Tests lower it to exercise the parallel blocks on
// small systems (0: every parallel loop of the run, the detectors' too); results are
// bit-identical either way.
void set_parallel_rows(int rows);
int parallel_rows();

}  // namespace rescue::core
