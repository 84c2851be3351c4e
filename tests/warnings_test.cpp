// Warnings about valid but suspicious input (docs/scenario.md, "Warnings"). The catalogue
// tests/suspicious_inputs/ (manifest: expected.json, file -> the suspicious value, its
// JSON path and a fragment of the message) holds one file per warning. Each must run
// (exit 0) with exactly one line on stderr, "warning: FILE: PATH: ...", the same from
// every command that loads it; with --warnings-as-errors (before or after the
// subcommand) it must exit 2 before any work, printing nothing on stdout and writing
// nothing. The scenarios and campaigns the repository ships must load without warnings.
#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <set>

#include "experiments/campaign/campaign.hpp"
#include "experiments/campaign/resolve.hpp"
#include "experiments/scenario/scenario.hpp"
#include "support.hpp"

using namespace rescue::test_support;
using nlohmann::json;
namespace fs = std::filesystem;

namespace {

const fs::path kDir = fs::path(RESCUE_SOURCE_DIR) / "tests" / "suspicious_inputs";

struct Case {
  std::string file;
  json expect;
  bool campaign() const { return expect.value("command", "run") == "campaign"; }
  std::string path() const { return (kDir / file).string(); }
  // The file the warning names: the case's own, or the scenario its campaign sweeps.
  std::string named_file() const { return (kDir / expect.value("file", file)).string(); }
  // "warning: FILE: PATH: " and the message fragment.
  std::string prefix() const {
    return "warning: " + named_file() + ": " + expect["where"].get<std::string>() + ": ";
  }
};

void PrintTo(const Case& c, std::ostream* os) {
  *os << c.file;
}

std::vector<Case> catalogue() {
  const json manifest = read_json((kDir / "expected.json").string());
  std::vector<Case> out;
  for (const auto& [file, e] : manifest.items()) out.push_back({file, e});
  return out;
}

std::string test_name(const testing::TestParamInfo<Case>& info) {
  std::string s = info.param.file.substr(0, info.param.file.rfind('.'));
  for (char& ch : s)
    if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
  return s;
}

std::string command_line(const Case& c, const fs::path& out) {
  if (c.campaign()) return "campaign run " + c.path() + " --out " + out.string() + " --quiet";
  return "run " + c.path() + " --out " + out.string();
}

void expect_the_one_warning(const Case& c, const Command& r, const std::string& args) {
  ASSERT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << args << "\n" << r.err;
  EXPECT_EQ(r.err.rfind(c.prefix(), 0), 0u) << args << "\n" << r.err;
  const std::string message = c.expect["message"];
  EXPECT_NE(r.err.find(message), std::string::npos) << "\"" << message << "\" in " << r.err;
}

}  // namespace

class Warning : public testing::TestWithParam<Case> {};

TEST_P(Warning, RunsWithOneLineNamingFileAndPlace) {
  const Case& c = GetParam();
  const fs::path out = scratch("warning_" + test_name({c, 0})) / "out";
  const std::string args = command_line(c, out);
  const Command r = run_rescue(args);
  EXPECT_EQ(r.status, 0) << r.err;
  expect_the_one_warning(c, r, args);
  EXPECT_FALSE(r.out.empty());
  EXPECT_TRUE(fs::exists(out / "summary.json")) << args;
  fs::remove_all(out.parent_path());
}

TEST_P(Warning, WithWarningsAsErrorsExitsTwoBeforeAnyWorkAndWritesNothing) {
  const Case& c = GetParam();
  const fs::path dir = scratch("warning_as_error_" + test_name({c, 0}));
  // The flag is global: before the subcommand, or after it.
  for (const bool before : {true, false}) {
    const fs::path out = dir / (before ? "before" : "after");
    const std::string command = command_line(c, out);
    const std::string args =
        before ? "--warnings-as-errors " + command : command + " --warnings-as-errors";
    const Command r = run_rescue(args);
    EXPECT_EQ(r.status, 2) << args << "\n" << r.err;
    EXPECT_EQ(r.err.rfind(c.prefix(), 0), 0u) << args << "\n" << r.err;
    EXPECT_NE(r.err.find("\nrescue: command line: --warnings-as-errors: 1 warning above; nothing "
                         "was run or written\n"),
              std::string::npos)
        << r.err;
    EXPECT_TRUE(r.out.empty()) << r.out;
    EXPECT_FALSE(fs::exists(out)) << args << " created its output directory";
  }
  for (const auto& left : fs::recursive_directory_iterator(dir))
    ADD_FAILURE() << "left behind: " << left.path();
  fs::remove_all(dir);
}

INSTANTIATE_TEST_SUITE_P(Catalogue, Warning, testing::ValuesIn(catalogue()), test_name);

// `check` and `graph pe` load a scenario as `run` does: the same warning.
class ScenarioWarning : public testing::TestWithParam<Case> {};

std::vector<Case> scenario_cases() {
  std::vector<Case> out;
  for (const auto& c : catalogue())
    if (!c.campaign()) out.push_back(c);
  return out;
}

