// Agents in R^d against an independent dense solution: the d-fold Kronecker system.
//
// A team of n agents in R^d is, axis by axis, the same protocol; as one linear system it
// is the network-level system with L replaced by L kron I_d. The reference writes that
// system as a one-dimensional team of n d agents, agent (i, a) = i d + a standing for
// agent i's axis a, linked to (j, a) whenever i and j are linked: its Laplacian is
// exactly L kron I_d, its observers are the per-axis observers, and it runs with the dense
// propagator (the exponential of the whole Kronecker system, no per-axis splitting).
// The network the d-dimensional run used (switching, DoS windows, isolations: the trace's
// "network" lines) is replayed as an explicit switch list, so the reference needs no
// detector decisions of its own; its residuals give, per axis, what the d-dimensional
// run's norms must be made of.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <optional>
#include <set>
#include <sstream>

#include "experiments/run/run.hpp"
#include "experiments/scenario/scenario.hpp"
#include "planar_support.hpp"

namespace rescue::experiments {
namespace {

using nlohmann::json;
using test_support::planar::network_steps;
using test_support::planar::RunRecord;

// A d-dimensional team with two topology modes, a DoS window, an additive attack with a
// signal per axis, a replace-mode attack along a direction, a feedback attack (in R^d it
// tracks a d-dimensional reference), and 2-hop detectors that isolate.
json planar_scenario(int d) {
  const std::vector<std::vector<double>> p0 = {{0.0, 0.3, -0.2}, {1.1, -0.4, 0.5},
                                               {2.0, 0.8, 0.1},  {2.9, -0.1, -0.6},
                                               {4.2, 0.5, 0.9},  {5.0, -0.7, 0.3}};
  const std::vector<std::vector<double>> v0 = {{0.2, 0.0, 0.1},  {0.0, -0.1, 0.0}, {-0.3, 0.2, 0.0},
                                               {0.1, 0.0, -0.2}, {0.0, 0.1, 0.0},  {0.0, 0.0, 0.3}};
  json pos = json::array(), vel = json::array(), off = json::array();
  for (int i = 0; i < 6; ++i) {
    json p = json::array(), v = json::array(), f = json::array();
    for (int a = 0; a < d; ++a) {
      p.push_back(p0[i][a]);
      v.push_back(v0[i][a]);
      f.push_back(0.5 * i * (a == 0));
    }
    pos.push_back(p);
    vel.push_back(v);
    off.push_back(f);
  }
  json per_axis = json::array({json{{"kind", "constant"}, {"value", 0.8}},
                               json{{"kind", "sinusoid"}, {"amplitude", 0.5}, {"frequency", 0.7}},
                               json{{"kind", "ramp"}, {"slope", -0.3}, {"offset", 0.1}}});
  per_axis.erase(per_axis.begin() + d, per_axis.end());
  json direction = json::array({1.0, -2.0, 0.5});
  direction.erase(direction.begin() + d, direction.end());
  // The feedback attack: a reference per axis in the plane, one along a direction in space.
  json reference = json::array();
  for (int a = 0; a < d; ++a)
    reference.push_back(json{{"kind", "feedback"},
                             {"kp", 2.0},
                             {"kv", 1.5},
                             {"position", {{"kind", "ramp"}, {"slope", 0.2 * (a + 1)}}}});
  json tracking = {{"agent", 5}, {"mode", "additive"}, {"start", 2.2}, {"signal", reference}};
  if (d == 3)
    tracking = {
        {"agent", 5},
        {"mode", "additive"},
        {"start", 2.2},
        {"direction", {0.3, 1.0, -0.6}},
        {"signal",
         {{"kind", "feedback"},
          {"kp", 2.0},
          {"kv", 1.5},
          {"position", {{"kind", "ramp"}, {"slope", 0.5}}},
          {"feedforward", {{"kind", "sinusoid"}, {"amplitude", 0.4}, {"frequency", 1.1}}}}}};
  return json{
      {"name", "kronecker_" + std::to_string(d)},
      {"horizon", 4.0},
      {"seed", 3},
      {"agents",
       {{"count", 6}, {"dimension", d}, {"position", pos}, {"velocity", vel}, {"formation", off}}},
      {"control", {{"alpha", 1.2}, {"gamma", 1.8}}},
      {"network",
       {{"modes",
         json::array({json{{"edges", {{0, 1}, {1, 2}, {2, 3}, {3, 4}, {4, 5}, {0, 2}, {3, 5}}}},
                      json{{"edges", {{0, 1}, {1, 3}, {2, 3}, {2, 4}, {4, 5}, {1, 5}}}}})},
        {"schedule", {{"kind", "periodic"}, {"dwell", {0.7, 0.45}}}},
        {"dos", {{"windows", json::array({json{{"start", 1.3}, {"end", 1.75}}})}}}}},
      {"attacks",
       json::array({json{{"agent", 1}, {"mode", "additive"}, {"start", 0.4}, {"signal", per_axis}},
                    json{{"agent", 4},
                         {"mode", "replace"},
                         {"start", 0.9},
                         {"direction", direction},
                         {"signal", {{"kind", "ramp"}, {"slope", 0.6}}}},
                    tracking})},
      {"detector",
       {{"kind", "two_hop"},
        {"hv", 1.0},
        {"sample_period", 0.01},
        {"threshold", {{"kind", "constant"}, {"value", 0.12}}},
        {"isolate", true}}}};
}

// The Kronecker system as a one-dimensional team (agent i's axis a is agent i d + a),
// under the network sequence the d-dimensional run used.
json kronecker_reference(const json& planar,
                         const std::vector<std::pair<double, core::EdgeList>>& steps) {
  const int n = planar["agents"]["count"], d = planar["agents"]["dimension"];
  json pos = json::array(), vel = json::array(), off = json::array();
  for (int i = 0; i < n; ++i)
    for (int a = 0; a < d; ++a) {
      pos.push_back(planar["agents"]["position"][i][a]);
      vel.push_back(planar["agents"]["velocity"][i][a]);
      off.push_back(planar["agents"]["formation"][i][a]);
    }
  std::map<core::EdgeList, int> mode_of;
  json modes = json::array(), switches = json::array();
  for (const auto& [t, edges] : steps) {
    auto [it, fresh] = mode_of.emplace(edges, static_cast<int>(mode_of.size()));
    if (fresh) {
      json e = json::array();
      for (const auto& link : edges)
        for (int a = 0; a < d; ++a) e.push_back({link.i * d + a, link.j * d + a});
      modes.push_back(json{{"edges", e}});
    }
    if (t > 0) switches.push_back(json{{"time", t}, {"mode", it->second}});
  }
  json attacks = json::array();
  for (const auto& at : planar["attacks"]) {
    for (int a = 0; a < d; ++a) {
      json signal;
      if (at.contains("direction")) {
        double norm = 0;
        for (double u : at["direction"]) norm += u * u;
        const double u = at["direction"][a].get<double>() / std::sqrt(norm);
        auto times_u = [u](const json& x) {
          return json{{"kind", "product"},
                      {"factors", json::array({json{{"kind", "constant"}, {"value", u}}, x})}};
        };
        signal = at["signal"];
        if (signal["kind"] == "feedback") {  // the reference terms along u
          for (const char* part : {"position", "velocity", "feedforward"})
            if (signal.contains(part)) signal[part] = times_u(signal[part]);
        } else {
          signal = times_u(signal);
        }
      } else {
        signal = at["signal"][a];
      }
      attacks.push_back(json{{"agent", at["agent"].get<int>() * d + a},
                             {"mode", at["mode"]},
                             {"start", at["start"]},
                             {"signal", signal}});
    }
  }
  json detector = planar["detector"];
  detector["threshold"] = {{"kind", "constant"}, {"value", 1e9}};
  detector["isolate"] = false;
  return json{
      {"name", "kronecker_reference"},
      {"horizon", planar["horizon"]},
      {"agents", {{"count", n * d}, {"position", pos}, {"velocity", vel}, {"formation", off}}},
      {"control", planar["control"]},
      {"network", {{"modes", modes}, {"schedule", {{"kind", "explicit"}, {"switches", switches}}}}},
      {"attacks", attacks},
      {"detector", detector}};
}

void expect_close(double got, double want, double tol, const std::string& what) {
  EXPECT_LE(std::abs(got - want), tol * std::max(1.0, std::abs(want)))
      << what << ": " << got << " vs " << want;
}

class Kronecker : public ::testing::TestWithParam<int> {};

TEST_P(Kronecker, MatchesTheDenseKroneckerSystemWithSwitchingDosAttacksAndDetectors) {
  const int d = GetParam();
  const json planar = planar_scenario(d);
  const RunRecord run = test_support::planar::run(planar, 0.05);
  // The run must exercise what it claims to: detections, isolations, several networks.
  ASSERT_GE(run.summary["detections"].size(), 2u);
  ASSERT_GE(run.summary["isolated_links"].size(), 2u);
  const auto steps = network_steps(run.trace);
  ASSERT_GE(steps.size(), 6u);

  const json reference = kronecker_reference(planar, steps);
  const RunRecord ref = test_support::planar::run(reference, 0.05, core::PropagationMethod::dense);
  EXPECT_EQ(ref.summary["propagation"], "dense");
  ASSERT_EQ(ref.summary["detections"].size(), 0u);

  const int n = 6;
  for (int i = 0; i < n; ++i)
    for (int a = 0; a < d; ++a) {
      const std::string at = "agent " + std::to_string(i) + " axis " + std::to_string(a);
      expect_close(run.summary["final_state"]["position"][i][a],
                   ref.summary["final_state"]["position"][i * d + a], 1e-10, "final p, " + at);
      expect_close(run.summary["final_state"]["velocity"][i][a],
                   ref.summary["final_state"]["velocity"][i * d + a], 1e-10, "final v, " + at);
    }
  // Every sample: positions then velocities, agent by agent, axes within an agent -- the
  // reference's agent order, so the rows compare entry by entry.
  ASSERT_EQ(run.samples.rows.size(), ref.samples.rows.size());
  for (std::size_t k = 0; k < run.samples.rows.size(); ++k)
    expect_close(run.samples.rows[k], ref.samples.rows[k], 1e-10,
                 "sample entry " + std::to_string(k));

  // Residual norms: the d per-axis residuals of the reference, combined. Instants at which
  // the network changed are left out: there the reference's switch comes before the tests
  // of that instant, while an isolation in the run comes after them.
  std::set<double> changes;
  for (const auto& [t, edges] : steps) changes.insert(t);
  std::map<std::tuple<double, int, int>, double> squares;
  for (std::size_t k = 0; k < ref.residuals.time.size(); ++k) {
    const int i = ref.residuals.detector[k], j = ref.residuals.neighbour[k];
    if (i % d != j % d) continue;
    const double r = ref.residuals.residual[k];
    squares[{ref.residuals.time[k], i / d, j / d}] += r * r;
  }
  int compared = 0;
  std::map<std::pair<int, int>, double> first_over;  // from the reference's norms
  for (std::size_t k = 0; k < run.residuals.time.size(); ++k) {
    const double t = run.residuals.time[k];
    const int i = run.residuals.detector[k], j = run.residuals.neighbour[k];
    const auto found = squares.find({t, i, j});
    if (changes.count(t) || found == squares.end()) continue;
    const double norm = std::sqrt(found->second);
    expect_close(
        run.residuals.residual[k], norm, 1e-10,
        "residual " + std::to_string(i) + "->" + std::to_string(j) + " at " + std::to_string(t));
    if (norm > run.residuals.threshold[k] && !first_over.count({i, j})) first_over[{i, j}] = t;
    ++compared;
  }
  EXPECT_GT(compared, 500);
  // Each detection is the first sample at which the reference's norm exceeds the threshold
  // (or falls on a change instant, before any compared sample exceeded it).
  for (const auto& det : run.summary["detections"]) {
    const std::pair<int, int> pair{det["detector"], det["suspect"]};
    const double t = det["time"];
    if (changes.count(t)) {
      EXPECT_TRUE(!first_over.count(pair) || first_over[pair] > t)
          << pair.first << "->" << pair.second;
      continue;
    }
    ASSERT_TRUE(first_over.count(pair)) << pair.first << "->" << pair.second << " at " << t;
    EXPECT_DOUBLE_EQ(first_over[pair], t);
  }

  // crossing_time, the first instant in the last sample period at which the norm reached
  // the threshold: against the reference's residuals tested every 0.1 ms (the observers are
  // continuous-time, so only the grid of their tests changes).
  json fine = reference;
  fine["detector"]["sample_period"] = 1e-4;
  const RunRecord dense = test_support::planar::run(fine, 0, core::PropagationMethod::dense);
  std::map<std::pair<int, int>, std::map<double, double>> fine_norm;  // (i, j) -> t -> |r|^2
  for (std::size_t k = 0; k < dense.residuals.time.size(); ++k) {
    const int i = dense.residuals.detector[k], j = dense.residuals.neighbour[k];
    if (i % d != j % d) continue;
    const double r = dense.residuals.residual[k];
    fine_norm[{i / d, j / d}][dense.residuals.time[k]] += r * r;
  }
  const double eps = planar["detector"]["threshold"]["value"], period = 0.01;
  int timed = 0;
  for (const auto& det : run.summary["detections"]) {
    const double t = det["time"], crossing = det["crossing_time"];
    ASSERT_GT(crossing, t - period);
    ASSERT_LE(crossing, t);
    std::optional<double> first;  // the first fine test in (t - period, t] above eps
    for (const auto& [when, square] : fine_norm[{det["detector"], det["suspect"]}])
      if (when > t - period + 1e-12 && when <= t + 1e-12 && std::sqrt(square) >= eps) {
        first = when;
        break;
      }
    if (!first && changes.count(t)) {
      // At a change instant the reference's test of t comes after its switch: the crossing
      // must lie in the last fine interval before t.
      EXPECT_GT(crossing, t - 1e-4 - 1e-9) << det.dump();
      continue;
    }
    ASSERT_TRUE(first.has_value()) << det.dump();
    EXPECT_LE(crossing, *first + 1e-9);
    EXPECT_GT(crossing, *first - 1e-4 - 1e-9);
    timed += crossing < t;
  }
  EXPECT_GT(timed, 0);  // some crossing fell inside a period, not on its sample
}

INSTANTIATE_TEST_SUITE_P(Dimensions, Kronecker, ::testing::Values(2, 3));

}  // namespace
}  // namespace rescue::experiments
