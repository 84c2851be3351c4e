// The envelope threshold (detector.threshold kind "envelope"): no x(0) of its ball or box
// raises a false alarm attack-free, 1% lower at the worst x(0)'s test it does; `rescue reach`
// reports when every x(0) of a ball detects the attacker.
#include <gtest/gtest.h>

#include "detectors/observer_parameters.hpp"
#include "reach_support.hpp"

namespace rescue::reach_test {
namespace {

constexpr double kRadius = 0.05;

// The ball of radius kRadius, or a box of half-widths that differ per agent.
rx::InitialSet envelope_set(bool box) {
  rx::InitialSet set;
  if (!box) {
    set.radius = kRadius;
    return set;
  }
  set.kind = rx::InitialSet::Kind::box;
  set.position_half_width = {0.02, 0.0, 0.05, 0.01, 0.03, 0.02};
  set.velocity_half_width = {0.01, 0.02, 0.0, 0.0, 0.01, 0.03};
  return set;
}

json envelope_line(bool attacks, bool box = false) {
  json j = line_scenario();
  j["detector"]["threshold"] = {
      {"kind", "envelope"},
      {"center", {{"position", j["agents"]["position"]}, {"velocity", j["agents"]["velocity"]}}}};
  const rx::InitialSet set = envelope_set(box);
  if (box)
    j["detector"]["threshold"]["box"] = {{"position", set.position_half_width},
                                         {"velocity", set.velocity_half_width}};
  else
    j["detector"]["threshold"]["radius"] = kRadius;
  if (!attacks) j.erase("attacks");
  return j;
}

rx::ReachResult reach_set(const json& scenario, const rx::InitialSet& set) {
  rx::ReachOptions o;
  o.set = set;
  return rx::reach(experiments::resolve(parse(scenario)), o);
}

std::size_t detections(const experiments::ResolvedScenario& r) {
  return experiments::run(r).detections.size();
}

// The scenario from another x(0) with a given (already resolved) detector.
experiments::ResolvedScenario from(const experiments::ResolvedScenario& resolved, const json& j) {
  experiments::ResolvedScenario r = resolved;
  r.scenario = std::make_shared<const experiments::Scenario>(parse(j));
  return r;
}

class EnvelopeThreshold : public ::testing::TestWithParam<bool> {};  // a box, or the ball

TEST_P(EnvelopeThreshold, NoInitialStateOfItsSetRaisesAFalseAlarmAttackFree) {
  const json scenario = envelope_line(false, GetParam());
  const rx::InitialSet set = envelope_set(GetParam());
  const rx::ReachResult r = reach_set(scenario, set);
  ASSERT_TRUE(r.certified());
  EXPECT_EQ(r.flagged, 0);
  const auto spec = parse(scenario).simulation;
  std::mt19937_64 rng(31);
  std::vector<json> points;
  // Each point resolves its envelope again (one attack-free run with the columns): the
  // ball, the case, takes kPoints, the box a fifth (half of them vertices).
  const int count = GetParam() ? kPoints / 5 : kPoints;
  for (int k = 0; k < count; ++k) points.push_back(random_point(*spec, set, rng, k % 2 == 1));
  for (const auto& p : r.pairs) points.push_back(rx::initial_state_json(*spec, p.max.x0));
  for (const json& x : points) {
    // rescue run resolves the threshold again: with its center given, the same table.
    const auto resolved = experiments::resolve(parse(with_initial_state(scenario, x)));
    ASSERT_EQ(detections(resolved), 0u) << x.dump();
  }
}

TEST_P(EnvelopeThreshold, OnePercentLowerTheWorstInitialStateFlags) {
  const json scenario = envelope_line(false, GetParam());
  const auto resolved = experiments::resolve(parse(scenario));
  const rx::ReachResult r = reach_set(scenario, envelope_set(GetParam()));
  ASSERT_FALSE(r.pairs.empty());
  const auto spec = parse(scenario).simulation;
  const auto& own = resolved.detector.as<detectors::ObserverParameters>();
  auto lowered_table = std::make_shared<detectors::EnvelopeTable>(*own.threshold.envelope);
  for (auto& [pair, row] : lowered_table->by_pair)
    for (double& e : row)
      if (e >= 0) e *= 0.99;
  auto lowered = std::make_shared<detectors::ObserverParameters>(own);
  lowered->threshold.envelope = lowered_table;
  experiments::ResolvedScenario low = resolved;
  low.detector = detectors::DetectorSpec(*resolved.detector.kind, lowered);
  int flagged = 0;
  for (const auto& p : r.pairs) {
    const json x = with_initial_state(scenario, rx::initial_state_json(*spec, p.max.x0));
    EXPECT_EQ(detections(from(resolved, x)), 0u);
    flagged += detections(from(low, x)) > 0;
  }
  EXPECT_EQ(flagged, static_cast<int>(r.pairs.size())) << "every pair's worst x(0) flags at 99%";
}

INSTANTIATE_TEST_SUITE_P(BallAndBox, EnvelopeThreshold, ::testing::Values(false, true),
                         [](const auto& info) { return info.param ? "box" : "ball"; });

// (With the envelope itself the attacked line team is undecided at 0.55 s: the attack
// pushes a cooperative residual past the tight attack-free envelope for some x(0). The
// report is shown here with the scenario's constant threshold.)
TEST(EnvelopeThresholdReach, ReachReportsWhenEveryInitialStateDetectsTheAttacker) {
  const json scenario = line_scenario();
  rx::ReachOptions o;
  o.set.radius = kRadius;
  const rx::ReachResult r = rx::reach(experiments::resolve(parse(scenario)), o);
  const auto spec = parse(scenario).simulation;
  const json out = rx::reach_json(r, *spec, o.set);
  ASSERT_EQ(out["detections"].size(), 1u);
  const json& d = out["detections"][0];
  EXPECT_EQ(d["adversary"], 5);
  ASSERT_FALSE(d["first_guaranteed"].is_null()) << out["decisions"].dump();
  const double t = d["first_guaranteed"];
  // Every x(0) of the ball detects agent 5 by then.
  std::mt19937_64 rng(32);
  for (int k = 0; k < 100; ++k) {
    const auto summary = experiments::run(
        experiments::resolve(parse(with_initial_state(scenario, random_point(*spec, o.set, rng)))));
    double first = INFINITY;
    for (const auto& det : summary.detections)
      if (det.suspect == 5) first = std::min(first, events::to_seconds(det.time));
    EXPECT_LE(first, t + 1e-12);
  }
}

TEST(EnvelopeThresholdReach, ReachRefusesAnEnvelopeThatMovesWithX0) {
  json scenario = envelope_line(false);
  scenario["detector"]["threshold"].erase("center");
  rx::ReachOptions o;
  o.set.radius = kRadius;
  try {
    rx::reach(experiments::resolve(parse(scenario)), o);
    FAIL() << "expected an InputError";
  } catch (const core::InputError& e) {
    EXPECT_EQ(e.where(), "detector.threshold.center");
  }
}

}  // namespace
}  // namespace rescue::reach_test
