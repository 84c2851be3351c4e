// The per-block Taylor stepper of core/cascade_operator.hpp against dense truths: the
// power bounds of each block's subsystem against the exact 1-norms of its powers, and
// whole steps against the dense exponential of the joint matrix, on random cascades
// whose plant columns fan out to many blocks (the case the per-block degrees are for).
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/cascade.hpp"
#include "core/cascade_operator.hpp"
#include "core/expm.hpp"
#include "core/row_runs.hpp"

using namespace rescue;

namespace {

// A plant of `np` states and `blocks` observers of `d` states, each fed by `fan`
// plant columns with gains of size `gain` (large gains: a large 1-norm of the whole
// cascade, but each block's subsystem stays small).
core::CascadeModel random_cascade(int np, int blocks, int d, int fan, double gain, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1, 1);
  std::uniform_int_distribution<int> col(0, np - 1), own(0, d - 1);
  std::vector<Eigen::Triplet<double>> p;
  for (int r = 0; r < np; ++r) {
    p.emplace_back(r, r, -1.5 + 0.5 * u(rng));
    for (int k = 0; k < 3; ++k) p.emplace_back(r, col(rng), u(rng));
  }
  auto plant = std::make_shared<Eigen::SparseMatrix<double>>(np, np);
  plant->setFromTriplets(p.begin(), p.end());
  core::CascadeModel m;
  m.plant = plant;
  for (int b = 0; b < blocks; ++b) {
    auto blk = std::make_shared<core::DrivenBlock>();
    std::vector<Eigen::Triplet<double>> f;
    for (int r = 0; r < d; ++r) {
      if (r % 3 != 0) f.emplace_back(r, r, -3 + u(rng));  // some rows without a diagonal
      for (int k = 0; k < 2; ++k) f.emplace_back(r, own(rng), 2 * u(rng));
    }
    blk->F.resize(d, d);
    blk->F.setFromTriplets(f.begin(), f.end());
    for (int k = 0; k < fan; ++k) blk->input.emplace_back(own(rng), col(rng), gain * u(rng));
    m.blocks.push_back(b == 1 ? nullptr : blk);  // an unused slot too
  }
  return m;
}

core::CascadeState random_state(const core::CascadeModel& m, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1, 1);
  core::CascadeState s;
  s.plant = Eigen::VectorXd::NullaryExpr(m.plant_dim(), [&] { return u(rng); });
  for (const auto& b : m.blocks)
    s.blocks.push_back(b ? Eigen::VectorXd::NullaryExpr(b->dim(), [&] { return u(rng); })
                         : Eigen::VectorXd());
  return s;
}

}  // namespace

TEST(CascadeOperator, BlockPowerBoundsDominateTheExactNormsOfEachSubsystem) {
  const auto m = random_cascade(12, 5, 6, 8, 20.0, 7);
  const Eigen::SparseMatrix<double> joint = core::joint_matrix(m);
  const double mu = Eigen::MatrixXd(joint).trace() / joint.rows();
  const core::Csr all = core::assemble_csr(m);
  core::Csr plant;
  plant.rows = plant.cols = m.plant_dim();
  plant.outer.assign(all.outer.begin(), all.outer.begin() + m.plant_dim() + 1);
  plant.inner.assign(all.inner.begin(), all.inner.begin() + all.outer[m.plant_dim()]);
  plant.value.assign(all.value.begin(), all.value.begin() + all.outer[m.plant_dim()]);
  const auto plant_bounds = plant.abs_power_norms(mu);
  int slot = 0, at = m.plant_dim();
  for (const auto& b : m.blocks) {
    if (!b) {
      ++slot;
      continue;
    }
    // The block's subsystem densely: [[P, 0], [G, F]] - mu I.
    const Eigen::MatrixXd sub =
        Eigen::MatrixXd(core::joint_matrix(m, slot)) -
        mu * Eigen::MatrixXd::Identity(m.plant_dim() + b->dim(), m.plant_dim() + b->dim());
    core::Csr rows;
    rows.rows = b->dim();
    rows.outer.push_back(0);
    for (int r = at; r < at + b->dim(); ++r) {
      for (int k = all.outer[r]; k < all.outer[r + 1]; ++k) {
        const int c = all.inner[k];
        rows.inner.push_back(c < m.plant_dim() ? c : c - at + m.plant_dim());
        rows.value.push_back(all.value[k]);
      }
      rows.outer.push_back(static_cast<int>(rows.inner.size()));
    }
    const auto bound = core::block_power_bounds(rows, m.plant_dim(), mu, plant_bounds);
    Eigen::MatrixXd power = sub, abs_power = sub.cwiseAbs();
    for (int p = 1; p <= 9; ++p) {
      const double exact = power.cwiseAbs().colwise().sum().maxCoeff();
      const double abs_exact = abs_power.colwise().sum().maxCoeff();
      EXPECT_GE(bound[p], abs_exact * (1 - 1e-12)) << "block " << slot << " p " << p;
      EXPECT_GE(abs_exact, exact * (1 - 1e-12));
      power = power * sub;
      abs_power = abs_power * sub.cwiseAbs();
    }
    // ...and far below the whole cascade's, which sums every block a column feeds.
    const auto whole = all.abs_power_norms(mu);
    EXPECT_LT(bound[1], whole[1]);
    at += b->dim();
    ++slot;
  }
}

