// experiments/checks: every check shown able to fail. Each evaluator is fed a constructed
// input that meets its premise and breaks its conclusion (violated), and one that misses
// its premise (not_applicable); the residual bound is compared with eq. res_threshold
// evaluated by hand.
#include <gtest/gtest.h>

#include <cmath>

#include "experiments/checks/parts.hpp"
#include "experiments/scenario/scenario.hpp"
#include "graph/generators.hpp"
#include "support.hpp"

using namespace rescue;
using namespace rescue::experiments;
using experiments::checks::ObserverChange;

namespace {

CheckStatus decided(CheckResult c) {
  return decide_status(c);
}

graph::Metrics metrics(int nodes, double lambda2, int kappa, int r) {
  graph::Metrics m;
  m.nodes = nodes;
  m.edges = nodes;
  m.lambda2 = lambda2;
  m.vertex_connectivity = kappa;
  m.robustness.value = r;
  m.robustness.exact = true;
  m.robustness.lower = m.robustness.upper = r;
  return m;
}

// Example 1 at gamma = 25 (PD_aux feasible) as the convergence input, without states.
checks::ConvergenceInput feasible_input() {
  checks::ConvergenceInput in;
  in.alpha = 1, in.gamma = 25, in.agents = 8, in.mu = 0.38, in.window = 1, in.horizon = 20;
  in.x0 = 10;
  return in;
}

}  // namespace

TEST(CheckEvaluators, StatusRule) {
  CheckResult c;
  c.conclusion = Conclusion::holds;
  EXPECT_EQ(decided(c), CheckStatus::holds);
  c.consistency = true;
  EXPECT_EQ(decided(c), CheckStatus::consistency);
  c.conclusion = Conclusion::violated;
  EXPECT_EQ(decided(c), CheckStatus::violated);  // a failed consistency check is a bug
  c.fail_premise("x");
  EXPECT_EQ(decided(c), CheckStatus::not_applicable);
  EXPECT_EQ(c.premise_failed, std::vector<std::string>{"x"});
}

TEST(CheckEvaluators, GraphBounds) {
  CheckResult ok, bad, none;
  checks::graph_bounds_list({{"g", false, metrics(5, 1.5, 2, 1)}}, ok);
  EXPECT_EQ(decided(ok), CheckStatus::consistency);
  checks::graph_bounds_list({{"g", false, metrics(5, 1.5, 2, 3)}}, bad);  // r = 3 > kappa = 2
  EXPECT_EQ(decided(bad), CheckStatus::violated);
  EXPECT_NE(bad.reason.find("r <= kappa"), std::string::npos);
  checks::graph_bounds_list({{"g", true, metrics(1, 0, 0, 0)}}, none);
  EXPECT_EQ(decided(none), CheckStatus::not_applicable);
}

TEST(CheckEvaluators, NetLevelObs) {
  // x1' = -x1 + u, x2' = -2 x2, y = x2: the input moves x1 and no mode sees it.
  Eigen::MatrixXd a(2, 2), b(2, 1), c(1, 2);
  a << -1, 0, 0, -2;
  b << 1, 0;
  c << 0, 1;
  CheckResult hidden;
  checks::stealth_of({a}, b, {c}, hidden);
  EXPECT_EQ(decided(hidden), CheckStatus::violated);
  EXPECT_EQ(hidden.numbers["common_weakly_unobservable_dim"], 1);
  // A second mode that couples x1 into x2 exposes it: no subspace survives both.
  Eigen::MatrixXd a2 = a;
  a2(1, 0) = 1;
  CheckResult exposed;
  checks::stealth_of({a, a2}, b, {c, c}, exposed);
  EXPECT_EQ(decided(exposed), CheckStatus::holds);
  CheckResult none;
  none.fail_premise("no adversaries");
  EXPECT_EQ(decided(none), CheckStatus::not_applicable);
}

