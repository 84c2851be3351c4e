// Option values the command line used to read loosely (tools/option_values.cpp) and
// generated files our own loader would refuse (scenario generate, graph generate): each
// is exit 2, one stderr line naming the option, nothing on stdout, nothing written.
#include <gtest/gtest.h>

#include <algorithm>

#include "support.hpp"

using namespace rescue::test_support;
namespace fs = std::filesystem;

namespace {

struct Case {
  std::string args, option, message;  // the line names `option` and says `message`
};

void expect_refused(const Case& c, const fs::path& dir) {
  const Command r = run_rescue(c.args);
  SCOPED_TRACE(c.args);
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_NE(r.err.find(c.option + ":"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find(c.message), std::string::npos) << r.err;
  EXPECT_TRUE(r.out.empty()) << r.out;
  EXPECT_TRUE(fs::is_empty(dir)) << "a file was written";
}

const std::string kScenario = paper("example1.json");

}  // namespace

TEST(CliNumbers, ListsRefuseEmptyListsAndItems) {
  const auto dir = scratch("cli_lists");
  const std::string d = dir.string() + "/";
  const std::string pe = "graph pe " + kScenario + " --window 1 --adversaries ";
  const std::string run = "run " + kScenario + " --residuals " + d + "r.csv --residual-agents ";
  for (const Case& c : std::vector<Case>{
           {pe + "''", "--adversaries", "expected a comma-separated list of agent ids, got \"\""},
           {pe + "1,,3", "--adversaries", "item 2 of \"1,,3\""},
           {pe + "1,3,", "--adversaries", "item 3 of \"1,3,\""},
           {pe + "1,x", "--adversaries", "item 2"},
           {run + "''", "--residual-agents", "got \"\""},
           {run + "1,,3", "--residual-agents", "item 2 of \"1,,3\""},
           {"run " + kScenario + " --residual-agents 1", "--residuals", "with --residual-agents"},
       })
    expect_refused(c, dir);
  // A well-formed list is read as written.
  const Command ok = run_rescue(pe + "2,3 --json");
  ASSERT_EQ(ok.status, 0) << ok.err;
}

TEST(CliNumbers, IntegersAreWholeDecimalsWithin64Bits) {
  const auto dir = scratch("cli_integers");
  const std::string d = dir.string() + "/";
  const std::string gnp = "graph generate gnp -n 10 -p 0.5 -o " + d + "g.json --seed ";
  const std::string scale = "scenario generate -o " + d + "s.json ";
  for (const Case& c : std::vector<Case>{
           {gnp + "-1", "--seed", "expected a non-negative decimal integer, got \"-1\""},
           {gnp + "18446744073709551616", "--seed", "in 0..18446744073709551615"},
           {scale + "--seed 99999999999999999999999", "--seed", "in 0..18446744073709551615"},
           {gnp + "0x10", "--seed", "decimal integer"},
           {gnp + "''", "--seed", "decimal integer"},
           {"run " + kScenario + " --threads 0x2", "--threads", "decimal integer"},
       })
    expect_refused(c, dir);
  // Leading zeros are decimal, not octal: --seed 010 is seed 10.
  ASSERT_EQ(run_rescue(gnp + "010").status, 0);
  const auto with_zero = read_json(d + "g.json");
  ASSERT_EQ(run_rescue(gnp + "10").status, 0);
  EXPECT_EQ(with_zero, read_json(d + "g.json"));
}

TEST(CliNumbers, FloatingValuesAreFinite) {
  const auto dir = scratch("cli_floats");
  const std::string d = dir.string() + "/";
  const std::string scale = "scenario generate -o " + d + "s.json ";
  for (const Case& c : std::vector<Case>{
           {scale + "--dos-p nan", "--dos-p", "expected a finite decimal number, got \"nan\""},
           {scale + "--horizon nan", "--horizon", "finite"},
           {scale + "--horizon inf", "--horizon", "finite"},
           {scale + "--horizon 1e999", "--horizon", "finite"},
           {"graph generate gnp -n 10 -p nan -o " + d + "g.json", "--p", "finite"},
           {"graph metrics " + paper("example1.json") + " --time-limit inf", "--time-limit",
            "finite"},
       })
    expect_refused(c, dir);
}

TEST(CliNumbers, SampleIntervalIsCheckedWithOrWithoutSamples) {
  const auto dir = scratch("cli_sample_dt");
  const std::string d = dir.string() + "/";
  const std::string run = "run " + kScenario;
  for (const Case& c : std::vector<Case>{
           {run + " --sample-dt nan", "--sample-dt", "finite"},
           {run + " --sample-dt -1", "--samples", "expected a CSV file name with --sample-dt"},
           {run + " --sample-dt 0.1", "--samples", "with --sample-dt"},
           {run + " --samples " + d + "s.csv --sample-dt 1e-300", "--sample-dt",
            "at least 1e-09 s"},
           {run + " --samples " + d + "s.csv --sample-dt 1e-9", "--sample-dt",
            "would write 10000000000 sample rows"},
       })
    expect_refused(c, dir);
}

// What `scenario generate` and `graph generate` write, `rescue run` and `graph metrics`
// load: the loader runs before the file is written, and its refusal names the option.
TEST(CliNumbers, GeneratedFilesLoadOrAreNotWritten) {
  const auto dir = scratch("cli_generated");
  const std::string d = dir.string() + "/";
  const std::string scale = "scenario generate --agents 20 --degree 4 -o " + d + "s.json ";
  for (const Case& c : std::vector<Case>{
           {scale + "--horizon 1e7", "--horizon", "horizon: expected a number > 0 and <= 1e+06"},
           {scale + "--sample-period 1e-10", "--sample-period",
            "detector.sample_period: expected a time on the nanosecond grid"},
           {scale + "--sample-period 1e-7", "--sample-period", "more than 2e8 events"},
           {scale + "--events 3", "--events", "network.schedule.dwell[0]"},
           {scale + "--events 1", "--events", "at least 2 network events"},
           {"scenario generate --agents 200000 -o " + d + "s.json", "--agents",
            "expected 4..100000 agents"},
           {"graph generate path -n 20000 -o " + d + "p.npy", "--output",
            "a .npy adjacency of 20000 nodes"},
       })
    expect_refused(c, dir);
  ASSERT_EQ(run_rescue(scale + "--horizon 1").status, 0);
  EXPECT_EQ(run_rescue("run " + d + "s.json").status, 0);
}
