#pragma once
// Network-level dynamics of double-integrator agents under the consensus /
// formation protocol (docs/model.md), with attack inputs:
//
//   p~_i' = v_i,
//   v_i'  = -alpha sum_j a_ij (p~_i - p~_j) - gamma v_i + u^a_i   (additive),
//   v_i'  = u^a_i                                                 (replace),
//
// where p~ = p - p*. Under a sampled protocol (DP-MSR) the cooperative input is
// a held state u^h_i (zero-order hold, set at sample instants).
//
// Plant state layout: [p~ (N); v (N); held u (N, sampled protocol only); exo states].
#include <Eigen/Sparse>
#include <vector>

#include "core/graph_types.hpp"
#include "core/signal.hpp"

namespace rescue::core {

enum class AttackMode { additive, replace };

// An attack that is active on the current interval: u^a = exo.output * w - kp p~_i - kv v_i
// (kp, kv are non-zero only for own-state feedback attacks).
// In R^d every axis shares exo.S and exo.output (so one plant matrix serves all axes) and
// starts the exosystem from its own state: axis_initial[a] (empty: exo.initial on the one
// axis). A law along a direction u is one exosystem started at u_a times its state; a law
// per axis is a stack of the axes' exosystems, each axis starting its own block.
struct AttackInput {
  int agent = 0;
  AttackMode mode = AttackMode::additive;
  Exosystem exo;
  double kp = 0, kv = 0;
  std::vector<Eigen::VectorXd> axis_initial;
  // The exosystem's start on each shadow column (events::SimulationSpec::shadows): the
  // part of axis_initial that is linear in the state (a feedback law's anchor); empty:
  // zero, the law being pure forcing.
  std::vector<Eigen::VectorXd> shadow_initial;
  const Eigen::VectorXd& initial(int axis) const {
    return axis_initial.empty() ? exo.initial : axis_initial[axis];
  }
};

struct Protocol {
  int agents = 0;
  double alpha = 1, gamma = 1;
  bool sampled = false;  // inputs held between samples (DP-MSR), else continuous consensus
};

class PlantLayout {
 public:
  PlantLayout(const Protocol& protocol, const std::vector<const AttackInput*>& attacks);
  int agents() const { return n_; }
  int position(int i) const { return i; }
  int velocity(int i) const { return n_ + i; }
  int held(int i) const { return 2 * n_ + i; }     // precondition: sampled protocol
  int exo(int k) const { return exo_offset_[k]; }  // k-th active attack's exo block
  int dim() const { return dim_; }

 private:
  int n_, dim_;
  std::vector<int> exo_offset_;
};

// The plant matrix for the current edge set and active attacks (null entries skipped).
Eigen::SparseMatrix<double> plant_matrix(const Protocol& protocol, const EdgeList& edges,
                                         const std::vector<const AttackInput*>& attacks);

}  // namespace rescue::core
