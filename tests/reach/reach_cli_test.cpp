// `rescue reach` on the command line: the JSON contract scripts rely on, its witnesses
// reproduced by `rescue run`, and one line with exit status 2 for what it cannot take.
#include <gtest/gtest.h>

#include <fstream>

#include "reach_support.hpp"
#include "support.hpp"

namespace rescue::reach_test {
namespace {

namespace ts = test_support;

TEST(ReachCli, TheJsonHasTheContractsKeysAndEachWitnessReproducesItsSideWithRescueRun) {
  const auto dir = ts::scratch("reach_cli");
  const json scenario = line_scenario();
  const std::string file = write(dir, "line.json", scenario);
  const ts::Command c = ts::run_rescue("reach " + file + " --ball 1 --json");
  ASSERT_EQ(c.status, 0) << c.err;
  const json out = json::parse(c.out);
  for (const char* key : {"decisions", "pairs", "disagreement", "speed", "fingerprint", "paper"})
    EXPECT_TRUE(out.contains(key)) << key;
  for (const char* label : {"prop:convergence_PE_like", "thm:detectability_local"})
    EXPECT_TRUE(out["paper"].contains(label)) << out["paper"].dump();
  ASSERT_TRUE(out["decisions"].is_object()) << "radius 1 should leave a test undecided";
  const json u = out["decisions"]["undecided"];
  for (const char* key : {"time", "detector", "neighbour", "witnesses"})
    EXPECT_TRUE(u.contains(key)) << key;
  for (const auto& p : out["pairs"])
    for (const char* key : {"detector", "neighbour", "max", "time", "worst_x0"})
      EXPECT_TRUE(p.contains(key)) << key;
  const double threshold = u["threshold"];
  for (int w = 0; w < 2; ++w) {
    const std::string witness = write(dir, "witness" + std::to_string(w) + ".json",
                                      with_initial_state(scenario, u["witnesses"][w]));
    const std::string csv = (dir / ("r" + std::to_string(w) + ".csv")).string();
    ASSERT_EQ(ts::run_rescue("run " + witness + " --residuals " + csv).status, 0);
    std::ifstream in(csv);
    std::string line;
    std::getline(in, line);
    bool found = false;
    while (std::getline(in, line)) {
      double t, r, eps;
      int i, j;
      if (std::sscanf(line.c_str(), "%lf,%d,%d,%lf,%lf", &t, &i, &j, &r, &eps) != 5) continue;
      if (std::abs(t - u["time"].get<double>()) > 1e-12 || i != u["detector"] ||
          j != u["neighbour"])
        continue;
      found = true;
      if (w == 0)
        EXPECT_GT(std::abs(r), threshold) << "the first witness flags";
      else
        EXPECT_LE(std::abs(r), threshold) << "the second does not";
    }
    EXPECT_TRUE(found);
  }
}

TEST(ReachCli, ABoxOfThePositionsAloneIsWrittenBackAsGiven) {
  const auto dir = ts::scratch("reach_cli_box");
  const std::string line = write(dir, "line.json", line_scenario());
  const json widths = {0.01, 0.02, 0.0, 0.01, 0.0, 0.03};
  const ts::Command c = ts::run_rescue("reach " + line + " --positions-only --json --box " +
                                       write(dir, "box.json", json{{"position", widths}}));
  ASSERT_EQ(c.status, 0) << c.err;
  const json out = json::parse(c.out);
  EXPECT_EQ(out["set"]["half_widths"], json({{"position", widths}}));
  EXPECT_EQ(out["columns"], 6);
}

TEST(ReachCli, TheSameBitsWithOneOrTwoThreads) {
  const std::string example = ts::paper("example1.json");
  const auto one = ts::run_rescue("reach " + example + " --ball 0.01 --json --threads 1");
  const auto two = ts::run_rescue("reach " + example + " --ball 0.01 --json --threads 2");
  ASSERT_EQ(one.status, 0) << one.err;
  EXPECT_EQ(one.out, two.out);
}

// Each refusal: exit 2, one line naming the place, nothing on stdout.
void expect_refused(const std::string& args, const std::string& where) {
  const ts::Command c = ts::run_rescue(args);
  EXPECT_EQ(c.status, 2) << args << "\n" << c.err;
  EXPECT_NE(c.err.find(where), std::string::npos) << args << "\n" << c.err;
  EXPECT_EQ(std::count(c.err.begin(), c.err.end(), '\n'), 1) << c.err;
  EXPECT_TRUE(c.out.empty()) << c.out;
}

TEST(ReachCli, WhatReachCannotTakeIsRefusedInOneLineWithExitStatus2) {
  const auto dir = ts::scratch("reach_cli_bad");
  const std::string line = write(dir, "line.json", line_scenario());
  const std::string reach = "reach " + line;
  expect_refused(reach, "--ball");
  expect_refused(reach + " --ball 0", "--ball");
  expect_refused(reach + " --ball -1", "--ball");
  expect_refused(reach + " --ball nan", "--ball");
  expect_refused(reach + " --ball 0.1 --sample-dt 0", "--sample-dt");
  expect_refused(reach + " --box " + write(dir, "b.json", json{{"position", {0.1}}}),
                 "b.json: position");
  expect_refused(reach + " --ball 0.1 --box " + write(dir, "b.json", json::object()), "--box");
  const json widths = {0.1, 0.1, 0.1, 0.1, 0.1, 0.1};
  expect_refused(reach + " --box " +
                     write(dir, "short.json", json{{"position", {0.1, 0.1}}, {"velocity", widths}}),
                 "position");
  expect_refused(
      reach + " --box " +
          write(dir, "neg.json",
                json{{"position", {0.1, 0.1, -0.1, 0.1, 0.1, 0.1}}, {"velocity", widths}}),
      "position[2]");
  expect_refused(reach + " --positions-only --box " +
                     write(dir, "pv.json", json{{"position", widths}, {"velocity", widths}}),
                 "velocity");
  expect_refused(reach + " --box " + (dir / "missing.json").string(), "missing.json");
  json theorem = line_scenario();
  theorem["detector"]["threshold"] = {{"kind", "theorem"}};
  theorem["control"]["gamma"] = 30.0;
  expect_refused("reach " + write(dir, "theorem.json", theorem) + " --ball 0.1",
                 "detector.threshold.kind");
  json msr = line_scenario();
  msr["detector"] = {{"kind", "dp_msr"}, {"F", 1}, {"period", 0.05}};
  expect_refused("reach " + write(dir, "msr.json", msr) + " --ball 0.1", "detector.kind");
}

}  // namespace
}  // namespace rescue::reach_test
