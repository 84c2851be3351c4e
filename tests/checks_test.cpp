// experiments/checks: the theorem checks of `rescue check` on the paper's Example 1,
// on hand-built cases with known numbers, and on a seeded corpus of generated
// switching scenarios.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "experiments/checks/checks.hpp"
#include "experiments/scenario/scenario.hpp"
#include "graph/generators.hpp"
#include "support.hpp"

using namespace rescue;
using nlohmann::json;

namespace {

const experiments::CheckResult& find(const experiments::CheckReport& r, const std::string& label) {
  for (const auto& c : r.checks)
    if (c.label == label) return c;
  throw std::runtime_error("no check " + label);
}

json edges_json(const graph::Graph& g) {
  json e = json::array();
  for (const auto& x : g.edges) e.push_back({x.i, x.j});
  return e;
}

// A scenario on n agents spread over [0, n), consensus gains 1 and 3.
json scenario(int n, const std::vector<graph::Graph>& modes, double horizon,
              const std::vector<double>& dwell) {
  json pos = json::array(), vel = json::array();
  for (int i = 0; i < n; ++i) pos.push_back(i), vel.push_back(0);
  json m = json::array();
  for (const auto& g : modes) m.push_back({{"edges", edges_json(g)}});
  return {{"name", "built"},
          {"horizon", horizon},
          {"agents", {{"count", n}, {"position", pos}, {"velocity", vel}}},
          {"control", {{"alpha", 1.0}, {"gamma", 3.0}}},
          {"network", {{"modes", m}, {"schedule", {{"kind", "periodic"}, {"dwell", dwell}}}}},
          {"detector",
           {{"kind", "two_hop"},
            {"hv", 2.0},
            {"sample_period", 0.01},
            {"threshold", {{"kind", "constant"}, {"value", 0.95}}},
            {"isolate", true}}}};
}

experiments::Scenario parse(const json& j) {
  return experiments::parse_scenario(j, "built.json", ".");
}

}  // namespace

TEST(Checks, CompleteGraphNumbersAreTheKnownOnes) {
  // K_N: lambda2 = N, kappa = N - 1, r = ceil(N/2); constant signal, so mu = N.
  for (int n : {4, 5, 7}) {
    const auto sc = parse(scenario(n, {graph::complete(n)}, 2.0, {2.0}));
    experiments::CheckOptions o;
    o.window = 1.0;
    o.dynamics = false;
    const auto report = experiments::run_checks(sc, o);
    const auto& gb = find(report, "prop:graph_bounds");
    EXPECT_EQ(gb.status, experiments::CheckStatus::consistency) << gb.reason;
    for (const auto& g : gb.numbers["graphs"]) {  // the PE graph and mode 0: both K_N
      EXPECT_NEAR(g["lambda2"].get<double>(), n, 1e-9);
      EXPECT_EQ(g["vertex_connectivity"].get<int>(), n - 1);
      EXPECT_TRUE(g["robustness"]["exact"].get<bool>());
      EXPECT_EQ(g["robustness"]["value"].get<int>(), (n + 1) / 2);
      EXPECT_TRUE(g["complete"].get<bool>());
    }
    const auto& rd = find(report, "thm:robustness-to-disconection");
    EXPECT_NEAR(rd.numbers["mu"].get<double>(), n, 1e-9);
    EXPECT_EQ(rd.status, experiments::CheckStatus::holds);
  }
}

TEST(Checks, OneAdversaryOnACompleteGraph) {
  // K_5 with agent 4 attacking: removing it leaves K_4, mu_bar = 4; 5 <= 4 + 1 (tight).
  json j = scenario(5, {graph::complete(5)}, 2.0, {2.0});
  j["attacks"] = {{{"agent", 4},
                   {"mode", "additive"},
                   {"start", 0.0},
                   {"signal", {{"kind", "constant"}, {"value", 1.0}}}}};
  experiments::CheckOptions o;
  o.window = 1.0;
  o.dynamics = false;
  const auto report = experiments::run_checks(parse(j), o);
  const auto& rd = find(report, "thm:robustness-to-disconection");
  EXPECT_EQ(rd.status, experiments::CheckStatus::holds);
  EXPECT_NEAR(rd.numbers["mu_bar"].get<double>(), 4, 1e-9);
  EXPECT_EQ(rd.numbers["F_local_of_A"].get<int>(), 1);
  EXPECT_TRUE(rd.numbers["F_local_bound_met"].get<bool>());
  EXPECT_TRUE(rd.numbers["pe_connectivity_survives"].get<bool>());
}

