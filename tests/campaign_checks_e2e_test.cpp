// `rescue campaign run` with theorem checks, end to end: a campaign whose two modes are
// generated from each run's seed and whose adversaries are placed at random, run with
// "checks": true. Every run's check:LABEL columns must equal what run_checks says when
// called directly on the scenario `rescue campaign show` prints for that run; the graph
// theorems must hold; --jobs 2 gives the rows of --jobs 1; summary.json counts what
// results.csv lists; without the key there is no check column.
#include <gtest/gtest.h>

#include <map>
#include <set>

#include "campaign_checks_support.hpp"
#include "experiments/campaign/results_store.hpp"
#include "experiments/checks/checks.hpp"

using namespace rescue;
using namespace rescue::experiments;
using namespace rescue::test_support;
using namespace rescue::test_support::checks_support;
using nlohmann::json;
using nlohmann::ordered_json;

namespace {

const char* kDosPath = "network.dos.bernoulli.p";

ordered_json swept(ordered_json campaign) {
  campaign["sweep"] = {{kDosPath, {0.1, 0.4}}};
  return campaign;
}

// The scenario `campaign show` prints for `run`, checked directly.
CheckReport direct_checks(const std::filesystem::path& out, std::size_t run,
                          const CheckOptions& options) {
  const auto shown = run_rescue("campaign show " + out.string() + " --run " + std::to_string(run));
  EXPECT_EQ(shown.status, 0) << shown.err;
  const auto file = out.parent_path() / ("shown-" + std::to_string(run) + ".json");
  std::ofstream(file) << shown.out;
  return run_checks(load_scenario(file.string()), options);
}

std::vector<std::string> check_columns(const std::vector<std::string>& header) {
  std::vector<std::string> out;
  for (const auto& h : header)
    if (h.rfind("check:", 0) == 0) out.push_back(h);
  return out;
}

// 2 sweep points x 3 repetitions with "checks": true, run once with --jobs 1.
class ChecksCampaign : public ::testing::Test {
 protected:
  static constexpr std::size_t kRuns = 6;
  static void SetUpTestSuite() {
    dir_ = new std::filesystem::path(scratch("checks_campaign"));
    write(*dir_, swept(generated_campaign(true, 3)));
    const auto r = run_rescue("campaign run " + campaign().string() + " --out " +
                              reference().string() + " --jobs 1 --quiet");
    ASSERT_EQ(r.status, 0) << r.err;
  }
  static void TearDownTestSuite() { delete dir_; }
  static std::filesystem::path campaign() { return *dir_ / "campaign.json"; }
  static std::filesystem::path reference() { return *dir_ / "jobs1"; }
  static const std::filesystem::path& dir() { return *dir_; }

 private:
  static std::filesystem::path* dir_;
};
std::filesystem::path* ChecksCampaign::dir_ = nullptr;

}  // namespace

TEST_F(ChecksCampaign, EveryRunsVerdictsAreRunChecksOnItsShownScenario) {
  const auto rows = csv_rows(reference() / "results.csv");
  ASSERT_EQ(rows.size(), kRuns + 1);
  EXPECT_EQ(
      check_columns(rows[0]),
      (std::vector<std::string>{"check:prop:graph_bounds", "check:thm:robustness-to-disconection",
                                "check:lemma:net_level_obs", "check:prop:observability_local"}));
  EXPECT_EQ(rows[0][rows[0].size() - 3], "check:prop:observability_local");  // then error, wall
  CheckOptions options;
  options.dynamics = false;
  std::set<double> mus;
  std::set<std::string> adversaries;
  for (std::size_t run = 0; run < kRuns; ++run) {
    ASSERT_EQ(column(rows, run, "error"), "") << run;
    EXPECT_EQ(column(rows, run, "check:prop:graph_bounds"), "consistency") << run;
    EXPECT_NE(column(rows, run, "check:thm:robustness-to-disconection"), "violated") << run;
    const CheckReport direct = direct_checks(reference(), run, options);
    ASSERT_EQ(direct.checks.size(), 4u);
    for (const auto& c : direct.checks)
      EXPECT_EQ(column(rows, run, "check:" + c.label), status_name(c.status))
          << "run " << run << " " << c.label << ": " << c.reason;
    mus.insert(direct.checks[1].numbers["mu"].get<double>());
    adversaries.insert(column(rows, run, "adversaries"));
  }
  EXPECT_GT(mus.size(), 1u) << "the runs should differ in their networks";
  EXPECT_GT(adversaries.size(), 1u) << "and in their adversaries";
}

