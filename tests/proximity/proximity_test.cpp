// Proximity switching against an independent solution (odeint_reference.hpp: Dormand-Prince
// with event location on dense output, no production code): the same link events, the
// same pairs, the same directions, times within 1e-6 s, final states within 1e-6. The
// cases: the two scenarios of issue 15, a near-grazing excursion, and randomised teams of
// 3 to 8 agents with oscillating attackers. Each is also run with samples every 0.7 and
// 2 ms, which must change nothing.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <optional>
#include <random>
#include <sstream>

#include "experiments/run/run.hpp"
#include "odeint_reference.hpp"
#include "simulated_links.hpp"
#include "support.hpp"

using namespace rescue;
using nlohmann::json;
using rescue::testing::simulate;
using rescue::testing::Simulated;

namespace {

void expect_agree(const json& scenario, double time_tol = 1e-6, double state_tol = 1e-6) {
  const Simulated sim = simulate(scenario);
  const rescue::testing::ReferenceRun ref = rescue::testing::proximity_reference(scenario);
  ASSERT_EQ(sim.events.size(), ref.events.size()) << scenario.dump();
  ASSERT_FALSE(ref.events.empty()) << "a case without link events tests nothing";
  for (std::size_t k = 0; k < ref.events.size(); ++k) {
    SCOPED_TRACE("event " + std::to_string(k));
    EXPECT_EQ(sim.events[k].i, ref.events[k].i);
    EXPECT_EQ(sim.events[k].j, ref.events[k].j);
    EXPECT_EQ(sim.events[k].up, ref.events[k].up);
    EXPECT_NEAR(sim.events[k].time, ref.events[k].time, time_tol);
  }
  for (events::Time dt : {700'000, 2'000'000}) {  // the same run, bit for bit, when sampled
    const Simulated sampled = simulate(scenario, dt);
    EXPECT_EQ(sampled.summary["fingerprint"], sim.summary["fingerprint"]) << dt;
    EXPECT_EQ(sampled.summary["final_state"].dump(), sim.summary["final_state"].dump()) << dt;
  }
  const auto& p = sim.summary["final_state"]["position"];
  const auto& v = sim.summary["final_state"]["velocity"];
  for (std::size_t i = 0; i < ref.position.size(); ++i) {
    EXPECT_NEAR(p[i].get<double>(), ref.position[i], state_tol) << "agent " << i;
    EXPECT_NEAR(v[i].get<double>(), ref.velocity[i], state_tol) << "agent " << i;
  }
}

json load(const std::string& name) {
  std::ifstream in(test_support::source_dir() + "/tests/data/proximity/" + name);
  return json::parse(in);
}

json sinusoid(double amplitude, double hz, double phase) {
  return {{"kind", "sinusoid"}, {"amplitude", amplitude}, {"frequency", hz}, {"phase", phase}};
}

// Agent 0 alone at 0 and a replace-mode attacker whose position is p1 - swing (1 - cos
// 2 pi s), p1 = radius (1 - depth) + 2 swing: its nearest approach, at s = 0.5, is
// radius (1 - depth), a shallow excursion of that depth into the ball.
constexpr double kSwing = 0.25;
json grazing(double depth, std::optional<double> tolerance = std::nullopt) {
  const double radius = 1.0, omega = 2 * M_PI;
  json schedule = {{"kind", "proximity"}, {"radius", radius}};
  if (tolerance) schedule["crossing_tolerance"] = *tolerance;
  return json{{"name", "grazing"},
              {"horizon", 0.9},
              {"agents",
               {{"count", 2},
                {"position", {0.0, radius * (1 - depth) + 2 * kSwing}},
                {"velocity", {0.0, 0.0}}}},
              {"control", {{"alpha", 1.0}, {"gamma", 1.0}}},
              {"network", {{"schedule", schedule}}},
              {"attacks",
               {{{"agent", 1},
                 {"mode", "replace"},
                 {"start", 0.0},
                 {"signal", sinusoid(-kSwing * omega * omega, 1.0, M_PI / 2)}}}},
              {"detector", {{"kind", "none"}}}};
}

// Before the link pulls agent 0, the entry is where p1 - swing (1 - cos w s) = radius.
double grazing_entry(double depth) {
  const double p1 = 1.0 * (1 - depth) + 2 * kSwing;
  return std::acos(1 - (p1 - 1.0) / kSwing) / (2 * M_PI);
}

}  // namespace

TEST(Proximity, AnAttackerSwingingAcrossTheRadiusAt200HzGivesEveryCrossing) {
  const json s = load("attacker_200hz.json");
  expect_agree(s);
  EXPECT_GT(simulate(s).events.size(), 250u);  // two crossings per period, 200 periods
}

TEST(Proximity, ThreeAgentsFindTheDipInsideTheRadius) {
  const json s = load("three_agents_dip.json");
  expect_agree(s);
  const auto events = simulate(s).events;
  ASSERT_FALSE(events.empty());
  EXPECT_EQ(events[0].i, 1);
  EXPECT_EQ(events[0].j, 2);
  EXPECT_NEAR(events[0].time, 0.765, 0.001);
}

TEST(Proximity, ANearGrazingExcursionIsFoundWithItsBothCrossings) {
  for (double depth : {1e-4, 1e-7}) {
    SCOPED_TRACE("depth " + std::to_string(depth));
    const json s = grazing(depth);
    expect_agree(s);
    const auto events = simulate(s).events;
    ASSERT_GE(events.size(), 1u);
    EXPECT_NEAR(events[0].time, grazing_entry(depth), 2e-9);
    EXPECT_TRUE(events[0].up);
  }
}

TEST(Proximity, RandomTeamsWithOscillatingAttackersAgreeWithTheReference) {
  int cases = 0;
  for (unsigned seed = 1; seed <= 8; ++seed) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(0, 1);
    const int n = 3 + static_cast<int>(seed % 6);
    const double radius = 1.0;
    json position = json::array(), velocity = json::array();
    for (int i = 0; i < n; ++i) {
      position.push_back(0.9 * i + 0.2 * u(rng));
      velocity.push_back(0.6 * (u(rng) - 0.5));
    }
    json attacks = json::array();
    const int attackers = 1 + static_cast<int>(seed % 2);
    for (int k = 0; k < attackers; ++k) {
      const double hz = 1 + 9 * u(rng), omega = 2 * M_PI * hz;
      const double swing = 0.1 + 0.3 * u(rng);  // position amplitude
      attacks.push_back({{"agent", (k == 0) ? n - 1 : 0},
                         {"mode", u(rng) < 0.5 ? "replace" : "additive"},
                         {"start", std::round(0.2e9 * u(rng)) * 1e-9},  // on the ns grid
                         {"signal", sinusoid(swing * omega * omega, hz, 2 * M_PI * u(rng))}});
    }
    const json s = {{"name", "random"},
                    {"horizon", 2.0},
                    {"agents", {{"count", n}, {"position", position}, {"velocity", velocity}}},
                    {"control", {{"alpha", 0.5 + 4 * u(rng)}, {"gamma", 0.5 + 2.5 * u(rng)}}},
                    {"network", {{"schedule", {{"kind", "proximity"}, {"radius", radius}}}}},
                    {"attacks", attacks},
                    {"detector", {{"kind", "none"}}}};
    expect_agree(s);
    ++cases;
  }
  EXPECT_EQ(cases, 8);
}

