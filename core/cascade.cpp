#include "core/cascade.hpp"

#include "core/expm.hpp"

namespace rescue::core {
namespace {
bool selected(int block, int select) {
  return select == kAllBlocks || select == block;
}
}  // namespace

int CascadeModel::dim() const {
  int n = plant_dim();
  for (const auto& b : blocks)
    if (b) n += b->dim();
  return n;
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
