// core/: signals and their exosystems, expm and expmv, the plant matrix, root finding.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <numbers>

#include "core/expm.hpp"
#include "core/input_error.hpp"
#include "core/linalg.hpp"
#include "core/plant.hpp"
#include "core/propagator.hpp"
#include "core/random.hpp"
#include "core/signal.hpp"

using namespace rescue::core;

namespace {

// Output of an exosystem at sigma, through a dense expm (the exosystem is small).
double exo_output(const Exosystem& e, double sigma) {
  return e.output * (expm(e.S, sigma) * e.initial);
}

Signal poly(std::vector<double> c) {
  return Signal{Polynomial{std::move(c)}};
}

}  // namespace

TEST(Signal, EvaluateMatchesDefinitions) {
  EXPECT_DOUBLE_EQ(evaluate(poly({1, 2, 3}), 2.0), 1 + 4 + 12);
  EXPECT_NEAR(evaluate(Signal{Sinusoid{2, 0.25, 0.5}}, 1.0),
              2 * std::sin(std::numbers::pi / 2 + 0.5), 1e-15);
  EXPECT_NEAR(evaluate(Signal{Exponential{0.5, -2}}, 1.5), 0.5 * std::exp(-3.0), 1e-16);
  Samples s{{0, 1, 3}, {0, 2, -2}};
  EXPECT_DOUBLE_EQ(evaluate(Signal{s}, 0.5), 1.0);
  EXPECT_DOUBLE_EQ(evaluate(Signal{s}, 2.0), 0.0);
  EXPECT_DOUBLE_EQ(evaluate(Signal{s}, 9.0), -2.0);
}

TEST(Signal, ExosystemReproducesEverySignalKindFromAnyShift) {
  const std::vector<Signal> signals = {
      poly({0.7}),
      poly({0.1, 0.3}),
      poly({1, -2, 0.5, 0.25}),
      Signal{Sinusoid{1.5, 0.3, 0.2}},
      Signal{Exponential{0.001, 1.0}},
      Signal{Sum{{poly({1, 1}), Signal{Sinusoid{2, 1, 0}}}}},
      Signal{Product{{poly({0, 1}), Signal{Sinusoid{1, 0.5, 0.3}}}}},
      Signal{Product{{Signal{Exponential{1, -0.5}}, Signal{Sinusoid{1, 0.2, 0}}, poly({2, 1})}}},
  };
  for (const auto& sig : signals)
    for (double s0 : {0.0, 0.37, 2.5})
      for (double sigma : {0.0, 0.01, 0.8, 3.0}) {
        const double want = evaluate(sig, s0 + sigma);
        EXPECT_NEAR(exo_output(exosystem_at(sig, s0), sigma), want, 1e-12 * (1 + std::abs(want)))
            << "s0=" << s0 << " sigma=" << sigma;
      }
}

TEST(Signal, SamplesSegmentsAreRampsBetweenBreakpoints) {
  const Signal s{Samples{{0.5, 1.0, 2.0}, {1.0, 3.0, 2.0}}};
  EXPECT_EQ(breakpoints(s), (std::vector<double>{0.5, 1.0, 2.0}));
  // Inside [1, 2) the segment exosystem is exact until the next breakpoint.
  const Exosystem e = exosystem_at(s, 1.2);
  for (double sigma : {0.0, 0.3, 0.79})
    EXPECT_NEAR(exo_output(e, sigma), evaluate(s, 1.2 + sigma), 1e-14);
  // Before the first sample the value is held.
  EXPECT_NEAR(exo_output(exosystem_at(s, 0.0), 0.4), 1.0, 1e-15);
}

