// Agents in R^d against truths that need no solver: the one-dimensional scalar form,
// rotations of the plane, and superposition of the zero-dynamics attack along its axis.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "planar_support.hpp"
#include "support.hpp"

namespace rescue::experiments {
namespace {

using nlohmann::json;
namespace planar = test_support::planar;

json load(const std::string& path) {
  std::ifstream in(path);
  return json::parse(in);
}

json without_clock(json summary) {
  summary.erase("wall_time_s");
  summary.erase("provenance");
  return summary;
}

// A paper example written in the vector form of agents.dimension 1 ([x] per agent, an
// explicit dimension, every attack along the direction [2]) is the scalar file, bit for bit.
class VectorForm : public ::testing::TestWithParam<const char*> {};

TEST_P(VectorForm, OfDimensionOneIsTheScalarFormBitForBit) {
  const json scalar = load(test_support::paper(GetParam()));
  json vector = scalar;
  vector["agents"]["dimension"] = 1;
  for (const char* key : {"position", "velocity", "formation"}) {
    if (!vector["agents"].contains(key)) continue;
    for (auto& x : vector["agents"][key]) x = json::array({x});
  }
  for (auto& a : vector["attacks"]) {
    if (a["signal"].value("kind", "") == "zda") continue;
    a["direction"] = json::array({2.0});
  }
  const planar::RunRecord s = planar::run(scalar, 0.01), v = planar::run(vector, 0.01);
  EXPECT_EQ(without_clock(s.summary).dump(), without_clock(v.summary).dump());
  EXPECT_EQ(s.trace, v.trace);
  EXPECT_EQ(s.samples.rows, v.samples.rows);  // exact: the same doubles
  EXPECT_EQ(s.residuals.residual, v.residuals.residual);
}

INSTANTIATE_TEST_SUITE_P(PaperExamples, VectorForm,
                         ::testing::Values("example1.json", "example1_dpmsr.json",
                                           "example2.json"));

// Rotating every position, velocity, formation offset and attack input of a planar
// scenario by one angle rotates the final state and changes no event: distances, the
// residuals' norms and per-axis trimming... except DP-MSR, whose trimming is per axis and
// so not rotation invariant (left out).
json rotated(json s, double angle) {
  const double c = std::cos(angle), sn = std::sin(angle);
  for (const char* key : {"position", "velocity", "formation"})
    for (auto& p : s["agents"][key]) {
      const double x = p[0], y = p[1];
      p = json::array({c * x - sn * y, sn * x + c * y});
    }
  auto times = [](double w, const json& signal) {
    return json{{"kind", "product"},
                {"factors", json::array({json{{"kind", "constant"}, {"value", w}}, signal})}};
  };
  for (auto& a : s["attacks"]) {
    if (a.contains("direction")) {
      const double x = a["direction"][0], y = a["direction"][1];
      a["direction"] = json::array({c * x - sn * y, sn * x + c * y});
    } else {  // (s_x, s_y) -> R (s_x, s_y), axis by axis a sum of scaled signals
      const json sx = a["signal"][0], sy = a["signal"][1];
      a["signal"] = json::array(
          {json{{"kind", "sum"}, {"terms", json::array({times(c, sx), times(-sn, sy)})}},
           json{{"kind", "sum"}, {"terms", json::array({times(sn, sx), times(c, sy)})}}});
    }
  }
  return s;
}

TEST(Rotation, OfAPlanarScenarioRotatesTheFinalStateAndKeepsEveryEvent) {
  const json hexagon = load(test_support::source_dir() + "/experiments/planar/hexagon12.json");
  const planar::RunRecord base = planar::run(hexagon, 0.1);
  ASSERT_GE(base.summary["detections"].size(), 4u);
  ASSERT_GE(base.summary["events"]["link_down"].get<int>(), 2);
  for (double angle : {0.7, 2.5, -1.9}) {
    const planar::RunRecord turned = planar::run(rotated(hexagon, angle), 0.1);
    const double c = std::cos(angle), sn = std::sin(angle);
    for (const char* what : {"position", "velocity"})
      for (int i = 0; i < 12; ++i) {
        const json& p = base.summary["final_state"][what][i];
        const json& q = turned.summary["final_state"][what][i];
        const double x = p[0], y = p[1];
        EXPECT_NEAR(q[0].get<double>(), c * x - sn * y, 1e-9) << what << " " << i;
        EXPECT_NEAR(q[1].get<double>(), sn * x + c * y, 1e-9) << what << " " << i;
      }
    EXPECT_EQ(turned.summary["detections"].size(), base.summary["detections"].size());
    for (std::size_t k = 0; k < base.summary["detections"].size(); ++k) {
      const json& a = base.summary["detections"][k];
      const json& b = turned.summary["detections"][k];
      EXPECT_EQ(a["detector"], b["detector"]);
      EXPECT_EQ(a["suspect"], b["suspect"]);
      EXPECT_EQ(a["time"], b["time"]);
      EXPECT_NEAR(a["crossing_time"].get<double>(), b["crossing_time"].get<double>(), 1e-9);
    }
    EXPECT_EQ(turned.summary["isolated_links"], base.summary["isolated_links"]);
    EXPECT_EQ(turned.summary["events"], base.summary["events"]);
    // Link changes at the same instants, to the nanosecond or within 1e-9 s.
    const auto a = planar::network_steps(base.trace), b = planar::network_steps(turned.trace);
    ASSERT_EQ(a.size(), b.size());
    for (std::size_t k = 0; k < a.size(); ++k) {
      EXPECT_NEAR(a[k].first, b[k].first, 1e-9);
      EXPECT_EQ(a[k].second, b[k].second);
    }
  }
}

// A zero-dynamics attack along the unit vector u of the plane: by linearity axis a is the
// attack-free trajectory plus u_a times what the one-dimensional attack adds to it, and
// the detectors see nothing on either axis.
TEST(Zda, AlongADirectionIsTheOneDimensionalAttackScaledPerAxis) {
  const json line = load(test_support::source_dir() + "/experiments/zda/hidden.json");
  // The zda is built for the detector's observers; those change no trajectory while
  // nothing is detected, so the attack-free run keeps them too.
  json free = line;
  free.erase("attacks");
  const double u[2] = {0.6, -0.8};
  json plane = line;
  plane["agents"]["dimension"] = 2;
  for (const char* key : {"position", "velocity"})
    for (auto& x : plane["agents"][key]) x = json::array({x, x});
  for (auto& a : plane["attacks"]) a["direction"] = json::array({3.0 * u[0], 3.0 * u[1]});

  const planar::RunRecord attacked = planar::run(line, 0.5), baseline = planar::run(free, 0.5),
                          run = planar::run(plane, 0.5);
  ASSERT_EQ(attacked.summary["detections"].size(), 0u);
  ASSERT_EQ(baseline.summary["detections"].size(), 0u);
  EXPECT_EQ(run.summary["detections"].size(), 0u);
  EXPECT_EQ(run.summary["isolated_links"].size(), 0u);
  const int n = line["agents"]["count"];
  int moved = 0;
  for (const char* what : {"position", "velocity"})
    for (int i = 0; i < n; ++i) {
      const double b = baseline.summary["final_state"][what][i];
      const double z = attacked.summary["final_state"][what][i];
      moved += std::abs(z - b) > 1e-3;
      for (int a = 0; a < 2; ++a)
        EXPECT_NEAR(run.summary["final_state"][what][i][a].get<double>(), b + u[a] * (z - b),
                    1e-9 * std::max(1.0, std::abs(z)))
            << what << " " << i << " axis " << a;
    }
  EXPECT_GT(moved, 0);  // the attack does move the team
}

}  // namespace
}  // namespace rescue::experiments
