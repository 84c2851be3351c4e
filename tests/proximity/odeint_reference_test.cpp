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

// --- Agents in R^d (agents.dimension 2 and 3) ---

using Points = std::vector<std::vector<double>>;  // one list of d coordinates per agent

// Agents in R^d (d = the length of each point) with a proximity schedule of radius 1.
json space_scenario(const Points& position, const Points& velocity, double alpha, double gamma,
                    double horizon, json attacks = json::array()) {
  json scenario =
      line_scenario(std::vector<double>(position.size()), std::vector<double>(position.size()),
                    alpha, gamma, horizon, std::move(attacks));
  scenario["agents"]["dimension"] = position.front().size();
  scenario["agents"]["position"] = position;
  scenario["agents"]["velocity"] = velocity;
  return scenario;
}

json along(json attack, std::vector<double> direction) {
  attack["direction"] = direction;
  return attack;
}

// Coordinate `axis` of agent i in a run's axis-by-axis layout.
double at(const std::vector<double>& values, const ReferenceRun& run, int i, int axis) {
  return values[axis * (values.size() / run.dimension) + i];
}

// The particular solution K t^2 + L t + M of p'' + gamma p' + alpha p = alpha (A t^2 + B t + C).
DampedOscillator quadratic_forcing(double alpha, double gamma, double A, double B, double C) {
  const double L = B - 2 * gamma * A / alpha, M = C - (2 * A + gamma * L) / alpha;
  return DampedOscillator(
      alpha, gamma, [=](double t) { return (A * t + L) * t + M; },
      [=](double t) { return 2 * A * t + L; });
}

// An attacker at rest at c (|c| = 5 in the plane, 7 in space) accelerates at a = 2 (3) toward
// agent 0 at the origin, along "direction" -c (not of unit length) in the plane and by one
// constant per axis in space: ||p_1|| = |c| - a t^2 / 2 reaches the radius at t = 2. From then
// on agent 0 obeys, on each axis, p'' + p' + p = p_1,a(t) = c_a - (c_a / |c|) (a / 2) t^2.
TEST(OdeintReference, DiagonalAttackerCrossesTheRadiusAtTheClosedFormTime) {
  struct Case {
    std::vector<double> c;
    double norm, a;
  };
  for (const Case& k : {Case{{3, 4}, 5, 2}, Case{{2, 3, 6}, 7, 3}}) {
    const int d = static_cast<int>(k.c.size());
    const Points rest(2, std::vector<double>(d, 0.0));
    json push = attack(1, "replace", 0, constant(k.a));
    if (d == 2) {
      push = along(push, {-k.c[0], -k.c[1]});
    } else {
      push["signal"] = json::array();
      for (const double c : k.c) push["signal"].push_back(constant(-k.a * c / k.norm));
    }
    const double horizon = 2.2;  // ||p_1 - p_0|| < 1 until then
    const ReferenceRun run = proximity_reference(
        space_scenario({rest[0], k.c}, rest, 1, 1, horizon, json::array({push})));
    ASSERT_EQ(run.dimension, d);
    ASSERT_EQ(run.position.size(), 2u * d);
    ASSERT_EQ(run.events.size(), 1u) << "d = " << d;
    expect_event(run.events[0], std::sqrt(2 * (k.norm - 1) / k.a), 0, 1, true);
    for (int axis = 0; axis < d; ++axis) {
      const double w = k.c[axis] / k.norm, tau = horizon - 2;
      EXPECT_NEAR(at(run.position, run, 1, axis), k.c[axis] - w * k.a * horizon * horizon / 2,
                  kTol);
      EXPECT_NEAR(at(run.velocity, run, 1, axis), -w * k.a * horizon, kTol);
      // p_1,a(2 + tau) = (c_a - 2 w a) - 2 w a tau - (w a / 2) tau^2.
      const DampedOscillator p0 =
          quadratic_forcing(1, 1, -w * k.a / 2, -2 * w * k.a, k.c[axis] - 2 * w * k.a);
      EXPECT_NEAR(at(run.position, run, 0, axis), p0.position(tau), kTol) << "axis " << axis;
      EXPECT_NEAR(at(run.velocity, run, 0, axis), p0.velocity(tau), kTol) << "axis " << axis;
    }
  }
}

