// A damaged results store is never used (issue 28): `campaign run --resume`, `show` and
// `status` check the whole store first (experiments/campaign/store_check.hpp) and refuse
// one that fails with exit 2 and one line naming the store and the first bad key or row,
// before anything is written. Each case takes a real store written by the CLI, cut to a
// partial one (so that --resume would have runs to do), damages a copy with SQLite or by
// overwriting bytes, runs the CLI on it, and checks that the store's bytes are unchanged.
#include <gtest/gtest.h>
#include <sqlite3.h>

#include <fstream>
#include <random>

#include "support.hpp"

using namespace rescue::test_support;
namespace fs = std::filesystem;

namespace {

std::string bytes_of(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

// first_campaign.json (3 points x 5 repetitions = 15 runs), run once by the CLI; its store
// is then cut to the first 10 runs.
class DamagedStore : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new fs::path(scratch("campaign_store"));
    for (const char* f : {"first.json", "first_campaign.json"})
      fs::copy_file(source_dir() + "/docs/examples/" + f, *dir_ / f);
    const auto r = run_rescue("campaign run " + campaign() + " --out " + (*dir_ / "full").string() +
                              " --jobs 1 --quiet");
    ASSERT_EQ(r.status, 0) << r.err;
  }
  static void TearDownTestSuite() { delete dir_; }

  static std::string campaign() { return (*dir_ / "first_campaign.json").string(); }
  static const fs::path& dir() { return *dir_; }

  // A copy of the store in DIR/<name>/ with runs 10 to 14 missing, then `sql` applied.
  static fs::path partial_store(const std::string& name, const std::string& sql = "") {
    const fs::path out = *dir_ / name;
    fs::create_directories(out);
    fs::copy_file(*dir_ / "full" / "results.sqlite", out / "results.sqlite");
    sqlite3* db = nullptr;
    EXPECT_EQ(sqlite3_open((out / "results.sqlite").string().c_str(), &db), SQLITE_OK);
    for (const std::string& s : {std::string("DELETE FROM runs WHERE run >= 10"), sql}) {
      char* error = nullptr;
      EXPECT_EQ(sqlite3_exec(db, s.c_str(), nullptr, nullptr, &error), SQLITE_OK)
          << s << ": " << (error ? error : "");
      sqlite3_free(error);
    }
    EXPECT_EQ(sqlite3_close(db), SQLITE_OK);  // checkpointed: the whole store is in the file
    EXPECT_FALSE(fs::exists(out / "results.sqlite-wal"));
    return out;
  }

  // `command` (with DIR for the store's folder) exits 2 with one line naming the store
  // and holding `fragment`, prints nothing on stdout, and leaves the store's bytes as they
  // were and no results.csv or summary.json.
  static void expect_refused(const fs::path& out, const std::string& command,
                             const std::string& fragment) {
    SCOPED_TRACE(command);
    const std::string store = (out / "results.sqlite").string();
    const std::string before = bytes_of(store);
    std::string line = command;
    line.replace(line.find("DIR"), 3, out.string());
    const auto r = run_rescue(line);
    EXPECT_EQ(r.status, 2) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_EQ(r.err.rfind("rescue: " + store + ": ", 0), 0u) << r.err;
    EXPECT_NE(r.err.find(fragment), std::string::npos) << r.err;
    EXPECT_EQ(r.out, "");
    EXPECT_EQ(bytes_of(store), before) << "the refused store was written";
    EXPECT_FALSE(fs::exists(out / "results.csv"));
    EXPECT_FALSE(fs::exists(out / "summary.json"));
  }

  // Refused alike by every command that opens the store.
  static void expect_every_command_refuses(const fs::path& out, const std::string& fragment) {
    for (const std::string& command :
         {"campaign run " + campaign() + " --out DIR --resume --quiet",
          "campaign run " + campaign() + " --out DIR --quiet", std::string("campaign status DIR"),
          std::string("campaign show DIR --run 0")})
      expect_refused(out, command, fragment);
  }

 private:
  static fs::path* dir_;
};
fs::path* DamagedStore::dir_ = nullptr;

}  // namespace

