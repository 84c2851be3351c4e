// `rescue campaign` end to end: the acceptance campaign (paper Example 1, random initial
// positions, Bernoulli DoS probability 0.1..0.5) gives the same rows with --jobs 1,
// --jobs 2 and two MPI ranks; kill -9 and --resume equals an uninterrupted run; bad
// campaigns exit 2 before any run; `campaign show` reruns to the row's fingerprint.
// The acceptance campaign's full 500 runs are in bench/campaign/acceptance.sh; this suite
// runs the same campaign with fewer repetitions per point (kRepetitions).
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>

#include <algorithm>
#include <chrono>
#include <fstream>
#include <functional>
#include <set>
#include <thread>

#include "support.hpp"

using namespace rescue::test_support;
using nlohmann::json;

extern char** environ;

namespace {

#if defined(__SANITIZE_ADDRESS__)
constexpr int kRepetitions = 6;  // 30 runs: the sanitizers make every run ~10x slower
#else
constexpr int kRepetitions = 40;  // 200 runs
#endif

std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// The acceptance campaign with `repetitions` runs per point, written into `dir`.
std::filesystem::path acceptance_campaign(const std::filesystem::path& dir, int repetitions) {
  json c = read_json(source_dir() + "/experiments/campaigns/example1_dos_sweep.json");
  c["scenario"] = paper("example1.json");
  c["repetitions"] = repetitions;
  const auto file = dir / "campaign.json";
  std::ofstream(file) << c.dump(1);
  return file;
}

// results.csv without its last column (wall_time_s), which alone may differ.
std::string rows_without_wall_time(const std::filesystem::path& csv) {
  std::istringstream in(slurp(csv));
  std::string line, out;
  while (std::getline(in, line)) out += line.substr(0, line.rfind(',')) + "\n";
  return out;
}

// RFC 4180 fields: quoted when they hold a comma or a quote, quotes doubled.
std::vector<std::string> csv_fields(const std::string& line) {
  std::vector<std::string> fields(1);
  bool quoted = false;
  for (std::size_t k = 0; k < line.size(); ++k) {
    const char c = line[k];
    if (quoted && c == '"' && k + 1 < line.size() && line[k + 1] == '"') {
      fields.back() += '"';
      ++k;
    } else if (c == '"') {
      quoted = !quoted;
    } else if (c == ',' && !quoted) {
      fields.emplace_back();
    } else {
      fields.back() += c;
    }
  }
  return fields;
}

std::vector<std::vector<std::string>> csv_rows(const std::filesystem::path& csv) {
  std::istringstream in(slurp(csv));
  std::vector<std::vector<std::string>> rows;
  std::string line;
  while (std::getline(in, line)) rows.push_back(csv_fields(line));
  return rows;
}

std::string column(const std::vector<std::vector<std::string>>& rows, std::size_t row,
                   const std::string& name) {
  const auto& header = rows.at(0);
  const auto it = std::find(header.begin(), header.end(), name);
  EXPECT_NE(it, header.end()) << name;
  return rows.at(row + 1).at(static_cast<std::size_t>(it - header.begin()));
}

std::string mpirun() {
  return RESCUE_MPIEXEC;
}

std::string run_status(const std::filesystem::path& out) {
  return run_rescue("campaign status " + out.string()).out;
}

int stored_runs(const std::filesystem::path& out) {
  const std::string s = run_status(out);
  if (s.empty()) return 0;
  return json::parse(s)["stored"].get<int>();
}

// A campaign run in the background, to be killed.
pid_t start_campaign(const std::filesystem::path& campaign, const std::filesystem::path& out) {
  std::vector<std::string> args = {RESCUE_BINARY, "campaign", "run", campaign.string(), "--out",
                                   out.string(),  "--jobs",   "1",   "--quiet"};
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t io;
  posix_spawn_file_actions_init(&io);
  posix_spawn_file_actions_addopen(&io, 1, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&io, 2, "/dev/null", O_WRONLY, 0);
  pid_t pid = 0;
  EXPECT_EQ(posix_spawn(&pid, RESCUE_BINARY, &io, nullptr, argv.data(), environ), 0);
  posix_spawn_file_actions_destroy(&io);
  return pid;
}

// A campaign with `Repetitions` runs per point, run once with --jobs 1 as the reference.
template <int Repetitions>
class CampaignFixture : public ::testing::Test {
 protected:
  static constexpr int kReps = Repetitions;
  static constexpr int kRuns = 5 * Repetitions;

