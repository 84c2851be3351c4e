// Proximity switching in the plane and in space (||p_i - p_j|| < radius) against the
// independent Dormand-Prince reference (odeint_reference.hpp, extended to R^d): the same
// link events, pairs and directions, times within 1e-6 s, final states within 1e-6, and
// samples that change nothing. Cases: randomised teams in R^2 and R^3 with attackers
// oscillating per axis or along a direction, and a chord across the ball whose entry is
// known in closed form.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <sstream>

#include "experiments/run/run.hpp"
#include "odeint_reference.hpp"
#include "simulated_links.hpp"

using namespace rescue;
using nlohmann::json;

namespace {

using rescue::testing::simulate;

void expect_agree(const json& scenario) {
  const auto [events, summary] = simulate(scenario);
  const rescue::testing::ReferenceRun ref = rescue::testing::proximity_reference(scenario);
  const int n = scenario["agents"]["count"], d = scenario["agents"]["dimension"];
  ASSERT_EQ(ref.dimension, d);
  ASSERT_EQ(events.size(), ref.events.size()) << scenario.dump();
  ASSERT_FALSE(ref.events.empty()) << "a case without link events tests nothing";
  for (std::size_t k = 0; k < ref.events.size(); ++k) {
    SCOPED_TRACE("event " + std::to_string(k));
    EXPECT_EQ(events[k].i, ref.events[k].i);
    EXPECT_EQ(events[k].j, ref.events[k].j);
    EXPECT_EQ(events[k].up, ref.events[k].up);
    EXPECT_NEAR(events[k].time, ref.events[k].time, 1e-6);
  }
  for (events::Time dt : {700'000, 2'000'000}) {  // readouts change nothing
    const auto sampled = simulate(scenario, dt).summary;
    EXPECT_EQ(sampled["fingerprint"], summary["fingerprint"]) << dt;
    EXPECT_EQ(sampled["final_state"].dump(), summary["final_state"].dump()) << dt;
  }
  for (int i = 0; i < n; ++i)
    for (int a = 0; a < d; ++a) {
      EXPECT_NEAR(summary["final_state"]["position"][i][a].get<double>(), ref.position[a * n + i],
                  1e-6)
          << "agent " << i << " axis " << a;
      EXPECT_NEAR(summary["final_state"]["velocity"][i][a].get<double>(), ref.velocity[a * n + i],
                  1e-6)
          << "agent " << i << " axis " << a;
    }
}

json sinusoid(double amplitude, double hz, double phase) {
  return {{"kind", "sinusoid"}, {"amplitude", amplitude}, {"frequency", hz}, {"phase", phase}};
}

}  // namespace

TEST(PlanarProximity, RandomTeamsInThePlaneAndInSpaceAgreeWithTheReference) {
  int cases = 0;
  for (unsigned seed = 1; seed <= 8; ++seed) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(0, 1);
    const int d = seed <= 5 ? 2 : 3, n = 3 + static_cast<int>(seed % 5);
    json position = json::array(), velocity = json::array();
    for (int i = 0; i < n; ++i) {
      json p = json::array(), v = json::array();
      for (int a = 0; a < d; ++a) {
        p.push_back((a == 0 ? 0.8 * i : 0.0) + 0.5 * u(rng));
        v.push_back(0.6 * (u(rng) - 0.5));
      }
      position.push_back(p);
      velocity.push_back(v);
    }
    json attacks = json::array();
    const int attackers = 1 + static_cast<int>(seed % 2);
    for (int k = 0; k < attackers; ++k) {
      json attack = {{"agent", k == 0 ? n - 1 : 0},
                     {"mode", u(rng) < 0.5 ? "replace" : "additive"},
                     {"start", std::round(0.2e9 * u(rng)) * 1e-9}};
      auto swing = [&] {
        const double hz = 1 + 5 * u(rng), omega = 2 * M_PI * hz, amplitude = 0.1 + 0.3 * u(rng);
        return sinusoid(amplitude * omega * omega, hz, 2 * M_PI * u(rng));
      };
      if (u(rng) < 0.5) {  // a signal per axis
        json per_axis = json::array();
        for (int a = 0; a < d; ++a) per_axis.push_back(swing());
        attack["signal"] = per_axis;
      } else {  // one signal along a direction
        json direction = json::array();
        for (int a = 0; a < d; ++a) direction.push_back(u(rng) - 0.5);
        attack["direction"] = direction;
        attack["signal"] = swing();
      }
      attacks.push_back(attack);
    }
    const json s = {
        {"name", "random_planar"},
        {"horizon", 2.0},
        {"agents",
         {{"count", n}, {"dimension", d}, {"position", position}, {"velocity", velocity}}},
        {"control", {{"alpha", 0.5 + 3 * u(rng)}, {"gamma", 0.5 + 2.5 * u(rng)}}},
        {"network", {{"schedule", {{"kind", "proximity"}, {"radius", 1.0}}}}},
        {"attacks", attacks},
        {"detector", {{"kind", "none"}}}};
    expect_agree(s);
    ++cases;
  }
  EXPECT_EQ(cases, 8);
}