TEST(Checks, PathWithAlternatingHalvesHasKnownMu) {
  // Two modes on 3 agents, {0-1} and {1-2}, half the period each: over one period the
  // average Laplacian is that of the path P_3 with weights 1/2, lambda2 = 1/2; the PE
  // graph (delta small) is P_3: lambda2 = 1, kappa = 1, r = 1.
  const auto sc = parse(scenario(
      3, {graph::make_graph(3, {{0, 1}}), graph::make_graph(3, {{1, 2}})}, 4.0, {0.5, 0.5}));
  experiments::CheckOptions o;
  o.window = 1.0;
  o.dynamics = false;
  const auto report = experiments::run_checks(sc, o);
  const auto& rd = find(report, "thm:robustness-to-disconection");
  EXPECT_NEAR(rd.numbers["mu"].get<double>(), 0.5, 1e-9);
  const auto& pe = find(report, "prop:graph_bounds").numbers["graphs"][0];
  EXPECT_NEAR(pe["lambda2"].get<double>(), 1.0, 1e-9);
  EXPECT_EQ(pe["vertex_connectivity"].get<int>(), 1);
  EXPECT_EQ(pe["robustness"]["value"].get<int>(), 1);
}

TEST(Checks, Example1StatusesWithThePapersConstants) {
  // gamma = 3 is below gamma_min for N = 8, mu, T = 1: PD_aux is infeasible, so the
  // results that need kappa_x are not applicable; the attacked run isolates both attackers.
  const auto sc = experiments::load_scenario(test_support::paper("example1.json"));
  const auto report = experiments::run_checks(sc);
  EXPECT_DOUBLE_EQ(report.window, 1.0);  // one period of the 0.5 s + 0.5 s schedule
  using S = experiments::CheckStatus;
  const std::vector<std::pair<std::string, S>> expected = {
      {"prop:graph_bounds", S::consistency},
      {"thm:robustness-to-disconection", S::holds},
      {"lemma:net_level_obs", S::holds},
      {"prop:observability_local", S::consistency},
      {"prop:convergence_PE_like", S::not_applicable},
      {"thm:detectability_local", S::not_applicable},
      {"alg:rescue", S::not_applicable}};
  ASSERT_EQ(report.checks.size(), expected.size());
  for (std::size_t k = 0; k < expected.size(); ++k) {
    EXPECT_EQ(report.checks[k].label, expected[k].first);
    EXPECT_EQ(report.checks[k].status, expected[k].second)
        << expected[k].first << ": " << report.checks[k].reason;
  }
  const auto& conv = find(report, "prop:convergence_PE_like");
  EXPECT_FALSE(conv.numbers["pd_aux_feasible"].get<bool>());
  const double gmin = conv.numbers["gamma_min"];
  EXPECT_GT(gmin, 3.0);
  ASSERT_EQ(conv.premise_failed.size(), 1u);
  EXPECT_NE(conv.premise_failed[0].find("gamma_min"), std::string::npos);
  const auto& obs = find(report, "prop:observability_local");
  EXPECT_EQ(obs.numbers["pairs"].get<int>(), 12);  // 6 cooperative agents x 2 modes
  // alg:rescue takes the proposition's premise too; its conclusion held anyway.
  const auto& rescue = find(report, "alg:rescue");
  EXPECT_EQ(rescue.conclusion, experiments::Conclusion::holds);
  EXPECT_TRUE(rescue.numbers["not_isolated"].empty());
  EXPECT_TRUE(rescue.numbers["cooperative_flagged"].empty());
}