  static void SetUpTestSuite() {
    dir_ = new std::filesystem::path(scratch("campaign" + std::to_string(Repetitions)));
    const auto campaign = acceptance_campaign(*dir_, Repetitions);
    const auto r = run_rescue("campaign run " + campaign.string() + " --out " +
                              (*dir_ / "jobs1").string() + " --jobs 1 --quiet");
    ASSERT_EQ(r.status, 0) << r.err;
  }
  static void TearDownTestSuite() { delete dir_; }
  static const std::filesystem::path& dir() { return *dir_; }
  static std::filesystem::path campaign() { return *dir_ / "campaign.json"; }
  static std::filesystem::path reference() { return *dir_ / "jobs1" / "results.csv"; }

 private:
  static std::filesystem::path* dir_;
};
template <int Repetitions>
std::filesystem::path* CampaignFixture<Repetitions>::dir_ = nullptr;

// The acceptance campaign (fewer repetitions than its 100), and a small one for the checks
// that need no size.
using AcceptanceCampaign = CampaignFixture<kRepetitions>;
using SmallCampaign = CampaignFixture<2>;

}  // namespace

TEST_F(SmallCampaign, WritesOneRowPerRunInRunOrder) {
  const auto rows = csv_rows(reference());
  const std::size_t runs = kRuns;
  ASSERT_EQ(rows.size(), runs + 1);
  EXPECT_EQ(rows[0].front(), "run");
  EXPECT_EQ(rows[0].back(), "wall_time_s");
  EXPECT_EQ(rows[0][4], "network.dos.bernoulli.p");
  const std::vector<std::string> probabilities = {"0.1", "0.2", "0.3", "0.4", "0.5"};
  std::set<std::string> seeds, fingerprints;
  for (std::size_t k = 0; k < runs; ++k) {
    EXPECT_EQ(column(rows, k, "run"), std::to_string(k));
    EXPECT_EQ(column(rows, k, "point"), std::to_string(k / kReps));
    EXPECT_EQ(column(rows, k, "network.dos.bernoulli.p"), probabilities[k / kReps]);
    EXPECT_EQ(column(rows, k, "error"), "");
    EXPECT_EQ(column(rows, k, "adversaries"), "4 5");
    EXPECT_EQ(column(rows, k, "true_pairs"), "9");  // the links of 4 and 5 to cooperative agents
    seeds.insert(column(rows, k, "seed"));
    fingerprints.insert(column(rows, k, "fingerprint"));
  }
  EXPECT_EQ(seeds.size(), runs);
  EXPECT_EQ(fingerprints.size(), runs);  // every run draws its own DoS slots
  const json summary = read_json((dir() / "jobs1" / "summary.json").string());
  ASSERT_EQ(summary["points"].size(), 5u);
  for (const auto& p : summary["points"]) {
    EXPECT_EQ(p["runs"], kReps);
    EXPECT_EQ(p["failures"], 0);
    const auto& rate = p["metrics"]["detection_rate"];
    EXPECT_EQ(rate["interval"], "wilson");
    EXPECT_LE(rate["ci95"][0].get<double>(), rate["mean"].get<double>());
    EXPECT_GE(rate["ci95"][1].get<double>(), rate["mean"].get<double>());
    EXPECT_EQ(p["metrics"]["cooperative_consensus_error"]["interval"], "student_t");
  }
}

