// End to end: the `rescue graph` commands as a user runs them.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "graph/generators.hpp"
#include "graph/io.hpp"
#include "graph/metrics.hpp"

namespace rescue::graph {
namespace {
namespace fs = std::filesystem;

struct Result {
  int status;
  std::string out, err;
};

class Cli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("rescue_cli_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  Result run(const std::string& args) {
    const auto out = dir_ / "stdout", err = dir_ / "stderr";
    const std::string cmd = std::string(RESCUE_BINARY) + " " + args + " > " + out.string() +
                            " 2> " + err.string() + " < /dev/null";
    const int raw = std::system(cmd.c_str());
    return {WIFEXITED(raw) ? WEXITSTATUS(raw) : -1, slurp(out), slurp(err)};
  }
  static std::string slurp(const fs::path& p) {
    std::ifstream in(p);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  }
  std::string file(const std::string& name, const std::string& bytes) {
    const auto p = (dir_ / name).string();
    std::ofstream(p, std::ios::binary) << bytes;
    return p;
  }
  // Exit status 2 and exactly one line on stderr that names the file and `where`.
  void expect_input_error(const std::string& args, const std::string& path,
                          const std::string& where) {
    const Result r = run(args);
    EXPECT_EQ(r.status, 2) << args;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_NE(r.err.find(path), std::string::npos) << r.err;
    EXPECT_NE(r.err.find(where), std::string::npos) << r.err;
  }
  fs::path dir_;
};

TEST_F(Cli, MetricsJsonMatchesLibrary) {
  const auto p = (dir_ / "fig6.json").string();
  ASSERT_EQ(run("graph generate leblanc-fig6 -o " + p).status, 0);
  const Result r = run("graph metrics " + p + " --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  const Metrics m = graph_metrics(leblanc2013_fig6());
  EXPECT_EQ(j["nodes"], 14);
  EXPECT_EQ(j["edges"], 31);
  EXPECT_NEAR(j["lambda2"].get<double>(), *m.lambda2, 1e-12);
  EXPECT_EQ(j["vertex_connectivity"], 2);
  EXPECT_EQ(j["edge_connectivity"], 2);
  EXPECT_EQ(j["min_degree"], 2);
  EXPECT_EQ(j["connected"], true);
  EXPECT_EQ(j["robustness"]["value"], 2);
  EXPECT_EQ(j["robustness"]["exact"], true);
  EXPECT_EQ(j["robustness"]["lower"], 2);
  EXPECT_EQ(j["robustness"]["upper"], 2);
  EXPECT_FALSE(j["robustness"]["witness"]["S1"].empty());
  const Result table = run("graph metrics " + p);
  EXPECT_EQ(table.status, 0);
  EXPECT_NE(table.out.find("r-robustness         2 (exact)"), std::string::npos) << table.out;
}

TEST_F(Cli, GenerateIsTheLibraryGenerator) {
  for (const char* ext : {".json", ".npy", ".graphml", ".dot"}) {
    const auto p = (dir_ / (std::string("g") + ext)).string();
    ASSERT_EQ(run("graph generate gnp -n 30 -p 0.3 --seed 11 -o " + p).status, 0);
    EXPECT_EQ(read_graph_file(p).edges, erdos_renyi(30, 0.3, 11).edges) << ext;
  }
  const auto q = (dir_ / "r.json").string();
  ASSERT_EQ(run("graph generate regular -n 20 -k 4 --seed 2 -o " + q).status, 0);
  EXPECT_EQ(read_graph_file(q).edges, random_regular(20, 4, 2).edges);
  ASSERT_EQ(run("graph generate bipartite -a 2 -b 3 -o " + q).status, 0);
  EXPECT_EQ(read_graph_file(q).edges, complete_bipartite(2, 3).edges);
}

TEST_F(Cli, TimeLimitReportsBounds) {
  const auto p = (dir_ / "dense.json").string();
  ASSERT_EQ(run("graph generate gnp -n 64 -p 0.5 --seed 4 -o " + p).status, 0);
  const Result r = run("graph metrics " + p + " --json --time-limit 0.05");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out)["robustness"];
  EXPECT_EQ(j["exact"], false);
  EXPECT_TRUE(j["value"].is_null());
  EXPECT_LE(j["lower"].get<int>(), j["upper"].get<int>());
}

TEST_F(Cli, BadGraphFilesExitTwoWithOneLine) {
  auto p = file("nonodes.json", R"({"edges": [[0, 1]]})");
  expect_input_error("graph metrics " + p, p, "nodes");
  p = file("loop.json", R"({"nodes": 3, "edges": [[0, 1], [2, 2]]})");
  expect_input_error("graph metrics " + p, p, "edges[1]");
  p = file("range.json", R"({"nodes": 2, "edges": [[0, 2]]})");
  expect_input_error("graph metrics --json " + p, p, "edges[0]");
  p = file("magic.npy", "not an npy file at all");
  expect_input_error("graph metrics " + p, p, "magic");
  p = (dir_ / "missing.json").string();
  expect_input_error("graph metrics " + p, p, "no such file");
  p = file("g.dot", "digraph { 0 -> 1 }");
  expect_input_error("graph metrics " + p, p, "directed");
}

TEST_F(Cli, FailedGenerateLeavesNoFile) {
  const auto p = (dir_ / "out.json").string();
  // Bad parameters are the command line's fault, whatever the output is called.
  expect_input_error("graph generate gnp -n 5 -p 1.5 -o " + p, "command line: graph generate",
                     "p must be in [0, 1]");
  expect_input_error("graph generate regular -n 5 -k 3 -o " + p, "command line: graph generate",
                     "even");
  expect_input_error("graph generate cycle -n 2 -o " + p, "command line: graph generate", "cycle");
  // Sizes beyond the generators' limits, refused from the parameters alone (these
  // used to end in std::bad_alloc after seconds of work).
  expect_input_error("graph generate complete -n 100000 -o " + p, "command line: graph generate",
                     "would generate about 4999950000 edges, more than the limit of 10000000");
  expect_input_error("graph generate gnp -n 100000 -p 0.5 -o " + p, "command line: graph generate",
                     "more than the limit");
  expect_input_error("graph generate path -n 200000 -o " + p, "command line: graph generate",
                     "more than 100000 nodes");
  const auto bad_ext = (dir_ / "out.txt").string();
  expect_input_error("graph generate path -n 4 -o " + bad_ext, bad_ext, "extension");
  EXPECT_FALSE(fs::exists(p));
  EXPECT_FALSE(fs::exists(bad_ext));
  for (const auto& e : fs::directory_iterator(dir_)) {
    const auto name = e.path().filename().string();
    EXPECT_TRUE(name == "stdout" || name == "stderr") << "left behind: " << name;
  }
}

TEST_F(Cli, HelpDocumentsEveryOption) {
  const Result r = run("graph metrics --help");
  EXPECT_EQ(r.status, 0);
  for (const char* opt : {"GRAPH_FILE", "--json", "--time-limit"})
    EXPECT_NE(r.out.find(opt), std::string::npos) << opt;
  const Result g = run("graph generate --help");
  for (const char* kind : {"gnp", "geometric", "regular", "pa-robust", "circulant", "complete",
                           "bipartite", "path", "cycle", "star", "leblanc-fig6"})
    EXPECT_NE(g.out.find(kind), std::string::npos) << kind;
}

}  // namespace
}  // namespace rescue::graph