// The partial store itself is sound: --resume runs the five missing runs. (So the
// refusals below are the damage's.)
TEST_F(DamagedStore, AnUndamagedPartialStoreResumes) {
  const auto out = partial_store("sound");
  const auto r =
      run_rescue("campaign run " + campaign() + " --out " + out.string() + " --resume --quiet");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(nlohmann::json::parse(r.out)["ran"], 5);
}

// 4 KiB of garbage over a middle page: --resume used to exit 0 and write into it.
TEST_F(DamagedStore, GarbageOverAPageFailsSqlitesIntegrityCheck) {
  const auto out = partial_store("garbage");
  const auto file = out / "results.sqlite";
  const auto pages = fs::file_size(file) / 4096;
  ASSERT_GE(pages, 4u);
  std::mt19937 random(28);
  std::string garbage(4096, '\0');
  for (char& c : garbage) c = static_cast<char>(random());
  std::fstream f(file, std::ios::in | std::ios::out | std::ios::binary);
  f.seekp(static_cast<std::streamoff>(pages / 2 * 4096));
  f.write(garbage.data(), static_cast<std::streamsize>(garbage.size()));
  f.close();
  expect_every_command_refuses(out, "damaged database file (SQLite integrity_check: ");
}

// A header declaring a newer write format (byte 18 above 2): SQLite opens the store and
// reads it, and refuses the first write. --resume used to start and stop at its first
// commit with exit 1; the store is now refused for writing before any run (show and
// status, which only read, still work).
TEST_F(DamagedStore, AHeaderThatForbidsWritingIsRefusedBeforeAnyRun) {
  for (const char version : {3, 4}) {
    const auto out = partial_store("write_version_" + std::to_string(version));
    std::fstream f(out / "results.sqlite", std::ios::in | std::ios::out | std::ios::binary);
    f.seekp(18);
    f.write(&version, 1);
    f.close();
    expect_refused(out, "campaign run " + campaign() + " --out DIR --resume --quiet",
                   "cannot be opened for writing: ");
    EXPECT_EQ(run_rescue("campaign status " + out.string()).status, 0);
  }
}

// Rows that do not fit the campaign: run 999 of 15 (results.csv got a 16th row and
// summary.json "finished: 16 of 15"), point 7 of 3 (summary.json's points came out empty),
// seed "-5x" (read as 18446744073709551611), a metric that is not a number (--resume ran
// and committed the missing runs, then exited 2 with a raw JSON parser message).
TEST_F(DamagedStore, RowsThatDoNotFitTheCampaignAreRefusedNamingTheRow) {
  struct Case {
    const char* name;
    const char* sql;
    const char* fragment;
  };
  for (const Case& c : std::vector<Case>{
           {"run_999", "UPDATE runs SET run = 999 WHERE run = 9",
            "runs row 10 (run 999): expected a run index below 15"},
           {"point_7", "UPDATE runs SET point = 7 WHERE run = 3",
            "runs row 4 (run 3): column point: expected 0 (run 3 of 5 repetitions per point), "
            "got 7"},
           {"seed", "UPDATE runs SET seed = '-5x' WHERE run = 2",
            "runs row 3 (run 2): column seed: expected the run's seed, a decimal unsigned 64-bit "
            "integer, got \"-5x\""},
           {"metric", "UPDATE runs SET detected_pairs = 'abc' WHERE run = 4",
            "runs row 5 (run 4): column detected_pairs: expected a count (an integer >= 0), got "
            "\"abc\""},
           {"adversaries", "UPDATE runs SET adversaries = '[4,' WHERE run = 4",
            "runs row 5 (run 4): column adversaries: expected a JSON array of agent ids"},
           {"failed_with_metrics", "UPDATE runs SET has_metrics = 0 WHERE run = 1",
            "runs row 2 (run 1): column adversaries: expected NULL in a failed run"},
           {"sweep_values", "UPDATE runs SET sweep_values = '{\"x\": 1}' WHERE run = 1",
            "runs row 2 (run 1): column sweep_values: expected a JSON object of the swept paths"},
           {"scenario", "UPDATE runs SET scenario = '{\"name\": ' WHERE run = 0",
            "runs row 1 (run 0): column scenario: expected the run's resolved scenario as a JSON "
            "object"},
       }) {
    SCOPED_TRACE(c.name);
    expect_every_command_refuses(partial_store(c.name, c.sql), c.fragment);
  }
}

