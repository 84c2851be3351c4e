// core/crossings: Taylor models of linear trajectories and the certified first crossing,
// against analytic solutions and brute-force evaluation on the nanosecond grid.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <optional>

#include "core/crossings.hpp"

using namespace rescue::core;

namespace {

constexpr double kGrid = 1e-9;

// z' = [[-sigma, omega], [-omega, -sigma]] z: z(s) = e^{-sigma s} (cos ws, -sin ws) from (1, 0).
Eigen::SparseMatrix<double> damped_rotation(double sigma, double omega) {
  Eigen::SparseMatrix<double> m(2, 2);
  m.insert(0, 0) = -sigma;
  m.insert(0, 1) = omega;
  m.insert(1, 0) = -omega;
  m.insert(1, 1) = -sigma;
  return m;
}

// The first n in [1, n_end] with f(n grid) >= 0 (or > 0), by evaluating every instant.
template <class F>
std::optional<std::int64_t> brute_force(F f, std::int64_t n_end, bool strict) {
  for (std::int64_t n = 1; n <= n_end; ++n) {
    const long double v = f(static_cast<long double>(n) * kGrid);
    if (strict ? v > 0 : v >= 0) return n;
  }
  return std::nullopt;
}

TaylorModel polynomial(std::initializer_list<double> c, double error = 0) {
  TaylorModel f;
  for (double x : c) f.coef[f.terms++] = x;
  f.error = error;
  return f;
}

}  // namespace

TEST(LinearTaylor, PolynomialAndRemainderEncloseTheAnalyticTrajectory) {
  for (double sigma : {0.5, -0.5}) {  // decaying, and growing (the log norm is then > 0)
    const double omega = 2 * M_PI * 200;
    const auto m = damped_rotation(sigma, omega);
    LinearTaylor taylor(m, balanced_log_norm(m), Eigen::Vector2d(1, 0));
    const double target = 1e-13;
    const double h = taylor.choose_step(target, 0.01);
    ASSERT_GT(h, 1e-5);
    EXPECT_LE(taylor.remainder(h), target);
    double worst = 0;
    for (int q = 0; q <= 200; ++q) {
      const double s = h * q / 200;
      const double exact[2] = {std::exp(-sigma * s) * std::cos(omega * s),
                               -std::exp(-sigma * s) * std::sin(omega * s)};
      for (int i = 0; i < 2; ++i) {
        const std::array<std::pair<int, double>, 1> w{{{i, 1.0}}};
        const TaylorModel f = taylor.model(w, 0.0, h);
        const double miss = std::abs(f.value(s) - exact[i]);
        EXPECT_LE(miss, f.error) << "sigma " << sigma << " s " << s;
        worst = std::max(worst, miss);
      }
    }
    EXPECT_LT(worst, 1e-13);
  }
}

TEST(LinearTaylor, AnExactPolynomialTrajectoryHasNoRemainder) {
  Eigen::SparseMatrix<double> m(3, 3);  // p' = v, v' = a, a' = 0
  m.insert(0, 1) = 1;
  m.insert(1, 2) = 1;
  LinearTaylor taylor(m, balanced_log_norm(m), Eigen::Vector3d(1, -2, 3));
  const double h = taylor.choose_step(1e-15, 5.0);
  EXPECT_EQ(h, 5.0);
  EXPECT_EQ(taylor.remainder(h), 0.0);
  const std::array<std::pair<int, double>, 1> w{{{0, 1.0}}};
  EXPECT_NEAR(taylor.model(w, 0.0, h).value(2.0), 1 - 4 + 6, 1e-14);
}

TEST(LinearTaylor, TheLogarithmicNormIsTheLargestRowOfDiagonalPlusOffDiagonalMagnitudes) {
  Eigen::SparseMatrix<double> m(2, 2);
  m.insert(0, 0) = -3;
  m.insert(0, 1) = 1;
  m.insert(1, 0) = -4;
  m.insert(1, 1) = 2;
  EXPECT_EQ(log_norm_inf(m), 6.0);  // row 1: 2 + 4
}

TEST(FirstReach, FindsTheFirstGridInstantOfASinusoidAgainstBruteForce) {
  const double omega = 2 * M_PI * 200;
  const auto m = damped_rotation(0.0, omega);
  int found = 0;
  for (double level : {0.3, 0.9, 0.99, -0.5}) {
    LinearTaylor taylor(m, balanced_log_norm(m), Eigen::Vector2d(0, 1));  // z0 = sin(w s) at s = 0
    const double h = taylor.choose_step(1e-14, 1.2e-3);
    const auto steps = static_cast<std::int64_t>(h / kGrid);
    // f(s) = sin(w s) - level, from z = (sin, cos): component 0 from (0, 1) is sin(w s).
    const std::array<std::pair<int, double>, 1> w{{{0, 1.0}}};
    const TaylorModel f = taylor.model(w, -level, kGrid * static_cast<double>(steps));
    if (f.value(0) >= 0) continue;  // precondition: not reached at the start
    const auto got = first_reach(f, steps, kGrid, false);
    const auto want = brute_force(
        [&](long double s) { return std::sin(static_cast<long double>(omega) * s) - level; }, steps,
        false);
    ASSERT_EQ(got.has_value(), want.has_value()) << "level " << level;
    if (!got) continue;
    EXPECT_NEAR(static_cast<double>(*got), static_cast<double>(*want), 1) << level;
    ++found;
  }
  EXPECT_EQ(found, 3);
}

