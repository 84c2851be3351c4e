#include "core/crossings.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

namespace rescue::core {

double log_norm_inf(const Eigen::SparseMatrix<double>& m) {
  Eigen::VectorXd row = Eigen::VectorXd::Zero(m.rows());
  for (int k = 0; k < m.outerSize(); ++k)
    for (Eigen::SparseMatrix<double>::InnerIterator it(m, k); it; ++it)
      row[it.row()] += it.row() == it.col() ? it.value() : std::abs(it.value());
  return m.rows() > 0 ? row.maxCoeff() : 0.0;
}

LogNormScaling balanced_log_norm(const Eigen::SparseMatrix<double>& m) {
  const auto n = m.rows();
  LogNormScaling out{Eigen::VectorXd::Ones(n), log_norm_inf(m)};
  Eigen::VectorXd d = out.d, row(n), col(n), sums(n);
  for (int sweep = 0; sweep < 8; ++sweep) {
    row.setZero();
    col.setZero();
    for (int k = 0; k < m.outerSize(); ++k)  // column k: entries m_ik
      for (Eigen::SparseMatrix<double>::InnerIterator it(m, k); it; ++it)
        if (it.row() != it.col()) {
          row[it.row()] += std::abs(it.value()) * d[k];  // row i of D^-1 M D, times d_i
          col[k] += std::abs(it.value()) / d[it.row()];  // column k of it, divided by d_k
        }
    for (Eigen::Index i = 0; i < n; ++i)
      if (row[i] > 0 && col[i] > 0)
        d[i] = std::exp2(std::round(0.5 * std::log2(row[i] / col[i])));  // a power of two
    sums.setZero();
    for (int k = 0; k < m.outerSize(); ++k)
      for (Eigen::SparseMatrix<double>::InnerIterator it(m, k); it; ++it)
        sums[it.row()] +=
            it.row() == it.col() ? it.value() : std::abs(it.value()) * d[k] / d[it.row()];
    const double mu = n > 0 ? sums.maxCoeff() : 0.0;
    if (mu < out.log_norm) out = {d, mu};
  }
  return out;
}

double TaylorModel::value(double s) const {
  double v = 0;
  for (int k = terms - 1; k >= 0; --k) v = v * s + coef[k];
  return v;
}

std::pair<double, double> TaylorModel::range(double a, double b) const {
  if (a == b) {
    const double v = value(a);
    return {v, v};
  }
  // Centred form: q(t) = p(m + t), |t| <= r, by repeated synthetic division (Taylor shift).
  const double m = 0.5 * (a + b), r = 0.5 * (b - a);
  std::array<double, kMaxModelTerms> q = coef;
  for (int i = 0; i < terms; ++i)
    for (int k = terms - 2; k >= i; --k) q[k] += m * q[k + 1];
  double spread = 0, rk = 1;
  for (int k = 1; k < terms; ++k) {
    rk *= r;
    spread += std::abs(q[k]) * rk;
  }
  // The shift's own rounding, relative to the terms it summed.
  double scale = 0, mk = 1;
  for (int k = 0; k < terms; ++k, mk *= std::max(std::abs(a), std::abs(b)))
    scale += std::abs(coef[k]) * mk;
  spread += kRoundingMargin * scale;
  return {q[0] - spread, q[0] + spread};
}

double TaylorModel::magnitude(double h) const {
  double s = 0, hk = 1;
  for (int k = 0; k < terms; ++k, hk *= h) s += std::abs(coef[k]) * hk;
  return s;
}

TaylorModel linear_combination(const TaylorModel& a, double wa, const TaylorModel& b, double wb,
                               double h) {
  TaylorModel f;
  f.terms = std::max(a.terms, b.terms);
  double magnitude = 0, hk = 1;  // of the terms over [0, h]
  for (int k = 0; k < f.terms; ++k, hk *= h) {
    f.coef[k] = wa * a.coef[k] + wb * b.coef[k];
    magnitude += (std::abs(wa * a.coef[k]) + std::abs(wb * b.coef[k])) * hk;
  }
  f.error = std::abs(wa) * a.error + std::abs(wb) * b.error + kRoundingMargin * magnitude;
  return f;
}

TaylorModel product(const TaylorModel& a, const TaylorModel& b, double h) {
  TaylorModel f;
  if (a.terms + b.terms - 1 > kMaxModelTerms)
    throw std::logic_error("product: more terms than a TaylorModel holds");
  f.terms = std::max(1, a.terms + b.terms - 1);
  double magnitude = 0;
  std::array<double, kMaxModelTerms> hk{};
  hk[0] = 1;
  for (int k = 1; k < kMaxModelTerms; ++k) hk[k] = hk[k - 1] * h;
  for (int i = 0; i < a.terms; ++i)
    for (int j = 0; j < b.terms; ++j) {
      const double c = a.coef[i] * b.coef[j];
      f.coef[i + j] += c;
      magnitude += std::abs(c) * hk[i + j];
    }
  // (p + e)(q + d) - p q = p d + q e + e d, |p| <= magnitude(h) on [0, h].
  f.error = a.magnitude(h) * b.error + b.magnitude(h) * a.error + a.error * b.error +
            kRoundingMargin * magnitude;
  return f;
}

TaylorModel shifted(const TaylorModel& f, double s0, double h) {
  TaylorModel g = f;
  for (int i = 0; i < g.terms; ++i)
    for (int k = g.terms - 2; k >= i; --k) g.coef[k] += s0 * g.coef[k + 1];
  g.error = f.error + kRoundingMargin * (f.magnitude(s0 + h) + g.magnitude(h));
  return g;
}

LinearTaylor::LinearTaylor(const Eigen::SparseMatrix<double>& m, const LogNormScaling& scaling,
                           const Eigen::VectorXd& z0)
    : m_(m), scaling_(scaling), coef_(z0.size(), kMaxTaylorOrder + 1), log_norm_(scaling.log_norm) {
  coef_.col(0) = z0;
  norm_[0] = z0.size() > 0 ? z0.cwiseAbs().cwiseQuotient(scaling.d).maxCoeff() : 0.0;
}

void LinearTaylor::compute_through(int k) {
  for (; computed_ < k; ++computed_) {
    const int q = computed_ + 1;
    coef_.col(q).noalias() = m_ * coef_.col(q - 1);
    coef_.col(q) /= static_cast<double>(q);
    norm_[q] =
        coef_.rows() > 0 ? coef_.col(q).cwiseAbs().cwiseQuotient(scaling_.d).maxCoeff() : 0.0;
  }
}

double LinearTaylor::remainder(double h) const {
  if (norm_[order_] == 0 || h == 0) return 0;  // an exact polynomial (never inf * 0)
  return std::exp(std::max(log_norm_, 0.0) * h + std::log(norm_[order_]) + order_ * std::log(h));
}

double LinearTaylor::choose_step(double target, double h_max) {
  // For each order K, the h where log R(h) = mu+ h + log ||c_K|| + K log h meets log target.
  // It is increasing and concave in h, so a Newton step from above (the root without
  // the exponential factor) lands at or below the root.
  const double mu = std::max(log_norm_, 0.0), log_target = std::log(target);
  double best_h = -1;
  int best_k = kMaxTaylorOrder;
  // Orders 8, 12, ..., 24, the higher ones only while the step falls short of h_max.
  for (int k = 8; k <= kMaxTaylorOrder && best_h < h_max; k += 4) {
    compute_through(k);
    double h = h_max;
    if (norm_[k] > 0) {
      const double rhs = log_target - std::log(norm_[k]);
      h = std::exp(rhs / k);
      for (int round = 0; round < 8; ++round) {
        const double f = mu * h + k * std::log(h) - rhs;
        if (f <= 0) break;
        h -= f / (mu + k / h);
      }
      h = std::min(h * (1 - 1e-9), h_max);
    }
    if (h > best_h) {
      best_h = h;
      best_k = k;
    }
  }
  order_ = best_k;
  // Rounding may leave the bound a hair above the target: step back until it holds.
  while (best_h > 0 && remainder(best_h) > target) best_h *= 0.99;
  return std::max(best_h, 0.0);
}

std::int64_t LinearTaylor::choose_grid_steps(double target, std::int64_t max_steps, double grid) {
  const double h_max = static_cast<double>(max_steps) * grid;
  const double h = choose_step(target, h_max);
  if (h >= h_max) return max_steps;  // not floor(h_max / grid), which may round to one short
  return std::clamp<std::int64_t>(static_cast<std::int64_t>(std::floor(h / grid)), 1, max_steps);
}

namespace {

bool reached(double v, bool strict) {
  return strict ? v > 0 : v >= 0;
}

// Between `clear` (not reached) and `hit` (reached): the grid instant where p's sign turns.
std::int64_t locate(const TaylorModel& f, std::int64_t clear, std::int64_t hit, double grid,
                    bool strict) {
  while (hit - clear > 1) {
    const std::int64_t mid = clear + (hit - clear) / 2;
    if (reached(f.value(static_cast<double>(mid) * grid), strict))
      hit = mid;
    else
      clear = mid;
  }
  return hit;
}

}  // namespace

std::optional<std::int64_t> first_reach(const TaylorModel& f, std::int64_t n_end, double grid,
                                        bool strict) {
  if (n_end < 1) return std::nullopt;
  const double e = f.error;
  std::int64_t clear = 0;  // the latest instant where f < 0 is proved (0: the start)
  struct Span {
    std::int64_t a, b;
  };
  std::vector<Span> todo{{1, n_end}};  // a stack: the earlier half on top
  while (!todo.empty()) {
    const Span s = todo.back();
    todo.pop_back();
    const auto [lo, hi] = f.range(static_cast<double>(s.a) * grid, static_cast<double>(s.b) * grid);
    if (hi + e < 0) {
      clear = s.b;
      continue;
    }
    if (hi <= e) continue;  // within the error band of zero: may be passed over
    if (lo - e > 0) return locate(f, clear, s.a, grid, strict);
    if (s.a == s.b) continue;  // only for a NaN error (callers refuse those): never loop
    const std::int64_t mid = s.a + (s.b - s.a) / 2;
    todo.push_back({mid + 1, s.b});
    todo.push_back({s.a, mid});
  }
  return std::nullopt;
}

}  // namespace rescue::core