// Damaged meta values name their key and what was expected (was "meta: damaged campaign
// metadata: stoull").
TEST_F(DamagedStore, DamagedMetadataNamesTheKey) {
  struct Case {
    const char* name;
    const char* sql;
    const char* fragment;
  };
  for (const Case& c : std::vector<Case>{
           {"meta_runs", "UPDATE meta SET value = 'x' WHERE key = 'runs'",
            "meta.runs: expected the number of runs, a decimal integer from 1 to 10000000, got "
            "\"x\""},
           {"meta_product", "UPDATE meta SET value = '16' WHERE key = 'runs'",
            "meta.runs: expected points x repetitions = 15, got 16"},
           {"meta_sweep", "UPDATE meta SET value = '{' WHERE key = 'sweep'",
            "meta.sweep: expected a JSON array of distinct swept paths"},
           {"meta_missing", "DELETE FROM meta WHERE key = 'repetitions'",
            "meta.repetitions: missing"},
           {"meta_unknown", "INSERT INTO meta VALUES ('colour', 'red')", "meta: unknown key"},
       }) {
    SCOPED_TRACE(c.name);
    expect_every_command_refuses(partial_store(c.name, c.sql), c.fragment);
  }
  // Counts that agree with each other and with the rows, but not with the campaign: only
  // --resume, which has the campaign, can tell.
  const auto out = partial_store("meta_points",
                                 "UPDATE meta SET value = '4' WHERE key = 'points';"
                                 "UPDATE meta SET value = '20' WHERE key = 'runs'");
  expect_refused(out, "campaign run " + campaign() + " --out DIR --resume --quiet",
                 "meta.runs: expected 15 (the campaign's), got 20");
}

// Not a store at all: a directory or an empty file (were "holds the results of an earlier
// campaign run" and, with --resume, exit 1 "unable to open database file").
TEST_F(DamagedStore, ADirectoryOrAnEmptyFileIsNoStore) {
  const auto folder = dir() / "folder";
  fs::create_directories(folder / "results.sqlite");
  const auto empty = dir() / "empty";
  fs::create_directories(empty);
  std::ofstream(empty / "results.sqlite").close();
  for (const auto& [out, fragment] :
       {std::pair{folder, "is a directory, not a campaign results database"},
        std::pair{empty, "is an empty file, not a campaign results database"}})
    for (const std::string& command :
         {"campaign run " + campaign() + " --out DIR --resume --quiet",
          "campaign run " + campaign() + " --out DIR --quiet", std::string("campaign status DIR"),
          std::string("campaign show DIR --run 0")}) {
      SCOPED_TRACE(command);
      std::string line = command;
      line.replace(line.find("DIR"), 3, out.string());
      const auto r = run_rescue(line);
      EXPECT_EQ(r.status, 2) << r.err;
      EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
      EXPECT_NE(r.err.find((out / "results.sqlite").string() + ": " + fragment), std::string::npos)
          << r.err;
      EXPECT_FALSE(fs::exists(out / "results.csv"));
    }
  EXPECT_TRUE(fs::is_directory(folder / "results.sqlite"));
  EXPECT_EQ(fs::file_size(empty / "results.sqlite"), 0u);
}

// `show --run -1` printed run 18446744073709551615 as "not stored" (every integer option
// is read whole by tools/option_values).
TEST_F(DamagedStore, ShowRefusesARunNumberThatIsNoNaturalNumber) {
  const auto out = partial_store("show");
  for (const char* run : {"-1", "1.5", "x", "99999999999999999999"}) {
    SCOPED_TRACE(run);
    const auto r = run_rescue("campaign show " + out.string() + " --run " + run);
    EXPECT_EQ(r.status, 2) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_NE(r.err.find("--run: expected a non-negative decimal integer"), std::string::npos)
        << r.err;
    EXPECT_EQ(r.out, "");
  }
  const auto shown = run_rescue("campaign show " + out.string() + " --run 3");
  EXPECT_EQ(shown.status, 0) << shown.err;
}