// Agent 1 crosses the plane at speed c along y = b (b < radius) past agent 0 at the origin:
// it enters the ball when x(t)^2 + b^2 = radius^2, x(t) = x0 + c t, before the link pulls
// agent 0 at all.
TEST(PlanarProximity, AChordAcrossTheBallEntersAtTheClosedFormInstant) {
  for (double b : {0.5, 0.999}) {
    SCOPED_TRACE("b " + std::to_string(b));
    const double x0 = -1.5, c = 2.0;
    const json s = {{"name", "chord"},
                    {"horizon", 1.5},
                    {"agents",
                     {{"count", 2},
                      {"dimension", 2},
                      {"position", {{0.0, 0.0}, {x0, b}}},
                      {"velocity", {{0.0, 0.0}, {c, 0.0}}}}},
                    {"control", {{"alpha", 1.0}, {"gamma", 1.0}}},
                    {"network", {{"schedule", {{"kind", "proximity"}, {"radius", 1.0}}}}},
                    {"attacks",
                     {{{"agent", 1},
                       {"mode", "replace"},
                       {"start", 0.0},
                       {"direction", {1.0, 0.0}},
                       {"signal", {{"kind", "constant"}, {"value", 0.0}}}}}},
                    {"detector", {{"kind", "none"}}}};
    expect_agree(s);
    const auto events = simulate(s).events;
    ASSERT_EQ(events.size(), 2u);
    EXPECT_TRUE(events[0].up);
    const double entry = (-std::sqrt(1.0 - b * b) - x0) / c;
    // the first nanosecond inside: within one grid step after the exact entry
    EXPECT_GE(events[0].time, entry - 1e-12);
    EXPECT_LE(events[0].time, entry + 1.5e-9);
    EXPECT_FALSE(events[1].up);
  }
}

// Review cases: a pass far faster than the radius (1e6 m/s through a 1 m ball, one step
// of the whole 2 s), a pass-by of a 1 um ball at half its radius, and a pass through a
// 1 um ball within one nanosecond (only its grid instant counts: at t = 1 s it is inside). The
// squared distance over such a step spans 1e12 m^2; it is followed piece by piece, so both are
// found, at the closed-form instants (both agents drop the protocol: straight lines).
TEST(PlanarProximity, FastPassesThroughAndBesideTheBallAreFound) {
  auto still = [](int agent) {
    return json{{"agent", agent},
                {"mode", "replace"},
                {"start", 0.0},
                {"direction", {1.0, 0.0}},
                {"signal", {{"kind", "constant"}, {"value", 0.0}}}};
  };
  auto pass = [&](double x0, double y0, double vx, double vy, double radius) {
    return json{{"name", "pass"},
                {"horizon", 2.0},
                {"agents",
                 {{"count", 3},
                  {"dimension", 2},  // agent 2: far away, cooperative
                  {"position", {{0.0, 0.0}, {x0, y0}, {1e9, 1e9}}},
                  {"velocity", {{0.0, 0.0}, {vx, vy}, {0.0, 0.0}}}}},
                {"control", {{"alpha", 1.0}, {"gamma", 2.0}}},
                {"network", {{"schedule", {{"kind", "proximity"}, {"radius", radius}}}}},
                {"attacks", {still(0), still(1)}},
                {"detector", {{"kind", "none"}}}};
  };
  struct Case {
    json scenario;
    double entry, exit;
  };
  const double half = std::sqrt(1e-12 - 0.25e-12);  // the chord's half length at offset r/2
  for (const Case& k : {Case{pass(-1e6, 0.0, 1e6, 0.0, 1.0), 1.0 - 1e-6, 1.0 + 1e-6},
                        Case{pass(5e-7, -1.0, 0.0, 1.0, 1e-6), 1.0 - half, 1.0 + half},
                        // through a 1 um ball at 1e6 m/s: inside for 2 ps, at t = 1 s exactly
                        Case{pass(-1e6, 0.0, 1e6, 0.0, 1e-6), 1.0, 1.0 + 1e-9}}) {
    const auto events = simulate(k.scenario).events;
    ASSERT_EQ(events.size(), 2u) << k.scenario.dump();
    EXPECT_TRUE(events[0].up);
    EXPECT_FALSE(events[1].up);
    EXPECT_NEAR(events[0].time, k.entry, 2e-9);
    EXPECT_NEAR(events[1].time, k.exit, 2e-9);
  }
}

