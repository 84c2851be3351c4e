// Self-tests of the Boost.Odeint proximity reference against analytic solutions.
#include "odeint_reference.hpp"

#include <cmath>
#include <complex>
#include <fstream>
#include <functional>
#include <numbers>

#include <gtest/gtest.h>

namespace rescue::testing {
namespace {

using nlohmann::json;
using Function = std::function<double(double)>;
constexpr double kTol = 1e-9;
constexpr double kPi = std::numbers::pi;

// Agents on a line with a proximity schedule of radius 1.
json line_scenario(std::vector<double> position, std::vector<double> velocity, double alpha,
                   double gamma, double horizon, json attacks = json::array()) {
  return {{"name", "odeint-reference-self-test"},
          {"horizon", horizon},
          {"agents", {{"count", position.size()}, {"position", position}, {"velocity", velocity}}},
          {"control", {{"alpha", alpha}, {"gamma", gamma}}},
          {"network", {{"schedule", {{"kind", "proximity"}, {"radius", 1.0}}}}},
          {"attacks", attacks}};
}

json attack(int agent, const char* mode, double start, json signal) {
  return {{"agent", agent}, {"mode", mode}, {"start", start}, {"signal", signal}};
}

json constant(double value) {
  return {{"kind", "constant"}, {"value", value}};
}

// The first root of f in [lo, hi]: a scan in steps of 1e-4, then bisection to the last bit.
double first_root(const Function& f, double lo, double hi) {
  double a = lo;
  while (a < hi && (f(a) < 0) == (f(a + 1e-4) < 0)) a += 1e-4;
  double b = a + 1e-4;
  const bool negative_at_a = f(a) < 0;
  for (double mid = a + (b - a) / 2; mid > a && mid < b; mid = a + (b - a) / 2)
    ((f(mid) < 0) == negative_at_a ? a : b) = mid;
  return b;
}

// p'' + gamma p' + alpha p = forcing, p(0) = p'(0) = 0, from a particular solution P:
// p = P + c1 e^(r1 t) + c2 e^(r2 t), r1 != r2 the roots of r^2 + gamma r + alpha.
struct DampedOscillator {
  DampedOscillator(double alpha, double gamma, Function particular, Function particular_rate)
      : P(std::move(particular)), dP(std::move(particular_rate)) {
    const std::complex<double> root = std::sqrt(std::complex<double>(gamma * gamma - 4 * alpha));
    r1 = (-gamma + root) / 2.0;
    r2 = (-gamma - root) / 2.0;
    c1 = (r2 * P(0) - dP(0)) / (r1 - r2);
    c2 = -P(0) - c1;
  }
  double position(double t) const {
    return P(t) + std::real(c1 * std::exp(r1 * t) + c2 * std::exp(r2 * t));
  }
  double velocity(double t) const {
    return dP(t) + std::real(c1 * r1 * std::exp(r1 * t) + c2 * r2 * std::exp(r2 * t));
  }
  Function P, dP;
  std::complex<double> r1, r2, c1, c2;
};

void expect_event(const ReferenceLinkEvent& event, double time, int i, int j, bool up) {
  EXPECT_NEAR(event.time, time, kTol);
  EXPECT_EQ(event.i, i);
  EXPECT_EQ(event.j, j);
  EXPECT_EQ(event.up, up);
}

// (a) alpha = gamma = 0: constant velocities; the links use the true positions.
TEST(OdeintReference, ConstantVelocitiesLinkAtTheExactCrossingTimes) {
  json scenario = line_scenario({0, 3, 10}, {0.5, -0.5, 0}, 0, 0, 5);
  scenario["agents"]["formation"] = {0, 0.5, 0};  // would move the crossings if used
  const ReferenceRun run = proximity_reference(scenario);
  ASSERT_EQ(run.events.size(), 2u);
  expect_event(run.events[0], 2, 0, 1, true);  // distance 3 - t
  expect_event(run.events[1], 4, 0, 1, false);
  EXPECT_NEAR(run.position[0], 2.5, kTol);
  EXPECT_NEAR(run.position[1], 0.5, kTol);
  EXPECT_NEAR(run.position[2], 10, kTol);
  EXPECT_NEAR(run.velocity[1], -0.5, kTol);
}

// (a) alpha = 0, gamma = 2: p_i = p_i(0) + v_i(0) (1 - e^(-2t)) / 2.
TEST(OdeintReference, DampedDriftLinksAtTheAnalyticTimes) {
  const ReferenceRun run = proximity_reference(line_scenario({0, 3}, {5, -5}, 0, 2, 2));
  ASSERT_EQ(run.events.size(), 2u);  // distance 3 - 5 (1 - e^(-2t))
  expect_event(run.events[0], -std::log(0.6) / 2, 0, 1, true);
  expect_event(run.events[1], std::log(5.0) / 2, 0, 1, false);
  EXPECT_NEAR(run.position[0], 2.5 * (1 - std::exp(-4)), kTol);
  EXPECT_NEAR(run.position[1], 3 - 2.5 * (1 - std::exp(-4)), kTol);
  EXPECT_NEAR(run.velocity[0], 5 * std::exp(-4), kTol);
}

// (b) A replace-mode sinusoid from t = 0.25: p_1 = 3.3 - s + sin(2 pi s) / (2 pi).
TEST(OdeintReference, ReplaceAttackerFollowsItsSignalFromItsStart) {
  const json sinusoid = {{"kind", "sinusoid"}, {"amplitude", -2 * kPi}, {"frequency", 1.0}};
  json scenario = line_scenario({0, 3.3}, {0, 0}, 0, 1, 5.25,
                                json::array({attack(1, "replace", 0.25, sinusoid)}));
  scenario["detector"] = {{"kind", "two_hop"},
                          {"isolate", false},
                          {"threshold", {{"kind", "constant"}, {"value", 1.0}}}};
  const ReferenceRun run = proximity_reference(scenario);
  const Function p1 = [](double s) { return 3.3 - s + std::sin(2 * kPi * s) / (2 * kPi); };
  ASSERT_EQ(run.events.size(), 2u);
  expect_event(run.events[0], 0.25 + first_root([&](double s) { return p1(s) - 1; }, 0, 5), 0, 1,
               true);
  expect_event(run.events[1], 0.25 + first_root([&](double s) { return p1(s) + 1; }, 0, 5), 0, 1,
               false);
  EXPECT_NEAR(run.position[1], p1(5), kTol);
  EXPECT_NEAR(run.velocity[1], -1 + std::cos(2 * kPi * 5), kTol);
  EXPECT_EQ(run.position[0], 0);
}

// (b) An additive sum of constant, ramp and polynomial, u = a + b s, keeps the damping:
// v' = -gamma v + a + b s from t = 0.5, alone (no neighbours).
TEST(OdeintReference, AdditiveAttackerAddsItsSignalToTheProtocol) {
  const json signal = {{"kind", "sum"},
                       {"terms",
                        {constant(0.25),
                         {{"kind", "ramp"}, {"slope", 0.5}, {"offset", 0.5}},
                         {{"kind", "polynomial"}, {"coefficients", {0.25, 0.5}}}}}};
  const double a = 1, b = 1, gamma = 2, s = 1.5;
  const ReferenceRun run = proximity_reference(line_scenario(
      {-10, 0}, {0, 0}, 1, gamma, 0.5 + s, json::array({attack(1, "additive", 0.5, signal)})));
  const double k = a / gamma - b / (gamma * gamma), decay = 1 - std::exp(-gamma * s);
  EXPECT_TRUE(run.events.empty());
  EXPECT_NEAR(run.velocity[1], k * decay + b * s / gamma, kTol);
  EXPECT_NEAR(run.position[1], k * (s - decay / gamma) + b * s * s / (2 * gamma), kTol);
}

// (b) alpha = 4, gamma = 2, formation {0, 0.2}: agent 0 obeys
// p0'' + 2 p0' + 4 p0 = 4 (p1 - 0.2) with p1 = 0.5 + 3t until the link breaks at distance 1,
// then p0'' = -2 p0'.
TEST(OdeintReference, LinkedAgentIsTheDampedOscillatorUntilTheLinkBreaks) {
  json scenario =
      line_scenario({0, 0.5}, {0, 3}, 4, 2, 2, json::array({attack(1, "replace", 0, constant(0))}));
  scenario["agents"]["formation"] = {0, 0.2};
  const ReferenceRun run = proximity_reference(scenario);
  const DampedOscillator p0(
      4, 2, [](double t) { return -1.2 + 3 * t; }, [](double) { return 3.0; });
  const double down = first_root([&](double t) { return 0.5 + 3 * t - p0.position(t) - 1; }, 0, 2);
  ASSERT_EQ(run.events.size(), 1u);
  expect_event(run.events[0], down, 0, 1, false);
  const double decay = std::exp(-2 * (2 - down));
  EXPECT_NEAR(run.position[0], p0.position(down) + p0.velocity(down) * (1 - decay) / 2, kTol);
  EXPECT_NEAR(run.velocity[0], p0.velocity(down) * decay, kTol);
  EXPECT_NEAR(run.position[1], 6.5, kTol);
}

// (c) p1 = 1 - 1e-8 + (t - 0.5)^2: inside for 2e-4 s, a fifth of the 1 ms step cap the
// solver takes on this quadratic.
TEST(OdeintReference, ExcursionShorterThanOneStepGivesTwoEvents) {
  const ReferenceRun run = proximity_reference(line_scenario(
      {0, 1.25 - 1e-8}, {0, -1}, 0, 1, 1, json::array({attack(1, "replace", 0, constant(2))})));
  ASSERT_EQ(run.events.size(), 2u);
  expect_event(run.events[0], 0.5 - 1e-4, 0, 1, true);
  expect_event(run.events[1], 0.5 + 1e-4, 0, 1, false);
  EXPECT_NEAR(run.position[1], 1.25 - 1e-8, kTol);
}

// Distance 1 reached from outside (p1 = 1.25 - t + t^2) or inside (p1 = 0.75 + t - t^2).
TEST(OdeintReference, TouchingTheRadiusChangesNoLink) {
  for (const double side : {1.0, -1.0}) {
    const ReferenceRun run = proximity_reference(
        line_scenario({0, 1 + side / 4}, {0, -side}, 0, 1, 1,
                      json::array({attack(1, "replace", 0, constant(2 * side))})));
    EXPECT_TRUE(run.events.empty()) << "side " << side << ": " << run.events.size();
    EXPECT_NEAR(run.position[1], 1 + side / 4, kTol);
  }
}

// Moving together at exactly the radius, the pair touches it all along; a link (even one
// from round-off) would pull the two together.
TEST(OdeintReference, MovingTogetherAtTheRadiusMakesNoLink) {
  const ReferenceRun run = proximity_reference(line_scenario({0.25, 1.25}, {0.3, 0.3}, 1, 0, 1));
  EXPECT_TRUE(run.events.empty()) << run.events.size();
  EXPECT_NEAR(run.position[0], 0.55, kTol);
  EXPECT_NEAR(run.position[1], 1.55, kTol);
}

// The 200 Hz attacker: p1 = 1 - a (1 - cos(w t)), a = A / w^2 ~ 0.1; starting at
// distance 1, the link comes up at once and stays, so p0'' + 3 p0' + p0 = p1(t).
TEST(OdeintReference, HighFrequencyAttackerDrivesTheForcedOscillator) {
  const double amplitude = 157913.67, omega = 2 * kPi * 200, a = amplitude / (omega * omega);
  const json sinusoid = {
      {"kind", "sinusoid"}, {"amplitude", amplitude}, {"frequency", 200.0}, {"phase", -kPi / 2}};
  const ReferenceRun run = proximity_reference(
      line_scenario({0, 1}, {0, 0}, 1, 3, 1, json::array({attack(1, "replace", 0, sinusoid)})));
  const std::complex<double> gain = 1.0 / std::complex<double>(1 - omega * omega, 3 * omega);
  const auto wave = [=](double t) {
    return a * gain * std::exp(std::complex<double>(0, omega * t));
  };
  const DampedOscillator p0(
      1, 3, [&](double t) { return 1 - a + std::real(wave(t)); },
      [&](double t) { return std::real(std::complex<double>(0, omega) * wave(t)); });
  ASSERT_EQ(run.events.size(), 1u);
  expect_event(run.events[0], 0, 0, 1, true);
  EXPECT_NEAR(run.position[0], p0.position(1), kTol);
  EXPECT_NEAR(run.velocity[0], p0.velocity(1), kTol);
  // cos(400 pi) = 1; the attacker's 125 m/s swings leave about 5e-10 of round-off.
  EXPECT_NEAR(run.position[1], 1, 2e-9);
}

TEST(OdeintReference, RefusesWhatChangesThePlant) {
  const json base = line_scenario({0, 0.5}, {0, 0}, 1, 1, 1);
  const json samples = {{"kind", "samples"}, {"file", "attack.csv"}};
  const json feedback = {{"kind", "feedback"}, {"kp", 1.0}, {"kv", 1.0}};
  const json changes[] = {
      {{"network", {{"dos", {{"windows", {{0.1, 0.2}}}}}}}},
      {{"network", {{"packet_loss", {{"kind", "bernoulli"}, {"p", 0.1}, {"slot", 0.1}}}}}},
      {{"network", {{"schedule", {{"kind", "periodic"}, {"dwell", {1.0}}}}}}},
      {{"detector", {{"kind", "dp_msr"}, {"F", 1}, {"period", 0.05}}}},
      {{"detector", {{"kind", "two_hop"}, {"threshold", {{"kind", "constant"}, {"value", 1.0}}}}}},
      {{"attacks", json::array({attack(1, "replace", 0, samples)})}},
      {{"attacks", json::array({attack(1, "additive", 0, feedback)})}},
  };
  for (const json& change : changes) {
    json scenario = base;
    scenario.merge_patch(change);
    EXPECT_THROW(proximity_reference(scenario), std::invalid_argument) << change.dump();
  }
  std::ifstream example(RESCUE_SOURCE_DIR "/docs/examples/proximity.json");
  EXPECT_THROW(proximity_reference(json::parse(example)), std::invalid_argument);  // DoS, DP-MSR
}

}  // namespace
}  // namespace rescue::testing
