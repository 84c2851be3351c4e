#pragma once
// A set of initial states around the scenario's own x̄(0), and the exact extremes over it
// of a norm that is affine in x(0) (docs/reach.md).
//
// Perturbations are stored per shadow column and axis: delta(k, a) changes plant
// coordinate shadow_coordinates()[k] (p~ or v of one agent) on axis a. A quantity of
// the run in R^d (a residual, p~_i - p~_j, v_i) is then
//   value_a(delta) = nominal_a + sum_k linear_k delta(k, a),
// the same linear part on every axis (the team's system is the Kronecker product with
// I_d), which makes its extremes over a ball or a box closed forms (initial_set.cpp).
#include <Eigen/Dense>

#include <vector>

namespace rescue::core {

struct InitialSet {
  enum class Kind { ball, box };
  Kind kind = Kind::ball;
  double radius = 0;  // ball: ||x(0) - x̄(0)||_2 <= radius over every perturbed coordinate
  // box: |x(0) - x̄(0)| <= half-width per coordinate, in the spec's layout (axis a of
  // agent i at a * agents + i)
  std::vector<double> position_half_width, velocity_half_width;
  bool positions_only = false;  // the velocities stay at x̄'s
};

// The plant coordinates the set perturbs: the positions 0..N-1, then (unless
// positions_only) the velocities N..2N-1.
std::vector<int> shadow_coordinates(int agents, bool positions_only);

// Where the extremes of ||value|| over the set are: the value and the perturbation that
// attains it (shadows x axes).
struct Extreme {
  double value = 0;
  Eigen::MatrixXd delta;
};

class SetGeometry {
 public:
  SetGeometry(const InitialSet& set, int agents, int dimension);
  int columns() const { return static_cast<int>(coordinates_.size()); }
  int dimension() const { return dimension_; }
  const std::vector<int>& coordinates() const { return coordinates_; }
  const InitialSet& set() const { return set_; }

  // The largest and smallest ||value|| over the set (value as above; `nominal` has
  // dimension() entries, `linear` columns()). Cheap: no perturbation is formed.
  double max(const double* nominal, const double* linear) const;
  double min(const double* nominal, const double* linear) const;
  // The same with a perturbation that attains each.
  Extreme argmax(const double* nominal, const double* linear) const;
  Extreme argmin(const double* nominal, const double* linear) const;

 private:
  double half_width(int column, int axis) const;
  // Per axis, sum_k |linear_k| w(k, a): the box's support of the linear part.
  void spread(const double* linear, std::vector<double>& rho) const;
  InitialSet set_;
  int agents_, dimension_;
  std::vector<int> coordinates_;
};

}  // namespace rescue::core