TEST(Checks, AttackFreeExample1AtAGammaAboveGammaMinMeetsBothBounds) {
  auto j = test_support::read_json(test_support::paper("example1_free.json"));
  j["control"]["gamma"] = 25.0;
  const auto report = experiments::run_checks(
      experiments::parse_scenario(j, test_support::paper("example1_free.json"), "."));
  const auto& c = find(report, "prop:convergence_PE_like");
  ASSERT_EQ(c.status, experiments::CheckStatus::holds) << c.reason;
  EXPECT_TRUE(c.premise_met);
  for (const auto* key : {"eta", "lambda_chi", "gamma_min", "beta", "lambda_x", "kappa_x",
                          "kappa_u", "mu", "T", "worst_ratio"})
    EXPECT_TRUE(c.numbers.contains(key)) << key;
  EXPECT_LT(c.numbers["lambda_x"].get<double>(), c.numbers["lambda_chi"].get<double>());
  EXPECT_GT(c.numbers["worst_ratio"].get<double>(), 0.0);
  EXPECT_LE(c.numbers["worst_ratio"].get<double>(), 1.0);
  const auto& d = find(report, "thm:detectability_local");
  ASSERT_EQ(d.status, experiments::CheckStatus::holds) << d.reason;
  EXPECT_GT(d.numbers["residuals_tested"].get<long long>(), 1000);
  EXPECT_EQ(d.numbers["kappa_x"].get<double>(), c.numbers["kappa_x"].get<double>());
  EXPECT_EQ(find(report, "alg:rescue").status, experiments::CheckStatus::not_applicable);
}

TEST(Checks, AttackedRunIsJudgedByTheBoundWithTheAttackTermWhereItIsKnown) {
  for (const auto* name : {"example1_additive.json", "example1.json"}) {
    auto j = test_support::read_json(test_support::paper(name));
    j["control"]["gamma"] = 25.0;
    const auto report =
        experiments::run_checks(experiments::parse_scenario(j, test_support::paper(name), "."));
    const auto& d = find(report, "thm:detectability_local");
    EXPECT_EQ(d.status, experiments::CheckStatus::holds) << name << d.reason;
    const auto& attacked = d.numbers["attacked_run"];
    if (std::string(name) == "example1_additive.json") {
      // Ramps 0.3 t and 0.5 t over 10 s: sup ||u_a|| <= sqrt(3^2 + 5^2).
      EXPECT_NEAR(attacked["sup_attack_bound"].get<double>(), std::sqrt(34.0), 1e-12);
      EXPECT_GT(attacked["residuals_tested"].get<long long>(), 1000);
      EXPECT_EQ(attacked["conclusion"], "holds");
    } else {
      EXPECT_NE(attacked.get<std::string>().find("replace-mode"), std::string::npos);
    }
  }
}

TEST(Checks, OverridesAreReportedAndOneOutsidePdAuxFailsThePremise) {
  auto j = test_support::read_json(test_support::paper("example1_free.json"));
  j["control"]["gamma"] = 25.0;
  const auto sc = experiments::parse_scenario(j, "free.json", ".");
  experiments::CheckOptions o;
  o.beta = 50.0;
  const auto with_beta = experiments::run_checks(sc, o);
  const auto& beta = find(with_beta, "prop:convergence_PE_like");
  EXPECT_EQ(beta.numbers["overrides"], nlohmann::ordered_json::array({"beta"}));
  EXPECT_EQ(beta.numbers["beta"].get<double>(), 50.0);
  EXPECT_EQ(beta.status, experiments::CheckStatus::holds) << beta.reason;
  o.lambda_x = 1.0;  // far above lambda_chi
  const auto with_both = experiments::run_checks(sc, o);
  const auto& out = find(with_both, "prop:convergence_PE_like");
  EXPECT_EQ(out.status, experiments::CheckStatus::not_applicable);
  ASSERT_FALSE(out.premise_failed.empty());
  EXPECT_NE(out.premise_failed.back().find("PD_aux"), std::string::npos);
}

TEST(Checks, NotApplicableWithoutObservers) {
  json j = scenario(4, {graph::complete(4)}, 1.0, {1.0});
  j["detector"] = {{"kind", "none"}};
  const auto report = experiments::run_checks(parse(j));
  const auto& d = find(report, "thm:detectability_local");
  EXPECT_EQ(d.status, experiments::CheckStatus::not_applicable);
  EXPECT_FALSE(d.premise_met);
}