TEST(Expm, ActionMatchesDenseExponential) {
  Eigen::MatrixXd a = Eigen::MatrixXd::Random(30, 30);
  a.diagonal().array() -= 3.0;
  const Eigen::VectorXd b = Eigen::VectorXd::Random(30);
  for (double t : {1e-4, 0.01, 0.5, 4.0}) {
    const Eigen::VectorXd dense = expm(a, t) * b;
    const Eigen::VectorXd action = expmv(a.sparseView(), t, b);
    EXPECT_LT((dense - action).norm(), 1e-12 * dense.norm()) << "t=" << t;
  }
}

TEST(Expm, ReusedActionKeepsNoStateAndJointTrajectoryIsEvaluate) {
  Eigen::MatrixXd a = Eigen::MatrixXd::Random(25, 25);
  a.diagonal().array() -= 2.0;
  const Eigen::SparseMatrix<double> s = a.sparseView();
  const Eigen::VectorXd b = Eigen::VectorXd::Random(25);
  const ExpmAction action(s);  // reused for every t, in a scrambled order
  for (double t : {0.37, 0.0, 3.0, 1e-4, 0.01, 0.37}) {
    const Eigen::VectorXd fresh = ExpmAction(s)(t, b), got = action(t, b);
    EXPECT_EQ(std::memcmp(fresh.data(), got.data(), sizeof(double) * 25), 0) << "t=" << t;
    EXPECT_LT((got - expm(a, t) * b).norm(), 1e-12 * std::max(1.0, got.norm())) << "t=" << t;
  }
  // The plant alone, one block, every block: the same values as evaluate().
  CascadeModel m;
  Eigen::MatrixXd p = Eigen::MatrixXd::Random(6, 6);
  p.diagonal().array() -= 1.0;
  m.plant = std::make_shared<Eigen::SparseMatrix<double>>(p.sparseView());
  CascadeState z;
  z.plant = Eigen::VectorXd::Random(6);
  for (int k = 0; k < 2; ++k) {
    auto blk = std::make_shared<DrivenBlock>();
    const Eigen::MatrixXd f = Eigen::MatrixXd::Random(3, 3) - 2 * Eigen::MatrixXd::Identity(3, 3);
    blk->F = f.sparseView();
    blk->input = {{0, 1 + k, 2.0}, {2, 4, -1.0}};
    m.blocks.push_back(blk);
    z.blocks.push_back(Eigen::VectorXd::Random(3));
  }
  for (int select : {kPlantOnly, 1, kAllBlocks}) {
    const JointTrajectory trajectory(m, z, select);
    for (double tau : {0.0, 0.2, 1.5}) {
      const Eigen::VectorXd want = evaluate(m, z, tau, select), got = trajectory(tau);
      ASSERT_EQ(want.size(), got.size());
      EXPECT_EQ(std::memcmp(want.data(), got.data(), sizeof(double) * want.size()), 0)
          << "select " << select << " tau " << tau;
    }
  }
}

TEST(Expm, ScalarAndNilpotentCasesAreExact) {
  Eigen::MatrixXd n = Eigen::MatrixXd::Zero(3, 3);
  n(0, 1) = n(1, 2) = 1;  // exp(tN) = I + tN + t^2 N^2 / 2
  const Eigen::MatrixXd e = expm(n, 2.0);
  EXPECT_DOUBLE_EQ(e(0, 2), 2.0);
  EXPECT_DOUBLE_EQ(e(0, 1), 2.0);
  const Eigen::VectorXd b = Eigen::Vector3d(1, 2, 3);
  EXPECT_NEAR((expmv(n.sparseView(), 2.0, b) - e * b).norm(), 0, 1e-14);
  EXPECT_EQ(taylor_plan(0).degree, 0);
}