// An attacker passing agent 0 at distance y0 on the line y = y0 at unit speed, p_1 = (t - 2, y0):
// y0 = 1 is a tangent miss (touching the radius at t = 2); y0 = 1 - 1e-6 cuts the disc over
// t = 2 -+ sqrt(1 - y0^2). In space, p_1 = (0.48, 0.36, z0 + t - t^2) touches the sphere from
// inside at t = 1/2 for z0 = 0.55 (0.48^2 + 0.36^2 + 0.8^2 = 1) and leaves it over
// t = 1/2 -+ 1e-3 for z0 = 0.55 + 1e-6. alpha = 0: the links change nothing else.
TEST(OdeintReference, TangentMissChangesNoLinkAndANearMissTwo) {
  for (const double y0 : {1.0, 1 - 1e-6}) {
    const ReferenceRun run = proximity_reference(
        space_scenario({{0, 0}, {-2, y0}}, {{0, 0}, {1, 0}}, 0, 1, 4,
                       json::array({along(attack(1, "replace", 0, constant(0)), {1, 0})})));
    if (y0 == 1) {
      EXPECT_TRUE(run.events.empty()) << run.events.size();
    } else {
      const double half = std::sqrt(1 - y0 * y0);
      ASSERT_EQ(run.events.size(), 2u);
      expect_event(run.events[0], 2 - half, 0, 1, true);
      expect_event(run.events[1], 2 + half, 0, 1, false);
    }
    EXPECT_NEAR(at(run.position, run, 1, 0), 2, kTol);
    EXPECT_NEAR(at(run.position, run, 1, 1), y0, kTol);
    EXPECT_EQ(at(run.position, run, 0, 0), 0);
  }
  for (const double z0 : {0.55, 0.55 + 1e-6}) {
    const json fall =
        attack(1, "replace", 0, json::array({constant(0), constant(0), constant(-2)}));
    const ReferenceRun run = proximity_reference(space_scenario(
        {{0, 0, 0}, {0.48, 0.36, z0}}, {{0, 0, 0}, {0, 0, 1}}, 0, 1, 1, json::array({fall})));
    if (z0 == 0.55) {
      EXPECT_TRUE(run.events.empty()) << run.events.size();
    } else {
      ASSERT_EQ(run.events.size(), 2u);
      expect_event(run.events[0], 0.5 - 1e-3, 0, 1, false);
      expect_event(run.events[1], 0.5 + 1e-3, 0, 1, true);
    }
    EXPECT_NEAR(at(run.position, run, 1, 2), z0, kTol);
    EXPECT_NEAR(at(run.velocity, run, 1, 2), -1, kTol);
    EXPECT_NEAR(at(run.position, run, 1, 0), 0.48, kTol);
  }
}

