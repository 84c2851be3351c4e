// Cross-check of r against the MILP of Usevitch & Panagou (2020) solved by CBC:
//   min t  s.t.  b1_i + b2_i <= 1;  1 <= sum b1, sum b2 <= N-1;
//                d_i b_i - sum_{j in N(i)} b_j <= t  for b in {b1, b2}, every i;
//                b1, b2 binary; t integer in [0, N].
// Skipped where cbc is not on PATH.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "graph/generators.hpp"
#include "graph/robustness.hpp"

namespace rescue::graph {
namespace {

bool on_path(const std::string& exe) {
  const char* path = std::getenv("PATH");
  std::stringstream dirs(path ? path : "");
  for (std::string d; std::getline(dirs, d, ':');)
    if (!d.empty() && ::access((d + "/" + exe).c_str(), X_OK) == 0) return true;
  return false;
}

std::string lp_text(const Graph& g) {
  const auto adj = neighbours(g);
  std::ostringstream o;
  o << "Minimize\n obj: t\nSubject To\n";
  for (int k = 0; k < g.nodes; ++k) o << " dis" << k << ": b1_" << k << " + b2_" << k << " <= 1\n";
  for (int s = 1; s <= 2; ++s) {
    std::string sum;
    for (int k = 0; k < g.nodes; ++k)
      sum += (k ? " + b" : "b") + std::to_string(s) + "_" + std::to_string(k);
    o << " lo" << s << ": " << sum << " >= 1\n hi" << s << ": " << sum << " <= " << g.nodes - 1
      << "\n";
  }
  for (int k = 0; k < g.nodes; ++k) {
    if (adj[k].empty()) continue;
    for (int s = 1; s <= 2; ++s) {
      o << " r" << s << "_" << k << ": " << adj[k].size() << " b" << s << "_" << k;
      for (int j : adj[k]) o << " - b" << s << "_" << j;
      o << " - t <= 0\n";
    }
  }
  o << "Bounds\n 0 <= t <= " << g.nodes << "\nGenerals\n t\nBinaries\n";
  for (int s = 1; s <= 2; ++s) {
    for (int k = 0; k < g.nodes; ++k) o << " b" << s << "_" << k;
    o << "\n";
  }
  o << "End\n";
  return o.str();
}

int cbc_r(const Graph& g, const std::filesystem::path& dir) {
  const auto lp = dir / "r.lp", out = dir / "cbc.out";
  std::ofstream(lp) << lp_text(g);
  const std::string cmd = "cbc " + lp.string() + " solve > " + out.string() + " 2>&1";
  EXPECT_EQ(std::system(cmd.c_str()), 0);
  std::ifstream in(out);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string key = "Objective value:";
  const auto at = text.find(key);
  EXPECT_NE(at, std::string::npos) << text;
  if (at == std::string::npos) return -1;
  return static_cast<int>(std::lround(std::stod(text.substr(at + key.size()))));
}

TEST(RobustnessMilp, AgreesWithCbc) {
  if (!on_path("cbc")) GTEST_SKIP() << "cbc not on PATH";
  const auto dir =
      std::filesystem::temp_directory_path() / ("rescue_milp_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  std::vector<Graph> corpus;
  for (std::uint64_t s = 1; s <= 8; ++s) corpus.push_back(erdos_renyi(8 + s, 0.25 + 0.06 * s, s));
  for (std::uint64_t s = 1; s <= 4; ++s) corpus.push_back(random_geometric(12, 0.45, s));
  for (std::uint64_t s = 1; s <= 4; ++s) corpus.push_back(random_regular(12, 3 + s % 3, s));
  for (std::uint64_t s = 1; s <= 3; ++s) corpus.push_back(preferential_attachment_robust(13, 3, s));
  corpus.push_back(leblanc2013_fig6());
  for (const auto& g : corpus) {
    const auto r = r_robustness(g);
    ASSERT_TRUE(r.exact);
    EXPECT_EQ(*r.value, cbc_r(g, dir)) << g.nodes << " nodes, " << g.edges.size() << " edges";
  }
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace rescue::graph