TEST(CascadeOperator, PerBlockStepsMatchTheDenseJointExponential) {
  for (unsigned seed : {1u, 2u, 3u}) {
    const auto m = random_cascade(20, 8, 6, 15, 30.0, seed);
    const auto from = random_state(m, seed + 10);
    const Eigen::MatrixXd joint(core::joint_matrix(m));
    for (double h : {0.01, 0.1, 0.7}) {  // one substep, and several
      core::CascadeTaylor stepper(m, h);
      core::CascadeState to;
      stepper.advance(from, to);
      const Eigen::VectorXd want = core::expm(joint, h) * core::pack(m, from);
      const Eigen::VectorXd got = core::pack(m, to);
      EXPECT_LE((got - want).lpNorm<Eigen::Infinity>(), 1e-13 * want.lpNorm<Eigen::Infinity>())
          << "seed " << seed << " h " << h << " steps " << stepper.plan().steps;
      EXPECT_EQ(to.blocks[1].size(), 0);  // the unused slot stays empty
      // Never more work than the whole cascade's one plan (the shift adds at most one
      // entry to a row): each block's degree is at most the whole cascade's.
      const core::Csr all = core::assemble_csr(m);
      const core::TaylorPlan whole =
          core::taylor_plan(all.abs_power_norms(joint.trace() / joint.rows()), h);
      EXPECT_LE(stepper.products(),
                static_cast<double>(whole.degree) * whole.steps * (all.value.size() + all.rows))
          << "h " << h;
    }
  }
}

TEST(CascadeOperator, FanOutCascadesTakeLowerDegreesThanTheWholeCascade) {
  // 400 blocks (several chunks of kChunkRows rows): the whole cascade's 1-norm sums
  // every block a plant column feeds, each block's subsystem only its own. (Measured:
  // 0.75 to 0.80 of the whole cascade's products.)
  const auto m = random_cascade(20, 400, 6, 15, 30.0, 4);
  const core::Csr all = core::assemble_csr(m);
  const double mu = all.trace() / all.rows;
  for (double h : {0.01, 0.1, 0.7}) {
    core::CascadeTaylor stepper(m, h);
    const core::TaylorPlan whole = core::taylor_plan(all.abs_power_norms(mu), h);
    EXPECT_LT(stepper.products(), 0.9 * whole.degree * whole.steps * all.value.size())
        << "h " << h << " whole " << whole.degree << " x " << whole.steps;
  }
}