// alpha = 4, gamma = 2, formation {0, (0.2, 0, -0.1)}: agent 0 obeys on each axis
// p'' + 2 p' + 4 p = 4 (p_1,a - f_1,a) with p_1 = (0.5, 3t, 0.3), i.e. the particular solutions
// 0.3, 3t - 1.5 and 0.4, until ||p_1 - p_0|| reaches 1; then p'' = -2 p' on each axis.
TEST(OdeintReference, LinkedAgentInSpaceIsThreeDampedOscillatorsUntilTheLinkBreaks) {
  json scenario = space_scenario(
      {{0, 0, 0}, {0.5, 0, 0.3}}, {{0, 0, 0}, {0, 3, 0}}, 4, 2, 2,
      json::array({attack(1, "replace", 0, json::array({constant(0), constant(0), constant(0)}))}));
  scenario["agents"]["formation"] = Points{{0, 0, 0}, {0.2, 0, -0.1}};
  const ReferenceRun run = proximity_reference(scenario);
  const auto flat = [](double value) {
    return DampedOscillator(
        4, 2, [=](double) { return value; }, [](double) { return 0.0; });
  };
  const DampedOscillator p0[] = {
      flat(0.3),
      DampedOscillator(
          4, 2, [](double t) { return 3 * t - 1.5; }, [](double) { return 3.0; }),
      flat(0.4)};
  const auto p1 = [](double t, int axis) { return axis == 0 ? 0.5 : axis == 1 ? 3 * t : 0.3; };
  const double down = first_root(
      [&](double t) {
        double squared = 0;
        for (int axis = 0; axis < 3; ++axis)
          squared += std::pow(p1(t, axis) - p0[axis].position(t), 2);
        return squared - 1;
      },
      0, 2);
  ASSERT_EQ(run.events.size(), 1u);
  expect_event(run.events[0], down, 0, 1, false);
  const double decay = std::exp(-2 * (2 - down));
  for (int axis = 0; axis < 3; ++axis) {
    const DampedOscillator& p = p0[axis];
    EXPECT_NEAR(at(run.position, run, 0, axis),
                p.position(down) + p.velocity(down) * (1 - decay) / 2, kTol)
        << "axis " << axis;
    EXPECT_NEAR(at(run.velocity, run, 0, axis), p.velocity(down) * decay, kTol) << "axis " << axis;
    EXPECT_NEAR(at(run.position, run, 1, axis), p1(2, axis), kTol) << "axis " << axis;
  }
}

// A team on the x axis of the plane (y = 0, attacks along x) is the team on a line: the same
// events and x coordinates, y = 0 throughout; laid along the unit vector (0.6, 0.8) instead,
// the same events and the line's coordinates times (0.6, 0.8), up to the solver's accuracy.
// Also [x] entries and "direction": [1] are the line's own form.
TEST(OdeintReference, TeamOnOneAxisOfThePlaneIsTheTeamOnALine) {
  const std::vector<double> x{0, 0.5, 2.2}, v{0, 3, -1}, f{0, 0.2, -0.1};
  const json sinusoid = {{"kind", "sinusoid"}, {"amplitude", -4.0}, {"frequency", 0.5}};
  const json ramp = {{"kind", "ramp"}, {"slope", 1.5}, {"offset", -0.5}};
  json line = line_scenario(
      x, v, 4, 2, 3,
      json::array({attack(1, "replace", 0.25, sinusoid), attack(2, "additive", 0.5, ramp)}));
  line["agents"]["formation"] = f;
  const ReferenceRun reference = proximity_reference(line);
  ASSERT_GE(reference.events.size(), 3u);  // links both ways, between more than one pair

  struct Case {
    double ux, uy, tol;
  };
  for (const Case& k : {Case{1, 0, 1e-12}, Case{0.6, 0.8, kTol}}) {
    const auto plane = [&](const std::vector<double>& line_values) {
      Points points;
      for (const double value : line_values) points.push_back({value * k.ux, value * k.uy});
      return points;
    };
    const json zero = constant(0);
    json scenario = space_scenario(
        plane(x), plane(v), 4, 2, 3,
        json::array(
            {along(attack(1, "replace", 0.25, sinusoid), {2 * k.ux, 2 * k.uy}),
             attack(2, "additive", 0.5,
                    k.uy == 0
                        ? json::array({ramp, zero})
                        : json::array(
                              {{{"kind", "product"}, {"factors", {ramp, constant(k.ux)}}},
                               {{"kind", "product"}, {"factors", {ramp, constant(k.uy)}}}}))}));
    scenario["agents"]["formation"] = plane(f);
    const ReferenceRun run = proximity_reference(scenario);
    ASSERT_EQ(run.events.size(), reference.events.size())
        << "along (" << k.ux << ", " << k.uy << ")";
    for (std::size_t e = 0; e < run.events.size(); ++e) {
      const ReferenceLinkEvent& r = reference.events[e];
      EXPECT_NEAR(run.events[e].time, r.time, k.tol);
      EXPECT_EQ(run.events[e].i, r.i);
      EXPECT_EQ(run.events[e].j, r.j);
      EXPECT_EQ(run.events[e].up, r.up);
    }
    for (int i = 0; i < 3; ++i) {
      EXPECT_NEAR(at(run.position, run, i, 0), reference.position[i] * k.ux, k.tol);
      EXPECT_NEAR(at(run.position, run, i, 1), reference.position[i] * k.uy, k.tol);
      EXPECT_NEAR(at(run.velocity, run, i, 0), reference.velocity[i] * k.ux, k.tol);
      EXPECT_NEAR(at(run.velocity, run, i, 1), reference.velocity[i] * k.uy, k.tol);
      if (k.uy == 0) {
        EXPECT_EQ(at(run.position, run, i, 1), 0);
      }
    }
  }

  json listed = line;
  listed["agents"]["dimension"] = 1;
  for (const char* key : {"position", "velocity", "formation"})
    for (json& entry : listed["agents"][key]) entry = json::array({entry});
  listed["attacks"][0]["direction"] = {1};
  const ReferenceRun same = proximity_reference(listed);
  ASSERT_EQ(same.events.size(), reference.events.size());
  for (std::size_t e = 0; e < same.events.size(); ++e)
    EXPECT_EQ(same.events[e].time, reference.events[e].time);
  EXPECT_EQ(same.position, reference.position);
  EXPECT_EQ(same.velocity, reference.velocity);
}