TEST(CheckEvaluators, ObservabilityLocal) {
  // Two nodes, one link: A = [[0, I], [-L, -gamma I]].
  checks::LocalPair p;
  p.a = Eigen::MatrixXd::Zero(4, 4);
  p.a.topRightCorner(2, 2).setIdentity();
  p.a.bottomLeftCorner(2, 2) << -1, 1, 1, -1;
  p.a.bottomRightCorner(2, 2) = -3 * Eigen::MatrixXd::Identity(2, 2);
  p.c = Eigen::MatrixXd::Zero(3, 4);
  p.c.topLeftCorner(2, 2).setIdentity();
  p.c(2, 2) = 1;
  CheckResult ok;
  checks::observability_of({p}, ok);
  EXPECT_EQ(decided(ok), CheckStatus::consistency);
  // Only the own velocity measured: the common position (consensus) mode is invisible.
  p.c = Eigen::MatrixXd::Zero(1, 4);
  p.c(0, 2) = 1;
  p.every_position_measured = false;
  CheckResult bad;
  checks::observability_of({p}, bad);
  EXPECT_EQ(decided(bad), CheckStatus::violated);
  EXPECT_FALSE(bad.consistency);
  CheckResult none;
  none.fail_premise("the topology has no mode graphs (proximity schedule)");
  checks::observability_of({}, none);
  EXPECT_EQ(decided(none), CheckStatus::not_applicable);
}

TEST(CheckEvaluators, ConvergenceViolatedByATrajectoryAboveTheBound) {
  auto in = feasible_input();
  CheckResult probe;
  const auto k = checks::convergence_of(in, probe);
  ASSERT_TRUE(k.feasible);
  const auto bound = [&](double t) { return k.kappa_x * std::exp(-k.lambda_x * t) * in.x0; };
  // Below the bound everywhere, then one velocity sample 1% above it.
  for (int s = 0; s <= 100; ++s) {
    const double t = 0.2 * s;
    in.states.push_back({t, 0.99 * std::sqrt(2.0) * bound(t), 0.99 * bound(t), 0});
  }
  CheckResult ok;
  checks::convergence_of(in, ok);
  EXPECT_EQ(decided(ok), CheckStatus::holds);
  in.states[50].speed = 1.01 * bound(in.states[50].t);
  CheckResult bad;
  checks::convergence_of(in, bad);
  EXPECT_EQ(decided(bad), CheckStatus::violated);
  EXPECT_EQ(bad.numbers["worst_at"]["quantity"], "velocity");
  EXPECT_NEAR(bad.numbers["worst_at"]["t"].get<double>(), 10.0, 1e-12);
}

TEST(CheckEvaluators, ConvergenceNotApplicableSaysWhichPartFailed) {
  auto in = feasible_input();
  in.states.push_back({0, 1e9, 1e9, 0});  // far above any bound
  in.gamma = 3;                           // below gamma_min
  CheckResult low;
  checks::convergence_of(in, low);
  EXPECT_EQ(decided(low), CheckStatus::not_applicable);
  ASSERT_EQ(low.premise_failed.size(), 1u);
  EXPECT_NE(low.premise_failed[0].find("gamma_min"), std::string::npos);
  in.gamma = 25;
  in.dos_in_window = 1.0;  // DoS over a whole window: premise fails, conclusion still evaluated
  CheckResult dos;
  checks::convergence_of(in, dos);
  EXPECT_EQ(decided(dos), CheckStatus::not_applicable);
  EXPECT_EQ(dos.conclusion, Conclusion::violated);  // and it says it failed anyway
  in.dos_in_window = 0;
  in.mu = 0;
  CheckResult flat;
  checks::convergence_of(in, flat);
  EXPECT_EQ(decided(flat), CheckStatus::not_applicable);
}