TEST_F(AcceptanceCampaign, SameRowsWithOneOrTwoThreadsAndTwoMpiRanks) {
  const auto threads = dir() / "jobs2";
  const auto r = run_rescue("campaign run " + campaign().string() + " --out " + threads.string() +
                            " --jobs 2");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(rows_without_wall_time(threads / "results.csv"), rows_without_wall_time(reference()));
  EXPECT_EQ(slurp(threads / "summary.json"), slurp(dir() / "jobs1" / "summary.json"));
  EXPECT_EQ(json::parse(r.out)["ran"], kRuns);
  EXPECT_NE(r.err.find("runs done"), std::string::npos) << "a last progress line on stderr";

  if (mpirun().empty()) GTEST_SKIP() << "built without MPI, or no mpirun on this machine";
  const auto ranks = dir() / "mpi2";
  const auto m = run_rescue(
      "campaign run " + campaign().string() + " --out " + ranks.string() + " --jobs 1 --quiet",
      "ASAN_OPTIONS=detect_leaks=0 " + mpirun() + " -np 2 --oversubscribe --allow-run-as-root");
  ASSERT_EQ(m.status, 0) << m.err;
  EXPECT_EQ(json::parse(m.out)["ranks"], 2);  // one report, from rank 0
  EXPECT_EQ(rows_without_wall_time(ranks / "results.csv"), rows_without_wall_time(reference()));
  EXPECT_EQ(slurp(ranks / "summary.json"), slurp(dir() / "jobs1" / "summary.json"));
}

TEST_F(AcceptanceCampaign, KilledThenResumedEqualsUninterrupted) {
  const auto out = dir() / "killed";
  const pid_t pid = start_campaign(campaign(), out);
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (stored_runs(out) < 2 && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  ASSERT_EQ(kill(pid, SIGKILL), 0);
  int status = 0;
  waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFSIGNALED(status)) << "the campaign must still have been running";
  const int stored = stored_runs(out);
  ASSERT_GE(stored, 2);
  ASSERT_LT(stored, kRuns);
  EXPECT_FALSE(std::filesystem::exists(out / "results.csv"));

  const auto again = run_rescue("campaign run " + campaign().string() + " --out " + out.string());
  EXPECT_EQ(again.status, 2) << "an existing store needs --resume";
  EXPECT_NE(again.err.find("--resume"), std::string::npos);

  const auto r = run_rescue("campaign run " + campaign().string() + " --out " + out.string() +
                            " --resume --jobs 2 --quiet");
  ASSERT_EQ(r.status, 0) << r.err;
  const json report = json::parse(r.out);
  EXPECT_EQ(report["skipped"], stored);
  EXPECT_EQ(report["ran"], kRuns - stored);
  EXPECT_EQ(rows_without_wall_time(out / "results.csv"), rows_without_wall_time(reference()));
  EXPECT_EQ(json::parse(run_status(out))["stored"], kRuns);
}

TEST_F(SmallCampaign, ResumeRefusesADifferentCampaign) {
  const auto out = dir() / "other";
  std::filesystem::copy(dir() / "jobs1", out);
  json c = read_json(campaign().string());
  c["seed"] = 8;
  const auto other = dir() / "other.json";
  std::ofstream(other) << c.dump();
  const auto r =
      run_rescue("campaign run " + other.string() + " --out " + out.string() + " --resume");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("different campaign"), std::string::npos) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
}

// A results store some other program damaged: bad input (exit 2, one line naming the
// file), whether it is no database at all or a database whose run rows do not parse.
TEST_F(SmallCampaign, ADamagedResultsStoreIsRefusedNamingTheFile) {
  const auto junk = dir() / "junk";
  std::filesystem::create_directories(junk);
  std::ofstream(junk / "results.sqlite") << "not a database, only some text\n";
  for (const std::string& command :
       {"campaign run " + campaign().string() + " --out " + junk.string() + " --resume",
        "campaign status " + junk.string()}) {
    const auto r = run_rescue(command);
    EXPECT_EQ(r.status, 2) << command << "\n" << r.err;
    EXPECT_NE(r.err.find((junk / "results.sqlite").string() + ": not a readable campaign results"),
              std::string::npos)
        << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  }
  const auto damaged = dir() / "damaged";
  std::filesystem::copy(dir() / "jobs1", damaged);
  const std::string db = (damaged / "results.sqlite").string();
  const std::string damage = "python3 -c \"import sqlite3; c = sqlite3.connect('" + db +
                             "'); c.execute(\\\"UPDATE runs SET seed = 'x' WHERE run = 1\\\"); "
                             "c.commit()\"";
  ASSERT_EQ(std::system(damage.c_str()), 0) << damage;
  const auto r = run_rescue("campaign run " + campaign().string() + " --out " + damaged.string() +
                            " --resume");
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find(db + ": runs row 2 (run 1): column seed: expected the run's seed"),
            std::string::npos)
      << r.err;
}