TEST(CascadeOperator, BalancingIsPowersOfTwoInRangeExactAndLowersTheNorm) {
  // Double-integrator rows: p' = v, v' = -k p - g v with k large; a position scale
  // against a velocity scale of sqrt(k) is what balancing finds.
  core::Csr m;
  m.rows = m.cols = 8;
  m.outer.push_back(0);
  for (int a = 0; a < 4; ++a) {
    m.inner.push_back(2 * a + 1);
    m.value.push_back(1.0);
    m.outer.push_back(static_cast<int>(m.inner.size()));
    m.inner.insert(m.inner.end(), {2 * a, 2 * a + 1, (2 * a + 2) % 8});
    m.value.insert(m.value.end(), {-30.0 - a, -3.0, 4.0});
    m.outer.push_back(static_cast<int>(m.inner.size()));
  }
  for (int k : {1, 3}) {
    const auto d = core::power_of_two_balance(m, k);
    ASSERT_EQ(d.size(), 8u);
    for (double x : d) {
      int e = 0;
      EXPECT_EQ(std::frexp(x, &e), 0.5);  // a power of two
      EXPECT_LE(std::abs(e - 1), k);
    }
    const core::Csr s = core::similar(m, d);
    EXPECT_LT(s.abs_power_norms(0)[1], m.abs_power_norms(0)[1]) << k;
    std::vector<double> inverse;
    for (double x : d) inverse.push_back(1 / x);
    EXPECT_EQ(core::similar(s, inverse).value, m.value);  // exact both ways
  }
  const auto none = core::power_of_two_balance(m, 0);
  EXPECT_EQ(none, std::vector<double>(8, 1.0));
}

TEST(CascadeOperator, SecondOrderObserversMatchTheDenseJointExponential) {
  // The testbed's own shape: a consensus plant [[0, I], [-L, -gamma I]] on a ring and
  // observers [[0, I], [-K, -D]] with large stiffness fed by plant positions. No
  // diagonal on the position rows (the shift is not taken) and velocity scales far
  // from the positions' (balancing changes the degrees).
  const int n = 10, d = 6;
  std::vector<Eigen::Triplet<double>> p;
  for (int i = 0; i < n; ++i) {
    p.emplace_back(i, n + i, 1.0);
    p.emplace_back(n + i, i, -2.0);
    p.emplace_back(n + i, (i + 1) % n, 1.0);
    p.emplace_back(n + i, (i + n - 1) % n, 1.0);
    p.emplace_back(n + i, n + i, -3.0);
  }
  auto plant = std::make_shared<Eigen::SparseMatrix<double>>(2 * n, 2 * n);
  plant->setFromTriplets(p.begin(), p.end());
  core::CascadeModel m;
  m.plant = plant;
  for (int b = 0; b < 5; ++b) {
    auto blk = std::make_shared<core::DrivenBlock>();
    std::vector<Eigen::Triplet<double>> f;
    for (int k = 0; k < d / 2; ++k) {
      f.emplace_back(k, d / 2 + k, 1.0);
      f.emplace_back(d / 2 + k, k, -(20.0 + 3 * b));
      f.emplace_back(d / 2 + k, (k + 1) % (d / 2), 1.0);
      f.emplace_back(d / 2 + k, d / 2 + k, -3.0 - (k == 0 ? 2.0 : 0.0));
      blk->input.emplace_back(d / 2 + k, (2 * b + k) % n, 15.0 + b);
    }
    blk->F.resize(d, d);
    blk->F.setFromTriplets(f.begin(), f.end());
    m.blocks.push_back(blk);
  }
  const auto from = random_state(m, 5);
  const Eigen::MatrixXd joint(core::joint_matrix(m));
  for (double h : {0.01, 0.1, 0.7}) {
    core::CascadeTaylor stepper(m, h);
    core::CascadeState to;
    stepper.advance(from, to);
    const Eigen::VectorXd want = core::expm(joint, h) * core::pack(m, from);
    EXPECT_LE((core::pack(m, to) - want).lpNorm<Eigen::Infinity>(),
              1e-13 * want.lpNorm<Eigen::Infinity>())
        << "h " << h << " steps " << stepper.plan().steps;
  }
}

TEST(CascadeOperator, ChunksOfManyBlocksMatchTheDenseJointExponentialAndMayStepInPlace) {
  // Blocks of 100 states (two to a chunk of kChunkRows) and of 300 (a chunk alone),
  // with the unused slot: every chunk boundary against the dense truth.
  for (int d : {100, 300}) {
    const auto m = random_cascade(20, 5, d, 40, 30.0, 7);
    const auto from = random_state(m, 8);
    const Eigen::MatrixXd joint(core::joint_matrix(m));
    for (double h : {0.01, 0.7}) {
      core::CascadeTaylor stepper(m, h);
      core::CascadeState to, in_place = from;
      stepper.advance(from, to);
      const Eigen::VectorXd want = core::expm(joint, h) * core::pack(m, from);
      EXPECT_LE((core::pack(m, to) - want).lpNorm<Eigen::Infinity>(),
                1e-13 * want.lpNorm<Eigen::Infinity>())
          << "d " << d << " h " << h << " steps " << stepper.plan().steps;
      stepper.advance(in_place, in_place);
      EXPECT_EQ(core::pack(m, in_place), core::pack(m, to)) << "d " << d << " h " << h;
    }
  }
}

