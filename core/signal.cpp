#include "core/signal.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace rescue::core {
namespace {

template <class... Ts>
struct Overloaded : Ts... {
  using Ts::operator()...;
};
template <class... Ts>
Overloaded(Ts...) -> Overloaded<Ts...>;  // clang 14 has no aggregate deduction yet

double samples_value(const Samples& s, double t) {
  if (s.times.empty()) return 0.0;
  if (t <= s.times.front()) return s.values.front();
  if (t >= s.times.back()) return s.values.back();
  auto k = std::upper_bound(s.times.begin(), s.times.end(), t) - s.times.begin();
  double t0 = s.times[k - 1], t1 = s.times[k];
  double w = (t - t0) / (t1 - t0);
  return s.values[k - 1] + w * (s.values[k] - s.values[k - 1]);
}

// State = [u, u', ..., u^(n)] of a polynomial shifted to s0; S is the shift (nilpotent).
Exosystem polynomial_at(const std::vector<double>& c, double s0) {
  const int n = std::max<int>(1, static_cast<int>(c.size()));
  Exosystem e{Eigen::MatrixXd::Zero(n, n), Eigen::RowVectorXd::Zero(n), Eigen::VectorXd::Zero(n)};
  for (int k = 0; k + 1 < n; ++k) e.S(k, k + 1) = 1.0;
  e.output(0) = 1.0;
  // k-th derivative at s0: sum_j c_j * j!/(j-k)! * s0^(j-k).
  for (int k = 0; k < static_cast<int>(c.size()); ++k) {
    double d = 0;
    for (int j = static_cast<int>(c.size()) - 1; j >= k; --j) {
      double falling = 1;
      for (int q = 0; q < k; ++q) falling *= (j - q);
      d = d * s0 + c[j] * falling;
    }
    e.initial(k) = d;
  }
  return e;
}

Exosystem samples_at(const Samples& s, double s0) {
  double slope = 0;
  if (!s.times.empty() && s0 >= s.times.front() && s0 < s.times.back()) {
    auto k = std::upper_bound(s.times.begin(), s.times.end(), s0) - s.times.begin();
    slope = (s.values[k] - s.values[k - 1]) / (s.times[k] - s.times[k - 1]);
  }
  return polynomial_at({samples_value(s, s0), slope}, 0.0);
}

Exosystem kronecker(const Exosystem& a, const Exosystem& b) {
  const int na = a.dim(), nb = b.dim();
  Exosystem e{Eigen::MatrixXd::Zero(na * nb, na * nb), Eigen::RowVectorXd::Zero(na * nb),
              Eigen::VectorXd::Zero(na * nb)};
  for (int i = 0; i < na; ++i)
    for (int j = 0; j < nb; ++j) {
      e.output(i * nb + j) = a.output(i) * b.output(j);
      e.initial(i * nb + j) = a.initial(i) * b.initial(j);
      for (int k = 0; k < na; ++k) e.S(i * nb + j, k * nb + j) += a.S(i, k);
      for (int k = 0; k < nb; ++k) e.S(i * nb + j, i * nb + k) += b.S(j, k);
    }
  return e;
}

}  // namespace

double evaluate(const Signal& signal, double s) {
  return std::visit(Overloaded{
                        [&](const Polynomial& p) {
                          double v = 0;
                          for (auto it = p.coefficients.rbegin(); it != p.coefficients.rend(); ++it)
                            v = v * s + *it;
                          return v;
                        },
                        [&](const Sinusoid& q) {
                          return q.amplitude *
                                 std::sin(2 * std::numbers::pi * q.frequency * s + q.phase);
                        },
                        [&](const Exponential& x) { return x.amplitude * std::exp(x.rate * s); },
                        [&](const Sum& x) {
                          double v = 0;
                          for (const auto& t : x.terms) v += evaluate(t, s);
                          return v;
                        },
                        [&](const Product& x) {
                          double v = 1;
                          for (const auto& f : x.factors) v *= evaluate(f, s);
                          return v;
                        },
                        [&](const Samples& x) { return samples_value(x, s); },
                    },
                    signal.kind);
}

