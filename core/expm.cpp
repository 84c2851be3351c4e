#include "core/expm.hpp"

#include <unsupported/Eigen/MatrixFunctions>

#include <array>
#include <cmath>
#include <limits>
#include <string>

#include "core/propagator.hpp"

namespace rescue::core {
namespace {

// theta_m for u = 2^-53 (Al-Mohy & Higham 2011, Table 3.1; Higham & Al-Mohy 2010, Table A.3).
struct Theta {
  int m;
  double theta;
};
constexpr std::array<Theta, 35> kTheta{{
    {1, 2.29e-16}, {2, 2.58e-8},  {3, 1.39e-5},  {4, 3.40e-4},  {5, 2.40e-3},  {6, 9.07e-3},
    {7, 2.38e-2},  {8, 5.00e-2},  {9, 8.96e-2},  {10, 1.44e-1}, {11, 2.14e-1}, {12, 3.00e-1},
    {13, 4.00e-1}, {14, 5.14e-1}, {15, 6.41e-1}, {16, 7.81e-1}, {17, 9.31e-1}, {18, 1.09},
    {19, 1.26},    {20, 1.44},    {21, 1.62},    {22, 1.82},    {23, 2.01},    {24, 2.22},
    {25, 2.43},    {26, 2.64},    {27, 2.86},    {28, 3.08},    {29, 3.31},    {30, 3.54},
    {35, 4.7},     {40, 6.0},     {45, 7.2},     {50, 8.5},     {55, 9.9},
}};
constexpr int kPMax = 8;

// || |A|^p ||_1 for p = 1..kPMax+1, by p products of the row vector 1^T with |A|.
std::array<double, kPMax + 2> abs_power_norms(const Eigen::SparseMatrix<double>& a) {
  Eigen::SparseMatrix<double> abs_t = a.cwiseAbs().transpose();
  Eigen::VectorXd w = Eigen::VectorXd::Ones(a.rows());
  std::array<double, kPMax + 2> out{};
  for (int p = 1; p <= kPMax + 1; ++p) {
    w = abs_t * w;
    out[p] = w.size() ? w.maxCoeff() : 0.0;
  }
  return out;
}

// f = exp(t (S + mu I)) b by the plan for t S: s substeps of m terms, then e^{t mu / s}.
// All planned terms are taken: the paper's early stop compares terms with the whole
// vector's norm, which truncates small components beside a huge one (an attacker at
// 1e62) -- the plan's bound then holds for every component.
template <class Sparse, class Dense>
Dense series(const Sparse& shifted, double mu, const TaylorPlan& plan, double t, const Dense& b) {
  if (too_stiff(plan))
    throw PropagationError("step too stiff for the Taylor series: " + std::to_string(plan.steps) +
                           " substeps of degree " + std::to_string(plan.degree) +
                           " (||t A|| too large, t = " + std::to_string(t) + " s)");
  const double eta = std::exp(t * mu / plan.steps);
  Dense f = b, v = b;
  for (int step = 0; step < plan.steps; ++step) {
    for (int j = 1; j <= plan.degree; ++j) {
      v = (t / (plan.steps * j)) * (shifted * v);
      f += v;
    }
    f *= eta;
    v = f;
  }
  return f;
}

template <class Sparse, class Dense>
Dense action(const Sparse& a, double t, const Dense& b) {
  const int n = static_cast<int>(a.rows());
  if (n == 0 || t == 0) return b;
  // Shift by mu = trace/n (Al-Mohy & Higham, section 3.1) to reduce the norm.
  const double mu = a.diagonal().sum() / n;
  Sparse identity(n, n);
  identity.setIdentity();
  const Sparse shifted = a - mu * identity;
  return series(shifted, mu, taylor_plan(Eigen::SparseMatrix<double>(shifted), t), t, b);
}

// ceil(x) steps, at least 1, clamped so the int conversion is defined for any x
// (a plan that long is refused as too stiff anyway).
double steps_for(double x) {
  constexpr double kMaxSteps = 1e9;
  return x > 1.0 ? std::min(kMaxSteps, std::ceil(x)) : 1.0;
}

}  // namespace

Eigen::MatrixXd expm(const Eigen::MatrixXd& a, double t) {
  return (a * t).exp();
}

TaylorPlan taylor_plan(double norm) {
  if (norm == 0) return {0, 1};
  TaylorPlan best{0, 0};
  double best_cost = std::numeric_limits<double>::infinity();
  for (const auto& [m, theta] : kTheta) {
    const double s = steps_for(norm / theta);
    if (m * s < best_cost) {
      best_cost = m * s;
      best = {m, static_cast<int>(s)};
    }
  }
  return best;
}

TaylorPlan taylor_plan(const Eigen::SparseMatrix<double>& a, double t) {
  return taylor_plan(abs_power_norms(a), t);
}

std::array<double, kPMax + 2> power_roots(const std::array<double, kPMax + 2>& norms) {
  std::array<double, kPMax + 2> roots{};
  roots[1] = norms[1];
  for (int p = 2; p <= kPMax + 1; ++p) roots[p] = std::pow(norms[p], 1.0 / p);
  return roots;
}

TaylorPlan taylor_plan(const std::array<double, kPMax + 2>& norms, double t) {
  return taylor_plan_from_roots(power_roots(norms), t);
}

TaylorPlan taylor_plan_from_roots(const std::array<double, kPMax + 2>& roots, double t) {
  const double at = std::abs(t);
  if (roots[1] * at == 0) return {0, 1};
  TaylorPlan best = taylor_plan(roots[1] * at);
  double best_cost = static_cast<double>(best.degree) * best.steps;
  for (int p = 2; p <= kPMax; ++p) {
    const double alpha = at * std::max(roots[p], roots[p + 1]);
    for (const auto& [m, theta] : kTheta) {
      if (p * (p - 1) > m + 1) continue;
      const double s = steps_for(alpha / theta);
      if (m * s < best_cost) {
        best_cost = m * s;
        best = {m, static_cast<int>(s)};
      }
    }
  }
  return best;
}

int taylor_degree_from_roots(const std::array<double, kPMax + 2>& roots, double t, int steps) {
  const double at = std::abs(t) / steps;
  if (roots[1] * at == 0) return 0;
  for (const auto& [m, theta] : kTheta) {
    if (roots[1] * at <= theta) return m;
    for (int p = 2; p <= kPMax && p * (p - 1) <= m + 1; ++p)
      if (at * std::max(roots[p], roots[p + 1]) <= theta) return m;
  }
  return -1;  // none: more substeps are needed
}

Eigen::VectorXd expmv(const Eigen::SparseMatrix<double>& a, double t, const Eigen::VectorXd& b) {
  return ExpmAction(a)(t, b);
}

ExpmAction::ExpmAction(const Eigen::SparseMatrix<double>& a) {
  const int n = static_cast<int>(a.rows());
  if (n == 0) return;
  mu_ = a.diagonal().sum() / n;
  Eigen::SparseMatrix<double> identity(n, n);
  identity.setIdentity();
  shifted_ = a - mu_ * identity;
  roots_ = power_roots(abs_power_norms(shifted_));
}

Eigen::VectorXd ExpmAction::operator()(double t, const Eigen::VectorXd& b) const {
  if (shifted_.rows() == 0 || t == 0) return b;
  return series(shifted_, mu_, taylor_plan_from_roots(roots_, t), t, b);
}

Eigen::MatrixXd expmv(const Eigen::SparseMatrix<double>& a, double t, const Eigen::MatrixXd& b) {
  // Row-major operands: each nonzero a_ik becomes one vectorised row update.
  using RowMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
  const Eigen::SparseMatrix<double, Eigen::RowMajor> rows = a;
  return action(rows, t, RowMatrix(b));
}

}  // namespace rescue::core