TEST(CheckEvaluators, ResidualBoundIsEqResThreshold) {
  // One observer: reset at t = 1 (kappa_e 2, lambda_e 1.5), links-only change at t = 2
  // (kappa_e 3, lambda_e 0.5). alpha 1, kappa_x 4, lambda_x 0.25, ||x(0)|| 2.
  checks::ResidualBoundInput in;
  in.alpha = 1, in.kappa_x = 4, in.lambda_x = 0.25, in.x0 = 2;
  in.changes[0] = {{1.0, ObserverChange::Kind::reset, 2.0, 1.5},
                   {2.0, ObserverChange::Kind::model, 3.0, 0.5}};
  const double w1 = 4 * std::exp(-0.25) * 2;  // kappa_x e^{-lambda_x t_k} ||x(0)||
  const auto eps1 = [&](double t) {
    const double d = std::exp(-1.5 * (t - 1));
    return 2 * w1 * d + (1 * 4 * 2 / 1.5) * 2 * std::exp(-0.25) * (1 - d);
  };
  const double w2 = eps1(2.0);
  const auto eps2 = [&](double t) {
    const double d = std::exp(-0.5 * (t - 2));
    return 3 * w2 * d + (1 * 4 * 3 / 0.5) * 2 * std::exp(-0.5) * (1 - d);
  };
  for (double f : {0.999, 1.001}) {
    in.residuals = {{1.5, 0, 1, f * eps1(1.5)}, {3.0, 0, 1, 0.5 * eps2(3.0)}};
    CheckResult c;
    checks::residual_bound_of(in, c);
    EXPECT_EQ(decided(c), f < 1 ? CheckStatus::holds : CheckStatus::violated) << f;
    in.residuals = {{1.5, 0, 1, 0.5 * eps1(1.5)}, {3.0, 0, 1, f * eps2(3.0)}};
    CheckResult d;
    checks::residual_bound_of(in, d);
    EXPECT_EQ(decided(d), f < 1 ? CheckStatus::holds : CheckStatus::violated) << f;
    EXPECT_NEAR(d.numbers["worst_at"]["eps"].get<double>(), eps2(3.0), 1e-12 * eps2(3.0));
  }
  // Under attack (eq. detectability_local_st2): the limit gains (1 + kappa_r)/lambda_e
  // sup ||u_a||, and w_I at the reset kappa_u sup ||u_a||.
  in.sup_attack = 0.1;
  in.kappa_u = 7;
  const double w1a = w1 + 7 * 0.1;
  const auto eps1a = [&](double t) {
    const double d = std::exp(-1.5 * (t - 1));
    return 2 * w1a * d + ((1 * 4 * 2 / 1.5) * 2 * std::exp(-0.25) + (1 + 8) / 1.5 * 0.1) * (1 - d);
  };
  const double w2a = eps1a(2.0);
  const auto eps2a = [&](double t) {
    const double d = std::exp(-0.5 * (t - 2));
    return 3 * w2a * d + ((1 * 4 * 3 / 0.5) * 2 * std::exp(-0.5) + (1 + 12) / 0.5 * 0.1) * (1 - d);
  };
  for (double f : {0.999, 1.001}) {
    in.residuals = {{1.5, 0, 1, f * eps1a(1.5)}, {3.0, 0, 1, 0.5 * eps2a(3.0)}};
    CheckResult a1;
    checks::residual_bound_of(in, a1);
    EXPECT_EQ(decided(a1), f < 1 ? CheckStatus::holds : CheckStatus::violated) << f;
    in.residuals = {{1.5, 0, 1, 0.5 * eps1a(1.5)}, {3.0, 0, 1, f * eps2a(3.0)}};
    CheckResult a2;
    checks::residual_bound_of(in, a2);
    EXPECT_EQ(decided(a2), f < 1 ? CheckStatus::holds : CheckStatus::violated) << f;
  }
  // A non-Hurwitz observer matrix: premise not met.
  in.changes[0][1].lambda_e = -0.1;
  CheckResult unstable;
  checks::residual_bound_of(in, unstable);
  EXPECT_EQ(decided(unstable), CheckStatus::not_applicable);
}

TEST(CheckEvaluators, RobustnessToDisconnection) {
  const auto sc = load_scenario(test_support::paper("example1.json"));
  checks::Input in(sc);
  in.window = 1, in.delta = 1e-9, in.horizon = 20, in.time_limit = 60;
  in.adversaries = sc.adversaries();
  in.pe.mu.mu = 0.4;
  in.pe.mu_bar.mu = 0.2;
  in.pe.pe_metrics = metrics(8, 2.1, 3, 3);
  EXPECT_EQ(decided(checks::robustness_to_disconnection(in)), CheckStatus::holds);
  in.pe.mu_bar.mu = 0;  // the induced network loses PE connectivity: the theorem says not
  EXPECT_EQ(decided(checks::robustness_to_disconnection(in)), CheckStatus::violated);
  // Agent 0 has both attackers (4, 5) as PE neighbours: A is 2-total and 2-local, and
  // kappa = r = 2 allows 1 of either kind: premise not met.
  in.pe.pe_edges = {{{0, 4}, 1.0}, {{0, 5}, 1.0}};
  in.pe.pe_metrics = metrics(8, 2.1, 2, 2);
  EXPECT_EQ(decided(checks::robustness_to_disconnection(in)), CheckStatus::not_applicable);
}

