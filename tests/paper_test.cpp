// The paper's examples end to end, against the reference implementation's outcomes
// (tests/data/reference/reference_results.json: Euler steps of 0.01 s, so times may
// differ by a few steps; sets of detected pairs and false alarms must agree).
#include <gtest/gtest.h>

#include <set>

#include "experiments/run/run.hpp"
#include "support.hpp"

using namespace rescue;
using nlohmann::json;

namespace {

json reference(const char* run) {
  return test_support::read_json(test_support::source_dir() +
                                 "/tests/data/reference/reference_results.json")["runs"][run];
}

std::set<std::pair<int, int>> pairs_of(const json& detections, const char* detector,
                                       const char* suspect) {
  std::set<std::pair<int, int>> out;
  for (const auto& d : detections) out.emplace(d[detector].get<int>(), d[suspect].get<int>());
  return out;
}

json run(const char* name, std::ostream* samples = nullptr) {
  experiments::RunOptions opt;
  opt.samples = samples;
  opt.sample_dt = events::from_seconds(0.01);
  return json(
      experiments::run_scenario(experiments::load_scenario(test_support::paper(name)), opt));
}

// Cooperative spread max - min at each sample row of a samples CSV.
std::vector<std::pair<double, double>> spread(const std::string& csv,
                                              const std::vector<int>& coop) {
  std::vector<std::pair<double, double>> out;
  std::istringstream in(csv);
  std::string line;
  std::getline(in, line);
  while (std::getline(in, line)) {
    std::vector<double> v;
    std::istringstream ls(line);
    for (std::string cell; std::getline(ls, cell, ',');) v.push_back(std::stod(cell));
    double lo = 1e300, hi = -1e300;
    for (int i : coop) {
      lo = std::min(lo, v[1 + i]);
      hi = std::max(hi, v[1 + i]);
    }
    out.emplace_back(v[0], hi - lo);
  }
  return out;
}

}  // namespace

TEST(Example1, TwoHopIsolatesBothAdversariesLikeTheReference) {
  std::ostringstream samples;
  const json s = run("example1.json", &samples);
  const json ref = reference("exp1_attacked");
  EXPECT_EQ(pairs_of(s["detections"], "detector", "suspect"),
            pairs_of(ref["detections_first_per_pair"], "agent", "neighbour"));
  EXPECT_EQ(s["false_alarms"], 0);
  EXPECT_TRUE(s["missed"].empty());
  const double err = s["cooperative_consensus_error"], ref_err = ref["consensus_error_coop"];
  EXPECT_LE(err, 1.2 * ref_err);
  // Detection instants within 0.25 s of the reference's (Euler) step times.
  for (const auto& d : s["detections"]) {
    for (const auto& r : ref["detections_first_per_pair"]) {
      if (r["agent"] == d["detector"] && r["neighbour"] == d["suspect"]) {
        EXPECT_NEAR(d["time"].get<double>(), r["t"].get<double>(), 0.25) << d;
      }
    }
  }
  // The cooperative agents keep converging after the last isolation.
  double last_cut = 0;
  for (const auto& iso : s["isolated_links"])
    last_cut = std::max(last_cut, iso["time"].get<double>());
  const auto sp = spread(samples.str(), {0, 1, 2, 3, 6, 7});
  double at_cut = 0;
  for (auto [t, e] : sp)
    if (std::abs(t - last_cut) < 1e-9) at_cut = e;
  EXPECT_GT(at_cut, 0);
  EXPECT_LT(sp.back().second, at_cut);
}

TEST(Example1, SameInstantDetectionsBothCountBeforeTheirIsolations) {
  // Agents 6 and 7 flag 5 at the same sample: the first cut must not reset 7's
  // observer before its own test (docs/model.md: all samples, then all isolations).
  const json s = run("example1.json");
  double t6 = -1, t7 = -2;
  for (const auto& d : s["detections"]) {
    if (d["detector"] == 6 && d["suspect"] == 5) t6 = d["time"];
    if (d["detector"] == 7 && d["suspect"] == 5) t7 = d["time"];
  }
  EXPECT_EQ(t6, t7);
}