TEST_F(ChecksCampaign, SummaryCountsTheVerdictsOfResultsCsv) {
  const auto rows = csv_rows(reference() / "results.csv");
  const json summary = read_json((reference() / "summary.json").string());
  ASSERT_EQ(summary["points"].size(), 2u);
  for (const auto& label : check_columns(rows[0])) {
    for (const auto& p : summary["points"]) {
      std::map<std::string, double> count;
      for (std::size_t run = 0; run < kRuns; ++run)
        if (std::to_string(run / 3) == p["point"].dump()) ++count[column(rows, run, label)];
      const auto& m = p["metrics"][label];
      EXPECT_EQ(m["interval"], "wilson") << label;
      EXPECT_EQ(m["holds"], count["holds"]) << label;
      EXPECT_EQ(m["consistency"], count["consistency"]) << label;
      EXPECT_EQ(m["violated"], count["violated"]) << label;
      EXPECT_EQ(m["not_applicable"], count["not_applicable"]) << label;
      EXPECT_EQ(m["trials"], count["holds"] + count["consistency"] + count["violated"]) << label;
    }
  }
  EXPECT_EQ(summary["points"][0]["metrics"]["check:prop:graph_bounds"]["mean"], 1.0);
}

TEST_F(ChecksCampaign, SameRowsAndSummaryWithTwoThreads) {
  const auto two = dir() / "jobs2";
  const auto r = run_rescue("campaign run " + campaign().string() + " --out " + two.string() +
                            " --jobs 2 --quiet");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(rows_without_wall_time(two / "results.csv"),
            rows_without_wall_time(reference() / "results.csv"));
  EXPECT_EQ(slurp(two / "summary.json"), slurp(reference() / "summary.json"));
}

TEST_F(ChecksCampaign, TwoMpiRanksGatherTheSameRowsAndStoredOutcomes) {
  const std::string mpirun = RESCUE_MPIEXEC;
  if (mpirun.empty()) GTEST_SKIP() << "built without MPI, or no mpirun on this machine";
  const auto ranks = dir() / "mpi2";
  const auto r = run_rescue(
      "campaign run " + campaign().string() + " --out " + ranks.string() + " --jobs 1 --quiet",
      "ASAN_OPTIONS=detect_leaks=0 " + mpirun + " -np 2 --oversubscribe --allow-run-as-root");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(rows_without_wall_time(ranks / "results.csv"),
            rows_without_wall_time(reference() / "results.csv"));
  // Rank 1's runs crossed as serialized records: their outcomes, reasons and numbers too.
  const auto gathered = ResultsStore::open_for_reading(ranks).records();
  const auto local = ResultsStore::open_for_reading(reference()).records();
  ASSERT_EQ(gathered.size(), local.size());
  for (std::size_t k = 0; k < local.size(); ++k) {
    ASSERT_TRUE(gathered[k].metrics && gathered[k].metrics->checks) << k;
    EXPECT_EQ(outcomes_to_json(*gathered[k].metrics->checks),
              outcomes_to_json(*local[k].metrics->checks))
        << k;
  }
}

TEST_F(ChecksCampaign, PlotsACheckHoldsRate) {
  if (std::system("/usr/bin/python3 -c 'import matplotlib' >/dev/null 2>&1") != 0)
    GTEST_SKIP() << "no matplotlib for /usr/bin/python3";
  const auto stem = dir() / "bounds";
  const auto r = run_rescue("campaign plot " + reference().string() + " --x " + kDosPath +
                            " --y check:prop:graph_bounds -o " + stem.string());
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_GT(std::filesystem::file_size(stem.string() + ".png"), 1000u);
}

