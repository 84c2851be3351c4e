#pragma once
// The continuous part of a run: the plant z' = P z, and blocks driven one way by
// it, x_k' = F_k x_k + G_k z (local observers). Between events this is one LTI
// system; the cascade structure is kept so propagators can exploit it.
#include <Eigen/Dense>
#include <Eigen/Sparse>
#include <memory>
#include <vector>

#include "core/expm.hpp"

namespace rescue::core {

struct DrivenBlock {
  Eigen::SparseMatrix<double, Eigen::RowMajor> F;  // block dynamics
  std::vector<Eigen::Triplet<double>> input;       // G entries: (row in block, plant column, value)
  int dim() const { return static_cast<int>(F.rows()); }
};

// Immutable snapshot: propagators and root finders may keep it while the run moves on.
struct CascadeModel {
  std::shared_ptr<const Eigen::SparseMatrix<double>> plant;
  std::vector<std::shared_ptr<const DrivenBlock>> blocks;  // null: slot unused
  int plant_dim() const { return plant ? static_cast<int>(plant->rows()) : 0; }
  int dim() const;
};

struct CascadeState {
  Eigen::VectorXd plant;
  std::vector<Eigen::VectorXd> blocks;  // same slots as CascadeModel::blocks
};

// Gives `state` sizes.size() block slots, slot k of sizes[k] entries (contents
// unspecified), reusing the buffers it holds: buffers of the wrong size move to slots
// that need their size before any is reallocated, so a state recycled from an earlier
// configuration costs an allocation only for the sizes it lacks.
void fit_blocks(CascadeState& state, const std::vector<int>& sizes);

// ||M||_1 of the joint matrix (the largest column sum of |M|), without assembling it.
double norm1(const CascadeModel& model);

// Which part of the system a joint view holds: every block, the plant alone, or
// the plant and one block (a block index >= 0).
inline constexpr int kAllBlocks = -1;
inline constexpr int kPlantOnly = -2;

// The system as one sparse matrix over [plant; block 0; block 1; ...] (selected blocks).
Eigen::SparseMatrix<double> joint_matrix(const CascadeModel& model, int select = kAllBlocks);
Eigen::VectorXd pack(const CascadeModel& model, const CascadeState& state, int select = kAllBlocks);
void unpack(const CascadeModel& model, const Eigen::VectorXd& z, CascadeState& state);

// The joint view's state after tau seconds from `state` (expm action, no dense
// exponential; for witnesses and root finding).
Eigen::VectorXd evaluate(const CascadeModel& model, const CascadeState& state, double tau,
                         int select = kAllBlocks);
// evaluate(model, state, tau, select) for many tau: the joint view assembled and its
// bounds computed once (the same values, bit for bit).
class JointTrajectory {
 public:
  JointTrajectory(const CascadeModel& model, const CascadeState& state, int select = kAllBlocks);
  Eigen::VectorXd operator()(double tau) const { return action_(tau, start_); }

 private:
  ExpmAction action_;
  Eigen::VectorXd start_;
};

}  // namespace rescue::core