TEST_F(SmallCampaign, ShownScenarioRerunsToTheRowsFingerprint) {
  const auto rows = csv_rows(reference());
  for (std::size_t run : {std::size_t{3}, std::size_t{kRuns - 1}}) {
    const auto shown =
        run_rescue("campaign show " + (dir() / "jobs1").string() + " --run " + std::to_string(run));
    ASSERT_EQ(shown.status, 0) << shown.err;
    const json scenario = json::parse(shown.out);
    EXPECT_EQ(scenario["seed"].get<std::string>(), column(rows, run, "seed"));
    EXPECT_TRUE(scenario["network"]["dos"].contains("bernoulli"));
    const auto file = dir() / ("run-" + std::to_string(run) + ".json");
    std::ofstream(file) << shown.out;
    const auto rerun = run_rescue("run " + file.string());
    ASSERT_EQ(rerun.status, 0) << rerun.err;
    EXPECT_EQ(json::parse(rerun.out)["fingerprint"], column(rows, run, "fingerprint"));
  }
  const auto missing = run_rescue("campaign show " + (dir() / "jobs1").string() + " --run 100000");
  EXPECT_EQ(missing.status, 2);
  EXPECT_NE(missing.err.find("not stored"), std::string::npos) << missing.err;
}

TEST_F(SmallCampaign, PlotsAMetricAgainstTheSweptValue) {
  if (std::system("/usr/bin/python3 -c 'import matplotlib' >/dev/null 2>&1") != 0)
    GTEST_SKIP() << "no matplotlib for /usr/bin/python3";
  const auto stem = dir() / "detection";
  const auto r =
      run_rescue("campaign plot " + (dir() / "jobs1").string() +
                 " --x network.dos.bernoulli.p --y mean_time_to_detection -o " + stem.string());
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_GT(std::filesystem::file_size(stem.string() + ".png"), 1000u);
  EXPECT_GT(std::filesystem::file_size(stem.string() + ".pdf"), 1000u);
  const auto bad = run_rescue("campaign plot " + (dir() / "jobs1").string() +
                              " --x network.dos.bernoulli.p --y no_such_metric");
  EXPECT_EQ(bad.status, 2);
  EXPECT_NE(bad.err.find("no_such_metric"), std::string::npos) << bad.err;
  EXPECT_EQ(std::count(bad.err.begin(), bad.err.end(), '\n'), 1) << bad.err;
}

TEST(CampaignCli, HelpListsTheSubcommandsAndOptions) {
  const auto top = run_rescue("campaign --help");
  EXPECT_EQ(top.status, 0);
  for (const char* sub : {"run", "show", "status", "plot"})
    EXPECT_NE(top.out.find(sub), std::string::npos) << sub;
  const auto run = run_rescue("campaign run --help");
  for (const char* opt : {"--out", "--jobs", "--resume", "--traces", "--quiet"})
    EXPECT_NE(run.out.find(opt), std::string::npos) << opt;
}

