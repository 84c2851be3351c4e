// Paired campaigns (docs/campaign.md, "Paired comparisons"): with "common_random_numbers"
// the listed sweep axes do not enter a run's seed, so every defence of the comparison meets
// the same generated graphs, DoS draws, initial positions and adversaries in each
// replicate; results.csv says which runs pair up, and summary.json holds the paired
// differences, checked here against differences recomputed from results.csv.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <set>

#include "campaign_checks_support.hpp"
#include "support.hpp"

using namespace rescue::test_support;
using namespace rescue::test_support::checks_support;
using nlohmann::json;
using nlohmann::ordered_json;
namespace fs = std::filesystem;

namespace {

// experiments/compare/defences.json cut to 4 replicates of RESCUE against no defence (read
// unordered: the sweep's axes come out as detector, then placement.F).
ordered_json paired_campaign(bool paired) {
  ordered_json c = read_json(source_dir() + "/experiments/compare/defences.json");
  c["scenario"] = source_dir() + "/experiments/compare/team.json";
  c["repetitions"] = 4;
  c["sweep"]["detector"] = {c["sweep"]["detector"][0], c["sweep"]["detector"][3]};
  if (!paired) c.erase("common_random_numbers");
  return c;
}

std::vector<std::vector<std::string>> run_campaign(const ordered_json& campaign,
                                                   const std::string& name, json* summary,
                                                   fs::path* out = nullptr) {
  const fs::path dir = scratch("campaign_paired_" + name);
  const fs::path file = dir / "campaign.json";
  std::ofstream(file) << campaign.dump(1);
  const auto r = run_rescue("campaign run " + file.string() + " --out " + (dir / "out").string() +
                            " --jobs 2 --quiet");
  EXPECT_EQ(r.status, 0) << r.err;
  *summary = read_json((dir / "out" / "summary.json").string());
  if (out) *out = dir / "out";
  return csv_rows(dir / "out" / "results.csv");
}

}  // namespace

TEST(PairedCampaign, EveryDefenceMeetsTheSameDrawsInEachReplicate) {
  json summary;
  const auto rows = run_campaign(paired_campaign(true), "paired", &summary);
  ASSERT_EQ(rows.size(), 1u + 2 * 2 * 4);  // placement.F x detector x replicates
  std::map<std::string, std::vector<std::size_t>> pairs;
  for (std::size_t run = 0; run + 1 < rows.size(); ++run)
    pairs[column(rows, run, "pair_key")].push_back(run);
  ASSERT_EQ(pairs.size(), 8u);
  std::set<std::string> graphs;
  for (const auto& [key, runs] : pairs) {
    SCOPED_TRACE("pair_key " + key);
    ASSERT_EQ(runs.size(), 2u);
    const std::size_t a = runs[0], b = runs[1];
    for (const char* same : {"seed", "replicate", "placement.F", "adversaries", "graph_fingerprint",
                             "dos_fingerprint", "true_pairs"})
      EXPECT_EQ(column(rows, a, same), column(rows, b, same)) << same;
    EXPECT_NE(column(rows, a, "detector"), column(rows, b, "detector"));
    // The placement's F is the number of adversaries.
    const std::string adversaries = column(rows, a, "adversaries");
    EXPECT_EQ(std::count(adversaries.begin(), adversaries.end(), ' ') + 1,
              std::stoi(column(rows, a, "placement.F")));
    graphs.insert(column(rows, a, "graph_fingerprint"));
  }
  EXPECT_EQ(graphs.size(), 8u) << "each replicate draws its own graphs";
}

TEST(PairedCampaign, WithoutTheKeyEachDefenceMeetsItsOwnDraws) {
  json summary;
  const auto rows = run_campaign(paired_campaign(false), "unpaired", &summary);
  EXPECT_EQ(std::count(rows[0].begin(), rows[0].end(), "pair_key"), 0);
  EXPECT_EQ(std::count(rows[0].begin(), rows[0].end(), "replicate"), 0);
  EXPECT_FALSE(summary.contains("paired"));
  // The sweep is detector (slowest) x placement.F x 4 replicates: run r and r + 8 differ
  // only in the defence, and here in their seeds and graphs too.
  ASSERT_EQ(rows.size(), 17u);
  for (std::size_t run = 0; run < 8; ++run) {
    ASSERT_EQ(column(rows, run, "placement.F"), column(rows, run + 8, "placement.F"));
    EXPECT_NE(column(rows, run, "seed"), column(rows, run + 8, "seed"));
    EXPECT_NE(column(rows, run, "graph_fingerprint"), column(rows, run + 8, "graph_fingerprint"));
  }
}