// The tolerance is the boundary of what may be missed: with crossing_tolerance 1e-6, an
// excursion 3e-6 deep is always found; one 1e-9 deep may be passed over, and is found
// with the default tolerance (1e-12). The 1e-9 excursion lasts 28 us, shorter than the
// reference's sample spacing, so its entry is checked against the closed form instead.
TEST(Proximity, TheCrossingToleranceIsTheBoundaryOfWhatMayBeMissed) {
  const json deep = grazing(3e-6, 1e-6);
  EXPECT_EQ(simulate(deep).events.size(), 2u);
  expect_agree(deep);
  const double entry = grazing_entry(1e-9);
  const auto passed = simulate(grazing(1e-9, 1e-6)).events;
  EXPECT_TRUE(passed.empty() || passed.size() == 2u);
  if (!passed.empty()) {
    EXPECT_NEAR(passed[0].time, entry, 2e-9);
  }
  const auto found = simulate(grazing(1e-9, std::nullopt)).events;
  ASSERT_EQ(found.size(), 2u);
  EXPECT_TRUE(found[0].up);
  EXPECT_NEAR(found[0].time, entry, 2e-9);
  EXPECT_FALSE(found[1].up);
  // Once linked, agent 0 is pulled towards the attacker: the exit comes a little later.
  EXPECT_GT(found[1].time, 1.0 - entry);
  EXPECT_LT(found[1].time, 1.0 - entry + 1e-5);
}