TEST(CampaignCli, BadCampaignsExitTwoBeforeAnyRun) {
  const auto dir = scratch("bad_campaigns");
  const json good = read_json(acceptance_campaign(dir, 2).string());
  struct Case {
    const char* name;
    std::function<void(json&)> mutate;
    const char* where;
  };
  const std::vector<Case> cases = {
      {"unknown_path",
       [](json& c) {
         c["sweep"] = {{"network.dos.bernouli.p", {0.1}}};
       },
       "sweep[\"network.dos.bernouli.p\"]"},
      {"empty_list", [](json& c) { c["sweep"]["network.dos.bernoulli.p"] = json::array(); },
       "sweep[\"network.dos.bernoulli.p\"]"},
      {"uniform",
       [](json& c) {
         c["randomize"]["agents.position"] = {{"uniform", {10, 0}}};
       },
       "randomize[\"agents.position\"].uniform"},
      {"normal",
       [](json& c) {
         c["randomize"]["agents.position"] = {{"normal", {5, -1}}};
       },
       "randomize[\"agents.position\"].normal[1]"},
      {"repetitions", [](json& c) { c["repetitions"] = 0; }, "repetitions"},
      {"bad_point",
       [](json& c) {
         c["sweep"]["network.dos.bernoulli.p"] = {0.1, 1.5};
       },
       "point 1 {network.dos.bernoulli.p=1.5}"},
  };
  for (const auto& c : cases) {
    json j = good;
    c.mutate(j);
    const auto file = dir / (std::string(c.name) + ".json");
    std::ofstream(file) << j.dump(1);
    const auto out = dir / (std::string(c.name) + "_out");
    const auto r = run_rescue("campaign run " + file.string() + " --out " + out.string());
    EXPECT_EQ(r.status, 2) << c.name << ": " << r.err;
    EXPECT_NE(r.err.find(file.string()), std::string::npos) << r.err;
    EXPECT_NE(r.err.find(c.where), std::string::npos) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_TRUE(r.out.empty()) << r.out;
    EXPECT_FALSE(std::filesystem::exists(out)) << c.name << ": nothing may be written";
    if (c.name == std::string("unknown_path") && !mpirun().empty()) {
      const auto m = run_rescue(
          "campaign run " + file.string() + " --out " + out.string(),
          "ASAN_OPTIONS=detect_leaks=0 " + mpirun() + " -np 2 --oversubscribe --allow-run-as-root");
      EXPECT_NE(m.status, 0);
      const std::string ours = "rescue: ";
      std::size_t lines = 0;
      for (std::size_t at = m.err.find(ours); at != std::string::npos;
           at = m.err.find(ours, at + 1))
        ++lines;
      EXPECT_EQ(lines, 1u) << "one rank reports: " << m.err;
      EXPECT_FALSE(std::filesystem::exists(out));
    }
  }
}

TEST(CampaignCli, FailedRunsAreRowsWithTheirError) {
  const auto dir = scratch("failing_runs");
  // Half the draws of gamma are negative, which the scenario refuses; this seed's
  // repetition 0 draws a positive one, so the campaign validates and runs.
  json c = read_json(acceptance_campaign(dir, 6).string());
  c["seed"] = 1;
  c["sweep"] = {{"network.dos.bernoulli.p", {0.2}}};
  c["randomize"]["control.gamma"] = {{"choice", {3.0, -3.0}}};
  const auto file = dir / "c.json";
  std::ofstream(file) << c.dump();
  const auto r =
      run_rescue("campaign run " + file.string() + " --out " + (dir / "out").string() + " --quiet");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto rows = csv_rows(dir / "out" / "results.csv");
  ASSERT_EQ(rows.size(), 7u);
  int failed = 0;
  for (std::size_t k = 0; k < 6; ++k) {
    const json scenario = json::parse(
        run_rescue("campaign show " + (dir / "out").string() + " --run " + std::to_string(k)).out);
    const bool negative = scenario["control"]["gamma"].get<double>() < 0;
    const std::string error = column(rows, k, "error");
    EXPECT_EQ(negative, !error.empty()) << error;
    EXPECT_EQ(negative, column(rows, k, "fingerprint").empty());
    if (negative) {
      EXPECT_NE(error.find("control.gamma"), std::string::npos) << error;
    }
    failed += negative;
  }
  EXPECT_GT(failed, 0) << "choose a seed whose draws include a negative gamma";
  EXPECT_EQ(json::parse(r.out)["failed"], failed);
  EXPECT_EQ(read_json((dir / "out" / "summary.json").string())["points"][0]["failures"], failed);
}

TEST(CampaignCli, TracesMatchARerunOfTheShownScenario) {
  const auto dir = scratch("campaign_traces");
  const auto file = acceptance_campaign(dir, 1);
  const auto out = dir / "out";
  const auto r =
      run_rescue("campaign run " + file.string() + " --out " + out.string() + " --traces --quiet");
  ASSERT_EQ(r.status, 0) << r.err;
  for (int run = 0; run < 5; ++run)
    EXPECT_TRUE(
        std::filesystem::exists(out / "traces" / ("run-" + std::to_string(run) + ".jsonl")));
  std::ofstream(dir / "run-2.json") << run_rescue("campaign show " + out.string() + " --run 2").out;
  const auto rerun = run_rescue("run " + (dir / "run-2.json").string() + " --trace " +
                                (dir / "run-2.jsonl").string());
  ASSERT_EQ(rerun.status, 0) << rerun.err;
  EXPECT_EQ(slurp(out / "traces" / "run-2.jsonl"), slurp(dir / "run-2.jsonl"));
}

