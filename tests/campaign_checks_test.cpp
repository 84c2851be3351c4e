// Theorem checks as campaign metrics (campaign key "checks"), in the library: the key's
// values and errors, the label list against run_checks, outcomes, records and the store
// with checks (and without: older stores), the check:LABEL columns of results.csv and the
// holds rates of summary.json. End to end: campaign_checks_e2e_test.cpp.
#include <gtest/gtest.h>

#include "campaign_checks_support.hpp"
#include "core/input_error.hpp"
#include "experiments/campaign/campaign.hpp"
#include "experiments/campaign/checks.hpp"
#include "experiments/campaign/report.hpp"
#include "experiments/campaign/results_store.hpp"
#include "experiments/campaign/stats.hpp"

using namespace rescue;
using namespace rescue::experiments;
using namespace rescue::test_support;
using namespace rescue::test_support::checks_support;
using nlohmann::ordered_json;

namespace {

std::string load_error(const ordered_json& checks) {
  const auto file = write(scratch("checks_bad"), generated_campaign(checks, 1));
  try {
    load_campaign(file.string());
  } catch (const core::InputError& e) {
    return e.what();
  }
  return "";
}

const std::vector<std::string> kGraphChecks = {"prop:graph_bounds",
                                               "thm:robustness-to-disconection",
                                               "lemma:net_level_obs", "prop:observability_local"};

}  // namespace

TEST(CampaignChecksKey, FalseTrueAndObjectMapToCheckOptions) {
  const auto dir = scratch("checks_key");
  EXPECT_FALSE(load_campaign(write(dir, generated_campaign(nullptr, 1)).string()).checks);
  EXPECT_FALSE(load_campaign(write(dir, generated_campaign(false, 1)).string()).checks);
  const auto on = load_campaign(write(dir, generated_campaign(true, 1)).string()).checks;
  ASSERT_TRUE(on);
  EXPECT_FALSE(on->dynamics);
  EXPECT_FALSE(on->window);
  const auto full = load_campaign(write(dir, generated_campaign({{"dynamics", true},
                                                                 {"window", 2.5},
                                                                 {"delta", 0.25},
                                                                 {"F", 3},
                                                                 {"time_limit", 7}},
                                                                1))
                                      .string())
                        .checks;
  ASSERT_TRUE(full);
  EXPECT_TRUE(full->dynamics);
  EXPECT_EQ(full->window, 2.5);
  EXPECT_EQ(full->delta, 0.25);
  EXPECT_EQ(full->F, 3);
  EXPECT_EQ(full->time_limit, 7.0);
}

TEST(CampaignChecksKey, BadValuesNameTheFileAndTheJsonPath) {
  const std::vector<std::pair<ordered_json, std::string>> cases = {
      {"yes", "checks: expected true (the graph checks), false"},
      {1, "checks: expected true"},
      {{{"dynamic", true}}, "checks.dynamic: unknown key \"dynamic\""},
      {{{"dynamics", "yes"}}, "checks.dynamics: expected true or false"},
      {{{"window", -1}}, "checks.window"},
      {{{"window", 0}}, "checks.window"},
      {{{"delta", 1.5}}, "checks.delta"},
      {{{"delta", 0}}, "checks.delta"},
      {{{"F", -1}}, "checks.F"},
      {{{"F", 1.5}}, "checks.F"},
      {{{"time_limit", 0}}, "checks.time_limit"}};
  for (const auto& [value, want] : cases) {
    const std::string e = load_error(value);
    EXPECT_NE(e.find("campaign.json: " + want), std::string::npos) << value << ": " << e;
  }
}

TEST(CampaignChecksKey, WindowLongerThanAHorizonFailsBeforeAnyRun) {
  const auto dir = scratch("checks_window");
  const auto file = write(dir, generated_campaign({{"window", 7.0}}, 2));  // horizon 6
  const Command r =
      run_rescue("campaign run " + file.string() + " --out " + (dir / "out").string() + " --quiet");
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find(file.string() + ": checks.window: expected a window no longer than the "
                                       "horizon of every run; run 0"),
            std::string::npos)
      << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "out" / "results.sqlite"));
}

TEST(CampaignChecks, LabelsAreTheOnesRunChecksReportsInOrder) {
  const Scenario sc = load_scenario(paper("example1.json"));
  for (bool dynamics : {false, true}) {
    CheckOptions o;
    o.dynamics = dynamics;
    std::vector<std::string> reported;
    for (const auto& c : run_checks(sc, o).checks) reported.push_back(c.label);
    EXPECT_EQ(check_labels(dynamics), reported) << dynamics;
  }
  EXPECT_EQ(check_labels(false), kGraphChecks);
}