// Cases found in review, each once wrong: an exact polynomial motion over a long step
// (the remainder bound was inf * 0 = NaN and every pair was passed over); a badly scaled
// signal (amplitude 6e11 times 1e-12: the unbalanced log norm cut steps below 1 ns); a pair
// that jumps over a 1e-9 ball between two nanoseconds (no grid instant is inside it); a
// noise-only detection on a state at rest with a long sample period (crossing_time looped).
TEST(Proximity, ReviewCasesFindEveryCrossingAndFinish) {
  const json drifting = json::parse(R"({"name": "drift", "horizon": 1500.0,
    "agents": {"count": 2, "position": [0.0, 1000.0], "velocity": [0.0, -1.0]},
    "control": {"alpha": 1.0, "gamma": 1.0},
    "network": {"schedule": {"kind": "proximity", "radius": 1.0}},
    "attacks": [{"agent": 1, "mode": "replace", "start": 0.0,
                 "signal": {"kind": "constant", "value": 0.0}}]})");
  const auto drift = simulate(drifting).events;
  ASSERT_EQ(drift.size(), 2u);
  EXPECT_TRUE(drift[0].up);
  EXPECT_NEAR(drift[0].time, 999.000000001, 1e-9);  // the first nanosecond with d < 1
  EXPECT_FALSE(drift[1].up);

  const json scaled = json::parse(R"({"name": "scaled", "horizon": 2e-4,
    "agents": {"count": 2, "position": [0.0, 1.5], "velocity": [0.0, -1e4]},
    "control": {"alpha": 1.0, "gamma": 1.0},
    "network": {"schedule": {"kind": "proximity", "radius": 1.0}},
    "attacks": [{"agent": 1, "mode": "replace", "start": 0.0, "signal": {"kind": "product",
      "factors": [{"kind": "sinusoid", "amplitude": 6e11, "frequency": 1.0},
                  {"kind": "constant", "value": 1e-12}]}}]})");
  json plain = scaled;
  plain["attacks"][0]["signal"] = sinusoid(0.6, 1.0, 0.0);
  const auto a = simulate(scaled).events, b = simulate(plain).events;
  ASSERT_EQ(a.size(), 1u);
  ASSERT_EQ(b.size(), 1u);
  EXPECT_EQ(a[0].time, b[0].time);
  EXPECT_NEAR(a[0].time, 50001e-9, 1e-12);

  const json jump = json::parse(R"({"name": "jump", "horizon": 1e-6,
    "agents": {"count": 2, "position": [0.0, 1.5015e-6], "velocity": [0.0, -3.0]},
    "control": {"alpha": 1.0, "gamma": 1e-9},
    "network": {"schedule": {"kind": "proximity", "radius": 1e-9}}})");
  EXPECT_TRUE(simulate(jump).events.empty());

  const json rest = json::parse(R"({"name": "rest", "seed": 1, "horizon": 2000.0,
    "agents": {"count": 3, "position": [0.0, 0.0, 0.0], "velocity": [0.0, 0.0, 0.0]},
    "control": {"alpha": 1.0, "gamma": 1.0},
    "network": {"schedule": {"kind": "proximity", "radius": 1.0}},
    "detector": {"kind": "two_hop", "threshold": {"kind": "constant", "value": 0.001},
                 "isolate": false, "sample_period": 800.0, "noise": {"std": 1.0}}})");
  const Simulated r = simulate(rest);
  EXPECT_FALSE(r.summary["detections"].empty());  // noise alone: crossing_time is the sample
  for (const auto& d : r.summary["detections"]) EXPECT_EQ(d["crossing_time"], d["time"]);
}