TEST(CampaignCli, RocFigureOfANoisyThresholdSweep) {
  if (std::system("/usr/bin/python3 -c 'import matplotlib' >/dev/null 2>&1") != 0)
    GTEST_SKIP() << "no matplotlib for /usr/bin/python3";
  const auto dir = scratch("campaign_roc");
  json c = read_json(source_dir() + "/experiments/campaigns/example1_roc.json");
  c["scenario"] = paper("example1.json");
  c["repetitions"] = 2;
  c["sweep"]["detector.threshold.value"] = {0.3, 1.0, 8.0};
  std::ofstream(dir / "roc.json") << c.dump();
  ASSERT_EQ(run_rescue("campaign run " + (dir / "roc.json").string() + " --out " +
                       (dir / "out").string() + " --quiet")
                .status,
            0);
  const auto r =
      run_rescue("campaign plot " + (dir / "out").string() + " --x detector.threshold.value --roc");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_GT(std::filesystem::file_size(dir / "out" / "roc.png"), 1000u);
  EXPECT_GT(std::filesystem::file_size(dir / "out" / "roc.pdf"), 1000u);
  // Times to detection run from each attack's start: never negative.
  const auto rows = csv_rows(dir / "out" / "results.csv");
  const auto column = std::find(rows[0].begin(), rows[0].end(), "mean_time_to_detection");
  ASSERT_NE(column, rows[0].end());
  const auto k = static_cast<std::size_t>(column - rows[0].begin());
  for (std::size_t r = 1; r < rows.size(); ++r) {
    if (rows[r].at(k).empty()) continue;
    EXPECT_GE(std::stod(rows[r].at(k)), 0.0) << "run " << rows[r][0];
  }
  // An ROC needs a threshold on its x axis.
  const auto off =
      run_rescue("campaign plot " + (dir / "out").string() + " --x agents.count --roc");
  EXPECT_EQ(off.status, 2);
  EXPECT_NE(off.err.find("--x: --roc needs a swept threshold parameter"), std::string::npos)
      << off.err;
}

// DIR/scenario.json naming two files beside it: a mode's graph file (g4.json) and an
// attack's samples (attack.csv).
void write_scenario_with_files(const std::filesystem::path& dir) {
  for (const char* f : {"g4.json", "attack.csv"})
    std::filesystem::copy_file(source_dir() + "/fuzz/data/" + f, dir / f);
  json sc = read_json(source_dir() + "/fuzz/seeds/scenario/files_and_generators.json");
  sc["network"]["modes"] =
      json::array({json{{"file", "g4.json"}}, json{{"generate", {{"kind", "complete"}}}}});
  sc["network"]["schedule"]["switches"] =
      json::array({json{{"time", 0.0}, {"mode", 0}}, json{{"time", 1.0}, {"mode", 1}}});
  std::ofstream(dir / "scenario.json") << sc.dump();
}