TEST(CampaignChecks, OutcomesKeepStatusesAndKeyNumbers) {
  const Scenario sc = load_scenario(paper("example1.json"));
  CheckOptions o;
  o.dynamics = false;
  const auto report = run_checks(sc, o);
  const auto outcomes = campaign_checks(resolve(sc), o);
  ASSERT_EQ(outcomes.size(), report.checks.size());
  for (std::size_t k = 0; k < outcomes.size(); ++k) {
    EXPECT_EQ(outcomes[k].label, report.checks[k].label);
    EXPECT_EQ(outcomes[k].status, report.checks[k].status);
  }
  const auto& pe = report.checks[0].numbers["graphs"][0];  // the PE graph
  EXPECT_EQ(outcomes[0].numbers["pe_kappa"], pe["vertex_connectivity"]);
  EXPECT_EQ(outcomes[0].numbers["pe_lambda2"], pe["lambda2"]);
  EXPECT_EQ(outcomes[0].numbers["pe_r_lower"], pe["robustness"]["lower"]);
  EXPECT_EQ(outcomes[1].numbers["mu"], report.checks[1].numbers["mu"]);
  EXPECT_EQ(outcomes[1].numbers["mu_bar"], report.checks[1].numbers["mu_bar"]);
  EXPECT_FALSE(outcomes[1].numbers.contains("adversaries"));  // lists stay out
  // An error of the checks is the run's error, named as such.
  o.window = 1e5;
  try {
    campaign_checks(resolve(sc), o);
    ADD_FAILURE() << "expected an error";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()).rfind("theorem checks: ", 0), 0u) << e.what();
  }
}

namespace {

RunMetrics metrics_with(std::optional<std::vector<CheckOutcome>> checks) {
  RunMetrics m;
  m.adversaries = {1};
  m.fingerprint = "ab";
  m.checks = std::move(checks);
  return m;
}

const std::vector<CheckOutcome> kOutcomes = {
    {"a", CheckStatus::holds, "", {{"pe_r", 2}, {"pe_lambda2", 1.5}}},
    {"b", CheckStatus::not_applicable, "no adversaries", ordered_json::object()},
    {"c", CheckStatus::violated, "failed: x", {{"mu", 0.25}}}};

void expect_outcomes(const std::optional<std::vector<CheckOutcome>>& got) {
  ASSERT_TRUE(got);
  ASSERT_EQ(got->size(), kOutcomes.size());
  for (std::size_t k = 0; k < kOutcomes.size(); ++k) {
    EXPECT_EQ((*got)[k].label, kOutcomes[k].label);
    EXPECT_EQ((*got)[k].status, kOutcomes[k].status);
    EXPECT_EQ((*got)[k].reason, kOutcomes[k].reason);
    EXPECT_EQ((*got)[k].numbers, kOutcomes[k].numbers);
  }
}

}  // namespace

TEST(CampaignChecksRecords, RoundTripThroughJsonAndMpiAndOldRecordsHaveNone) {
  const RunMetrics m = metrics_with(kOutcomes);
  const ordered_json j = metrics_to_json(m);
  expect_outcomes(metrics_from_json(ordered_json::parse(j.dump())).checks);
  RunRecord r;
  r.metrics = m;
  expect_outcomes(deserialize(serialize(r)).metrics->checks);
  // Metrics written without checks (and by builds before them) have no "checks" key.
  const ordered_json plain = metrics_to_json(metrics_with(std::nullopt));
  EXPECT_FALSE(plain.contains("checks"));
  EXPECT_FALSE(metrics_from_json(plain).checks);
  ordered_json bad = j;
  bad["checks"][0]["status"] = "maybe";
  EXPECT_THROW(metrics_from_json(bad), std::invalid_argument);
}

TEST(CampaignChecksStore, KeepsLabelsAndOutcomesAndReadsStoresWithoutThem) {
  CampaignInfo info{"x", "c.json", std::string(64, 'a'), "{}", 2,  1,
                    2,   {},       {"a", "b", "c"},      {},   {}, {}};
  RunRecord r;
  r.scenario = "{}";
  r.summary = "{}";
  r.metrics = metrics_with(kOutcomes);
  const auto dir = scratch("checks_store");
  ResultsStore::open_for_writing(dir, info, false).insert({r});
  const auto store = ResultsStore::open_for_reading(dir);
  EXPECT_EQ(store.info().checks, info.checks);
  expect_outcomes(store.records().at(0).metrics->checks);

  info.checks.clear();  // a campaign without checks: the store of before
  r.metrics = metrics_with(std::nullopt);
  const auto old_dir = scratch("checks_store_old");
  ResultsStore::open_for_writing(old_dir, info, false).insert({r});
  const auto old = ResultsStore::open_for_reading(old_dir);
  EXPECT_TRUE(old.info().checks.empty());
  EXPECT_FALSE(old.records().at(0).metrics->checks);
}

