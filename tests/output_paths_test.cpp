// Every output path is checked before the run (exit 2, one line, nothing written),
// non-regular targets are written in place, and a signal leaves no temporary behind.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <fstream>
#include <random>
#include <set>
#include <thread>

#include "core/output_file.hpp"
#include "support.hpp"

using namespace rescue::test_support;
namespace fs = std::filesystem;

namespace {

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// Files in `dir` other than those listed.
std::vector<std::string> extra_files(const fs::path& dir, const std::set<std::string>& known) {
  std::vector<std::string> out;
  for (const auto& e : fs::directory_iterator(dir))
    if (!known.count(e.path().filename().string())) out.push_back(e.path().filename().string());
  return out;
}

// `rescue --log-level info` logs "running" as the run starts: its absence shows the
// refusal came first.
void expect_refused_before_run(const Command& r, const std::string& message) {
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find(message), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("running"), std::string::npos) << "refused only after the run: " << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_TRUE(r.out.empty()) << "the summary went out although the outputs were bad";
}

const std::string kScenario = paper("example1_free.json");

}  // namespace

TEST(OutputPaths, EachRuleIsCheckedBeforeTheRun) {
  const auto dir = scratch("output_paths");
  { std::ofstream(dir / "afile") << "keep me"; }
  fs::create_directories(dir / "adir");
  const std::string d = dir.string() + "/";
  const std::string run = "--log-level info run " + kScenario;
  struct Case {
    std::string args, message;
  };
  const std::vector<Case> cases = {
      {" --out " + d + "afile", "afile: --out: exists and is not a directory"},
      {" --trace " + d + "adir", "adir: --trace: is a directory"},
      {" --trace " + d + "no/such/t.jsonl", "--trace: directory " + d + "no/such does not exist"},
      {" --trace " + d + "t.jsonl --samples " + d + "t.jsonl --sample-dt 0.5",
       "--samples: names the same file as --trace"},
      {" --trace " + d + "t.jsonl --residuals " + d + "adir/../t.jsonl",
       "--residuals: names the same file as --trace"},
      {" --trace " + kScenario, "--trace: names the same file as the scenario"},
      // Spellings of one new file: relative against absolute, through "..".
      {" --trace " + fs::relative(dir / "n.csv").string() + " --samples " + d +
           "n.csv --sample-dt 0.5",
       "--samples: names the same file as --trace"},
      {" --out " + d + "new --trace " + d + "adir/../new/./summary.json",
       "--out: names the same file as --trace"},
      {" --out " + d + "o --trace " + d + "o/summary.json",
       "--out: names the same file as --trace"},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.args);
    expect_refused_before_run(run_rescue(run + c.args), c.message);
  }
  const auto empty = run_rescue(run + " --trace ''");  // not "no trace"
  EXPECT_EQ(empty.status, 2);
  EXPECT_NE(empty.err.find("--trace: expected a file name"), std::string::npos) << empty.err;
  EXPECT_EQ(empty.err.find("running"), std::string::npos) << empty.err;
  EXPECT_EQ(slurp(dir / "afile"), "keep me");
  EXPECT_TRUE(fs::is_empty(dir / "adir"));
  EXPECT_EQ(extra_files(dir, {"afile", "adir"}), std::vector<std::string>{});
}