TEST(Plant, MatrixHasConsensusRowsAndReplacedAttackerRows) {
  Protocol pr{3, 2.0, 5.0, false};
  AttackInput a{2, AttackMode::replace, exosystem_at(poly({0, 1}), 0), 0, 0, {}};
  const Eigen::MatrixXd m(plant_matrix(pr, {Edge(0, 1), Edge(1, 2)}, {&a}));
  ASSERT_EQ(m.rows(), 8);  // 3 p + 3 v + 2 exo
  EXPECT_EQ(m(0, 3), 1.0);
  EXPECT_EQ(m(4, 1), -4.0);  // agent 1: -alpha * degree
  EXPECT_EQ(m(4, 0), 2.0);
  EXPECT_EQ(m(4, 4), -5.0);
  EXPECT_EQ(m.row(5).segment(0, 6).norm(), 0.0);  // replaced: no consensus, no damping
  EXPECT_EQ(m(5, 6), 1.0);                        // driven by the ramp's value state
  EXPECT_EQ(m(6, 7), 1.0);
}

TEST(Random, StreamsArePureFunctionsOfSeedAndPath) {
  RandomStream a(7, {1, 2}), b(7, {1, 2}), c(7, {1, 3});
  for (int k = 0; k < 100; ++k) {
    const auto x = a.bits();
    EXPECT_EQ(x, b.bits());
    EXPECT_NE(x, c.bits());
  }
  RandomStream u(11, {4});
  double mean = 0, var = 0;
  const int n = 200000;
  for (int k = 0; k < n; ++k) {
    const double z = u.normal();
    mean += z / n;
    var += z * z / n;
  }
  EXPECT_NEAR(mean, 0, 0.01);
  EXPECT_NEAR(var, 1, 0.01);
}

TEST(Expm, ActionKeepsRelativeAccuracyOfSmallComponentsBesideHugeOnes) {
  // Two decoupled components: a diverging attacker at 1e62 and a small consensus pair.
  // Each component must keep its own relative accuracy (no early stop on the big one).
  // The small pair is stiff, so its Taylor terms converge much more slowly.
  Eigen::MatrixXd a = Eigen::MatrixXd::Zero(5, 5);
  a(0, 1) = 1.0;                      // attacker: p' = v, v' = 0, huge
  a(2, 3) = 1.0;                      // p' = v
  a(3, 2) = -400.0, a(3, 3) = -30.0;  // v' = -400 p - 30 v
  a(4, 4) = -0.5;
  Eigen::VectorXd b(5);
  b << 1e62, 1e59, 1e-3, 2e-3, 1e-2;
  const Eigen::VectorXd want = expm(a, 0.3) * b;
  const Eigen::VectorXd got = expmv(a.sparseView(), 0.3, b);
  for (int i = 0; i < 5; ++i) EXPECT_NEAR(got[i], want[i], 1e-13 * std::abs(want[i])) << i;
}

TEST(Signal, ExosystemDimensionIsKnownWithoutBuildingIt) {
  const Signal sine{Sinusoid{1, 0.5, 0}}, cubic = poly({1, 2, 3}), decay{Exponential{1, -1}};
  const Signal product{Product{{sine, cubic}}},
      sum{Sum{{product, decay, Signal{Samples{{0, 1}, {0, 1}}}}}};
  for (const Signal* s : {&sine, &cubic, &decay, &product, &sum})
    EXPECT_EQ(exosystem_dim(*s, 256), exosystem_at(*s, 0.3).dim());
  // 64 sinusoids would need 2^64 states: the count saturates at cap + 1, nothing is built.
  const Signal huge{Product{std::vector<Signal>(64, sine)}};
  EXPECT_EQ(exosystem_dim(huge, 256), 257);
}