TEST(OdeintReference, RefusesMalformedOrUnsupportedTeamsInSpace) {
  const json push = attack(1, "replace", 0, constant(1));
  const json base = space_scenario({{0, 0}, {0.5, 0}}, {{0, 0}, {0, 0}}, 1, 1, 1,
                                   json::array({along(push, {1, 1})}));
  EXPECT_NO_THROW(proximity_reference(base));
  const json zda = {{"kind", "zda"}, {"mode", 0}, {"amplitude", 1.0}};
  const json feedback = {{"kind", "feedback"}, {"kp", 1.0}, {"kv", 1.0}};
  const json samples = {{"kind", "samples"}, {"file", "attack.csv"}};
  json unknown = push;
  unknown["axis"] = 0;
  const json changes[] = {
      {{"agents", {{"dimension", 4}}}},
      {{"agents", {{"position", {0, 0.5}}}}},                // numbers in the plane
      {{"agents", {{"velocity", {{0, 0}, {0, 0, 0}}}}}},     // a point in space
      {{"agents", {{"formation", Points{{0, 0}}}}}},         // one entry for two agents
      {{"attacks", json::array({push})}},                    // one signal, no direction
      {{"attacks", json::array({along(push, {1, 0, 0})})}},  // a direction in space
      {{"attacks", json::array({along(push, {0, 0})})}},     // of no length
      {{"attacks", json::array({along(attack(1, "replace", 0, {constant(1), constant(1)}),
                                      {1, 0})})}},  // per axis and a direction
      {{"attacks", json::array({attack(1, "replace", 0, json::array({constant(1)}))})}},
      {{"attacks", json::array({along(attack(1, "replace", 0, zda), {1, 0})})}},
      {{"attacks", json::array({attack(1, "additive", 0, {feedback, feedback})})}},
      {{"attacks", json::array({along(attack(1, "replace", 0, feedback), {0, 1})})}},
      {{"attacks", json::array({along(attack(1, "replace", 0, samples), {0, 1})})}},
      {{"attacks", json::array({along(unknown, {1, 1})})}},
  };
  for (const json& change : changes) {
    json scenario = base;
    scenario.merge_patch(change);
    EXPECT_THROW(proximity_reference(scenario), std::invalid_argument) << change.dump();
  }
}

}  // namespace
}  // namespace rescue::testing
