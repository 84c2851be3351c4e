// `rescue check --for-all=R`: eq. detectability_local_st2 for every x(0) of a ball around the
// scenario's. The evaluator against the bound's closed form on constructed residuals; the
// verdict for the ball against plain checks of points of the ball; a counterexample that a
// plain check of its x(0) reproduces.
#include <gtest/gtest.h>

#include <cmath>

#include "experiments/checks/checks.hpp"
#include "experiments/checks/parts.hpp"
#include "reach_support.hpp"
#include "support.hpp"

namespace rescue::reach_test {
namespace {

namespace ck = experiments::checks;
namespace ts = test_support;
using experiments::CheckResult;
using experiments::Conclusion;

// One observer reset at t = 0: eps(t) = kappa_e w e^{-l t} + (kappa_r / l) X (1 - e^{-l t})
// + ((1 + kappa_r) / l) S (1 - e^{-l t}), w = kappa_x X + kappa_u S, kappa_r = alpha
// kappa_x kappa_e (the header of experiments/checks/detectability.cpp), X = ||x(0)||.
double closed_form(double t, double x0, double kappa_x, double kappa_e, double l, double sup,
                   double kappa_u) {
  const double kappa_r = kappa_x * kappa_e, e = std::exp(-l * t);
  return kappa_e * (kappa_x * x0 + kappa_u * sup) * e + kappa_r / l * x0 * (1 - e) +
         (1 + kappa_r) / l * sup * (1 - e);
}

TEST(ForAllAttacked, TheVerdictOverTheBallFollowsTheBoundAtEachMaximisersNorm) {
  ck::ResidualBoundInput in;
  in.kappa_x = 2, in.lambda_x = 0.5, in.sup_attack = 0.3, in.kappa_u = 1.5;
  in.changes[0] = {{0.0, ck::ObserverChange::Kind::reset, 3.0, 0.8}};
  const double x0_min = 4, t = 1.5;
  const double at_min = closed_form(t, x0_min, 2, 3, 0.8, 0.3, 1.5);
  const double at_own = closed_form(t, 6, 2, 3, 0.8, 0.3, 1.5);
  ASSERT_LT(at_min, at_own);
  auto verdict = [&](double r) {
    ck::ResidualBoundInput with = in;
    with.residuals = {{t, 0, 1, r, 6.0}};  // attained by an x(0) of norm 6
    CheckResult c;
    ck::residual_bound_over_set(with, x0_min, c);
    return c;
  };
  const CheckResult holds = verdict(0.999 * at_min);
  EXPECT_EQ(holds.conclusion, Conclusion::holds);
  EXPECT_TRUE(holds.numbers["holds_for_all"].get<bool>());
  const CheckResult between = verdict(0.5 * (at_min + at_own));
  EXPECT_EQ(between.conclusion, Conclusion::not_evaluated);
  EXPECT_TRUE(between.numbers["counterexample_at"].is_null());
  const CheckResult above = verdict(1.001 * at_own);
  EXPECT_EQ(above.conclusion, Conclusion::violated);
  EXPECT_NEAR(above.numbers["counterexample_at"]["bound"].get<double>(), at_own, 1e-12 * at_own);
}

// Example 1 with additive attackers (a bound on sup ||u_a|| exists) and gamma raised.
json additive_example(double slope_scale) {
  json j = ts::read_json(ts::paper("example1_additive.json"));
  j["control"]["gamma"] = 25.0;
  for (auto& a : j["attacks"])
    a["signal"]["slope"] = a["signal"]["slope"].get<double>() * slope_scale;
  return j;
}

json attacked_part(const experiments::CheckReport& report) {
  for (const auto& c : report.checks)
    if (c.label == "thm:detectability_local") return c.numbers.at("attacked_run");
  return nullptr;
}

experiments::CheckReport check(const json& scenario, std::optional<double> radius,
                               std::optional<double> lambda_x = std::nullopt) {
  experiments::CheckOptions o;
  o.for_all = radius.has_value();
  o.for_all_radius = radius;
  o.lambda_x = lambda_x;
  o.time_limit = 1;
  return experiments::run_checks(parse(scenario), o);
}

TEST(ForAllAttacked, WhatHoldsForTheBallHoldsAtItsPoints) {
  const json scenario = additive_example(1.0);
  const json ball = attacked_part(check(scenario, 0.01));
  ASSERT_TRUE(ball.is_object()) << ball.dump();
  EXPECT_TRUE(ball["holds_for_all"].get<bool>()) << ball.dump();
  EXPECT_EQ(ball["certified_until"], 10.0);
  const auto spec = parse(scenario).simulation;
  rx::InitialSet set;
  set.radius = 0.01;
  std::mt19937_64 rng(41);
  for (int k = 0; k < kPoints / 25; ++k) {
    const json one =
        attacked_part(check(with_initial_state(scenario, random_point(*spec, set, rng)), {}));
    EXPECT_EQ(one["conclusion"], "holds") << one.dump();
    EXPECT_LE(one["worst_ratio"].get<double>(), ball["worst_ratio"].get<double>() * (1 + 1e-9));
  }
}

TEST(ForAllAttacked, ACounterexampleIsViolatedByAPlainCheckOfItsInitialState) {
  // With lambda_x overridden to 10 (outside eq. PD_aux: the premise fails, the conclusion is
  // still judged) and the attacks 1e-9 as strong, the bound decays faster than the residuals.
  const json scenario = additive_example(1e-9);
  const json ball = attacked_part(check(scenario, 0.01, 10.0));
  ASSERT_EQ(ball["conclusion"], "violated") << ball.dump();
  ASSERT_TRUE(ball["counterexample"].is_object());
  const json& x = ball["counterexample"]["x0"];
  const json one = attacked_part(check(with_initial_state(scenario, x), {}, 10.0));
  EXPECT_EQ(one["conclusion"], "violated") << one.dump();
  EXPECT_GT(one["above_bound"].get<long long>(), 0);
}

TEST(ForAllAttacked, ARadiusIsRefusedUnlessPositiveOnTheCommandLine) {
  const auto dir = ts::scratch("for_all_attacked");
  const std::string file = write(dir, "example.json", additive_example(1.0));
  for (const char* bad : {"--for-all=0", "--for-all=-1", "--for-all=nan", "--for-all=x"}) {
    const auto c = ts::run_rescue("check " + file + " " + bad);
    EXPECT_EQ(c.status, 2) << bad;
    EXPECT_NE(c.err.find("--for-all"), std::string::npos) << c.err;
  }
  const auto c = ts::run_rescue("check " + file + " --for-all=0.01 --json");
  ASSERT_EQ(c.status, 0) << c.err;
  const json report = json::parse(c.out);  // kept: a range-for over a temporary's member dangles
  for (const auto& k : report["checks"])
    if (k["label"] == "thm:detectability_local")
      EXPECT_TRUE(k["attacked_run"]["holds_for_all"].get<bool>());
}

}  // namespace
}  // namespace rescue::reach_test