TEST(RowRuns, VectorLanesAndPortableLoopsSumEachRowAsARowByRowProduct) {
  // Runs of every length the fixed loops cover and past them, with counts that leave
  // 0 to 3 rows outside the groups of kRowLanes; each row against its own plain sum.
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1, 1);
  const int columns = 300;
  std::uniform_int_distribution<int> col(0, columns - 1);
  std::vector<core::RowRun> runs;
  std::vector<int> row_major_in;
  std::vector<double> row_major_v;
  for (int length = 1; length <= 19; ++length)
    for (int count : {1, 3, 4, 6, 13}) {
      runs.push_back({length, count});
      for (int e = 0; e < length * count; ++e) {
        row_major_in.push_back(col(rng));
        row_major_v.push_back(u(rng) * std::pow(10.0, col(rng) % 9 - 4));
      }
    }
  std::vector<int> in = row_major_in;
  std::vector<double> v = row_major_v;
  for (std::size_t g = 0, at = 0; g < runs.size(); ++g) {
    core::interleave_run(runs[g], in.data() + at, v.data() + at);
    at += static_cast<std::size_t>(runs[g].length) * runs[g].count;
  }
  std::vector<double> base(columns);
  for (double& x : base) x = u(rng);
  const double c = 0.37;
  std::vector<double> want_out, want_sum;
  for (std::size_t g = 0, at = 0; g < runs.size(); ++g)
    for (int q = 0; q < runs[g].count; ++q, at += runs[g].length) {
      double s = 0;
      for (int e = 0; e < runs[g].length; ++e)
        s += row_major_v[at + e] * base[row_major_in[at + e]];
      want_out.push_back(c * s);
      want_sum.push_back(1.0 + c * s);
    }
  const bool vector = core::vector_rows();
  for (bool on : {false, true}) {
    core::set_vector_rows(on);
    std::vector<double> out(want_out.size()), sum(want_out.size(), 1.0);
    core::multiply_runs(runs.data(), static_cast<int>(runs.size()), in.data(), v.data(),
                        base.data(), c, out.data(), sum.data());
    EXPECT_EQ(out, want_out) << "vector " << core::vector_rows();
    EXPECT_EQ(sum, want_sum) << "vector " << core::vector_rows();
  }
  core::set_vector_rows(vector);
}

TEST(CascadeState, FitBlocksGivesEverySlotItsSizeReusingTheBuffersItHolds) {
  core::CascadeState s;
  s.blocks = {Eigen::VectorXd(2), Eigen::VectorXd(44), Eigen::VectorXd(), Eigen::VectorXd(7)};
  const double* two = s.blocks[0].data();
  const double* forty_four = s.blocks[1].data();
  // Two slots trade shapes, one appears, one slot goes: no buffer is reallocated.
  core::fit_blocks(s, {44, 2, 7});
  ASSERT_EQ(s.blocks.size(), 3u);
  EXPECT_EQ(s.blocks[0].size(), 44);
  EXPECT_EQ(s.blocks[1].size(), 2);
  EXPECT_EQ(s.blocks[2].size(), 7);
  EXPECT_EQ(s.blocks[0].data(), forty_four);
  EXPECT_EQ(s.blocks[1].data(), two);
  // A shape given up before is found again among the spares.
  const double* seven = s.blocks[2].data();
  core::fit_blocks(s, {44, 2, 0});
  EXPECT_EQ(s.blocks[2].size(), 0);
  core::fit_blocks(s, {7, 2, 44});
  EXPECT_EQ(s.blocks[0].data(), seven);
  EXPECT_EQ(s.blocks[2].data(), forty_four);
  EXPECT_EQ(s.blocks[1].data(), two);  // a slot that fits keeps its buffer
}