TEST(Checks, GeneratedSwitchingCorpusHasNoGraphViolations) {
  // 20 seeded scenarios: 2-3 Erdos-Renyi modes on 6-12 agents, random dwell times,
  // random DoS windows, 0-2 attackers.
  int checked = 0;
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    std::mt19937_64 rng(seed);
    const int n = 6 + static_cast<int>(rng() % 7), k = 2 + static_cast<int>(rng() % 2);
    std::vector<graph::Graph> modes;
    std::vector<double> dwell;
    for (int m = 0; m < k; ++m) {
      modes.push_back(graph::erdos_renyi(n, 0.3 + 0.1 * m, seed * 10 + m));
      dwell.push_back(0.2 + 0.1 * static_cast<double>(rng() % 5));
    }
    json j = scenario(n, modes, 5.0, dwell);
    json windows = json::array();
    for (double t = 0.3; t < 4.5; t += 1.0 + 0.1 * static_cast<double>(rng() % 5))
      windows.push_back({t, t + 0.1 + 0.05 * static_cast<double>(rng() % 3)});
    j["network"]["dos"] = {{"windows", windows}};
    const int attackers = static_cast<int>(rng() % 3);
    json attacks = json::array();
    for (int a = 0; a < attackers; ++a)
      attacks.push_back({{"agent", n - 1 - a},
                         {"mode", "replace"},
                         {"start", 0.0},
                         {"signal", {{"kind", "ramp"}, {"slope", 0.2}}}});
    if (attackers) j["attacks"] = attacks;
    experiments::CheckOptions o;
    o.dynamics = false;
    o.time_limit = 5;
    const auto report = experiments::run_checks(parse(j), o);
    const auto& gb = find(report, "prop:graph_bounds");
    EXPECT_EQ(gb.status, experiments::CheckStatus::consistency) << "seed " << seed << gb.reason;
    const auto& rd = find(report, "thm:robustness-to-disconection");
    EXPECT_NE(rd.status, experiments::CheckStatus::violated) << "seed " << seed << rd.reason;
    checked += rd.status == experiments::CheckStatus::holds;
  }
  EXPECT_GE(checked, 5);  // some meet the premise (PE connected, attackers within the bound)
}

TEST(Checks, CommandPrintsJsonAndExitsZero) {
  const auto c =
      test_support::run_rescue("check " + test_support::paper("example1.json") + " --json");
  ASSERT_EQ(c.status, 0) << c.err;
  const auto j = json::parse(c.out);
  EXPECT_EQ(j["scenario"], "example1");
  EXPECT_EQ(j["violations"], 0);
  ASSERT_TRUE(j["checks"].is_array());
  for (const auto& x : j["checks"]) {
    EXPECT_TRUE(x.contains("label"));
    EXPECT_TRUE(x.contains("status"));
  }
  const auto table =
      test_support::run_rescue("check " + test_support::paper("example1.json") + " --graph-only");
  EXPECT_EQ(table.status, 0);
  EXPECT_NE(table.out.find("prop:graph_bounds"), std::string::npos);
}

TEST(Checks, CommandBadInputExitsTwo) {
  const auto missing = test_support::run_rescue("check /nonexistent/s.json");
  EXPECT_EQ(missing.status, 2);
  const auto window =
      test_support::run_rescue("check " + test_support::paper("example1.json") + " --window 100");
  EXPECT_EQ(window.status, 2);
  EXPECT_NE(window.err.find("--window"), std::string::npos);
  const auto help = test_support::run_rescue("check --help");
  EXPECT_EQ(help.status, 0);
  for (const auto* label :
       {"prop:graph_bounds", "thm:robustness-to-disconection", "prop:convergence_PE_like",
        "prop:observability_local", "thm:detectability_local", "lemma:net_level_obs", "alg:rescue",
        "gamma_min", "consistency", "--window", "--delta", "--beta"})
    EXPECT_NE(help.out.find(label), std::string::npos) << label;
}