TEST(CampaignChecksReport, ColumnsBeforeTheErrorAndHoldsRatesPerPoint) {
  const CampaignInfo info{"x", "c.json", "h", "{}", 5, 1, 5, {}, {"a", "b"}, {}, {}, {}};
  const auto with = [](CheckStatus a, CheckStatus b) {
    return metrics_with(std::vector<CheckOutcome>{{"a", a, "", {}}, {"b", b, "", {}}});
  };
  using S = CheckStatus;
  std::vector<RunRecord> records(5);
  records[0].metrics = with(S::holds, S::not_applicable);
  records[1].metrics = with(S::holds, S::holds);
  records[2].metrics = with(S::violated, S::not_applicable);
  records[3].metrics = metrics_with(std::nullopt);  // recorded no checks: empty, not counted
  records[4].error = "boom";                        // failed
  for (std::size_t k = 0; k < records.size(); ++k) {
    records[k].run = k;
    records[k].repetition = static_cast<int>(k);
  }
  const std::string csv = results_csv(info, records);
  std::istringstream lines(csv);
  std::vector<std::string> row(6);
  for (auto& line : row) std::getline(lines, line);
  EXPECT_EQ(row[0],
            "run,point,repetition,seed,adversaries,detected_pairs,early_detections,true_pairs,"
            "pre_attack_links,false_alarms,"
            "cooperative_links,missed,isolated_all,first_detection_time,mean_time_to_detection,"
            "cooperative_consensus_error,detects,detection_rate,false_alarm_rate_with_early,"
            "isolation_correct,fingerprint,graph_fingerprint,dos_fingerprint,check:a,check:b,error,"
            "wall_time_s");
  EXPECT_EQ(row[1], "0,0,0,0,1,0,0,0,0,0,0,0,0,,,0,0,,,,ab,,,holds,not_applicable,,0");
  EXPECT_EQ(row[3], "2,0,2,0,1,0,0,0,0,0,0,0,0,,,0,0,,,,ab,,,violated,not_applicable,,0");
  EXPECT_EQ(row[4], "3,0,3,0,1,0,0,0,0,0,0,0,0,,,0,0,,,,ab,,,,,,0");
  EXPECT_EQ(row[5], "4,0,4,0,,,,,,,,,,,,,,,,,,,,,,boom,0");

  const auto m = campaign_summary(info, records)["points"][0]["metrics"];
  const auto& a = m["check:a"];
  EXPECT_EQ(a["interval"], "wilson");
  EXPECT_EQ(a["holds"], 2.0);
  EXPECT_EQ(a["violated"], 1.0);
  EXPECT_EQ(a["not_applicable"], 0.0);
  EXPECT_EQ(a["trials"], 3.0);
  EXPECT_DOUBLE_EQ(a["mean"].get<double>(), 2.0 / 3);
  const Interval ci = wilson95(2, 3);
  EXPECT_EQ(a["ci95"], ordered_json({ci.lo, ci.hi}));
  const auto& b = m["check:b"];
  EXPECT_EQ(b["holds"], 1.0);
  EXPECT_EQ(b["not_applicable"], 2.0);
  EXPECT_EQ(b["trials"], 1.0);
  EXPECT_EQ(b["mean"], 1.0);
}

TEST(CampaignChecksReport, NoCheckColumnsOrRatesWithoutChecks) {
  const CampaignInfo info{"x", "c.json", "h", "{}", 1, 1, 1, {}, {}, {}, {}, {}};
  std::vector<RunRecord> records(1);
  records[0].metrics = metrics_with(kOutcomes);  // even if a record held some
  const std::string csv = results_csv(info, records);
  EXPECT_EQ(csv.substr(0, csv.find('\n')),
            "run,point,repetition,seed,adversaries,detected_pairs,early_detections,true_pairs,"
            "pre_attack_links,false_alarms,"
            "cooperative_links,missed,isolated_all,first_detection_time,mean_time_to_detection,"
            "cooperative_consensus_error,detects,detection_rate,false_alarm_rate_with_early,"
            "isolation_correct,fingerprint,graph_fingerprint,dos_fingerprint,error,wall_time_s");
  const auto summary = campaign_summary(info, records);
  for (const auto& [name, value] : summary["points"][0]["metrics"].items())
    EXPECT_EQ(name.find("check:"), std::string::npos) << name;
  EXPECT_EQ(summary["intervals"]["wilson"].get<std::string>().find("check:"), std::string::npos);
}
