#pragma once
// Matrix exponential and its action on vectors.
#include <Eigen/Dense>
#include <Eigen/Sparse>
#include <array>

namespace rescue::core {

// exp(t A) for a dense A: Eigen's MatrixFunctions (Pade scaling and squaring, Higham 2005).
Eigen::MatrixXd expm(const Eigen::MatrixXd& a, double t = 1.0);

// exp(t A) B without forming exp(t A): truncated Taylor series with the degree and
// scaling chosen for double precision from bounds on ||A^p||^(1/p) (Al-Mohy & Higham
// 2011, "Computing the action of the matrix exponential", Algorithm 3.2, with the
// upper bounds || |A|^p ||_1 in place of the 1-norm estimates, and without the early
// stop, which is unsafe for vectors mixing scales). B may have many columns.
Eigen::VectorXd expmv(const Eigen::SparseMatrix<double>& a, double t, const Eigen::VectorXd& b);
Eigen::MatrixXd expmv(const Eigen::SparseMatrix<double>& a, double t, const Eigen::MatrixXd& b);

// exp(t A) b for many t and one A (root finding on a trajectory): the shift and the
// power bounds are computed once; expmv(a, t, b) is ExpmAction(a)(t, b).
class ExpmAction {
 public:
  explicit ExpmAction(const Eigen::SparseMatrix<double>& a);
  Eigen::VectorXd operator()(double t, const Eigen::VectorXd& b) const;

 private:
  Eigen::SparseMatrix<double> shifted_;  // A - mu I, mu = trace / n
  double mu_ = 0;
  std::array<double, 10> roots_{};  // power_roots of || |A - mu I|^p ||_1
};

// Taylor degree m and number of steps s of the algorithm for t A (exposed for tests).
struct TaylorPlan {
  int degree = 0, steps = 1;
};
// Past this many terms (degree * steps) ||t A|| is near 1e5: the step is far too stiff
// for a Taylor series to be trusted, and expmv throws core::PropagationError.
inline constexpr double kMaxTaylorTerms = 1e6;
inline bool too_stiff(const TaylorPlan& p) {
  return static_cast<double>(p.degree) * p.steps > kMaxTaylorTerms;
}
TaylorPlan taylor_plan(double norm1);                                    // from ||t A||_1 alone
TaylorPlan taylor_plan(const Eigen::SparseMatrix<double>& a, double t);  // with the ||A^p|| bounds
// From norms[p] >= ||A^p||_1, p = 1..9 (norms[0] unused).
TaylorPlan taylor_plan(const std::array<double, 10>& norms, double t);
// From roots[p] = norms[p]^(1/p) (power_roots), for plans made many times from the
// same bounds: the plan, and the least degree that meets the same criterion with
// `steps` substeps fixed (0 if t A = 0; -1 if no degree of the table does: too few
// substeps, never when steps is at least the plan's own).
std::array<double, 10> power_roots(const std::array<double, 10>& norms);
TaylorPlan taylor_plan_from_roots(const std::array<double, 10>& roots, double t);
int taylor_degree_from_roots(const std::array<double, 10>& roots, double t, int steps);

}  // namespace rescue::core