TEST(PairedCampaign, TheSummaryHoldsThePairedDifferencesOfResultsCsv) {
  json summary;
  const auto rows = run_campaign(paired_campaign(true), "differences", &summary);
  ASSERT_TRUE(summary.contains("paired"));
  const json& paired = summary["paired"];
  EXPECT_EQ(paired["axes"], json::array({"detector"}));
  EXPECT_EQ(paired["reference"]["detector"]["kind"], "two_hop");
  ASSERT_EQ(paired["comparisons"].size(), 2u);  // no defence against RESCUE, at F = 1 and 2
  for (const json& c : paired["comparisons"]) {
    const std::string F = c["cell"]["placement.F"].dump();
    EXPECT_EQ(c["values"]["detector"]["kind"], "none");
    EXPECT_EQ(c["pairs"], 4);
    // Recomputed from results.csv: the mean over replicates of none - RESCUE.
    for (const char* metric : {"cooperative_consensus_error", "detected_pairs", "missed"}) {
      SCOPED_TRACE(std::string(metric) + " at F = " + F);
      std::map<std::string, std::map<std::string, double>> by_pair;  // pair_key -> kind -> value
      for (std::size_t run = 0; run + 1 < rows.size(); ++run) {
        if (column(rows, run, "placement.F") != F) continue;
        const std::string kind =
            column(rows, run, "detector").find("two_hop") != std::string::npos ? "ref" : "none";
        by_pair[column(rows, run, "pair_key")][kind] = std::stod(column(rows, run, metric));
      }
      double sum = 0;
      for (const auto& [key, v] : by_pair) sum += v.at("none") - v.at("ref");
      const json& d = c["differences"][metric];
      EXPECT_EQ(d["n"], 4);
      EXPECT_NEAR(d["mean"].get<double>(), sum / 4, 1e-12 * (1 + std::abs(sum)));
      EXPECT_LE(d["ci95"][0].get<double>(), d["mean"].get<double>());
      EXPECT_GE(d["ci95"][1].get<double>(), d["mean"].get<double>());
    }
    // No defence detects nothing: its detection rate does not apply, so no pair has one.
    EXPECT_EQ(c["differences"]["detection_rate"]["n"], 0);
  }
  // Nor does the per-point rate: null and marked, where RESCUE's is a number.
  for (const json& p : summary["points"]) {
    const json& rate = p["metrics"]["detection_rate"];
    if (p["values"]["detector"]["kind"] == "none") {
      EXPECT_TRUE(rate["mean"].is_null()) << rate;
      EXPECT_EQ(rate["applicable"], false);
    } else {
      EXPECT_TRUE(rate["mean"].is_number()) << rate;
      EXPECT_FALSE(rate.contains("applicable"));
    }
  }
}

// The per-run rates of results.csv follow their definitions (docs/campaign.md), and are
// empty for a defence that tests for nothing.
TEST(PairedCampaign, PerRunRatesFollowTheirDefinitionsAndApplyOnlyToDetectors) {
  json summary;
  const auto rows = run_campaign(paired_campaign(true), "rates", &summary);
  for (std::size_t run = 0; run + 1 < rows.size(); ++run) {
    SCOPED_TRACE("run " + std::to_string(run));
    const auto number = [&](const char* name) { return std::stod(column(rows, run, name)); };
    if (column(rows, run, "detector").find("two_hop") == std::string::npos) {
      EXPECT_EQ(column(rows, run, "detects"), "0");
      for (const char* empty :
           {"detection_rate", "false_alarm_rate_with_early", "isolation_correct"})
        EXPECT_EQ(column(rows, run, empty), "") << empty;
      continue;
    }
    EXPECT_EQ(column(rows, run, "detects"), "1");
    EXPECT_DOUBLE_EQ(number("detection_rate"), number("detected_pairs") / number("true_pairs"));
    EXPECT_DOUBLE_EQ(number("false_alarm_rate_with_early"),
                     (number("false_alarms") + number("early_detections")) /
                         (2 * number("cooperative_links") + number("pre_attack_links")));
    EXPECT_EQ(number("isolation_correct"),
              number("missed") == 0 && number("false_alarms") == 0 ? 1.0 : 0.0);
  }
}

// `rescue campaign plot` over the swept defences draws the comparison (tools/plot), with
// names from --labels; labels that are no JSON object are one line and exit 2.
TEST(PairedCampaign, TheComparisonFigureIsDrawnAndBadLabelsRefused) {
  if (std::system("/usr/bin/python3 -c 'import matplotlib' >/dev/null 2>&1") != 0)
    GTEST_SKIP() << "no matplotlib for /usr/bin/python3";
  json summary;
  fs::path out;
  (void)run_campaign(paired_campaign(true), "plot", &summary, &out);
  const std::string labels = source_dir() + "/experiments/compare/labels.json";
  const auto r =
      run_rescue("campaign plot " + out.string() +
                 " --x detector --y detection_rate,cooperative_consensus_error --labels " + labels +
                 " -o " + (out / "cmp").string());
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_GT(fs::file_size(out / "cmp.png"), 1000u);
  const auto bad = run_rescue("campaign plot " + out.string() +
                              " --x detector --y detection_rate --labels '[1]'");
  EXPECT_EQ(bad.status, 2);
  EXPECT_EQ(std::count(bad.err.begin(), bad.err.end(), '\n'), 1) << bad.err;
  EXPECT_NE(bad.err.find("expected a JSON object"), std::string::npos) << bad.err;
}
