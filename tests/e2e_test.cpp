// The `rescue` command line end to end: exit statuses, one-line errors, atomic
// outputs, byte-identical traces.
#include <gtest/gtest.h>

#include <fstream>

#include "support.hpp"

using namespace rescue::test_support;
using nlohmann::json;

namespace {

std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

void write(const std::filesystem::path& p, const std::string& text) {
  std::ofstream(p) << text;
}

}  // namespace

TEST(Cli, HelpTeachesEverySubcommand) {
  const auto top = run_rescue("--help");
  EXPECT_EQ(top.status, 0);
  EXPECT_NE(top.out.find("run"), std::string::npos);
  const auto run = run_rescue("run --help");
  EXPECT_EQ(run.status, 0);
  for (const char* opt : {"--out", "--trace", "--samples", "--sample-dt", "--propagation"})
    EXPECT_NE(run.out.find(opt), std::string::npos) << opt;
}

TEST(Cli, RunPrintsTheSummaryContract) {
  const auto dir = scratch("summary");
  const auto r = run_rescue("run " + paper("example1_free.json") + " --out " + dir.string());
  ASSERT_EQ(r.status, 0) << r.err;
  const json s = json::parse(r.out);
  for (const char* key : {"scenario", "horizon", "agents", "final_state", "detections",
                          "isolated_links", "false_alarms", "missed", "cooperative_consensus_error",
                          "events", "fingerprint", "provenance", "wall_time_s"})
    EXPECT_TRUE(s.contains(key)) << key;
  EXPECT_EQ(s["final_state"]["position"].size(), 8u);
  EXPECT_EQ(s["provenance"]["scenario_sha256"].get<std::string>().size(), 64u);
  EXPECT_EQ(json::parse(slurp(dir / "summary.json"))["fingerprint"], s["fingerprint"]);
  EXPECT_TRUE(r.err.empty()) << "stderr must stay quiet by default: " << r.err;
}

TEST(Cli, TracesAreByteIdenticalAcrossRuns) {
  const auto dir = scratch("trace");
  for (const char* n : {"a", "b"}) {
    const auto r = run_rescue("run " + paper("example1.json") + " --trace " + (dir / n).string() +
                              ".jsonl --samples " + (dir / n).string() + ".csv --sample-dt 0.05");
    ASSERT_EQ(r.status, 0) << r.err;
  }
  const std::string a = slurp(dir / "a.jsonl"), b = slurp(dir / "b.jsonl");
  EXPECT_GT(a.size(), 1000u);
  EXPECT_EQ(a, b);
  EXPECT_EQ(slurp(dir / "a.csv"), slurp(dir / "b.csv"));
  // Every trace line is a JSON object with t and type; the samples end at the horizon.
  std::istringstream lines(a);
  std::string line;
  int n = 0;
  while (std::getline(lines, line)) {
    const json j = json::parse(line);
    EXPECT_TRUE(j.contains("t") && j.contains("type"));
    ++n;
  }
  EXPECT_GT(n, 40);
  const std::string csv = slurp(dir / "a.csv");
  EXPECT_EQ(csv.substr(0, 6), "t,p0,p");
  EXPECT_NE(csv.find("\n10,"), std::string::npos);
}