TEST(OutputPaths, AnUnwritableDirectoryIsFoundBeforeTheRun) {
  const auto dir = scratch("output_paths_ro");
  fs::create_directories(dir / "ro");
  const auto r_x = fs::perms::owner_read | fs::perms::owner_exec | fs::perms::group_read |
                   fs::perms::group_exec | fs::perms::others_read | fs::perms::others_exec;
  fs::permissions(dir / "ro", r_x);
  Command r;
  if (::geteuid() != 0) {
    r = run_rescue("--log-level info run " + kScenario + " --trace " +
                   (dir / "ro" / "t.jsonl").string());
  } else {
    // Root may write anywhere: run a copy of rescue as the unprivileged user nobody (the
    // copy, because the build tree may sit in a directory only root can enter).
    fs::copy_file(RESCUE_BINARY, dir / "rescue");
    fs::copy_file(kScenario, dir / "s.json");
    fs::permissions(dir, r_x | fs::perms::owner_write);
    const std::string err = (dir / "err.txt").string();
    const int rc = std::system(("setpriv --reuid=65534 --regid=65534 --clear-groups " +
                                (dir / "rescue").string() + " --log-level info run " +
                                (dir / "s.json").string() + " --trace " +
                                (dir / "ro" / "t.jsonl").string() + " >/dev/null 2>" + err)
                                   .c_str());
    r = {WIFEXITED(rc) ? WEXITSTATUS(rc) : -1, "", slurp(err)};
  }
  fs::permissions(dir / "ro", fs::perms::owner_all);
  expect_refused_before_run(r, "--trace: cannot create a file in");
  EXPECT_TRUE(fs::is_empty(dir / "ro"));
}

// A FIFO stays a FIFO: written in place (a reader gets exactly the trace a regular file
// gets), or refused at once when nobody reads it, instead of blocking forever.
TEST(OutputPaths, AFifoIsWrittenInPlaceNeverReplaced) {
  const auto dir = scratch("output_paths_fifo");
  const auto fifo = dir / "trace.fifo";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  expect_refused_before_run(
      run_rescue("--log-level info run " + kScenario + " --trace " + fifo.string()),
      "FIFO has no reader");

  const int reader = ::open(fifo.c_str(), O_RDONLY | O_NONBLOCK);
  ASSERT_GE(reader, 0);
  const int keep_open = ::open(fifo.c_str(), O_WRONLY);  // no EOF before rescue writes
  ASSERT_GE(keep_open, 0);
  ::fcntl(reader, F_SETFL, ::fcntl(reader, F_GETFL) & ~O_NONBLOCK);
  std::string received;
  std::thread drain([&] {
    char buf[65536];
    for (ssize_t n; (n = ::read(reader, buf, sizeof buf)) > 0;) received.append(buf, n);
  });
  const auto r = run_rescue("run " + kScenario + " --trace " + fifo.string());
  ::close(keep_open);
  drain.join();
  ::close(reader);
  EXPECT_EQ(r.status, 0) << r.err;
  struct stat st {};
  ASSERT_EQ(::lstat(fifo.c_str(), &st), 0);
  EXPECT_TRUE(S_ISFIFO(st.st_mode)) << "the FIFO was replaced by a regular file";

  ASSERT_EQ(run_rescue("run " + kScenario + " --trace " + (dir / "t.jsonl").string()).status, 0);
  EXPECT_GT(received.size(), 1000u);
  EXPECT_EQ(received, slurp(dir / "t.jsonl"));
  EXPECT_EQ(extra_files(dir, {"trace.fifo", "t.jsonl"}), std::vector<std::string>{});
}

// A symbolic link is followed: its target gets the output, the link stays a link. A link
// through /proc (what /dev/stdout is) is written in place: renaming onto the file behind
// the descriptor would cut the descriptor off.
TEST(OutputPaths, ASymbolicLinkIsFollowedNeverReplaced) {
  const auto dir = scratch("output_paths_links");
  fs::create_symlink("target.jsonl", dir / "link.jsonl");
  ASSERT_EQ(run_rescue("run " + kScenario + " --trace " + (dir / "link.jsonl").string()).status, 0);
  EXPECT_TRUE(fs::is_symlink(dir / "link.jsonl"));
  ASSERT_EQ(run_rescue("run " + kScenario + " --trace " + (dir / "plain.jsonl").string()).status,
            0);
  EXPECT_EQ(slurp(dir / "target.jsonl"), slurp(dir / "plain.jsonl"));

  fs::create_symlink("/proc/self/fd/1", dir / "stdout");
  const auto r = run_rescue("run " + kScenario + " --trace " + (dir / "stdout").string());
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(fs::is_symlink(dir / "stdout"));
  EXPECT_EQ(extra_files(dir, {"link.jsonl", "target.jsonl", "plain.jsonl", "stdout"}),
            std::vector<std::string>{});
}

