#pragma once
// Certified first crossings on a closed-form linear trajectory z(s) = e^{M s} z0.
//
// A scalar of interest (a pair's distance, a residual) is a Taylor model (Berz & Makino
// 1998, "Verified integration of ODEs and flows using differential algebraic methods on
// high-order Taylor models"): a polynomial of degree K - 1 in s plus a bound on the
// remainder. The remainder is Lagrange's, with the K-th derivative bounded over the
// whole step by the logarithmic norm (Dahlquist 1958; Soderlind 2006):
//     ||M^K z(xi)||_inf = ||e^{M xi} M^K z0||_inf <= e^{mu_inf(M) xi} ||M^K z0||_inf.
// The range of the polynomial over a sub-interval is bounded by its centred form (the
// polynomial shifted to the sub-interval's midpoint), so each sub-interval is proved
// free of a crossing or is split: a branch-and-bound on the nanosecond grid.
//
// Floating-point rounding is covered by a relative margin (kRoundingMargin) added to
// the error of every model, not by interval arithmetic.
#include <Eigen/Dense>
#include <Eigen/Sparse>
#include <array>
#include <cstdint>
#include <optional>
#include <utility>

namespace rescue::core {

// mu_inf(M) = max_i (m_ii + sum_{j != i} |m_ij|), so ||e^{M s}||_inf <= e^{mu_inf s}, s >= 0.
double log_norm_inf(const Eigen::SparseMatrix<double>& m);

// A diagonal scaling D and mu_inf(D^-1 M D): in the norm ||x||_D = max_i |x_i| / d_i the
// same bound holds with this log norm. D balances the off-diagonal row and column sums
// (Osborne 1960, "On pre-conditioning of matrices"), which keeps a badly scaled input (an
// attack signal of amplitude 1e10 times a factor 1e-10) from inflating the log norm.
struct LogNormScaling {
  Eigen::VectorXd d;
  double log_norm = 0;
};
LogNormScaling balanced_log_norm(const Eigen::SparseMatrix<double>& m);

// Relative margin for rounding in coefficients, shifts and Horner sums (of the sum of
// the magnitudes of the terms; 2K unit roundoffs at K = 24 are 5e-15).
inline constexpr double kRoundingMargin = 3e-14;

inline constexpr int kMaxTaylorOrder = 24;
// A model's terms: a product of two models of kMaxTaylorOrder terms fits whole.
inline constexpr int kMaxModelTerms = 2 * kMaxTaylorOrder - 1;

// A scalar function on [0, h] known as p(s) + e with |e| <= error (coefficients ascending).
struct TaylorModel {
  std::array<double, kMaxModelTerms> coef{};
  int terms = 0;  // p has degree terms - 1
  double error = 0;

  double value(double s) const;
  // Bounds of p (without the error) over [a, b].
  std::pair<double, double> range(double a, double b) const;
  // sum_k |c_k| h^k: the scale of the rounding in p over [0, h].
  double magnitude(double h) const;
};

// Taylor-model arithmetic over [0, h] (Berz & Makino 1998): a weighted sum, and a product
// (kept whole: truncating it would bound terms that cancel, cos^2 + sin^2, one by one).
// For norms of vectors (distances and residuals in R^d: sums of squares against r^2).
// Precondition of product: a.terms + b.terms - 1 <= kMaxModelTerms.
TaylorModel linear_combination(const TaylorModel& a, double wa, const TaylorModel& b, double wb,
                               double h);
TaylorModel product(const TaylorModel& a, const TaylorModel& b, double h);
// The model of f(s0 + t) over t in [0, h] (s0 + h within f's interval): the polynomial
// shifted by synthetic division, the error kept and the shift's rounding added.
TaylorModel shifted(const TaylorModel& f, double s0, double h);

// The Taylor coefficients of every component of z(s) = e^{M s} z0 at s = 0, and a step
// h with an order K whose remainder bound is small.
class LinearTaylor {
 public:
  // Keeps a reference to m: it must outlive the LinearTaylor.
  LinearTaylor(const Eigen::SparseMatrix<double>& m, const LogNormScaling& scaling,
               const Eigen::VectorXd& z0);

  // Picks the order K and the largest h <= h_max whose remainder bound is <= target
  // (h may be below what a caller's grid can use: remainder(h) is then still a bound).
  double choose_step(double target, double h_max);
  // The same on a grid: the most whole grid steps, between 1 and max_steps, within the
  // step choose_step gives (1 when even that is shorter than one grid step).
  std::int64_t choose_grid_steps(double target, std::int64_t max_steps, double grid);
  int order() const { return order_; }
  // z_i^{(k)}(0) / k!.
  double coefficient(int k, int i) const { return coef_(i, k); }
  // Bound on |z_i(s) - sum_{k < K} c_{k,i} s^k| over s in [0, h] is scale(i) * remainder(h).
  double remainder(double h) const;
  double scale(int i) const { return scaling_.d[i]; }

  // The model of sum_i weight_i z_i(s) + offset over [0, h] (remainder scaled by sum |w|,
  // rounding margin included).
  template <class Weights>
  TaylorModel model(const Weights& weights, double offset, double h) const;

 private:
  void compute_through(int k);  // coefficients up to order k (computed when first needed)

  const Eigen::SparseMatrix<double>& m_;
  LogNormScaling scaling_;
  Eigen::MatrixXd coef_;  // column k: M^k z0 / k!, for k <= computed_
  int computed_ = 0;
  std::array<double, kMaxTaylorOrder + 1> norm_{};  // ||column k||_D
  double log_norm_ = 0;                             // mu_inf(D^-1 M D)
  int order_ = 0;  // until choose_step: the zero polynomial, remainder e^{mu h} ||z0||
};

// The first grid instant n * grid, n in [1, n_end], at which f reaches zero (f >= 0, or
// f > 0 when `strict`), f < 0 being proved at every instant before it except where p
// stays within f.error of zero (a stretch of f <= 2 error, which may be passed over).
// The instant returned is where p changes sign (bisection on the grid), after the last
// instant proved clear and at or before the first proved reached. Precondition: f has
// not reached zero at s = 0.
std::optional<std::int64_t> first_reach(const TaylorModel& f, std::int64_t n_end, double grid,
                                        bool strict);

// ---- implementation --------------------------------------------------------------

template <class Weights>
TaylorModel LinearTaylor::model(const Weights& weights, double offset, double h) const {
  TaylorModel f;
  f.terms = order_;
  double scale = 0;
  for (const auto& [index, w] : weights) {
    for (int k = 0; k < order_; ++k) f.coef[k] += w * coef_(index, k);
    scale += std::abs(w) * scaling_.d[index];
  }
  f.coef[0] += offset;
  double magnitude = std::abs(offset);
  for (const auto& [index, w] : weights) {
    double hk = 1;
    for (int k = 0; k < order_; ++k, hk *= h) magnitude += std::abs(w * coef_(index, k)) * hk;
  }
  f.error = scale * remainder(h) + kRoundingMargin * magnitude;
  return f;
}

}  // namespace rescue::core