TEST(Cli, BadInputExitsTwoWithOneLineAndWritesNothing) {
  const auto dir = scratch("bad");
  const json good = read_json(paper("example1_free.json"));
  struct Case {
    const char* name;
    std::function<void(json&)> mutate;
    const char* path;
  };
  const std::vector<Case> cases = {
      {"typo", [](json& j) { j["network"]["shedule"] = j["network"]["schedule"]; },
       "network.shedule"},
      {"type", [](json& j) { j["control"]["alpha"] = "one"; }, "control.alpha"},
      {"range", [](json& j) { j["network"]["modes"][1]["edges"][2][0] = 8; },
       "network.modes[1].edges[2][0]"},
      {"negative", [](json& j) { j["network"]["dos"]["windows"][3][0] = -1.0; },
       "network.dos.windows[3][0]"},
      {"overlap",
       [](json& j) {
         j["network"]["dos"]["windows"][4] = {1.6, 1.95};
       },
       "network.dos.windows[4]"},
      {"dwell", [](json& j) { j["network"]["schedule"]["dwell"][0] = 0.0; },
       "network.schedule.dwell[0]"},
      {"gamma", [](json& j) { j["control"]["gamma"] = -3.0; }, "control.gamma"},
  };
  for (const auto& c : cases) {
    json j = good;
    c.mutate(j);
    const auto file = dir / (std::string(c.name) + ".json");
    write(file, j.dump(1));
    const auto out = dir / c.name;
    const auto r =
        run_rescue("run " + file.string() + " --out " + out.string() + " --trace " + out.string() +
                   ".jsonl --samples " + out.string() + ".csv --sample-dt 0.1");
    EXPECT_EQ(r.status, 2) << c.name;
    EXPECT_NE(r.err.find(file.string()), std::string::npos) << r.err;
    EXPECT_NE(r.err.find(c.path), std::string::npos) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_TRUE(r.out.empty());
    EXPECT_FALSE(std::filesystem::exists(out / "summary.json")) << c.name;
    EXPECT_FALSE(std::filesystem::exists(out.string() + ".jsonl")) << c.name;
    EXPECT_FALSE(std::filesystem::exists(out.string() + ".csv")) << c.name;
  }
  // No stray temporaries either.
  for (const auto& e : std::filesystem::directory_iterator(dir))
    EXPECT_EQ(e.path().extension(), ".json") << e.path();
  const auto missing = run_rescue("run " + (dir / "nope.json").string());
  EXPECT_EQ(missing.status, 2);
  EXPECT_NE(missing.err.find("nope.json"), std::string::npos);
}

// --sample-dt obeys the one rule for times (on the nanosecond grid) and the cap on sample
// rows, decided before the run: exit 2, one line, no samples file.
TEST(Cli, SampleIntervalsOffTheGridOrTooFineAreRefusedBeforeTheRun) {
  const auto dir = scratch("sample_dt");
  const auto samples = dir / "s.csv";
  for (const auto& [dt, message] :
       {std::pair<const char*, const char*>{"1.5e-9", "on the nanosecond grid"},
        {"1e-9", "more than the limit of 10000000"},
        {"nan", "expected a finite decimal number"}}) {
    const auto r = run_rescue("run " + paper("example1_free.json") + " --samples " +
                              samples.string() + " --sample-dt " + dt);
    EXPECT_EQ(r.status, 2) << dt << ": " << r.err;
    EXPECT_NE(r.err.find("--sample-dt: "), std::string::npos) << r.err;
    EXPECT_NE(r.err.find(message), std::string::npos) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_TRUE(r.out.empty());
    EXPECT_FALSE(std::filesystem::exists(samples)) << dt;
  }
}

// --propagation dense on a team whose observers alone pass the dense limit is refused
// from the scenario's modes before the run (it used to be refused seconds into the run,
// at the first configuration that large).
TEST(Cli, DenseBeyondItsLimitIsRefusedFromTheModesBeforeTheRun) {
  const auto dir = scratch("dense_limit");
  const auto scenario = (dir / "s.json").string();
  ASSERT_EQ(run_rescue("scenario generate --agents 200 --horizon 2 -o " + scenario).status, 0);
  const auto trace = dir / "t.jsonl";
  const auto r = run_rescue("run " + scenario + " --propagation dense --trace " + trace.string());
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find("command line: --propagation dense: mode 0 of " + scenario +
                       " makes a joint system of"),
            std::string::npos)
      << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_FALSE(std::filesystem::exists(trace));
  const auto fine = run_rescue("run " + scenario + " --propagation sparse");
  EXPECT_EQ(fine.status, 0) << fine.err;
}