// A campaign's identity covers the files its scenarios name: edit a mode's graph file
// or an attack's samples between two runs and --resume refuses, naming the file,
// instead of mixing rows of both versions; with the file restored it resumes again.
TEST(CampaignCli, ResumeRefusesWhenAReferencedFileChanged) {
  const auto dir = scratch("campaign_inputs");
  write_scenario_with_files(dir);
  std::ofstream(dir / "campaign.json") << json{
      {"name", "inputs"},
      {"scenario", "scenario.json"},
      {"repetitions", 2},
      {"seed", 1}}.dump();
  const std::string run = "campaign run " + (dir / "campaign.json").string() + " --out " +
                          (dir / "out").string() + " --quiet";
  ASSERT_EQ(run_rescue(run).status, 0);
  const auto unchanged = run_rescue(run + " --resume");
  EXPECT_EQ(unchanged.status, 0) << unchanged.err;
  // The same campaign by another spelling, from another working directory.
  const auto elsewhere = run_rescue("campaign run campaign.json --out ./out/ --quiet --resume",
                                    "cd " + dir.string() + " &&");
  EXPECT_EQ(elsewhere.status, 0) << elsewhere.err;

  for (const auto& [file, edit] :
       {std::pair<std::string, std::string>{
            "g4.json", "{\"nodes\": 4, \"edges\": [[0, 1], [1, 2], [2, 3], [0, 3]]}"},
        {"attack.csv", "time,value\n0,0\n0.5,3\n"}}) {
    SCOPED_TRACE(file);
    std::ifstream in(dir / file);
    const std::string original(std::istreambuf_iterator<char>(in), {});
    in.close();
    std::ofstream(dir / file) << edit;
    const auto r = run_rescue(run + " --resume");
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.err.find((dir / file).string() + ": changed since the campaign"), std::string::npos)
        << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    std::ofstream(dir / file) << original;
    const auto restored = run_rescue(run + " --resume");
    EXPECT_EQ(restored.status, 0) << restored.err;
  }
}

// Files that only draws name (randomize over mode files) are in the identity too: a run
// after the first repetition may use them.
TEST(CampaignCli, ResumeCoversFilesThatOnlyDrawsName) {
  const auto dir = scratch("campaign_drawn_inputs");
  write_scenario_with_files(dir);
  std::ofstream(dir / "g4b.json") << "{\"nodes\": 4, \"edges\": [[0, 1], [1, 2], [2, 3]]}";
  std::ofstream(dir / "campaign.json")
      << json{{"name", "drawn"},
              {"scenario", "scenario.json"},
              {"repetitions", 6},
              {"seed", 3},
              {"randomize", {{"network.modes[0].file", {{"choice", {"g4.json", "g4b.json"}}}}}}}
             .dump();
  const std::string run = "campaign run " + (dir / "campaign.json").string() + " --out " +
                          (dir / "out").string() + " --quiet";
  ASSERT_EQ(run_rescue(run).status, 0);
  for (const char* file : {"g4.json", "g4b.json"}) {
    SCOPED_TRACE(file);
    std::ifstream in(dir / file);
    const std::string original(std::istreambuf_iterator<char>(in), {});
    in.close();
    std::ofstream(dir / file) << "{\"nodes\": 4, \"edges\": [[0, 1], [1, 2], [2, 3], [0, 3]]}";
    const auto r = run_rescue(run + " --resume");
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.err.find((dir / file).string() + ": changed since the campaign"), std::string::npos)
        << r.err;
    std::ofstream(dir / file) << original;
  }
}

// A campaign's outputs are checked before its first run, and never overwrite its inputs.
TEST(CampaignCli, OutputsAreCheckedBeforeAnyRunAndSpareTheInputs) {
  const auto dir = scratch("campaign_outputs");
  namespace fs = std::filesystem;
  fs::copy_file(source_dir() + "/docs/examples/first.json", dir / "summary.json");
  json c = read_json(source_dir() + "/docs/examples/first_campaign.json");
  c["scenario"] = "summary.json";
  std::ofstream(dir / "c.json") << c.dump();
  const auto over = run_rescue("campaign run " + (dir / "c.json").string() + " --out " +
                               dir.string() + " --quiet");
  EXPECT_EQ(over.status, 2);
  EXPECT_NE(over.err.find("--out: names the same file as the base scenario"), std::string::npos)
      << over.err;
  fs::create_directories(dir / "o" / "results.csv");
  const auto blocked = run_rescue("campaign run " + (dir / "c.json").string() + " --out " +
                                  (dir / "o").string() + " --quiet");
  EXPECT_EQ(blocked.status, 2);
  EXPECT_NE(blocked.err.find("results.csv: --out: is a directory"), std::string::npos)
      << blocked.err;
  EXPECT_FALSE(fs::exists(dir / "o" / "results.sqlite")) << "runs were stored before the refusal";
  EXPECT_EQ(read_json((dir / "summary.json").string())["name"],
            read_json(source_dir() + "/docs/examples/first.json")["name"]);
}
