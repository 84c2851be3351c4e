// The scenario key initial_set: `rescue reach` takes it in place of --ball, and each run of
// a campaign over it carries its reach_* metrics, those of the library's reach of the
// run's own scenario.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "experiments/reach/reach.hpp"
#include "experiments/scenario/scenario.hpp"
#include "reach_support.hpp"
#include "support.hpp"

namespace rescue::reach_test {
namespace {

namespace ts = test_support;

std::vector<std::vector<std::string>> csv_rows(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::vector<std::vector<std::string>> rows;
  for (std::string line; std::getline(in, line);) {
    std::vector<std::string> cells;
    std::stringstream s(line);
    for (std::string cell; std::getline(s, cell, ',');) cells.push_back(cell);
    if (!line.empty() && line.back() == ',') cells.emplace_back();
    rows.push_back(cells);
  }
  return rows;
}

TEST(ReachInitialSet, TheScenariosSetIsTheSameAsTheFlag) {
  const auto dir = ts::scratch("reach_initial_set");
  json scenario = line_scenario();
  const std::string plain = write(dir, "plain.json", scenario);
  scenario["initial_set"] = {{"ball", 0.01}};
  const std::string keyed = write(dir, "keyed.json", scenario);
  const auto by_flag = ts::run_rescue("reach " + plain + " --ball 0.01 --json --no-paper");
  const auto by_key = ts::run_rescue("reach " + keyed + " --json --no-paper");
  ASSERT_EQ(by_flag.status, 0) << by_flag.err;
  EXPECT_EQ(by_flag.out, by_key.out);
  // A flag replaces the key; --positions-only alone does not say which set.
  const auto replaced = ts::run_rescue("reach " + keyed + " --ball 1 --json --no-paper");
  EXPECT_TRUE(json::parse(replaced.out)["decisions"].is_object());
  const auto alone = ts::run_rescue("reach " + keyed + " --positions-only");
  EXPECT_EQ(alone.status, 2);
  EXPECT_NE(alone.err.find("--positions-only"), std::string::npos) << alone.err;
}

TEST(ReachInitialSet, EachCampaignRunCarriesTheReachOfItsScenario) {
  const auto dir = ts::scratch("reach_campaign");
  json base = line_scenario();
  base["initial_set"] = {{"ball", 0.001}};
  const std::vector<double> radii = {0.001, 1.0};  // certified; undecided (ReachCli)
  const json campaign = {{"name", "reach_campaign"},
                         {"scenario", base},
                         {"sweep", {{"initial_set.ball", radii}}},
                         {"repetitions", 1},
                         {"seed", 4}};
  const auto out = dir / "out";
  const auto c = ts::run_rescue("campaign run " + write(dir, "campaign.json", campaign) +
                                " --out " + out.string() + " --quiet");
  ASSERT_EQ(c.status, 0) << c.err;
  const auto rows = csv_rows(out / "results.csv");
  ASSERT_EQ(rows.size(), 3u);
  const auto column = [&](const std::string& name) {
    const auto it = std::find(rows[0].begin(), rows[0].end(), name);
    EXPECT_NE(it, rows[0].end()) << name;
    return static_cast<std::size_t>(it - rows[0].begin());
  };
  for (std::size_t p = 0; p < radii.size(); ++p) {
    json scenario = base;
    scenario["initial_set"]["ball"] = radii[p];
    const auto loaded = experiments::load_scenario(write(dir, "point.json", scenario));
    rx::ReachOptions o;
    o.set = *loaded.initial_set;
    const auto r = rx::reach(experiments::resolve(loaded), o);
    const auto& row = rows[p + 1];
    EXPECT_EQ(row[column("reach_decisions")], r.certified() ? "certified" : "undecided");
    EXPECT_DOUBLE_EQ(std::stod(row[column("reach_certified_until")]), events::to_seconds(r.end));
    EXPECT_DOUBLE_EQ(std::stod(row[column("reach_disagreement_max")]), r.disagreement.value);
    EXPECT_DOUBLE_EQ(std::stod(row[column("reach_speed_max")]), r.speed.value);
    // Agent 5 attacks from 0.5 s: guaranteed when some test after it flags for every x(0).
    bool agent5 = false;
    double first = 0;
    for (const auto& d : r.detections)
      if (d.neighbour == 5 && events::to_seconds(d.time) >= 0.5 && !agent5)
        agent5 = true, first = events::to_seconds(d.time);
    EXPECT_EQ(row[column("reach_guaranteed_adversaries")], agent5 ? "1" : "0");
    if (agent5) {
      EXPECT_DOUBLE_EQ(std::stod(row[column("reach_first_guaranteed_detection")]), first);
    }
  }
  EXPECT_EQ(rows[1][column("reach_decisions")], "certified");
  EXPECT_EQ(rows[2][column("reach_decisions")], "undecided");
  EXPECT_LT(std::stod(rows[2][column("reach_certified_until")]), 4.0);
  const json summary = ts::read_json((out / "summary.json").string());
  EXPECT_EQ(summary["points"][0]["metrics"]["reach_certified_rate"]["mean"], 1.0);
  EXPECT_EQ(summary["points"][1]["metrics"]["reach_certified_rate"]["mean"], 0.0);
}

}  // namespace
}  // namespace rescue::reach_test
