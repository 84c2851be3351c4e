#include "core/expm.hpp"

#include <unsupported/Eigen/MatrixFunctions>

#include <array>
#include <cmath>
#include <limits>

namespace rescue::core {
namespace {

// theta_m for u = 2^-53 (Al-Mohy & Higham 2011, Table 3.1 / Higham & Al-Mohy 2010, Table A.3).
struct Theta {
  int m;
  double theta;
};
constexpr std::array<Theta, 35> kTheta{{
    {1, 2.29e-16}, {2, 2.58e-8}, {3, 1.39e-5}, {4, 3.40e-4}, {5, 2.40e-3},  {6, 9.07e-3},
    {7, 2.38e-2},  {8, 5.00e-2}, {9, 8.96e-2}, {10, 1.44e-1}, {11, 2.14e-1}, {12, 3.00e-1},
    {13, 4.00e-1}, {14, 5.14e-1}, {15, 6.41e-1}, {16, 7.81e-1}, {17, 9.31e-1}, {18, 1.09},
    {19, 1.26},    {20, 1.44},   {21, 1.62},   {22, 1.82},   {23, 2.01},   {24, 2.22},
    {25, 2.43},    {26, 2.64},   {27, 2.86},   {28, 3.08},   {29, 3.31},   {30, 3.54},
    {35, 4.7},     {40, 6.0},    {45, 7.2},    {50, 8.5},    {55, 9.9},
}};

double norm1(const Eigen::SparseMatrix<double>& a) {
  double best = 0;
  for (int k = 0; k < a.outerSize(); ++k) {
    // Column sums need column-major storage; SparseMatrix<double> is column-major by default.
    double s = 0;
    for (Eigen::SparseMatrix<double>::InnerIterator it(a, k); it; ++it) s += std::abs(it.value());
    best = std::max(best, s);
  }
  return best;
}

}  // namespace

Eigen::MatrixXd expm(const Eigen::MatrixXd& a, double t) { return (a * t).exp(); }

TaylorPlan taylor_plan(double norm) {
  if (norm == 0) return {0, 1};
  TaylorPlan best{0, 0};
  double best_cost = std::numeric_limits<double>::infinity();
  for (const auto& [m, theta] : kTheta) {
    const double s = std::ceil(norm / theta);
    if (m * s < best_cost) {
      best_cost = m * s;
      best = {m, static_cast<int>(std::max(1.0, s))};
    }
  }
  return best;
}

Eigen::VectorXd expmv(const Eigen::SparseMatrix<double>& a, double t, const Eigen::VectorXd& b) {
  const int n = static_cast<int>(a.rows());
  if (n == 0 || t == 0) return b;
  // Shift by mu = trace/n (Al-Mohy & Higham, section 3.1) to reduce the norm.
  double mu = 0;
  for (int i = 0; i < n; ++i) mu += a.coeff(i, i);
  mu /= n;
  Eigen::SparseMatrix<double> shifted = a;
  for (int i = 0; i < n; ++i) shifted.coeffRef(i, i) -= mu;
  const TaylorPlan plan = taylor_plan(std::abs(t) * norm1(shifted));
  const double tol = std::ldexp(1.0, -53);
  const double eta = std::exp(t * mu / plan.steps);
  Eigen::VectorXd f = b, v = b;
  for (int step = 0; step < plan.steps; ++step) {
    double c1 = v.lpNorm<Eigen::Infinity>();
    for (int j = 1; j <= plan.degree; ++j) {
      v = (t / (plan.steps * j)) * (shifted * v);
      const double c2 = v.lpNorm<Eigen::Infinity>();
      f += v;
      if (c1 + c2 <= tol * f.lpNorm<Eigen::Infinity>()) break;
      c1 = c2;
    }
    f *= eta;
    v = f;
  }
  return f;
}

}  // namespace rescue::core