TEST(Example1, OneHopStillIsolatesBothAdversaries) {
  const json s = run("example1_one_hop.json");
  EXPECT_EQ(s["false_alarms"], 0);
  EXPECT_TRUE(s["missed"].empty());
  std::set<int> suspects;
  for (const auto& d : s["detections"]) suspects.insert(d["suspect"].get<int>());
  EXPECT_EQ(suspects, (std::set<int>{4, 5}));
}

TEST(Example1, DpMsrFailsToReachConsensus) {
  const json s = run("example1_dpmsr.json");
  const json ref = reference("exp1_dpmsr");
  EXPECT_GT(s["cooperative_consensus_error"].get<double>(), 5.0);  // reference: 12.67
  EXPECT_NEAR(s["cooperative_consensus_error"].get<double>(),
              ref["consensus_error_coop"].get<double>(), 0.5);
}

TEST(Example1, AttackFreeRunRaisesNoAlarm) {
  const json s = run("example1_free.json");
  EXPECT_TRUE(s["detections"].empty());
  EXPECT_LT(s["cooperative_consensus_error"].get<double>(), 0.1);
}

TEST(Example2, TwoHopIsolatesAllNineAdversariesWithoutFalseAlarm) {
  const json s = run("example2.json");
  const json ref = reference("exp2_attacked");
  EXPECT_EQ(pairs_of(s["detections"], "detector", "suspect"),
            pairs_of(ref["detections_first_per_pair"], "agent", "neighbour"));
  EXPECT_EQ(s["detections"].size(), 46u);
  EXPECT_EQ(s["false_alarms"], 0);
  EXPECT_TRUE(s["missed"].empty());
  // The cooperative agents stay connected once every adversary link is cut.
  const json sc = test_support::read_json(test_support::paper("example2.json"));
  std::set<std::pair<int, int>> cut;
  for (const auto& iso : s["isolated_links"])
    cut.emplace(iso["link"][0].get<int>(), iso["link"][1].get<int>());
  std::set<int> adversaries;
  for (const auto& a : s["adversaries"]) adversaries.insert(a.get<int>());
  std::vector<std::vector<int>> adj(84);
  for (const auto& e : sc["network"]["modes"][0]["edges"]) {
    const int i = e[0], j = e[1];
    if (adversaries.count(i) || adversaries.count(j) || cut.count({i, j})) continue;
    adj[i].push_back(j);
    adj[j].push_back(i);
  }
  std::vector<bool> seen(84, false);
  std::vector<int> stack{1};
  seen[1] = true;
  while (!stack.empty()) {
    const int v = stack.back();
    stack.pop_back();
    for (int w : adj[v]) {
      if (seen[w]) continue;
      seen[w] = true;
      stack.push_back(w);
    }
  }
  for (int i = 0; i < 84; ++i) {
    if (adversaries.count(i)) continue;
    EXPECT_TRUE(seen[i]) << i;
  }
  EXPECT_LT(s["cooperative_consensus_error"].get<double>(), 10.0);  // reference 4.44
}

TEST(Example2, AttackFreeRunRaisesNoAlarm) {
  const json s = run("example2_free.json");
  EXPECT_TRUE(s["detections"].empty());
}

TEST(Propagation, SparseAgreesWithDenseOnExample1AndGivesTheSameEvents) {
  const auto sc = experiments::load_scenario(test_support::paper("example1.json"));
  experiments::RunOptions dense, sparse;
  dense.propagation = core::PropagationMethod::dense;
  sparse.propagation = core::PropagationMethod::sparse;
  const json a = json(experiments::run_scenario(sc, dense)),
             b = json(experiments::run_scenario(sc, sparse));
  EXPECT_EQ(a["propagation"], "dense");
  EXPECT_EQ(b["propagation"], "sparse");
  EXPECT_EQ(a["fingerprint"], b["fingerprint"]);
  for (int i = 0; i < 8; ++i) {
    const double pa = a["final_state"]["position"][i], pb = b["final_state"]["position"][i];
    EXPECT_NEAR(pa, pb, 1e-9 * (1 + std::abs(pa))) << i;
  }
}
