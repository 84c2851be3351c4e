// The catalogue of bad inputs, tests/bad_inputs/ (manifest: expected.json, file ->
// the mistake, the JSON path or location and a fragment of the message). Each file
// is one realistic mistake; `rescue` must exit with status 2 (never a signal), print
// exactly one line on stderr naming the file and the place, nothing on stdout, and
// write no output file, not even a temporary. Campaign cases are skipped while this
// build has no `rescue campaign`; they run as soon as it does.
#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <fstream>
#include <map>
#include <set>

#include "support.hpp"

using namespace rescue::test_support;
using nlohmann::json;
namespace fs = std::filesystem;

namespace {

const fs::path kDir = fs::path(RESCUE_SOURCE_DIR) / "tests" / "bad_inputs";

struct Case {
  std::string file;
  json expect;
  std::string command() const { return expect.value("command", "run"); }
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

// Whether `rescue --help` lists a `campaign` subcommand (`rescue campaign --help`
// cannot tell: an unknown word before --help still prints the top-level help).
bool have_campaign() {
  static const bool yes = run_rescue("--help").out.find("\n  campaign ") != std::string::npos;
  return yes;
}

// The command for a case, with every output option pointing into `out`.
std::string command_line(const Case& c, const fs::path& out) {
  const std::string file = (kDir / c.file).string();
  if (c.command() == "graph") return "graph metrics " + file + " --json";
  if (c.command() == "campaign")
    return "campaign run " + file + " --out " + (out / "results").string();
  return "run " + file + " --out " + (out / "out").string() + " --trace " +
         (out / "trace.jsonl").string() + " --samples " + (out / "samples.csv").string() +
         " --sample-dt 0.1";
}

std::string test_name(const testing::TestParamInfo<Case>& info) {
  std::string s = info.param.file;
  for (char& ch : s)
    if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
  return s;
}

}  // namespace

class BadInput : public testing::TestWithParam<Case> {};

TEST_P(BadInput, ExitsTwoWithOneLineNamingFileAndPlaceAndWritesNothing) {
  const Case& c = GetParam();
  if (c.command() == "campaign" && !have_campaign())
    GTEST_SKIP() << "this build has no `rescue campaign` yet; the case runs once it lands";
  const fs::path out = scratch("bad_input_" + test_name({c, 0}));
  const Command r = run_rescue(command_line(c, out));
  EXPECT_EQ(r.status, 2) << c.expect["mistake"] << "\n" << r.err;  // a signal: 128 + signo
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_NE(r.err.find((kDir / c.file).string()), std::string::npos) << r.err;
  for (const char* key : {"where", "message", "names"}) {
    const std::string want = c.expect.value(key, "");
    EXPECT_NE(r.err.find(want), std::string::npos) << key << " \"" << want << "\" in " << r.err;
  }
  EXPECT_TRUE(r.out.empty()) << r.out;
  for (const auto& left : fs::recursive_directory_iterator(out))
    ADD_FAILURE() << "left behind: " << left.path();
  fs::remove_all(out);
}

INSTANTIATE_TEST_SUITE_P(Catalogue, BadInput, testing::ValuesIn(catalogue()), test_name);

// Every command that takes a scenario refuses a bad one alike: the same exit status 2 and
// the same one line, whether it runs the scenario, checks it, analyses its switching
// signal (with or without the detector's isolations) or sweeps it in a campaign (whose
// line names the campaign and the run before the scenario's own message). They all load
// and assemble it through the same functions (experiments/run/assembly.hpp).
class BadScenario : public testing::TestWithParam<Case> {};

std::vector<Case> scenario_cases() {
  std::vector<Case> out;
  for (const auto& c : catalogue())
    if (c.command() == "run") out.push_back(c);
  return out;
}

TEST_P(BadScenario, EveryCommandThatTakesAScenarioRefusesItAlike) {
  const Case& c = GetParam();
  const fs::path out = scratch("bad_scenario_" + test_name({c, 0}));
  const std::string file = (kDir / c.file).string();
  const Command run = run_rescue("run " + file);
  ASSERT_EQ(run.status, 2) << run.err;
  ASSERT_EQ(std::count(run.err.begin(), run.err.end(), '\n'), 1) << run.err;
  const std::string prefix = "rescue: ";
  ASSERT_EQ(run.err.rfind(prefix, 0), 0u) << run.err;
  const std::string message = run.err.substr(prefix.size());  // "FILE: PATH: expected\n"
  for (const std::string& args : {"check " + file + " --json", "check " + file + " --graph-only",
                                  "graph pe " + file + " --window 0.5 --json",
                                  "graph pe " + file + " --window 0.5 --isolations --json"}) {
    const Command r = run_rescue(args);
    EXPECT_EQ(r.status, 2) << args << "\n" << r.err;
    EXPECT_EQ(r.err, run.err) << args;
    EXPECT_TRUE(r.out.empty()) << args << "\n" << r.out;
  }
  // A campaign gives every run its own seed, so the base scenario's seed is never used.
  if (c.expect.value("where", "") == "seed") return;
  const fs::path campaign = out / "campaign.json";
  std::ofstream(campaign) << json{
      {"name", "bad-scenario"}, {"scenario", file}, {"repetitions", 1}, {"seed", 1}};
  const Command r = run_rescue("campaign run " + campaign.string() + " --out " +
                               (out / "results").string() + " --quiet");
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  // The same line, or (when the file parses and only a value is wrong, found while
  // resolving the runs) the campaign and the run first, then the same message.
  const bool same = r.err == run.err;
  const bool named = r.err.rfind(prefix + campaign.string() + ": run 0 ", 0) == 0 &&
                     r.err.size() >= message.size() &&
                     r.err.compare(r.err.size() - message.size(), message.size(), message) == 0;
  EXPECT_TRUE(same || named) << "campaign: " << r.err << "run:      " << run.err;
  EXPECT_FALSE(fs::exists(out / "results")) << "the campaign wrote its results folder";
  fs::remove_all(out);
}

INSTANTIATE_TEST_SUITE_P(Catalogue, BadScenario, testing::ValuesIn(scenario_cases()), test_name);

TEST(BadInputCatalogue, CoversEveryInputKindAndListsEveryFile) {
  std::map<std::string, int> kinds;
  std::set<std::string> listed, graph_formats;
  for (const auto& c : catalogue()) {
    ++kinds[c.command()];
    listed.insert(c.file);
    EXPECT_FALSE(c.expect.value("mistake", "").empty()) << c.file;
    if (c.command() == "graph") graph_formats.insert(fs::path(c.file).extension().string());
  }
  EXPECT_GE(listed.size(), 40u);
  EXPECT_GE(kinds["run"], 30);
  EXPECT_GE(kinds["campaign"], 5);
  for (const char* ext : {".json", ".graphml", ".dot", ".npy"})
    EXPECT_TRUE(graph_formats.count(ext)) << ext;
  // No file without its expectation (support files live in scenario/files/).
  for (const char* sub : {"scenario", "graph", "campaign"})
    for (const auto& f : fs::directory_iterator(kDir / sub)) {
      if (!f.is_regular_file()) continue;
      EXPECT_TRUE(listed.count(std::string(sub) + "/" + f.path().filename().string()))
          << f.path() << " has no entry in expected.json";
    }
}

TEST(BadInputCatalogue, TheScenarioEveryMistakeStartsFromIsValid) {
  const Command r = run_rescue("run " + (kDir / "scenario/files/base.json").string());
  EXPECT_EQ(r.status, 0) << r.err;
}