// A pass 1e-10 deep (100 times the tolerance, ~28 us inside a 1 m ball) by a pair 1000 m
// from the origin: once missed by every propagator, the rounding margin being taken on
// |p| ~ 1e3 (3e-14 x 2000 = 6e-11 on the distance); the search follows positions relative
// to the team's centre, so the margin is that of the team's extent (a few metres). The
// entry and exit are the closed-form chord's (agent 1 moves at 1 m/s along y, 1 - 1e-10
// from agent 0 along x, the axis on which both are 1000 from the origin).
TEST(PlanarProximity, AShallowPassFarFromTheOriginIsFoundByEveryPropagator) {
  const double far = 1000, depth = 1e-10, y0 = -3;
  const json still = {{"kind", "constant"}, {"value", 0.0}};
  const json s = {{"name", "far-pass"},
                  {"horizon", 6.0},
                  {"agents",
                   {{"count", 3},
                    {"dimension", 2},  // agent 2: cooperative, out of everyone's reach
                    {"position", {{far, 0.0}, {far + 1.0 - depth, y0}, {far, 50.0}}},
                    {"velocity", {{0.0, 0.0}, {0.0, 1.0}, {0.0, 0.0}}}}},
                  {"control", {{"alpha", 1.0}, {"gamma", 1.0}}},
                  {"network", {{"schedule", {{"kind", "proximity"}, {"radius", 1.0}}}}},
                  {"attacks",
                   {{{"agent", 0},
                     {"mode", "replace"},
                     {"start", 0.0},
                     {"direction", {1.0, 0.0}},
                     {"signal", still}},
                    {{"agent", 1},
                     {"mode", "replace"},
                     {"start", 0.0},
                     {"direction", {1.0, 0.0}},
                     {"signal", still}}}},
                  {"detector", {{"kind", "none"}}}};
  // The chord of the offset as stored (1001 - 1e-10 is rounded to 1.1e-13); at its ends the
  // distance grows at only half/1 x 1 m/s = 1.4e-5 m/s, so the tolerance of 1e-12 m on the
  // distance is ~7e-8 s on the instant: twice that is allowed.
  const double offset = (far + 1.0 - depth) - far;  // exact (Sterbenz)
  const double half = std::sqrt(1.0 - offset * offset), within = 2 * 1e-12 / half;
  for (const auto method : {core::PropagationMethod::dense, core::PropagationMethod::sparse,
                            core::PropagationMethod::cascade}) {
    SCOPED_TRACE(static_cast<int>(method));
    const auto events = simulate(s, 0, method).events;
    ASSERT_EQ(events.size(), 2u);
    EXPECT_TRUE(events[0].up);
    EXPECT_FALSE(events[1].up);
    EXPECT_NEAR(events[0].time, -half - y0, within);
    EXPECT_NEAR(events[1].time, half - y0, within);
  }
}
