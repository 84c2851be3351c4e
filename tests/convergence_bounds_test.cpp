// core/convergence_bounds: prop:convergence_PE_like's constants against independent
// computations -- the PD_aux matrix written out and tested by its eigenvalues on grids
// of beta and lambda_x, gamma_min by a scan of gamma, ||C|| and ||C^-1|| from the dense
// C with an explicit Q (eq. PE_Q).
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>

#include "core/convergence_bounds.hpp"
#include "core/signal.hpp"

using namespace rescue;

namespace {

// eq. PD_aux as printed, positive definite by its smallest eigenvalue.
bool pd_aux_positive(double alpha, double gamma, int n, double lc, double beta, double lx) {
  const double off = -(alpha / gamma) * (beta + 1 / lc) * n / 2;
  Eigen::Matrix2d m;
  m << 1 - lx / lc, off, off, beta * (gamma - alpha / gamma * n - lx);
  return Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d>(m).eigenvalues()[0] > 0;
}

// Some beta on a wide log grid around 1/lambda_chi with lambda_x = 1e-9 lambda_chi.
bool brute_feasible(double alpha, double gamma, int n, double lc) {
  for (int k = -3000; k <= 3000; ++k) {
    const double beta = std::exp(k * 1e-3 * std::log(10.0) * 2) / lc;  // 1e-6 .. 1e6 / lc
    if (pd_aux_positive(alpha, gamma, n, lc, beta, 1e-9 * lc)) return true;
  }
  return false;
}

struct Case {
  double alpha, gamma;
  int n;
  double mu, T;
};

}  // namespace

TEST(ConvergenceBounds, EtaAndLambdaChiAreThePapersFormula) {
  // Example 1's numbers typed in: alpha 1, gamma 25, N 8, mu 0.38378, T 1.
  const auto r = core::pe_rate(1.0, 25.0, 8, 0.38378, 1.0);
  const double x = 1.0 / 25, a = x * 0.38378 / (1 + x * x * 64);
  EXPECT_NEAR(r.eta, -0.5 * std::log(1 - a), 1e-15);
  EXPECT_NEAR(r.lambda_chi, r.eta * std::exp(-2 * r.eta), 1e-15);
  // Large gamma: eta -> alpha mu / (2 gamma) (first order of the logarithm).
  const auto far = core::pe_rate(1.0, 1e6, 8, 0.5, 1.0);
  EXPECT_NEAR(far.eta / (0.5 / 2e6), 1.0, 1e-5);
  EXPECT_EQ(core::pe_rate(1.0, 3.0, 8, 0.0, 1.0).lambda_chi, 0.0);
}

TEST(ConvergenceBounds, FeasibilityMatchesABruteForceGrid) {
  int feasible = 0, infeasible = 0;
  for (const Case c : {Case{1, 3, 8, 0.38, 1}, Case{1, 25, 8, 0.38, 1}, Case{1, 15, 8, 0.38, 1},
                       Case{2, 40, 5, 1.2, 0.5}, Case{0.5, 10, 4, 2.0, 2}, Case{1, 6, 4, 2.0, 1},
                       Case{1, 100, 20, 0.1, 1}, Case{3, 12, 3, 3.0, 0.2}}) {
    const double lc = core::pe_rate(c.alpha, c.gamma, c.n, c.mu, c.T).lambda_chi;
    const bool closed = core::pd_aux_feasible(c.alpha, c.gamma, c.n, lc);
    EXPECT_EQ(closed, brute_feasible(c.alpha, c.gamma, c.n, lc))
        << c.alpha << " " << c.gamma << " " << c.n << " " << c.mu << " " << c.T;
    (closed ? feasible : infeasible)++;
  }
  EXPECT_GE(feasible, 2);  // the cases cover both answers
  EXPECT_GE(infeasible, 2);
}

TEST(ConvergenceBounds, LambdaSupIsWherePositiveDefinitenessEnds) {
  const double alpha = 1, gamma = 25, lc = core::pe_rate(1, 25, 8, 0.38, 1).lambda_chi;
  for (double scale : {0.5, 1.0, 3.0}) {
    const double beta = scale / lc;
    const double sup = core::pd_aux_lambda_sup(alpha, gamma, 8, lc, beta);
    ASSERT_GT(sup, 0);
    // A grid of lambda_x over (0, lambda_chi): PD exactly below sup.
    for (int k = 1; k < 20000; ++k) {
      const double lx = lc * k / 20000.0;
      if (std::abs(lx - sup) < 1e-9 * lc) continue;
      EXPECT_EQ(pd_aux_positive(alpha, gamma, 8, lc, beta, lx), lx < sup) << lx << " " << sup;
    }
  }
  EXPECT_EQ(core::pd_aux_lambda_sup(alpha, 3.0, 8, lc, 1 / lc), 0.0);  // gamma < sqrt(alpha N)
}

TEST(ConvergenceBounds, GammaMinMatchesAScanOfGamma) {
  for (const Case c : {Case{1, 0, 8, 0.38, 1}, Case{2, 0, 5, 1.2, 0.5}, Case{1, 0, 4, 2.0, 1}}) {
    const double g = core::gamma_min(c.alpha, c.n, c.mu, c.T);
    ASSERT_TRUE(std::isfinite(g));
    // Below and above by 0.1%: infeasible, then feasible, by the brute-force grid.
    for (const auto& [gamma, expected] :
         {std::pair{g * 0.999, false}, std::pair{g * 1.001, true}}) {
      const double lc = core::pe_rate(c.alpha, gamma, c.n, c.mu, c.T).lambda_chi;
      EXPECT_EQ(brute_feasible(c.alpha, gamma, c.n, lc), expected) << gamma;
    }
    // And no feasible gamma on a scan below it.
    for (double gamma = std::sqrt(c.alpha * c.n); gamma < g * 0.999; gamma *= 1.05)
      EXPECT_FALSE(brute_feasible(c.alpha, gamma, c.n,
                                  core::pe_rate(c.alpha, gamma, c.n, c.mu, c.T).lambda_chi))
          << gamma;
  }
}

