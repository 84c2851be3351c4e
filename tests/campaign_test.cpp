// experiments/ campaign machinery: paths, campaign files, run resolution and seeds,
// random draws, placement, statistics, metrics, the results store, the run pool.
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <functional>
#include <map>
#include <set>
#include <sstream>

#include "core/input_error.hpp"
#include "experiments/campaign/campaign.hpp"
#include "experiments/campaign/placement.hpp"
#include "experiments/campaign/record.hpp"
#include "experiments/campaign/report.hpp"
#include "experiments/campaign/resolve.hpp"
#include "experiments/campaign/results_store.hpp"
#include "experiments/campaign/run_pool.hpp"
#include "experiments/campaign/runner.hpp"
#include "experiments/campaign/sqlite_db.hpp"
#include "experiments/campaign/stats.hpp"
#include "experiments/scenario/json_path.hpp"
#include "support.hpp"

using namespace rescue;
using namespace rescue::experiments;
using nlohmann::ordered_json;

namespace {

// A campaign over paper Example 1, written to a scratch file; `extra` adds or replaces keys.
Campaign campaign_with(const std::string& name, const ordered_json& extra) {
  ordered_json c = {{"name", name},
                    {"scenario", test_support::paper("example1.json")},
                    {"repetitions", 3},
                    {"seed", 42}};
  for (const auto& [k, v] : extra.items()) c[k] = v;
  const auto file = test_support::scratch("campaign_" + name) / "c.json";
  std::ofstream(file) << c.dump(1);
  return load_campaign(file.string());
}

std::string load_error(const std::string& name, const ordered_json& extra) {
  try {
    campaign_with(name, extra);
  } catch (const core::InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(JsonPath, ParsesKeysAndIndices) {
  const auto p = JsonPath::parse("network.modes[1].edges[2][0]");
  ASSERT_EQ(p.steps().size(), 6u);
  EXPECT_EQ(std::get<std::string>(p.steps()[0]), "network");
  EXPECT_EQ(std::get<std::size_t>(p.steps()[2]), 1u);
  EXPECT_EQ(std::get<std::string>(p.steps()[3]), "edges");
  EXPECT_EQ(std::get<std::size_t>(p.steps()[5]), 0u);
  for (const char* bad : {"", "a.", ".a", "a..b", "a[", "a[x]", "a[-1]", "a[1]b", "[0]", "a]"})
    EXPECT_THROW(JsonPath::parse(bad), std::invalid_argument) << bad;
}

TEST(JsonPath, FindsSetsAndNamesWhatIsMissing) {
  ordered_json j = {{"a", {{"b", {10, 20, 30}}}}};
  EXPECT_EQ(JsonPath::parse("a.b[1]").find(j), 20);
  JsonPath::parse("a.b[2]").set(j, 99);
  EXPECT_EQ(j["a"]["b"][2], 99);
  JsonPath::parse("a.c").set(j, "new");  // a new key of an existing object
  EXPECT_EQ(j["a"]["c"], "new");
  const auto message = [&](const char* path) {
    try {
      JsonPath::parse(path).find(j);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(message("a.x").find("a has no key \"x\""), std::string::npos);
  EXPECT_NE(message("a.b[3]").find("a.b has 3 elements"), std::string::npos);
  EXPECT_NE(message("a.b.0").find("index it as a.b[k]"), std::string::npos);
  EXPECT_THROW(JsonPath::parse("a.x.y").set(j, 1), std::invalid_argument);
}

TEST(CampaignFile, SweepPointsFollowTheFileOrderFirstKeySlowest) {
  const auto c = campaign_with("order", {{"sweep",
                                          {{"network.dos.windows[0][1]", {0.45, 0.48}},
                                           {"detector.threshold.value", {0.5, 0.7, 0.9}}}}});
  EXPECT_EQ(c.points(), 6u);
  EXPECT_EQ(c.runs(), 18u);
  ASSERT_EQ(c.sweep_paths(),
            (std::vector<std::string>{"network.dos.windows[0][1]", "detector.threshold.value"}));
  const auto v = [&](std::size_t point) { return c.point_values(point).dump(); };
  EXPECT_EQ(v(0), R"({"network.dos.windows[0][1]":0.45,"detector.threshold.value":0.5})");
  EXPECT_EQ(v(1), R"({"network.dos.windows[0][1]":0.45,"detector.threshold.value":0.7})");
  EXPECT_EQ(v(3), R"({"network.dos.windows[0][1]":0.48,"detector.threshold.value":0.5})");
  const auto run = resolve_run(c, 3 * 5 + 2);  // point 5, repetition 2
  EXPECT_EQ(run.point, 5u);
  EXPECT_EQ(run.repetition, 2);
  EXPECT_EQ(run.scenario["network"]["dos"]["windows"][0][1], 0.48);
  EXPECT_EQ(run.scenario["detector"]["threshold"]["value"], 0.9);
}

TEST(CampaignFile, SetReplacesWholeObjectsBeforeTheSweep) {
  const auto c = campaign_with(
      "set", {{"set", {{"network.dos", {{"bernoulli", {{"trials", 100}, {"p", 0.1}}}}}}},
              {"sweep", {{"network.dos.bernoulli.p", {0.2, 0.4}}}}});
  const auto run = resolve_run(c, 3);
  EXPECT_FALSE(run.scenario["network"]["dos"].contains("windows"));
  EXPECT_EQ(run.scenario["network"]["dos"]["bernoulli"]["p"], 0.4);
  const Scenario sc = parse_resolved(c, run);
  ASSERT_TRUE(sc.simulation->dos.bernoulli.has_value());
  EXPECT_EQ(sc.simulation->dos.bernoulli->trials, 100);
  EXPECT_EQ(sc.simulation->seed, run.seed);
}

TEST(CampaignFile, BadFilesNameTheKeyAndWhatWasExpected) {
  struct Case {
    ordered_json extra;
    const char* where;
    const char* expected;
  };
  const std::vector<Case> cases = {
      {{{"sweep", {{"network.dos.bernoli.p", {0.1}}}}},
       "sweep[\"network.dos.bernoli.p\"]",
       "no key \"bernoli\""},
      {{{"sweep", {{"detector.threshold.value", ordered_json::array()}}}},
       "sweep[\"detector.threshold.value\"]",
       "non-empty"},
      {{{"randomize", {{"agents.position", {{"uniform", {5, 1}}}}}}},
       "randomize[\"agents.position\"].uniform",
       "a <= b"},
      {{{"randomize", {{"agents.position", {{"normal", {0, -1}}}}}}},
       "randomize[\"agents.position\"].normal[1]",
       "sigma >= 0"},
      {{{"randomize", {{"agents.position", {{"choice", ordered_json::array()}}}}}},
       "randomize[\"agents.position\"].choice",
       "non-empty"},
      {{{"randomize", {{"agents.position", {{"poisson", {1}}}}}}}, "poisson", "unknown key"},
      {{{"repetitions", 0}}, "repetitions", "1..10000000"},
      {{{"sweep", {{"seed", {1, 2}}}}}, "sweep[\"seed\"]", "derived"},
      {{{"sweeps", ordered_json::object()}}, "sweeps", "unknown key"},
      {{{"placement", {{"kind", "max_degree"}, {"F", 1}, {"count", 2}}}},
       "placement.count",
       "unknown key"},
      {{{"sweep", {{"agents.position", {1}}}},
        {"randomize", {{"agents.position", {{"uniform", {0, 1}}}}}}},
       "randomize[\"agents.position\"]",
       "overlaps sweep[\"agents.position\"]"},
  };
  for (const auto& c : cases) {
    const std::string e = load_error("bad", c.extra);
    EXPECT_NE(e.find("c.json: "), std::string::npos) << e;
    EXPECT_NE(e.find(c.where), std::string::npos) << e;
    EXPECT_NE(e.find(c.expected), std::string::npos) << e;
    EXPECT_EQ(e.find('\n'), std::string::npos) << e;
  }
}

// Writes into each run's scenario whose paths overlap would overwrite each other in every
// run (issue 28: a draw of "control" over a sweep of "control.alpha" ran every run with
// the drawn alpha while results.csv showed 1 and 2): refused, naming both paths.
TEST(CampaignFile, OverlappingPathsAreRefusedNamingBoth) {
  const ordered_json control = {{"alpha", 1.0}, {"gamma", 3.0}};
  struct Case {
    ordered_json extra;
    const char* where;
    const char* other;
  };
  const std::vector<Case> cases = {
      {{{"sweep", {{"control.alpha", {1, 2}}}},
        {"randomize", {{"control", {{"choice", {control}}}}}}},
       "randomize[\"control\"]",
       "sweep[\"control.alpha\"]"},
      {{{"sweep", {{"control.alpha", {1, 2}}, {"control", {control}}}}},
       "sweep[\"control\"]",
       "sweep[\"control.alpha\"]"},
      {{{"sweep", {{"control", {control}}, {"control.alpha", {1, 2}}}}},
       "sweep[\"control.alpha\"]",
       "sweep[\"control\"]"},
      {{{"set", {{"control.alpha", 2}, {"control", control}}}},
       "set[\"control\"]",
       "set[\"control.alpha\"]"},
      {{{"set", {{"control.alpha", 2}}}, {"sweep", {{"control", {control}}}}},
       "sweep[\"control\"]",
       "set[\"control.alpha\"]"},
      {{{"set", {{"control.alpha", 2}}}, {"sweep", {{"control.alpha", {1}}}}},
       "sweep[\"control.alpha\"]",
       "set[\"control.alpha\"]"},
      {{{"randomize",
         {{"agents.position", {{"uniform", {0, 1}}}},
          {"agents.position[1]", {{"uniform", {0, 1}}}}}}},
       "randomize[\"agents.position[1]\"]",
       "randomize[\"agents.position\"]"},
      {{{"sweep", {{"attacks[0].start", {1, 2}}}},
        {"randomize", {{"attacks", {{"choice", {ordered_json::array()}}}}}}},
       "randomize[\"attacks\"]",
       "sweep[\"attacks[0].start\"]"},
      {{{"placement", {{"kind", "random_f_total"}, {"F", 1}}},
        {"randomize", {{"attacks[1].agent", {{"choice", {0, 1}}}}}}},
       "randomize[\"attacks[1].agent\"]",
       "placement"},
  };
  for (const auto& c : cases) {
    const std::string e = load_error("overlap", c.extra);
    EXPECT_NE(e.find(std::string("c.json: ") + c.where + ": overlaps " + c.other),
              std::string::npos)
        << c.extra.dump() << "\n"
        << e;
    EXPECT_EQ(e.find('\n'), std::string::npos) << e;
  }
}

// What does not overwrite anything stays allowed: a later write inside a "set" value (how a
// section is replaced, then swept), paths side by side (control.alpha and control.gamma,
// keys that only share a prefix of letters), and attack templates that a placement assigns.
TEST(CampaignFile, WritesInsideASetValueOrSideBySideAreAccepted) {
  const std::vector<ordered_json> cases = {
      {{"set", {{"control", {{"alpha", 1.0}, {"gamma", 3.0}}}}},
       {"sweep", {{"control.alpha", {1, 2}}}},
       {"randomize", {{"control.gamma", {{"uniform", {2, 4}}}}}}},
      {{"set", {{"control", {{"alpha", 1.0}, {"gamma", 3.0}}}, {"control.alpha", 2}}}},
      {{"set", {{"network.dos", {{"windows", ordered_json::array()}}}, {"network.dosx", 1}}},
       {"sweep", {{"network.dos.windows", {ordered_json::array()}}}}},
      {{"sweep", {{"attacks[0].start", {1, 2}}, {"attacks[1].start", {2}}}},
       {"placement", {{"kind", "random_f_total"}, {"F", 2}}}},
  };
  for (const auto& extra : cases) EXPECT_EQ(load_error("side_by_side", extra), "") << extra.dump();
}

TEST(CampaignFile, InvalidPointFailsValidationNamingThePoint) {
  auto c = campaign_with("invalid", {{"sweep", {{"detector.threshold.value", {0.5, -1}}}}});
  try {
    validate_campaign(c);
    FAIL() << "a negative threshold must not validate";
  } catch (const core::InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("point 1 {detector.threshold.value=-1}"), std::string::npos) << what;
    EXPECT_NE(what.find("example1.json: detector.threshold.value"), std::string::npos) << what;
  }
}

TEST(CampaignSeeds, DependOnlyOnCampaignSeedPointAndRepetition) {
  const ordered_json sweep = {{"sweep", {{"detector.threshold.value", {0.5, 0.7}}}}};
  const auto three = campaign_with("seeds3", sweep);
  ordered_json more = sweep;
  more["repetitions"] = 5;
  const auto five = campaign_with("seeds5", more);
  // Point 1, repetition 2 is run 5 of one and run 7 of the other: the same seed.
  EXPECT_EQ(resolve_run(three, 5).seed, resolve_run(five, 7).seed);
  EXPECT_EQ(resolve_run(three, 5).seed,
            core::derive_seed(42, {static_cast<std::uint64_t>(core::Stream::campaign), 1, 2}));
  std::set<std::uint64_t> seeds;
  for (std::size_t r = 0; r < five.runs(); ++r) seeds.insert(resolve_run(five, r).seed);
  EXPECT_EQ(seeds.size(), five.runs());
  more["seed"] = 43;
  EXPECT_NE(campaign_with("seeds43", more).runs(), 0u);
  EXPECT_NE(resolve_run(campaign_with("seeds43b", more), 7).seed, resolve_run(five, 7).seed);
}

TEST(CampaignRandomize, DrawsOneValuePerElementReproducibly) {
  const auto c = campaign_with("draws", {{"randomize",
                                          {{"agents.position", {{"uniform", {2, 3}}}},
                                           {"agents.velocity", {{"normal", {-1, 0}}}},
                                           {"control.gamma", {{"choice", {2.5, 3.5}}}}}}});
  std::set<double> gammas;
  for (std::size_t r = 0; r < c.runs(); ++r) {
    const auto run = resolve_run(c, r);
    EXPECT_EQ(run.scenario, resolve_run(c, r).scenario);  // a pure function of the run
    const auto& p = run.scenario["agents"]["position"];
    ASSERT_EQ(p.size(), 8u);
    std::set<double> distinct;
    for (const auto& x : p) {
      EXPECT_GE(x.get<double>(), 2.0);
      EXPECT_LT(x.get<double>(), 3.0);
      distinct.insert(x.get<double>());
    }
    EXPECT_EQ(distinct.size(), 8u);
    for (const auto& v : run.scenario["agents"]["velocity"]) EXPECT_EQ(v.get<double>(), -1.0);
    gammas.insert(run.scenario["control"]["gamma"].get<double>());
  }
  for (double g : gammas) EXPECT_TRUE(g == 2.5 || g == 3.5) << g;
  EXPECT_NE(resolve_run(c, 0).scenario["agents"]["position"],
            resolve_run(c, 1).scenario["agents"]["position"]);
}

TEST(Placement, MaxDegreeTakesHighestDegreeLowestIdFirst) {
  // Degrees: 0:1, 1:3, 2:2, 3:2, 4:2.
  const core::EdgeList edges = {{0, 1}, {1, 2}, {1, 3}, {2, 4}, {3, 4}};
  core::RandomStream random(1);
  EXPECT_EQ(place_adversaries({Placement::Kind::max_degree, 2, 0}, 5, edges, random),
            (std::vector<int>{1, 2}));
  EXPECT_EQ(place_adversaries({Placement::Kind::max_degree, 3, 0}, 5, edges, random),
            (std::vector<int>{1, 2, 3}));
  EXPECT_THROW(place_adversaries({Placement::Kind::max_degree, 5, 0}, 5, edges, random),
               std::invalid_argument);
}

TEST(Placement, RandomFTotalIsDistinctAndFollowsTheStream) {
  std::set<std::vector<int>> seen;
  for (std::uint64_t seed = 0; seed < 20; ++seed) {
    core::RandomStream a(seed), b(seed);
    const auto x = place_adversaries({Placement::Kind::random_f_total, 3, 0}, 10, {}, a);
    EXPECT_EQ(x, place_adversaries({Placement::Kind::random_f_total, 3, 0}, 10, {}, b));
    ASSERT_EQ(x.size(), 3u);
    EXPECT_TRUE(std::is_sorted(x.begin(), x.end()));
    EXPECT_EQ(std::set<int>(x.begin(), x.end()).size(), 3u);
    seen.insert(x);
  }
  EXPECT_GT(seen.size(), 10u);
}

TEST(Placement, RandomFLocalBoundsAdversarialNeighbours) {
  // A ring where i links to i +- 1 and i +- 2: with F = 1 adversaries must be 5 apart.
  const int n = 20;
  core::EdgeList ring;
  for (int i = 0; i < n; ++i) {
    ring.emplace_back(i, (i + 1) % n);
    ring.emplace_back(i, (i + 2) % n);
  }
  core::normalize(ring);
  const auto neighbours = core::adjacency(n, ring);
  for (std::uint64_t seed = 0; seed < 20; ++seed) {
    core::RandomStream random(seed);
    const auto adv = place_adversaries({Placement::Kind::random_f_local, 1, 3}, n, ring, random);
    ASSERT_EQ(adv.size(), 3u);
    for (int i = 0; i < n; ++i) {
      if (std::binary_search(adv.begin(), adv.end(), i)) continue;
      int bad = 0;
      for (int j : neighbours[i]) bad += std::binary_search(adv.begin(), adv.end(), j);
      EXPECT_LE(bad, 1) << "agent " << i << " seed " << seed;
    }
  }
  core::RandomStream random(0);  // every agent of a 5-clique sees all others
  core::EdgeList clique;
  for (int i = 0; i < 5; ++i)
    for (int j = i + 1; j < 5; ++j) clique.emplace_back(i, j);
  EXPECT_THROW(place_adversaries({Placement::Kind::random_f_local, 1, 2}, 5, clique, random),
               std::invalid_argument);
}

// The F-local reference is the PE edge set: with two modes of 1 s dwell and no DoS, a
// window of one period (the default) sees every edge of both modes; a 0.5 s window may
// fall inside one mode, so only the edges common to both modes persist.
TEST(Placement, RandomFLocalIsJudgedOnThePeEdgeSet) {
  nlohmann::json j = {
      {"name", "pe-ref"},
      {"horizon", 4.0},
      {"agents", {{"count", 4}, {"position", {0, 1, 2, 3}}, {"velocity", {0, 0, 0, 0}}}},
      {"control", {{"alpha", 1.0}, {"gamma", 3.0}}},
      {"network",
       {{"modes", {{{"edges", {{0, 1}, {1, 2}, {2, 3}}}}, {{"edges", {{0, 1}, {0, 3}}}}}},
        {"schedule", {{"kind", "periodic"}, {"dwell", {1.0, 1.0}}}}}}};
  const auto sc = parse_scenario(j, "pe-ref.json", ".");
  Placement p{Placement::Kind::random_f_local, 1, 1};
  EXPECT_EQ(placement_reference_edges(sc, p), (core::EdgeList{{0, 1}, {0, 3}, {1, 2}, {2, 3}}));
  p.window = 0.5;
  EXPECT_EQ(placement_reference_edges(sc, p), (core::EdgeList{{0, 1}}));
  p.window = 5;
  EXPECT_THROW(placement_reference_edges(sc, p), std::invalid_argument);
  Placement degree{Placement::Kind::max_degree, 1};  // the others: the union of the modes
  EXPECT_EQ(placement_reference_edges(sc, degree),
            (core::EdgeList{{0, 1}, {0, 3}, {1, 2}, {2, 3}}));
}

TEST(Placement, CampaignAssignsTemplatesCyclically) {
  const auto c = campaign_with("place", {{"placement", {{"kind", "max_degree"}, {"F", 3}}}});
  const auto run = resolve_run(c, 0);
  const auto& attacks = run.scenario["attacks"];
  ASSERT_EQ(attacks.size(), 3u);
  // Union of Example 1's modes: agent 4 has degree 6, 5 and 7 have 5 (ties by id).
  EXPECT_EQ(attacks[0]["agent"], 4);
  EXPECT_EQ(attacks[1]["agent"], 5);
  EXPECT_EQ(attacks[2]["agent"], 7);
  EXPECT_EQ(attacks[0]["signal"]["slope"], 0.3);  // templates 0, 1, 0
  EXPECT_EQ(attacks[1]["signal"]["slope"], 0.5);
  EXPECT_EQ(attacks[2]["signal"]["slope"], 0.3);
  EXPECT_EQ(parse_resolved(c, run).adversaries(), (std::vector<int>{4, 5, 7}));
}

TEST(CampaignStats, WilsonAndStudentTMatchReferenceValues) {
  const Interval w = wilson95(8, 10);  // Wilson (1927); e.g. Newcombe (1998), table I
  EXPECT_NEAR(w.lo, 0.4902, 1e-4);
  EXPECT_NEAR(w.hi, 0.9433, 1e-4);
  EXPECT_EQ(wilson95(0, 10).lo, 0.0);
  EXPECT_NEAR(wilson95(0, 10).hi, 0.2775, 1e-4);
  EXPECT_EQ(wilson95(10, 10).hi, 1.0);
  const MeanEstimate t = student_t95({1, 2, 3, 4, 5});  // t(0.975, 4) = 2.776445
  EXPECT_DOUBLE_EQ(t.mean, 3.0);
  EXPECT_NEAR(t.sd, std::sqrt(2.5), 1e-12);
  EXPECT_NEAR(t.ci95.hi - t.mean, 2.776445 * std::sqrt(2.5) / std::sqrt(5.0), 1e-5);
  const MeanEstimate one = student_t95({7});
  EXPECT_EQ(one.ci95.lo, 7.0);
  EXPECT_EQ(one.ci95.hi, 7.0);
}

// A detection of an adversary before its attack starts is an early detection, not a
// detected pair: times to detection are measured from the start and never negative.
// Exact Poisson limits (Garwood 1936), as tabulated e.g. by Ulm (1990): x = 0 gives
// [0, 3.689], x = 5 gives [1.623, 11.668]; per run, divided by the runs.
TEST(CampaignStats, PoissonIntervalOfACountNeverGoesBelowZero) {
  const Interval zero = poisson95(0, 1);
  EXPECT_EQ(zero.lo, 0.0);
  EXPECT_NEAR(zero.hi, 3.6889, 1e-4);
  const Interval five = poisson95(5, 1);
  EXPECT_NEAR(five.lo, 1.6235, 1e-4);
  EXPECT_NEAR(five.hi, 11.6683, 1e-4);
  const Interval per_run = poisson95(5, 10);
  EXPECT_NEAR(per_run.lo, 0.16235, 1e-5);
  EXPECT_NEAR(per_run.hi, 1.16683, 1e-5);
  // Where a Student t interval of the same counts would go below zero.
  const MeanEstimate t = student_t95({0, 0, 0, 0, 5});
  EXPECT_LT(t.ci95.lo, 0.0);
  EXPECT_GE(poisson95(5, 5).lo, 0.0);
}

TEST(CampaignMetrics, CountDetectedPairsAndTimeFromAttackStart) {
  const auto c = campaign_with("metrics", {{"set", {{"attacks[0].start", 1.0}}}});
  const Scenario sc = parse_resolved(c, resolve_run(c, 0));
  RunSummary summary;
  summary.adversaries = {4, 5};
  const auto s = [](double t) { return events::from_seconds(t); };
  summary.detections = {
      {s(0.5), 0.4, 3, 4}, {s(3.0), 2.9, 0, 4}, {s(3.5), 3.4, 1, 2}, {s(4.0), 3.9, 1, 5}};
  summary.false_alarms = 1;
  summary.missed = {5};
  summary.adversary_links = 9;
  summary.adversary_links_each = {5, 4};
  summary.cooperative_links = 8;
  summary.cooperative_consensus_error = 0.25;
  summary.fingerprint = "ab";
  const RunMetrics m = run_metrics(summary, sc);
  EXPECT_EQ(m.detected_pairs, 2);
  EXPECT_EQ(m.early_detections, 1);  // agent 4 at 0.5 s, its attack starting at 1 s
  EXPECT_EQ(m.pre_attack_links, 5);  // agent 4's links; agent 5 attacks from t = 0
  EXPECT_EQ(m.true_pairs, 9);
  EXPECT_EQ(m.false_alarms, 1);
  EXPECT_EQ(m.missed, 1);
  EXPECT_FALSE(m.isolated_all);
  EXPECT_EQ(*m.first_detection_time, 3.0);
  EXPECT_DOUBLE_EQ(*m.mean_time_to_detection, ((3.0 - 1.0) + (4.0 - 0.0)) / 2);
  EXPECT_EQ(metrics_to_json(metrics_from_json(metrics_to_json(m))), metrics_to_json(m));
}

TEST(CampaignReport, CsvQuotesValuesAndLeavesFailedMetricsEmpty) {
  CampaignInfo info{"x", "c.json", "hash", "{}", 2, 2, 1, {"network.dos"}, {}, {}, {}, {}};
  RunRecord ok, failed;
  ok.values = {{"network.dos", {{"windows", {{1, 2}}}}}};
  ok.metrics = RunMetrics{{4},
                          3,
                          0,
                          4,
                          2,
                          0,
                          5,
                          0,
                          true,
                          1.5,
                          2.0,
                          0.1,
                          "ff",
                          std::nullopt,
                          true,  // detects: its rates apply
                          std::nullopt,
                          std::nullopt,
                          std::nullopt,
                          "",
                          "",
                          "",  // no initial_set: the reach_* metrics are empty
                          std::nullopt,
                          std::nullopt,
                          std::nullopt,
                          std::nullopt,
                          std::nullopt};
  ok.wall_time_s = 0.5;
  failed.run = failed.point = 1;
  failed.seed = 18446744073709551615ull;
  failed.values = {{"network.dos", "a \"b\""}};
  failed.error = "boom, with comma";
  const std::string csv = results_csv(info, {ok, failed});
  std::istringstream lines(csv);
  std::string header, row0, row1;
  std::getline(lines, header);
  std::getline(lines, row0);
  std::getline(lines, row1);
  EXPECT_EQ(header.substr(0, 38), "run,point,repetition,seed,network.dos,");
  EXPECT_EQ(row0, R"(0,0,0,0,"{""windows"":[[1,2]]}",4,3,0,4,2,0,5,0,1,1.5,2,0.1,1,,,,ff,,,,0.5)");
  EXPECT_EQ(
      row1,
      R"(1,1,0,18446744073709551615,"""a \""b\""""",,,,,,,,,,,,,,,,,,,,"boom, with comma",0)");
  const auto summary = campaign_summary(info, {ok, failed});
  ASSERT_EQ(summary["points"].size(), 2u);
  EXPECT_EQ(summary["points"][0]["metrics"]["detection_rate"]["mean"], 0.75);
  EXPECT_EQ(summary["points"][0]["metrics"]["detection_rate"]["interval"], "wilson");
  EXPECT_EQ(summary["points"][0]["metrics"]["false_alarm_rate"]["trials"], 10.0);
  // Early detections count as false alarms over every link direction that could raise one:
  // the 2 x 5 cooperative directions and the 2 links of adversaries that start late.
  EXPECT_EQ(summary["points"][0]["metrics"]["false_alarm_rate_with_early"]["trials"], 12.0);
  const auto& alarms = summary["points"][0]["metrics"]["false_alarms"];
  EXPECT_EQ(alarms["interval"], "poisson");
  EXPECT_EQ(alarms["ci95"][0], 0.0);
  EXPECT_EQ(summary["points"][1]["failures"], 1);
  EXPECT_TRUE(summary["points"][1]["metrics"]["detection_rate"]["mean"].is_null());
}

TEST(ResultsStore, KeepsRowsRefusesOtherCampaignsAndSecondWriters) {
  const auto dir = test_support::scratch("store");
  CampaignInfo info{"x", "c.json", std::string(64, 'a'), "{}", 4, 2, 2, {"p"}, {}, {}, {}, {}};
  RunRecord r;
  r.run = 2;
  r.point = 1;
  r.seed = 12345678901234567890ull;
  r.values = {{"p", 0.5}};
  r.scenario = R"({"name":"s"})";
  r.summary = "{}";
  r.metrics = RunMetrics{};
  {
    auto store = ResultsStore::open_for_writing(dir, info, false);
    store.insert({r});
    EXPECT_THROW(ResultsStore::open_for_writing(dir, info, true), core::InputError);  // locked
    EXPECT_EQ(store.missing_runs(), (std::vector<std::size_t>{0, 1, 3}));
  }
  EXPECT_THROW(ResultsStore::open_for_writing(dir, info, false), core::InputError);
  CampaignInfo other = info;
  other.sha256 = std::string(64, 'b');
  EXPECT_THROW(ResultsStore::open_for_writing(dir, other, true), core::InputError);
  auto store = ResultsStore::open_for_writing(dir, info, true);
  EXPECT_THROW(store.insert({r}), std::runtime_error);  // a run is stored once
  EXPECT_EQ(store.stored_runs(), 1u);
  const auto rows = store.records();
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_EQ(rows[0].seed, r.seed);
  EXPECT_EQ(rows[0].values, r.values);
  EXPECT_EQ(*store.scenario(2), r.scenario);
  EXPECT_FALSE(store.scenario(0).has_value());
  EXPECT_EQ(ResultsStore::open_for_reading(dir).info().name, "x");
}

TEST(ResultsStore, MetricsAreTypedColumnsThatReadBackAndEarlierFormatsAreRefused) {
  const auto dir = test_support::scratch("typed-store");
  CampaignInfo info{"x", "c.json", std::string(64, 'a'),  "{}", 2,  1,
                    2,   {},       {"prop:graph_bounds"}, {},   {}, {}};
  RunRecord ok, failed;
  ok.metrics = RunMetrics{{4, 7},
                          3,
                          1,
                          6,
                          2,
                          1,
                          9,
                          1,
                          false,
                          1.25,
                          std::nullopt,
                          0.5,
                          "ff",
                          {},
                          false,
                          std::nullopt,
                          std::nullopt,
                          std::nullopt,
                          "",
                          "",
                          "",  // no initial_set: the reach_* metrics are empty
                          std::nullopt,
                          std::nullopt,
                          std::nullopt,
                          std::nullopt,
                          std::nullopt};
  ok.metrics->checks =
      std::vector<CheckOutcome>{{"prop:graph_bounds", CheckStatus::consistency, "", {}}};
  failed.run = 1;
  failed.error = "boom";
  {
    auto store = ResultsStore::open_for_writing(dir, info, false);
    store.insert({ok, failed});
    const auto rows = store.records();
    ASSERT_EQ(rows.size(), 2u);
    EXPECT_EQ(metrics_to_json(*rows[0].metrics), metrics_to_json(*ok.metrics));
    EXPECT_FALSE(rows[1].metrics.has_value());
    EXPECT_EQ(store.failed_runs(), 1u);
  }
  sqlite::Database db((dir / "results.sqlite").string(), false);
  {
    sqlite::Statement s(
        db,
        "SELECT typeof(detected_pairs), typeof(first_detection_time), "
        "typeof(mean_time_to_detection), typeof(adversaries) FROM runs WHERE run = 0");
    ASSERT_TRUE(s.step());
    EXPECT_EQ(s.text(0), "integer");
    EXPECT_EQ(s.text(1), "real");
    EXPECT_EQ(s.text(2), "null");
    EXPECT_EQ(s.text(3), "text");
  }
  db.exec("UPDATE meta SET value = 'rescue-campaign-results 2' WHERE key = 'format'");
  try {
    ResultsStore::open_for_reading(dir);
    ADD_FAILURE() << "read a format-2 store";
  } catch (const core::InputError& e) {
    EXPECT_EQ(e.where(), "meta.format");
    EXPECT_NE(std::string(e.what()).find("written by an earlier rescue-sim"), std::string::npos)
        << e.what();
  }
}

namespace {

std::string file_text(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

// results.csv without its last column (wall_time_s), which alone may differ.
std::string rows_without_wall_time(const std::filesystem::path& csv) {
  std::istringstream in(file_text(csv));
  std::string line, out;
  while (std::getline(in, line)) out += line.substr(0, line.rfind(',')) + "\n";
  return out;
}

}  // namespace

// A campaign reads each file its scenarios name once, before the first run, and every run
// parses those bytes (issue 28: a graph file edited during a campaign gave some runs the
// old graph and some the new, and the store kept the old hash). Here the graph file and
// the samples CSV are rewritten as the campaign starts: every row equals those of the
// campaign on the untouched files, and the store keeps the hash of the bytes all used.
TEST(CampaignInputs, FilesEditedWhileACampaignRunsChangeNoRun) {
  const auto dir = test_support::scratch("campaign_pinned_inputs");
  for (const char* f : {"g4.json", "attack.csv"})
    std::filesystem::copy_file(test_support::source_dir() + "/fuzz/data/" + f, dir / f);
  ordered_json sc = ordered_json::parse(
      file_text(test_support::source_dir() + "/fuzz/seeds/scenario/files_and_generators.json"));
  sc["network"]["modes"] = {{{"file", "g4.json"}}, {{"generate", {{"kind", "complete"}}}}};
  sc["network"]["schedule"]["switches"] = {{{"time", 0.0}, {"mode", 0}},
                                           {{"time", 1.0}, {"mode", 1}}};
  std::ofstream(dir / "scenario.json") << sc.dump();
  std::ofstream(dir / "campaign.json") << ordered_json{
      {"name", "pinned"},
      {"scenario", "scenario.json"},
      {"repetitions", 24},
      {"seed", 5}}.dump();
  const std::string graph = file_text(dir / "g4.json"), samples = file_text(dir / "attack.csv");
  const auto edit = [&] {
    std::ofstream(dir / "g4.json") << R"({"nodes": 4, "edges": [[0, 1], [1, 2], [2, 3]]})";
    std::ofstream(dir / "attack.csv") << "time,value\n0,0\n0.5,3\n";
  };
  const auto run = [&](const char* out, std::function<void()> on_start) {
    CampaignRunOptions options;
    options.campaign_file = (dir / "campaign.json").string();
    options.out_dir = dir / out;
    options.jobs = 1;
    options.progress = false;
    options.on_progress = [&, on_start, started = false](std::size_t, std::size_t,
                                                         std::size_t) mutable {
      if (!started && on_start) on_start();
      started = true;
    };
    const auto report = run_campaign(options);
    EXPECT_EQ(report.ran, 24u);
    EXPECT_EQ(report.failed, 0u);
    return rows_without_wall_time(dir / out / "results.csv");
  };
  const std::string untouched = run("untouched", nullptr);
  const std::string edited_meanwhile = run("edited_meanwhile", edit);
  EXPECT_EQ(edited_meanwhile, untouched) << "a run parsed a file edited after the campaign began";
  const auto inputs = ResultsStore::open_for_reading(dir / "edited_meanwhile").info().inputs;
  std::map<std::string, std::string> hashes;
  for (const auto& f : inputs) hashes[std::filesystem::path(f.path).filename().string()] = f.sha256;
  EXPECT_EQ(hashes, (std::map<std::string, std::string>{{"g4.json", sha256_hex(graph)},
                                                        {"attack.csv", sha256_hex(samples)}}));
  // The edit matters: the same campaign started on the edited files gives other rows.
  EXPECT_NE(run("edited_before", nullptr), untouched);
}

TEST(RunPool, RunsEveryRunOnceOnSeveralThreads) {
  std::vector<std::size_t> runs(50);
  for (std::size_t k = 0; k < runs.size(); ++k) runs[k] = 3 * k;
  RunPool pool(runs, 3, [](std::size_t run) {
    RunRecord r;
    r.run = run;
    return r;
  });
  std::vector<RunRecord> got;
  while (pool.collect(got, std::chrono::milliseconds(50))) {
  }
  std::vector<std::size_t> ids;
  for (const auto& r : got) ids.push_back(r.run);
  std::sort(ids.begin(), ids.end());
  EXPECT_EQ(ids, runs);
}

TEST(RunRecord, SerializesLosslessly) {
  RunRecord r;
  r.run = 7;
  r.point = 2;
  r.repetition = 1;
  r.seed = 18446744073709551615ull;
  r.values = {{"a.b", {{"c", 1}}}};
  r.metrics = RunMetrics{{1, 2},
                         1,
                         6,
                         2,
                         7,
                         3,
                         4,
                         5,
                         false,
                         std::nullopt,
                         0.1,
                         1.0 / 3,
                         "f",
                         std::nullopt,
                         false,
                         std::nullopt,
                         std::nullopt,
                         std::nullopt,
                         "",
                         "",
                         "",
                         std::nullopt,
                         std::nullopt,
                         std::nullopt,
                         std::nullopt,
                         std::nullopt};
  r.error = "";
  r.wall_time_s = 0.125;
  r.scenario = "{\"x\":1}";
  r.summary = "{}";
  r.trace = "line\n";
  EXPECT_EQ(serialize(deserialize(serialize(r))), serialize(r));
  EXPECT_EQ(deserialize(serialize(r)).metrics->mean_time_to_detection, 0.1);
}