// SIGTERM, SIGINT and SIGHUP in the middle of a run: the process ends by the signal and
// leaves neither the outputs, nor their .rescue-PID-K.tmp temporaries, nor the --out
// directory it created.
TEST(OutputPaths, ASignalLeavesNoTemporaryFile) {
  const auto dir = scratch("output_paths_signal");
  auto long_run = read_json(paper("example1.json"));
  long_run["horizon"] = 20000.0;  // seconds of work, so the signal lands mid-run
  { std::ofstream(dir / "long.json") << long_run.dump(); }
  for (const int sig : {SIGTERM, SIGINT, SIGHUP}) {
    SCOPED_TRACE(sig);
    const std::string trace = (dir / "t.jsonl").string(), samples = (dir / "s.csv").string();
    const pid_t child = ::fork();
    ASSERT_GE(child, 0);
    if (child == 0) {
      ::freopen("/dev/null", "w", stdout);
      ::execl(RESCUE_BINARY, RESCUE_BINARY, "run", (dir / "long.json").c_str(), "--trace",
              trace.c_str(), "--samples", samples.c_str(), "--sample-dt", "0.5", "--out",
              (dir / "new" / "out").c_str(), nullptr);
      ::_exit(127);
    }
    // The first temporary the run opens (DIR/summary.json's), in the --out directory.
    const std::string temp =
        (dir / "new" / "out" / ".rescue-").string() + std::to_string(child) + "-0.tmp";
    const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(60);
    while (!fs::exists(temp) && std::chrono::steady_clock::now() < give_up)
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    ASSERT_TRUE(fs::exists(temp)) << "the run never opened its trace";
    std::this_thread::sleep_for(std::chrono::milliseconds(200));  // well inside the run
    ::kill(child, sig);
    int status = 0;
    ASSERT_EQ(::waitpid(child, &status, 0), child);
    ASSERT_TRUE(WIFSIGNALED(status)) << "finished before the signal; status " << status;
    EXPECT_EQ(WTERMSIG(status), sig);
    EXPECT_EQ(extra_files(dir, {"long.json"}), std::vector<std::string>{});
  }
}

// File names are bytes, JSON is UTF-8: core::utf8_path must keep exactly the strings
// nlohmann::json can write, and turn every other one into one it can.
TEST(OutputPaths, Utf8PathKeepsWhatJsonCanWriteAndEscapesTheRest) {
  std::mt19937 rng(7);
  const std::string alphabet("a/\x7f\xc0\xc1\xc2\xa0\x80\xbf\xe0\xed\x9f\xf0\x90\xf4\x8f\xf5\xff",
                             19);
  for (int k = 0; k < 20000; ++k) {
    std::string s;
    for (int n = rng() % 7; n > 0; --n) s += alphabet[rng() % alphabet.size()];
    bool json_ok = true;
    try {
      (void)nlohmann::json(s).dump();
    } catch (const nlohmann::json::type_error&) {
      json_ok = false;
    }
    const std::string u = rescue::core::utf8_path(s);
    EXPECT_EQ(u == s, json_ok) << nlohmann::json(u).dump();
    EXPECT_NO_THROW((void)nlohmann::json(u).dump());
  }
  EXPECT_EQ(rescue::core::utf8_path("out\xff/r\xc3\xa9sultats"), "out\\xff/r\xc3\xa9sultats");
}

// A campaign --out that is not valid UTF-8 runs, and its JSON report names it escaped.
TEST(OutputPaths, ANonUtf8OutDirectoryIsEscapedInTheReport) {
  const auto dir = scratch("output_paths_utf8");
  const std::string out = (dir / "r\xff").string();
  const auto r = run_rescue("campaign run " + source_dir() +
                            "/docs/examples/first_campaign.json --quiet --out '" + out + "'");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto report = nlohmann::json::parse(r.out);
  EXPECT_EQ(report["results"], (dir / "r\\xff" / "results.csv").string());
  EXPECT_TRUE(fs::exists(fs::path(out) / "results.csv"));
}