TEST_P(ScenarioWarning, EveryCommandThatLoadsTheScenarioWarnsAlike) {
  const Case& c = GetParam();
  for (const std::string& args : {"check " + c.path() + " --json --graph-only",
                                  "graph pe " + c.path() + " --window 0.005 --json"}) {
    const Command r = run_rescue(args);
    EXPECT_EQ(r.status, 0) << args << "\n" << r.err;
    expect_the_one_warning(c, r, args);
    const Command refused = run_rescue(args + " --warnings-as-errors");
    EXPECT_EQ(refused.status, 2) << args << "\n" << refused.err;
    EXPECT_TRUE(refused.out.empty()) << args << "\n" << refused.out;
  }
}

INSTANTIATE_TEST_SUITE_P(Catalogue, ScenarioWarning, testing::ValuesIn(scenario_cases()),
                         test_name);

TEST(WarningCatalogue, ListsEveryFile) {
  std::set<std::string> listed;
  for (const auto& c : catalogue()) {
    listed.insert(c.file);
    EXPECT_FALSE(c.expect.value("mistake", "").empty()) << c.file;
  }
  EXPECT_GE(listed.size(), 15u);
  for (const auto& f : fs::directory_iterator(kDir)) {
    const std::string name = f.path().filename().string();
    if (name == "expected.json" || name == "campaign_base.json") continue;
    EXPECT_TRUE(listed.count(name)) << f.path() << " has no entry in expected.json";
  }
}

// What `scenario generate` writes is loaded as `run` loads it: its warnings are shown,
// and with --warnings-as-errors the file is not written.
TEST(GeneratedScenario, WarnsAboutWhatItWouldWrite) {
  const fs::path dir = scratch("warning_generate");
  const std::string options =
      "scenario generate --agents 20 --degree 4 --modes 2 --horizon 1 --sample-period 0.8 "
      "--events 10 --adversaries 1 -o ";
  const Command r = run_rescue(options + (dir / "a.json").string());
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.err.rfind("warning: " + (dir / "a.json").string() +
                            ": detector.sample_period: 0.8 s "
                            "is more than half the horizon (1 s)",
                        0),
            0u)
      << r.err;
  EXPECT_TRUE(fs::exists(dir / "a.json"));
  const Command refused = run_rescue(options + (dir / "b.json").string() + " --warnings-as-errors");
  EXPECT_EQ(refused.status, 2) << refused.err;
  EXPECT_FALSE(fs::exists(dir / "b.json"));
  fs::remove_all(dir);
}

// A warning that only some sweep points have comes from the swept values, which a sweep
// chooses on purpose (experiments/campaigns/zda_switching.json compares never switching
// with switching): not shown. Each point's scenario alone would warn.
TEST(CampaignWarnings, OnlyThoseEverySweepPointHas) {
  const fs::path dir = scratch("warning_sweep");
  const json campaign = {{"name", "sweep-into-suspicious"},
                         {"scenario", source_dir() + "/docs/examples/first.json"},
                         {"repetitions", 1},
                         {"seed", 1},
                         {"sweep", {{"network.schedule.dwell", {{0.5, 0.5}, {10.0, 0.5}}}}}};
  std::ofstream(dir / "c.json") << campaign.dump();
  const Command r = run_rescue("--warnings-as-errors campaign run " + (dir / "c.json").string() +
                               " --out " + (dir / "out").string() + " --quiet");
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.err, "");
  json point = read_json(source_dir() + "/docs/examples/first.json");
  point["network"]["schedule"]["dwell"] = {10.0, 0.5};
  std::ofstream(dir / "point1.json") << point.dump();
  const Command alone = run_rescue("run " + (dir / "point1.json").string());
  EXPECT_NE(alone.err.find("network.schedule.dwell[0]: 10 s is not shorter than the horizon"),
            std::string::npos)
      << alone.err;
  fs::remove_all(dir);
}

// The files the repository ships, as schema_test finds them: every scenario and campaign
// loads without a warning, so the warnings do not fire on good input.
TEST(ShippedInputs, LoadWithoutWarnings) {
  int scenarios = 0, campaigns = 0;
  for (const char* folder : {"docs/examples", "experiments"}) {
    for (const auto& f : fs::recursive_directory_iterator(fs::path(RESCUE_SOURCE_DIR) / folder)) {
      if (f.path().extension() != ".json") continue;
      const json j = read_json(f.path().string());
      if (!j.is_object() || j.contains("nodes")) continue;  // a graph file
      const std::string file = f.path().string();
      if (j.contains("repetitions")) {
        auto campaign = rescue::experiments::load_campaign(file);
        const auto warnings = rescue::experiments::validate_campaign(campaign);
        for (const auto& w : warnings) ADD_FAILURE() << w.what();
        ++campaigns;
      } else if (j.contains("horizon")) {
        for (const auto& w : rescue::experiments::load_scenario(file).warnings)
          ADD_FAILURE() << w.what();
        ++scenarios;
      }
    }
  }
  EXPECT_GE(scenarios, 15);
  EXPECT_GE(campaigns, 5);
}
