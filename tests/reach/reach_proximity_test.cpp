// A proximity network's links decided for a whole set of initial states, against plain
// runs of points of the set: none changes a link before the instant reach stops at, the
// nearest witness changes it there and the farthest does not; a set that stays clear of
// the radius is certified with the events of every point.
#include <gtest/gtest.h>

#include <sstream>

#include "experiments/reach/reach.hpp"
#include "reach_support.hpp"

namespace rescue::reach_test {
namespace {

// Five agents on a line, linked while closer than 1; agent 4 closes in on agent 2 and
// links at about 0.67 s.
json line_proximity() {
  return json::parse(R"({
    "name": "reach_proximity_line", "horizon": 1.5, "seed": 7,
    "agents": {"count": 5, "position": [0.0, 0.8, 1.6, 2.4, 3.2],
               "velocity": [0.5, 0.0, 0.0, 0.0, -2.0], "formation": [0.0, 0.2, 0.4, 0.6, 0.8]},
    "control": {"alpha": 1.0, "gamma": 3.0},
    "network": {"schedule": {"kind": "proximity", "radius": 1.0}},
    "attacks": [{"agent": 4, "mode": "additive", "start": 0.0,
                 "signal": {"kind": "constant", "value": 0.1}}],
    "detector": {"kind": "two_hop", "hv": 2.0, "sample_period": 0.05,
                 "threshold": {"kind": "constant", "value": 0.95}}
  })");
}

// Four agents in the plane: agent 3 passes by the others, a link goes down then others
// come up.
json planar_proximity() {
  return json::parse(R"({
    "name": "reach_proximity_planar", "horizon": 2.0, "seed": 2,
    "agents": {"count": 4, "dimension": 2,
               "position": [[0, 0], [0.9, 0], [0.45, 0.8], [0.45, -0.6]],
               "velocity": [[0, 0], [0, 0], [0, 0], [1.5, -0.5]]},
    "control": {"alpha": 1.0, "gamma": 2.0},
    "network": {"schedule": {"kind": "proximity", "radius": 1.0}},
    "detector": {"kind": "none"}
  })");
}

struct LinkChange {
  events::Time time = 0;
  json pair;
  bool up = false;  // the link came up
};

// The plain run's link changes, in order.
std::vector<LinkChange> link_changes(const json& scenario) {
  std::ostringstream trace;
  experiments::RunOptions options;
  options.trace = &trace;
  experiments::run(experiments::resolve(parse(scenario)), options);
  std::vector<LinkChange> out;
  std::istringstream lines(trace.str());
  for (std::string line; std::getline(lines, line);) {
    const json e = json::parse(line);
    if (e["type"] == "link_up" || e["type"] == "link_down")
      out.push_back({e["t_ns"].get<events::Time>(), e["links"][0], e["type"] == "link_up"});
  }
  return out;
}

std::optional<LinkChange> first_change_of(const std::vector<LinkChange>& changes,
                                          const json& pair) {
  for (const auto& c : changes)
    if (c.pair == pair) return c;
  return std::nullopt;
}

void expect_no_point_changes_a_link_before(const json& scenario, const rx::InitialSet& set) {
  const auto sc = parse(scenario);
  rx::ReachOptions o;
  o.set = set;
  const auto r = rx::reach(experiments::resolve(sc), o);
  ASSERT_TRUE(r.undecided_link) << scenario["name"] << ": the set should reach the radius";
  const rx::UndecidedLink& u = *r.undecided_link;
  EXPECT_EQ(r.end, u.time);
  EXPECT_LT(u.min, u.radius);
  EXPECT_GE(u.max, u.radius);
  const auto& center = link_changes(scenario);
  ASSERT_FALSE(center.empty());
  EXPECT_LE(u.time, center.front().time) << "the scenario's own x(0) is in the set";
  std::mt19937_64 rng(11);
  for (int k = 0; k < kPoints; ++k) {
    const auto changes =
        link_changes(with_initial_state(scenario, random_point(*sc.simulation, set, rng)));
    if (!changes.empty()) ASSERT_GE(changes.front().time, u.time) << scenario["name"] << " #" << k;
  }
  // The witnesses on the two sides at the undecided instant: the one that changes the
  // link does so there (within the grid's nanosecond), the other only later if at all. A
  // link that was down comes up for the nearest x(0); one that was up goes for the farthest.
  const json pair = {u.i, u.j};
  const auto& spec = *sc.simulation;
  const auto near = first_change_of(
      link_changes(with_initial_state(scenario, rx::initial_state_json(spec, u.linked))), pair);
  const auto far = first_change_of(
      link_changes(with_initial_state(scenario, rx::initial_state_json(spec, u.unlinked))), pair);
  const auto own = first_change_of(center, pair);
  ASSERT_TRUE(own) << "the scenario's x(0) changes that link next";
  const auto& changes = own->up ? near : far;
  const auto& keeps = own->up ? far : near;
  ASSERT_TRUE(changes) << scenario["name"];
  EXPECT_LE(std::llabs(changes->time - u.time), 1) << scenario["name"];
  if (keeps) EXPECT_GT(keeps->time, u.time) << scenario["name"];
}

TEST(ReachProximity, NoPointOfTheSetChangesALinkBeforeTheUndecidedInstant) {
  rx::InitialSet ball;
  ball.radius = 1e-3;
  expect_no_point_changes_a_link_before(line_proximity(), ball);
  expect_no_point_changes_a_link_before(planar_proximity(), ball);
  rx::InitialSet box;
  box.kind = rx::InitialSet::Kind::box;
  box.position_half_width = {0.002, 0.0, 0.001, 0.003, 0.001, 0.0, 0.002, 0.001};
  box.velocity_half_width = {0.001, 0.001, 0.0, 0.002, 0.0, 0.0, 0.001, 0.001};
  expect_no_point_changes_a_link_before(planar_proximity(), box);
}

TEST(ReachProximity, ASetClearOfTheRadiusIsCertifiedWithTheEventsOfEveryPoint) {
  json scenario = line_proximity();
  scenario["horizon"] = 0.5;  // before agent 4 reaches agent 2
  const auto sc = parse(scenario);
  rx::ReachOptions o;
  o.set.radius = 1e-3;
  const auto r = rx::reach(experiments::resolve(sc), o);
  ASSERT_TRUE(r.certified());
  std::mt19937_64 rng(5);
  for (int k = 0; k < kPoints / 5; ++k)
    EXPECT_EQ(run_plain(with_initial_state(scenario, random_point(*sc.simulation, o.set, rng)), 0)
                  .fingerprint,
              r.fingerprint);
}

}  // namespace
}  // namespace rescue::reach_test