TEST(Guards, SemigroupCheckRejectsAnInaccurateExponential) {
  Eigen::MatrixXd m(2, 2);
  m << 0, 1, -4, -1;
  // h = 2: ||hM||_1 = 10, past kPadeExactNorm, where scaling and squaring is used and
  // the a posteriori comparison is made.
  Eigen::MatrixXd phi = expm(m, 2.0);
  EXPECT_NO_THROW(check_semigroup(m, 2.0, phi));
  phi(0, 1) += 1e-6;
  EXPECT_THROW(check_semigroup(m, 2.0, phi), PropagationError);
  // Any step: a non-finite exponential.
  Eigen::MatrixXd small = expm(m, 0.5);
  small(0, 1) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(check_semigroup(m, 0.5, small), PropagationError);
  // Far too stiff for scaling and squaring (an oscillator at 1e6 rad/s over 0.5 s):
  // exp(hM) is off, and the check sees it where exp(hM/2)^2 would agree to the bit.
  Eigen::MatrixXd stiff(2, 2);
  stiff << 0, 1, -1e12, -3;
  const Eigen::MatrixXd bad = expm(stiff, 0.5), half = expm(stiff, 0.25);
  EXPECT_EQ((half * half - bad).cwiseAbs().maxCoeff(), 0.0);
  EXPECT_THROW(check_semigroup(stiff, 0.5, bad), PropagationError);
}

TEST(Guards, TaylorActionRefusesAFarTooStiffStep) {
  // An oscillator at 1e6 rad/s over 1 s: millions of Taylor terms.
  Eigen::SparseMatrix<double> a(2, 2);
  a.insert(0, 1) = 1;
  a.insert(1, 0) = -1e12;
  EXPECT_THROW(expmv(a, 1.0, Eigen::VectorXd(Eigen::VectorXd::Ones(2))), PropagationError);
  EXPECT_NO_THROW(expmv(a, 1e-5, Eigen::VectorXd(Eigen::VectorXd::Ones(2))));
  // Even an unbounded norm gives a well-defined plan, refused as too stiff.
  EXPECT_TRUE(too_stiff(taylor_plan(std::numeric_limits<double>::infinity())));
}

TEST(DensePropagator, RefusesASystemAboveItsLimitBeforeFormingTheMatrix) {
  const int n = kMaxDenseStates + 1;
  Eigen::SparseMatrix<double> plant(n, n);
  plant.setIdentity();
  CascadeModel model;
  model.plant = std::make_shared<const Eigen::SparseMatrix<double>>(plant);
  CascadeState from, to;
  from.plant = Eigen::VectorXd::Ones(n);
  auto dense = make_dense_propagator();
  try {
    dense->advance(model, 1, 0.1, from, to);
    ADD_FAILURE() << "a " << n << "-state system was accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where(), "--propagation dense");
    EXPECT_NE(std::string(e.what()).find("more than the dense method's limit of 4096"),
              std::string::npos)
        << e.what();
  }
  // A system within the limit runs.
  const int m = 64;
  Eigen::SparseMatrix<double> small(m, m);
  small.setIdentity();
  model.plant = std::make_shared<const Eigen::SparseMatrix<double>>(small);
  from.plant = Eigen::VectorXd::Ones(m);
  dense->advance(model, 2, 0.1, from, to);
  EXPECT_NEAR(to.plant[0], std::exp(0.1), 1e-14);
}

// The pruned diameter against all pairs, on clouds in the plane and in space, clustered
// and spread, and on the line (max - min, bit for bit).
TEST(Diameter, IsTheLargestPairwiseDistanceByBruteForce) {
  RandomStream rng(5, {1});
  for (int d : {1, 2, 3})
    for (int n : {0, 1, 2, 7, 300}) {
      Eigen::MatrixXd p(n, d);
      for (int i = 0; i < n; ++i)
        for (int a = 0; a < d; ++a) p(i, a) = (i % 3 == 0 ? 100.0 : 1.0) * (rng.uniform() - 0.5);
      double brute = 0;
      for (int i = 0; i < n; ++i)
        for (int j = i + 1; j < n; ++j) brute = std::max(brute, (p.row(i) - p.row(j)).norm());
      EXPECT_EQ(diameter(p), brute) << d << " " << n;
      if (d == 1 && n > 0) {
        EXPECT_EQ(diameter(p), p.maxCoeff() - p.minCoeff());
      }
    }
}
