// Numerical guards end to end: a run whose trajectory cannot be trusted (a step too
// stiff for the Taylor series, a state that overflows) stops with exit status 1 and
// one line naming the time and the last event, and writes no output; a run whose
// attacker diverges by design (Example 2's agent 28) raises no alarm.
#include <gtest/gtest.h>

#include <fstream>

#include "support.hpp"

using namespace rescue::test_support;
using nlohmann::json;
namespace fs = std::filesystem;

namespace {

json three_agents() {
  return json::parse(R"({
    "name": "guard", "horizon": 2.0,
    "agents": {"count": 3, "position": [0, 1, 2], "velocity": [0, 0, 0]},
    "control": {"alpha": 1.0, "gamma": 3.0},
    "network": {"modes": [{"edges": [[0, 1], [1, 2]]}, {"edges": [[0, 2]]}],
                "schedule": {"kind": "periodic", "dwell": [0.5, 0.5]}}
  })");
}

// Runs `rescue run` with every output option into a scratch folder; expects exit 1,
// one stderr line containing each of `fragments`, no stdout and nothing written.
void expect_numerical_stop(const std::string& name, const json& scenario,
                           const std::string& options,
                           std::initializer_list<const char*> fragments) {
  const fs::path dir = scratch("guard_" + name), out = dir / "out";
  const fs::path file = scratch("guard_in_" + name) / "scenario.json";
  std::ofstream(file) << scenario.dump(1);
  const Command r = run_rescue("run " + file.string() + " " + options + " --out " + out.string() +
                               " --trace " + (dir / "t.jsonl").string() + " --samples " +
                               (dir / "s.csv").string() + " --sample-dt 0.1");
  EXPECT_EQ(r.status, 1) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  for (const char* f : fragments)
    EXPECT_NE(r.err.find(f), std::string::npos) << f << " in " << r.err;
  EXPECT_TRUE(r.out.empty()) << r.out;
  for (const auto& left : fs::recursive_directory_iterator(dir))
    ADD_FAILURE() << "left behind: " << left.path();
  fs::remove_all(dir);
  fs::remove_all(file.parent_path());
}

}  // namespace

TEST(Guards, StepTooStiffStopsNamingIntervalAndEventWhateverThePropagation) {
  // alpha = 1e12: modes oscillate at ~1e6 rad/s, ||h M||_1 ~ 1e11 over the first 0.1 s
  // (--sample-dt 0.1): more than core::kMaxPieces pieces of core::kPieceNorm, so every
  // method refuses alike (before the pieces, the dense exponential came out wrong and
  // only its a-posteriori check found it).
  json s = three_agents();
  s["control"]["alpha"] = 1e12;
  for (const char* method : {"sparse", "cascade", "dense", "auto"})
    expect_numerical_stop(std::string("stiff_") + method, s, std::string("--propagation ") + method,
                          {"step too stiff", "on [0, 0.1] s", "after event 'mode_switch'"});
}

// A run the loader accepts completes: 1e6 s without an event (allowed, and once refused
// as too stiff past ~5e4 s by the Taylor methods) is advanced in pieces by every method,
// in R^1 and R^2, against the modal solution (eigenvectors of L, no exponential). The
// pieces' rounding grows as u T ||M||_1 (||M||_1 = 4 here: a 5-cycle, alpha = 1,
// gamma = 3), so the tolerance is 10 u T ||M||_1 times the positions' scale, ~1e-8.
TEST(Guards, AMillionQuietSecondsMatchTheModalSolutionWithEveryPropagator) {
  const double horizon = 1e6, tolerance = 10 * 1.1e-16 * horizon * 4 * 6;
  const std::vector<std::pair<int, int>> ring = {{0, 1}, {1, 2}, {2, 3}, {3, 4}, {0, 4}};
  const std::vector<std::vector<double>> p0 = {{1, -2}, {2, 0.5}, {3, 4}, {4, -1}, {5.5, 2}},
                                         v0 = {{0, 1}, {0.1, 0}, {0, -0.2}, {-0.3, 0}, {0, 0.4}};
  for (int d : {1, 2}) {
    json s = json::parse(R"({"name": "quiet", "horizon": 1e6, "seed": 1,
      "control": {"alpha": 1.0, "gamma": 3.0},
      "network": {"modes": [{"edges": [[0, 1], [1, 2], [2, 3], [3, 4], [0, 4]]}],
                  "schedule": {"kind": "periodic", "dwell": [1e6]}}})");
    s["agents"] = {{"count", 5}, {"position", json::array()}, {"velocity", json::array()}};
    if (d == 2) s["agents"]["dimension"] = 2;
    for (int i = 0; i < 5; ++i) {
      s["agents"]["position"].push_back(d == 1 ? json(p0[i][0]) : json({p0[i][0], p0[i][1]}));
      s["agents"]["velocity"].push_back(d == 1 ? json(v0[i][0]) : json({v0[i][0], v0[i][1]}));
    }
    const fs::path dir = scratch("quiet_" + std::to_string(d));
    std::ofstream(dir / "quiet.json") << s.dump();
    for (const char* method : {"sparse", "cascade", "dense", "auto"}) {
      SCOPED_TRACE(std::string(method) + " in R^" + std::to_string(d));
      const Command r =
          run_rescue("run " + (dir / "quiet.json").string() + " --propagation " + method);
      ASSERT_EQ(r.status, 0) << r.err;
      const json final_state = json::parse(r.out)["final_state"];
      for (int axis = 0; axis < d; ++axis) {
        Eigen::VectorXd p(5), v(5);
        for (int i = 0; i < 5; ++i) p[i] = p0[i][axis], v[i] = v0[i][axis];
        modal_step(laplacian(5, ring), 1.0, 3.0, horizon, p, v);
        for (int i = 0; i < 5; ++i) {
          const json& pi = final_state["position"][i];
          const json& vi = final_state["velocity"][i];
          EXPECT_NEAR((d == 1 ? pi : pi[axis]).get<double>(), p[i], tolerance) << i;
          EXPECT_NEAR((d == 1 ? vi : vi[axis]).get<double>(), v[i], tolerance) << i;
        }
      }
    }
    fs::remove_all(dir);
  }
}

TEST(Guards, OverflowingStateStopsNamingTimeAndEvent) {
  // u = 1e12 exp(1000 s) overflows a double before t = 0.7 s.
  json s = three_agents();
  s["attacks"] = json::parse(R"([{"agent": 2, "mode": "replace", "start": 0.0,
      "signal": {"kind": "exponential", "amplitude": 1e12, "rate": 1000}}])");
  expect_numerical_stop("overflow", s, "", {"non-finite state at t = ", "after event '"});
}

TEST(Guards, Example2AttackerDivergesByDesignWithoutAlarm) {
  const Command r = run_rescue("run " + paper("example2.json"));
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(r.err.empty()) << r.err;
  const json s = json::parse(r.out);
  EXPECT_GT(std::abs(s["final_state"]["position"][28].get<double>()), 1e50);  // agent 28
  EXPECT_EQ(s["false_alarms"], 0);
}
