#include "core/cascade.hpp"

#include <algorithm>
#include <cmath>

#include "core/expm.hpp"

namespace rescue::core {
namespace {
bool selected(int block, int select) {
  return select == kAllBlocks || select == block;
}
}  // namespace

void fit_blocks(CascadeState& state, const std::vector<int>& sizes) {
  // Spare buffers by size, kept across calls: a team whose observers change shape at
  // every network change (DoS windows) finds here the buffers of shapes it had before,
  // freed by states recycled from them. At most 16 per slot are kept (the N = 125 scale
  // scenario then finds 97% of its buffers here, against 37% with 4), of up to 1024
  // entries.
  constexpr std::size_t kLargest = 1024;
  thread_local std::vector<std::vector<Eigen::VectorXd>> spare(kLargest + 1);
  thread_local std::size_t spares = 0;
  auto& blocks = state.blocks;
  const std::size_t cap = 16 * sizes.size();
  auto release = [&](Eigen::VectorXd& b) {
    const auto n = static_cast<std::size_t>(b.size());
    if (n > 0 && n <= kLargest && spares < cap) {
      spare[n].emplace_back().swap(b);
      ++spares;
    }
    b.resize(0);
  };
  for (std::size_t k = sizes.size(); k < blocks.size(); ++k) release(blocks[k]);
  blocks.resize(sizes.size());
  bool misfit = false;
  for (std::size_t k = 0; k < sizes.size(); ++k)
    if (blocks[k].size() != sizes[k]) {
      release(blocks[k]);  // first all, so that one slot's buffer can serve another
      misfit = true;
    }
  if (!misfit) return;
  for (std::size_t k = 0; k < sizes.size(); ++k) {
    const auto n = static_cast<std::size_t>(sizes[k]);
    if (static_cast<std::size_t>(blocks[k].size()) == n) continue;
    if (n <= kLargest && !spare[n].empty()) {
      blocks[k].swap(spare[n].back());
      spare[n].pop_back();
      --spares;
    } else {
      blocks[k].resize(sizes[k]);
    }
  }
}

int CascadeModel::dim() const {
  int n = plant_dim();
  for (const auto& b : blocks)
    if (b) n += b->dim();
  return n;
}

double norm1(const CascadeModel& model) {
  Eigen::VectorXd column = Eigen::VectorXd::Zero(model.plant_dim());
  for (int k = 0; k < model.plant->outerSize(); ++k)
    for (Eigen::SparseMatrix<double>::InnerIterator it(*model.plant, k); it; ++it)
      column[it.col()] += std::abs(it.value());
  double block_norm = 0;
  for (const auto& blk : model.blocks) {
    if (!blk) continue;
    for (const auto& g : blk->input) column[g.col()] += std::abs(g.value());
    Eigen::VectorXd own = Eigen::VectorXd::Zero(blk->dim());
    for (int r = 0; r < blk->F.outerSize(); ++r)
      for (Eigen::SparseMatrix<double, Eigen::RowMajor>::InnerIterator it(blk->F, r); it; ++it)
        own[it.col()] += std::abs(it.value());
    if (own.size()) block_norm = std::max(block_norm, own.maxCoeff());
  }
  return std::max(column.size() ? column.maxCoeff() : 0.0, block_norm);
}

Eigen::SparseMatrix<double> joint_matrix(const CascadeModel& model, int select) {
  const int np = model.plant_dim();
  std::vector<Eigen::Triplet<double>> t;
  t.reserve(model.plant->nonZeros());
  for (int k = 0; k < model.plant->outerSize(); ++k)
    for (Eigen::SparseMatrix<double>::InnerIterator it(*model.plant, k); it; ++it)
      t.emplace_back(static_cast<int>(it.row()), static_cast<int>(it.col()), it.value());
  int at = np;
  for (int b = 0; b < static_cast<int>(model.blocks.size()); ++b) {
    const auto& blk = model.blocks[b];
    if (!blk || !selected(b, select)) continue;
    for (int r = 0; r < blk->F.outerSize(); ++r)
      for (Eigen::SparseMatrix<double, Eigen::RowMajor>::InnerIterator it(blk->F, r); it; ++it)
        t.emplace_back(at + r, at + static_cast<int>(it.col()), it.value());
    for (const auto& g : blk->input) t.emplace_back(at + g.row(), g.col(), g.value());
    at += blk->dim();
  }
  Eigen::SparseMatrix<double> m(at, at);
  m.setFromTriplets(t.begin(), t.end());
  return m;
}

Eigen::VectorXd pack(const CascadeModel& model, const CascadeState& state, int select) {
  int n = model.plant_dim();
  for (int b = 0; b < static_cast<int>(model.blocks.size()); ++b)
    if (model.blocks[b] && selected(b, select)) n += model.blocks[b]->dim();
  Eigen::VectorXd z(n);
  z.head(model.plant_dim()) = state.plant;
  int at = model.plant_dim();
  for (int b = 0; b < static_cast<int>(model.blocks.size()); ++b) {
    if (!model.blocks[b] || !selected(b, select)) continue;
    const int d = model.blocks[b]->dim();
    z.segment(at, d) = state.blocks[b];
    at += d;
  }
  return z;
}

void unpack(const CascadeModel& model, const Eigen::VectorXd& z, CascadeState& state) {
  state.plant = z.head(model.plant_dim());
  int at = model.plant_dim();
  for (std::size_t b = 0; b < model.blocks.size(); ++b) {
    if (!model.blocks[b]) continue;
    const int d = model.blocks[b]->dim();
    state.blocks[b] = z.segment(at, d);
    at += d;
  }
}

Eigen::VectorXd evaluate(const CascadeModel& model, const CascadeState& state, double tau,
                         int select) {
  if (select == kPlantOnly) return expmv(*model.plant, tau, state.plant);
  return expmv(joint_matrix(model, select), tau, pack(model, state, select));
}

JointTrajectory::JointTrajectory(const CascadeModel& model, const CascadeState& state, int select)
    : action_(select == kPlantOnly ? *model.plant : joint_matrix(model, select)),
      start_(select == kPlantOnly ? state.plant : pack(model, state, select)) {}

}  // namespace rescue::core