TEST(FirstReach, AnInAndOutExcursionInsideOnePieceIsFound) {
  // f(s) = depth - c (s - s0)^2: above zero for 1.4 us around s0 = 4.3 ms, in a 10 ms
  // interval (the former search split it into four 2.5 ms pieces and saw none of it).
  const double s0 = 4.3e-3, c = 1e3, depth = 5e-10;
  const TaylorModel f = polynomial({depth - c * s0 * s0, 2 * c * s0, -c});
  const std::int64_t steps = 10'000'000;
  const auto got = first_reach(f, steps, kGrid, false);
  ASSERT_TRUE(got);
  const double first = s0 - std::sqrt(depth / c);
  EXPECT_NEAR(static_cast<double>(*got) * kGrid, first, 1.5e-9);
}

TEST(FirstReach, ExcursionsWithinTheErrorBandMayBePassedOverDeeperOnesNever) {
  const double s0 = 2e-3, c = 1e2, error = 1e-12;
  auto excursion = [&](double depth) {
    return polynomial({depth - c * s0 * s0, 2 * c * s0, -c}, error);
  };
  EXPECT_FALSE(first_reach(excursion(0.5 * error), 4'000'000, kGrid, false));
  for (double depth : {2.5 * error, 10 * error, 1e-6}) {
    const auto got = first_reach(excursion(depth), 4'000'000, kGrid, false);
    ASSERT_TRUE(got) << depth;
    EXPECT_NEAR(static_cast<double>(*got) * kGrid, s0 - std::sqrt(depth / c), 2e-9) << depth;
  }
}

TEST(FirstReach, ATangencyNeverReachesAStrictCondition) {
  // f(s) = -(s - s0)^2 touches zero at s0 (a grid instant) and never exceeds it.
  const double s0 = 1e-3;
  const TaylorModel f = polynomial({-s0 * s0, 2 * s0, -1});
  EXPECT_FALSE(first_reach(f, 2'000'000, kGrid, true));
}

TEST(FirstReach, RangeEnclosesThePolynomialOnEverySubinterval) {
  const TaylorModel f = polynomial({0.3, -2, 5, -1, 0.25});
  for (double a : {0.0, 0.4, 1.7})
    for (double b : {a + 1e-6, a + 0.1, a + 1.3}) {
      const auto [lo, hi] = f.range(a, b);
      for (int q = 0; q <= 100; ++q) {
        const double v = f.value(a + (b - a) * q / 100);
        EXPECT_LE(lo, v);
        EXPECT_GE(hi, v);
      }
    }
}

// The squared norm of the damped rotation, |z(s)|^2 = e^{-2 sigma s}, from the product and
// sum of its components' Taylor models: the enclosure holds on the whole step, and its
// error is of the order of the components' (a truncated product would bound the terms of
// cos^2 and sin^2 that cancel one by one: 1e-6 at omega = 30).
TEST(TaylorArithmetic, TheSquaredNormOfATrajectoryIsEnclosedByProductsAndSums) {
  for (double omega : {1.0, 30.0}) {
    const double sigma = 0.4;
    const Eigen::SparseMatrix<double> m = damped_rotation(sigma, omega);
    const LogNormScaling scaling = balanced_log_norm(m);
    LinearTaylor taylor(m, scaling, Eigen::Vector2d(1.0, 0.0));
    const double h = taylor.choose_step(1e-12, 1.0);
    const std::array<std::pair<int, double>, 1> x{{{0, 1.0}}}, y{{{1, 1.0}}};
    const TaylorModel zx = taylor.model(x, 0.0, h), zy = taylor.model(y, 0.0, h);
    const TaylorModel square =
        linear_combination(product(zx, zx, h), 1.0, product(zy, zy, h), 1.0, h);
    EXPECT_LE(square.terms, kMaxModelTerms);
    EXPECT_LT(square.error, 1e-10) << omega;
    for (int q = 0; q <= 200; ++q) {
      const double s = h * q / 200;
      EXPECT_LE(std::abs(square.value(s) - std::exp(-2 * sigma * s)), square.error)
          << omega << " " << s;
    }
  }
}

TEST(TaylorArithmetic, AProductBoundsTheFactorsErrors) {
  // (1 + s + e1)(2 - s^2 + e2) on [0, 0.5], |e1| <= 0.01, |e2| <= 0.02: every extreme
  // choice of the errors stays within the product's error around its polynomial.
  const TaylorModel a = polynomial({1, 1}, 0.01), b = polynomial({2, 0, -1}, 0.02);
  const TaylorModel p = product(a, b, 0.5);
  ASSERT_EQ(p.terms, 4);
  EXPECT_DOUBLE_EQ(p.coef[0], 2);
  EXPECT_DOUBLE_EQ(p.coef[1], 2);
  EXPECT_DOUBLE_EQ(p.coef[2], -1);
  EXPECT_DOUBLE_EQ(p.coef[3], -1);
  for (double s : {0.0, 0.2, 0.5})
    for (double e1 : {-0.01, 0.01})
      for (double e2 : {-0.02, 0.02}) {
        const double exact = (1 + s + e1) * (2 - s * s + e2);
        EXPECT_LE(std::abs(exact - p.value(s)), p.error) << s;
      }
  const TaylorModel d = linear_combination(a, 2.0, b, -1.0, 0.5);
  EXPECT_DOUBLE_EQ(d.value(0.5), 2 * 1.5 - 1.75);
  EXPECT_GE(d.error, 2 * 0.01 + 0.02);
}