TEST(CheckEvaluators, RescueOutcome) {
  const auto sc = load_scenario(test_support::paper("example1.json"));
  checks::Input in(sc);
  in.window = 1, in.delta = 1e-9, in.horizon = 20, in.time_limit = 60;
  in.adversaries = sc.adversaries();  // {4, 5}
  in.pe.pe_metrics = metrics(8, 2.1, 3, 3);
  CheckResult lemma, convergence;  // convergence: premise met
  lemma.status = CheckStatus::holds;
  // A run in which agent 4 links to 0 and 5 to 1, both cut at 1 s, on 20 s of a complete
  // cooperative graph, with shrinking disagreement.
  checks::RecordedRun run;
  run.observers = true;
  run.cooperative = {0, 1, 2, 3, 6, 7};
  run.changes[0] = {{0.0, ObserverChange::Kind::reset, 1.0, 1.0}};
  core::EdgeList coop;
  for (int a : run.cooperative)
    for (int b : run.cooperative)
      if (a < b) coop.push_back({a, b});
  core::EdgeList with = coop;
  with.push_back({0, 4});
  with.push_back({1, 5});
  run.pieces = {{0, 1, with}, {1, 20, coop}};
  run.isolations = {{events::from_seconds(1.0), {0, 4}}, {events::from_seconds(1.0), {1, 5}}};
  run.states = {{0, 1, 1, 2.0}, {1, 1, 1, 1.0}, {20, 0, 0, 0.01}};
  EXPECT_EQ(decided(checks::rescue_outcome(in, lemma, convergence, run)), CheckStatus::holds);
  auto flagged = run;
  flagged.detections.push_back({events::from_seconds(0.5), 0.5, 2, 3});  // 2 flags 3
  const auto f = checks::rescue_outcome(in, lemma, convergence, flagged);
  EXPECT_EQ(decided(f), CheckStatus::violated);
  EXPECT_NE(f.reason.find("flagged"), std::string::npos);
  auto kept = run;
  kept.isolations.pop_back();  // 5 keeps its link to 1
  EXPECT_EQ(decided(checks::rescue_outcome(in, lemma, convergence, kept)), CheckStatus::violated);
  // The cooperative agents split in two after the isolations: not PE connected.
  auto split = run;
  core::EdgeList halves = {{0, 1}, {0, 2}, {1, 2}, {3, 6}, {3, 7}, {6, 7}};
  split.pieces = {{0, 1, with}, {1, 20, halves}};
  const auto s = checks::rescue_outcome(in, lemma, convergence, split);
  EXPECT_EQ(decided(s), CheckStatus::violated);
  EXPECT_NE(s.reason.find("PE connected"), std::string::npos);
  // The disagreement grows after the last isolation.
  auto grows = run;
  grows.states.back().disagreement = 3.0;
  const auto g = checks::rescue_outcome(in, lemma, convergence, grows);
  EXPECT_EQ(decided(g), CheckStatus::violated);
  EXPECT_NE(g.reason.find("shrink"), std::string::npos);
  // The last isolation less than one window T before the horizon: not evaluated.
  auto late = run;
  late.isolations.back().time = events::from_seconds(19.5);
  late.pieces = {{0, 1, with}, {1, 19.5, coop}, {19.5, 20, coop}};
  late.pieces[1].edges.push_back({1, 5});
  late.states = {{0, 1, 1, 2.0}, {19.5, 1, 1, 1.0}, {20, 0, 0, 3.0}};
  const auto l = checks::rescue_outcome(in, lemma, convergence, late);
  EXPECT_EQ(l.conclusion, Conclusion::not_evaluated);
  EXPECT_EQ(decided(l), CheckStatus::not_applicable);
  // prop:convergence_PE_like's premise is part of this one.
  auto infeasible = convergence;
  infeasible.fail_premise("eq. PD_aux is infeasible at gamma = 3 (gamma_min = 19.96)");
  EXPECT_EQ(decided(checks::rescue_outcome(in, lemma, infeasible, run)),
            CheckStatus::not_applicable);
  lemma.status = CheckStatus::violated;  // a stealthy attack exists: premise not met
  EXPECT_EQ(decided(checks::rescue_outcome(in, lemma, convergence, run)),
            CheckStatus::not_applicable);
}