TEST(CampaignChecksCli, WithoutTheKeyOrWithFalseThereIsNoCheckColumn) {
  const auto dir = scratch("checks_none");
  std::string rows[2];
  int k = 0;
  for (const ordered_json& checks : {ordered_json(nullptr), ordered_json(false)}) {
    const auto sub = dir / std::to_string(k);
    std::filesystem::create_directories(sub);
    const auto file = write(sub, generated_campaign(checks, 2));
    const auto r = run_rescue("campaign run " + file.string() + " --out " + (sub / "out").string() +
                              " --jobs 1 --quiet");
    ASSERT_EQ(r.status, 0) << r.err;
    const auto csv = csv_rows(sub / "out" / "results.csv");
    EXPECT_TRUE(check_columns(csv[0]).empty());
    // (the last metric column comes right before error and wall_time_s)
    EXPECT_EQ(csv[0][csv[0].size() - 3], "dos_fingerprint");
    const json summary = read_json((sub / "out" / "summary.json").string());
    for (const auto& [name, value] : summary["points"][0]["metrics"].items())
      EXPECT_EQ(name.rfind("check:", 0), std::string::npos) << name;
    rows[k++] = rows_without_wall_time(sub / "out" / "results.csv");
  }
  EXPECT_EQ(rows[0], rows[1]);
}

TEST(CampaignChecksCli, DynamicsAddsTheTwoDynamicChecksAsRunChecksDoes) {
  const auto dir = scratch("checks_dynamics");
  const auto file = write(dir, generated_campaign({{"dynamics", true}, {"window", 1.0}}, 2));
  const auto out = dir / "out";
  const auto r =
      run_rescue("campaign run " + file.string() + " --out " + out.string() + " --quiet");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto rows = csv_rows(out / "results.csv");
  std::vector<std::string> want;
  for (const auto& label : check_labels(true)) want.push_back("check:" + label);
  EXPECT_EQ(check_columns(rows[0]), want);
  CheckOptions options;
  options.window = 1.0;
  for (std::size_t run = 0; run < 2; ++run) {
    ASSERT_EQ(column(rows, run, "error"), "");
    for (const auto& c : direct_checks(out, run, options).checks)
      EXPECT_EQ(column(rows, run, "check:" + c.label), status_name(c.status)) << c.label;
  }
}

TEST(CampaignChecksCli, AnErrorOfTheChecksFailsItsRunOnly) {
  // Horizons of 6 s or 2 s drawn per run, a 4 s window: the checks of the short runs throw.
  // Seed 3 draws 6 s for repetition 0 (validated before any run) and 2 s for another.
  const auto dir = scratch("checks_throw");
  ordered_json c = generated_campaign({{"window", 4.0}}, 4);
  c["randomize"] = {{"horizon", {{"choice", {6.0, 2.0}}}}};
  const auto out = dir / "out";
  const auto r = run_rescue("campaign run " + write(dir, c).string() + " --out " + out.string() +
                            " --jobs 2 --quiet");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto rows = csv_rows(out / "results.csv");
  ASSERT_EQ(rows.size(), 5u);
  int failed = 0;
  for (std::size_t run = 0; run < 4; ++run) {
    const auto shown =
        run_rescue("campaign show " + out.string() + " --run " + std::to_string(run));
    ASSERT_EQ(shown.status, 0) << shown.err;
    if (json::parse(shown.out)["horizon"] == 2.0) {
      ++failed;
      EXPECT_EQ(column(rows, run, "error").rfind("theorem checks: ", 0), 0u)
          << column(rows, run, "error");
      EXPECT_NE(column(rows, run, "error").find("window"), std::string::npos);
      EXPECT_EQ(column(rows, run, "check:prop:graph_bounds"), "");
      EXPECT_EQ(column(rows, run, "fingerprint"), "");  // a failed run has no metrics
    } else {
      EXPECT_EQ(column(rows, run, "error"), "");
      EXPECT_EQ(column(rows, run, "check:prop:graph_bounds"), "consistency");
    }
  }
  EXPECT_GE(failed, 1);
  EXPECT_EQ(json::parse(r.out)["failed"], failed);
  const json summary = read_json((out / "summary.json").string());
  EXPECT_EQ(summary["points"][0]["failures"], failed);
  EXPECT_EQ(summary["points"][0]["metrics"]["check:prop:graph_bounds"]["trials"], 4 - failed);
}