TEST(ConvergenceBounds, NormsOfCMatchTheDenseMatrix) {
  for (int n : {2, 3, 6}) {
    // Q: an orthonormal basis of 1-perp, as rows (eq. PE_Q).
    Eigen::MatrixXd ones = Eigen::MatrixXd::Ones(n, 1);
    Eigen::HouseholderQR<Eigen::MatrixXd> qr(ones);
    const Eigen::MatrixXd full = qr.householderQ();
    const Eigen::MatrixXd q = full.rightCols(n - 1).transpose();
    ASSERT_LT((q * q.transpose() - Eigen::MatrixXd::Identity(n - 1, n - 1)).norm(), 1e-12);
    for (double gamma : {0.3, 1.0, 3.0, 25.0}) {
      Eigen::MatrixXd c = Eigen::MatrixXd::Zero(2 * n - 1, 2 * n - 1);
      c.topLeftCorner(n - 1, n - 1) = Eigen::MatrixXd::Identity(n - 1, n - 1) / gamma;
      c.topRightCorner(n - 1, n) = -q / gamma;
      c.bottomRightCorner(n, n).setIdentity();
      const Eigen::VectorXd s = Eigen::JacobiSVD<Eigen::MatrixXd>(c).singularValues();
      const auto norms = core::c_norms(gamma);
      EXPECT_NEAR(norms.c, s[0], 1e-12 * s[0]) << n << " " << gamma;
      EXPECT_NEAR(norms.c_inverse, 1 / s[s.size() - 1], 1e-9 / s[s.size() - 1]);
    }
  }
}

TEST(ConvergenceBounds, ChosenPairIsFeasibleAndNoGridPairIsTighter) {
  const double alpha = 1, gamma = 25, mu = 0.38, T = 1, horizon = 20;
  const auto k = core::convergence_constants(alpha, gamma, 8, mu, T, horizon);
  ASSERT_TRUE(k.feasible);
  EXPECT_TRUE(pd_aux_positive(alpha, gamma, 8, k.lambda_chi, k.beta, k.lambda_x));
  const double chosen = std::log(k.kappa_x) - k.lambda_x * horizon;
  for (int s = -2000; s <= 2000; ++s) {
    const double beta = std::exp(s * 1e-3 * std::log(10.0)) / k.lambda_chi;
    const double sup = core::pd_aux_lambda_sup(alpha, gamma, 8, k.lambda_chi, beta);
    if (!(sup > 0)) continue;
    const double cost =
        std::log(core::kappa_x_of(alpha, gamma, 8, k.lambda_chi, beta)) - sup * horizon;
    EXPECT_GE(cost, chosen - 1e-6) << beta;
  }
}

TEST(SignalMagnitudeBound, BoundsEveryKindOnADenseGrid) {
  using core::Signal;
  const Signal ramp{core::Polynomial{{1.0, -0.5, 0.02}}};
  const Signal wave{core::Sinusoid{2.0, 0.3, 0.1}};
  const Signal grow{core::Exponential{-0.5, 0.4}};
  const Signal fall{core::Exponential{3.0, -1.0}};
  const Signal sum{core::Sum{{ramp, wave}}};
  const Signal prod{core::Product{{wave, grow}}};
  const Signal samples{core::Samples{{0.0, 1.0, 2.0}, {0.5, -4.0, 1.0}}};
  for (const Signal* s : {&ramp, &wave, &grow, &fall, &sum, &prod, &samples}) {
    const double duration = 7.5, bound = core::magnitude_bound(*s, duration);
    double largest = 0;
    for (int k = 0; k <= 75000; ++k)
      largest = std::max(largest, std::abs(core::evaluate(*s, duration * k / 75000.0)));
    EXPECT_GE(bound, largest);
  }
  EXPECT_DOUBLE_EQ(core::magnitude_bound(wave, 10), 2.0);  // attained
  EXPECT_DOUBLE_EQ(core::magnitude_bound(samples, 10), 4.0);
  EXPECT_DOUBLE_EQ(core::magnitude_bound(fall, 10), 3.0);  // at s = 0
}

TEST(ConvergenceBounds, LargeGammaStaysFiniteAndFeasible) {
  // Where the smaller root of the beta interval would cancel to 0 (gamma 5e4 for N = 2,
  // 1e6 for N = 8): the pair must still be found, inside PD_aux.
  for (const auto& [n, gamma] : {std::pair{2, 5e4}, std::pair{8, 1e5}, std::pair{8, 1e6}}) {
    const auto k = core::convergence_constants(1.0, gamma, n, 0.38, 1.0, 10.0);
    ASSERT_TRUE(k.feasible) << n << " " << gamma;
    EXPECT_GT(k.beta, 0);
    EXPECT_TRUE(std::isfinite(k.kappa_x));
    EXPECT_GT(k.lambda_x, 0);
    EXPECT_TRUE(pd_aux_positive(1.0, gamma, n, k.lambda_chi, k.beta, k.lambda_x)) << gamma;
  }
}
