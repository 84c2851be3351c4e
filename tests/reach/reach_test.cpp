// `rescue reach` against independent truths: plain runs of points of the set (soundness),
// plain runs of the reported worst initial states (tightness), the dense exponential of
// the team's matrix (the transition columns), an eigen-decomposition solution of the
// trust-region problem (the closed-form extremes in the plane), and witnesses that
// reproduce an undecided test.
#include <gtest/gtest.h>

#include <unsupported/Eigen/MatrixFunctions>

#include "experiments/run/assembly.hpp"
#include "reach_support.hpp"

namespace rescue::reach_test {
namespace {

constexpr double kRelative = 1e-9;

double slack(double value) {
  return kRelative * std::max(1.0, std::abs(value));
}

rx::ReachResult reach_of(const json& scenario, const rx::InitialSet& set,
                         events::Time sample_dt = 0) {
  rx::ReachOptions options;
  options.set = set;
  options.keep_tests = true;
  options.sample_dt = sample_dt;
  return rx::reach(experiments::resolve(parse(scenario)), options);
}

rx::InitialSet ball(double radius, bool positions_only = false) {
  rx::InitialSet set;
  set.radius = radius;
  set.positions_only = positions_only;
  return set;
}

// Every residual and team value of a plain run within the reach envelopes, and the same
// events.
void expect_inside(const rx::ReachResult& r, const PlainRun& run, int& compared) {
  ASSERT_EQ(run.fingerprint, r.fingerprint) << "a certified set's point applied other events";
  for (const auto& e : r.test_envelopes) {
    const auto it = run.residual.find({e.time, e.detector, e.neighbour});
    ASSERT_NE(it, run.residual.end()) << "test at " << e.time << " missing";
    EXPECT_LE(it->second, e.max + slack(e.max))
        << "t " << e.time << " " << e.detector << "-" << e.neighbour;
    EXPECT_GE(it->second, e.min - slack(e.min)) << "t " << e.time;
    ++compared;
  }
  for (const auto& row : r.team) {
    const auto it = run.team.find(row.time);
    ASSERT_NE(it, run.team.end()) << "sample at " << row.time << " missing";
    EXPECT_LE(it->second.first, row.spread_max + slack(row.spread_max));
    EXPECT_LE(it->second.second, row.speed_max + slack(row.speed_max));
    ++compared;
  }
}

constexpr events::Time kTeamDt = 50'000'000;  // 0.05 s

TEST(Reach, EveryPointOfABallStaysInsideTheEnvelopesAndAppliesTheSameEvents) {
  const json scenario = line_scenario();
  const rx::InitialSet set = ball(0.05);
  const rx::ReachResult r = reach_of(scenario, set, kTeamDt);
  ASSERT_FALSE(r.undecided) << "the test scenario should be certified at this radius";
  ASSERT_GT(r.flagged, 0) << "the attacker should be detected by every x(0)";
  const auto spec = parse(scenario).simulation;
  std::mt19937_64 rng(11);
  int compared = 0;
  for (int k = 0; k < kPoints; ++k)
    expect_inside(r,
                  run_plain(with_initial_state(scenario, random_point(*spec, set, rng)), kTeamDt),
                  compared);
  EXPECT_GT(compared, kPoints * 100);
}

TEST(Reach, EveryPointAndVertexOfABoxInThePlaneStaysInsideTheEnvelopes) {
  const json scenario = planar_scenario();
  const auto spec = parse(scenario).simulation;
  rx::InitialSet set;
  set.kind = rx::InitialSet::Kind::box;
  for (int k = 0; k < 10; ++k) {
    set.position_half_width.push_back(0.004 * (1 + k % 3));
    set.velocity_half_width.push_back(0.002 * (1 + k % 2));
  }
  const rx::ReachResult r = reach_of(scenario, set, kTeamDt);
  ASSERT_FALSE(r.undecided);
  ASSERT_GT(r.flagged, 0);
  std::mt19937_64 rng(12);
  int compared = 0;
  for (int k = 0; k < kPoints; ++k)
    expect_inside(
        r,
        run_plain(with_initial_state(scenario, random_point(*spec, set, rng, k % 2 == 0)), kTeamDt),
        compared);
}

// Each reported maximum, replayed from its worst x(0), is attained.
void expect_attained(const json& scenario, const rx::ReachResult& r) {
  for (const auto& p : r.pairs) {
    const PlainRun run = run_plain(
        with_initial_state(scenario, rx::initial_state_json(*parse(scenario).simulation, p.max.x0)),
        kTeamDt);
    const auto it = run.residual.find({p.max.time, p.detector, p.neighbour});
    ASSERT_NE(it, run.residual.end());
    EXPECT_NEAR(it->second, p.max.value, slack(p.max.value))
        << "pair " << p.detector << "-" << p.neighbour << " at " << p.max.time;
  }
  for (const auto* m : {&r.disagreement, &r.speed}) {
    const PlainRun run = run_plain(
        with_initial_state(scenario, rx::initial_state_json(*parse(scenario).simulation, m->x0)),
        kTeamDt);
    const auto it = run.team.find(m->time);
    ASSERT_NE(it, run.team.end());
    EXPECT_NEAR(m == &r.disagreement ? it->second.first : it->second.second, m->value,
                slack(m->value));
  }
}

TEST(Reach, EveryWorstInitialStateAttainsItsMaximum) {
  for (const json& scenario :
       {line_scenario(), planar_scenario(), line_feedback_scenario(), planar_per_axis_scenario()}) {
    const rx::ReachResult r = reach_of(scenario, ball(0.03), kTeamDt);
    ASSERT_FALSE(r.undecided) << scenario["name"];
    ASSERT_FALSE(r.pairs.empty());
    expect_attained(scenario, r);
  }
  rx::InitialSet positions = ball(0.03, true);
  const rx::ReachResult r = reach_of(line_scenario(), positions, kTeamDt);
  ASSERT_FALSE(r.undecided);
  for (const auto& p : r.pairs)
    EXPECT_EQ(p.max.x0.velocity, parse(line_scenario()).simulation->velocity);
  expect_attained(line_scenario(), r);
}

// The shadow columns are the columns of the team's transition matrix: with one mode and
// a DoS window, exp(A (T - t2)) exp(A_dos (t2 - t1)) exp(A t1), by Eigen's own expm.
TEST(Reach, TheShadowColumnsAreTheColumnsOfTheDenseTransitionMatrix) {
  json j = line_scenario();
  j.erase("attacks");
  j["detector"] = {{"kind", "none"}};
  j["network"]["modes"] = json::array({j["network"]["modes"][0]});
  j["network"]["schedule"]["dwell"] = {4.0};
  const experiments::Scenario sc = parse(j);
  for (auto method : {core::PropagationMethod::dense, core::PropagationMethod::cascade,
                      core::PropagationMethod::sparse}) {
    experiments::AssemblyOptions options;
    options.propagation = method;
    options.shadows = rx::shadow_coordinates(6, false);
    auto a = experiments::assemble(experiments::resolve(sc), options);
    a.run();
    const int n = 6;
    auto team_matrix = [&](bool down) {
      Eigen::MatrixXd m = Eigen::MatrixXd::Zero(2 * n, 2 * n);
      m.topRightCorner(n, n).setIdentity();
      m.bottomRightCorner(n, n) = -3.0 * Eigen::MatrixXd::Identity(n, n);
      if (!down)
        for (const auto& e : j["network"]["modes"][0]["edges"]) {
          const int p = e[0], q = e[1];
          m(n + p, p) -= 1, m(n + p, q) += 1, m(n + q, q) -= 1, m(n + q, p) += 1;
        }
      return m;
    };
    const Eigen::MatrixXd phi = (team_matrix(false) * 2.7).exp() * (team_matrix(true) * 0.3).exp() *
                                (team_matrix(false) * 1.0).exp();
    for (int k = 0; k < 2 * n; ++k) {
      const Eigen::VectorXd column = a.context().state(1 + k).plant.head(2 * n);
      EXPECT_LT((column - phi.col(k)).norm(), 1e-12 * phi.norm()) << "column " << k;
    }
  }
}

// max ||n + M delta|| over ||delta|| <= R for M = h^T (x) I_d, solved as a general
// trust-region problem: delta = (lambda - M^T M)^{-1} M^T n on the sphere, lambda found by
// bisection over M^T M's eigen-decomposition (the closed form never enters).
double trust_region_max(const Eigen::VectorXd& n, const Eigen::MatrixXd& m, double radius) {
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(m.transpose() * m);
  const Eigen::VectorXd g = eig.eigenvectors().transpose() * (m.transpose() * n);
  const Eigen::VectorXd& mu = eig.eigenvalues();
  const double top = mu.maxCoeff();
  auto length = [&](double lambda) {
    return std::sqrt((g.array() / (lambda - mu.array())).square().sum());
  };
  double lo = top * (1 + 1e-15) + 1e-300, hi = top + (g.norm() + 1) / radius + 1;
  for (int it = 0; it < 300; ++it) {
    const double mid = 0.5 * (lo + hi);
    (length(mid) > radius ? lo : hi) = mid;
  }
  const Eigen::VectorXd y = g.array() / (hi - mu.array());
  const Eigen::VectorXd delta = eig.eigenvectors() * y;
  return (n + m * delta).norm();
}

TEST(Reach, ThePlanarBallMaximumIsTheTrustRegionSolution) {
  std::mt19937_64 rng(4);
  std::normal_distribution<double> normal;
  const int columns = 10, d = 2;
  rx::InitialSet set = ball(0.7);
  const rx::SetGeometry g(set, 5, d);
  for (int trial = 0; trial < 50; ++trial) {
    Eigen::VectorXd n(d), h(columns);
    for (auto& x : n) x = normal(rng);
    for (auto& x : h) x = normal(rng) * (trial % 5 == 0 ? 1e-3 : 1.0);
    Eigen::MatrixXd m = Eigen::MatrixXd::Zero(d, columns * d);  // delta stacked column-major
    for (int a = 0; a < d; ++a)
      for (int k = 0; k < columns; ++k) m(a, a * columns + k) = h[k];
    const double expected = trust_region_max(n, m, set.radius);
    EXPECT_NEAR(g.max(n.data(), h.data()), expected, 1e-10 * expected) << "trial " << trial;
    const rx::Extreme e = g.argmax(n.data(), h.data());
    EXPECT_LE(e.delta.norm(), set.radius * (1 + 1e-12));
    const Eigen::VectorXd value = n + e.delta.transpose() * h;
    EXPECT_NEAR(value.norm(), expected, 1e-10 * expected);
  }
}

TEST(Reach, AnUndecidedTestStopsTheRunWithTwoWitnessesThatReproduceTheirSides) {
  const json scenario = line_scenario();
  const rx::ReachResult r = reach_of(scenario, ball(1.0));
  ASSERT_TRUE(r.undecided) << "radius 1 should make some test depend on x(0)";
  const rx::Undecided& u = *r.undecided;
  EXPECT_EQ(r.end, u.time);
  EXPECT_LE(u.min, u.threshold);
  EXPECT_GT(u.max, u.threshold);
  const auto spec = parse(scenario).simulation;
  const PlainRun flags =
      run_plain(with_initial_state(scenario, rx::initial_state_json(*spec, u.flags)), kTeamDt);
  const PlainRun passes =
      run_plain(with_initial_state(scenario, rx::initial_state_json(*spec, u.passes)), kTeamDt);
  const double f = flags.residual.at({u.time, u.detector, u.neighbour});
  const double p = passes.residual.at({u.time, u.detector, u.neighbour});
  EXPECT_GT(f, u.threshold);
  EXPECT_LE(p, u.threshold);
  EXPECT_NEAR(f, u.max, slack(u.max));
  EXPECT_NEAR(p, u.min, slack(u.min));
}

}  // namespace
}  // namespace rescue::reach_test