double magnitude_bound(const Signal& signal, double duration) {
  const double d = std::max(0.0, duration);
  return std::visit(Overloaded{
                        [&](const Polynomial& p) {
                          double v = 0;
                          for (auto it = p.coefficients.rbegin(); it != p.coefficients.rend(); ++it)
                            v = v * d + std::abs(*it);
                          return v;
                        },
                        [&](const Sinusoid& q) { return std::abs(q.amplitude); },
                        [&](const Exponential& x) {
                          return std::abs(x.amplitude) * std::exp(std::max(x.rate, 0.0) * d);
                        },
                        [&](const Sum& x) {
                          double v = 0;
                          for (const auto& t : x.terms) v += magnitude_bound(t, d);
                          return v;
                        },
                        [&](const Product& x) {
                          double v = 1;
                          for (const auto& f : x.factors) v *= magnitude_bound(f, d);
                          return v;
                        },
                        [&](const Samples& x) {
                          double v = 0;
                          for (double y : x.values) v = std::max(v, std::abs(y));
                          return v;
                        },
                    },
                    signal.kind);
}

Exosystem exosystem_at(const Signal& signal, double s0) {
  return std::visit(
      Overloaded{
          [&](const Polynomial& p) { return polynomial_at(p.coefficients, s0); },
          [&](const Sinusoid& q) {
            // State [sin(theta), cos(theta)] with theta = omega s + phase.
            const double w = 2 * std::numbers::pi * q.frequency, th = w * s0 + q.phase;
            Exosystem e{Eigen::MatrixXd::Zero(2, 2), Eigen::RowVectorXd::Zero(2),
                        Eigen::VectorXd::Zero(2)};
            e.S(0, 1) = w;
            e.S(1, 0) = -w;
            e.output(0) = q.amplitude;
            e.initial << std::sin(th), std::cos(th);
            return e;
          },
          [&](const Exponential& x) {
            Exosystem e{Eigen::MatrixXd::Constant(1, 1, x.rate), Eigen::RowVectorXd::Ones(1),
                        Eigen::VectorXd::Constant(1, x.amplitude * std::exp(x.rate * s0))};
            return e;
          },
          [&](const Sum& x) {
            std::vector<std::pair<double, Exosystem>> parts;
            for (const auto& t : x.terms) parts.emplace_back(1.0, exosystem_at(t, s0));
            return weighted_sum(parts);
          },
          [&](const Product& x) {
            Exosystem e = polynomial_at({1.0}, 0.0);
            for (const auto& f : x.factors) e = kronecker(e, exosystem_at(f, s0));
            return e;
          },
          [&](const Samples& x) { return samples_at(x, s0); },
      },
      signal.kind);
}

std::int64_t exosystem_dim(const Signal& signal, std::int64_t cap) {
  const std::int64_t over = cap + 1;
  return std::visit(
      Overloaded{
          [](const Polynomial& p) { return std::max<std::int64_t>(1, std::ssize(p.coefficients)); },
          [](const Sinusoid&) { return std::int64_t{2}; },
          [](const Exponential&) { return std::int64_t{1}; },
          [&](const Sum& x) {
            std::int64_t n = 0;
            for (const auto& t : x.terms) n = std::min(over, n + exosystem_dim(t, cap));
            return n;
          },
          [&](const Product& x) {
            std::int64_t n = 1;
            for (const auto& f : x.factors) n = std::min(over, n * exosystem_dim(f, cap));
            return n;
          },
          [](const Samples&) { return std::int64_t{2}; },
      },
      signal.kind);
}

std::vector<double> breakpoints(const Signal& signal) {
  std::vector<double> out;
  std::visit(Overloaded{
                 [&](const Sum& x) {
                   for (const auto& t : x.terms) {
                     auto b = breakpoints(t);
                     out.insert(out.end(), b.begin(), b.end());
                   }
                 },
                 [&](const Product& x) {
                   for (const auto& f : x.factors) {
                     auto b = breakpoints(f);
                     out.insert(out.end(), b.begin(), b.end());
                   }
                 },
                 [&](const Samples& x) {
                   for (double t : x.times)
                     if (t > 0) out.push_back(t);
                 },
                 [](const auto&) {},
             },
             signal.kind);
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

Exosystem weighted_sum(const std::vector<std::pair<double, Exosystem>>& terms) {
  int n = 0;
  for (const auto& [w, e] : terms) n += e.dim();
  Exosystem out{Eigen::MatrixXd::Zero(n, n), Eigen::RowVectorXd::Zero(n), Eigen::VectorXd::Zero(n)};
  int at = 0;
  for (const auto& [w, e] : terms) {
    const int d = e.dim();
    out.S.block(at, at, d, d) = e.S;
    out.output.segment(at, d) = w * e.output;
    out.initial.segment(at, d) = e.initial;
    at += d;
  }
  return out;
}

}  // namespace rescue::core
