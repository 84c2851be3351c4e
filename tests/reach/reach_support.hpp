#pragma once
// Small scenarios for `rescue reach` and plain runs of one initial state of their sets,
// the independent truth each reach result is compared with.
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <map>
#include <random>
#include <string>
#include <tuple>

#include "experiments/reach/reach_json.hpp"
#include "experiments/run/run.hpp"

namespace rescue::reach_test {

using nlohmann::json;

// Points of a set run plainly per soundness test: 500 in the Release pass; the sanitizers
// make every run ~10x slower, so their pass runs a fifth of them.
#if defined(__SANITIZE_ADDRESS__)
constexpr int kPoints = 100;
#else
constexpr int kPoints = 500;
#endif
namespace rx = experiments::reach;

// Six agents on a line: two modes switching every 0.5 s, a DoS window, agent 5 an additive
// ramp from 0.5 s, two-hop observers with a constant threshold that isolate.
inline json line_scenario() {
  return json::parse(R"({
    "name": "reach_line", "horizon": 4.0, "seed": 3,
    "agents": {"count": 6, "position": [0.0, 1.0, 2.5, 3.0, 4.5, 5.0],
               "velocity": [0.1, -0.2, 0.0, 0.3, -0.1, 0.0]},
    "control": {"alpha": 1.0, "gamma": 3.0},
    "network": {"modes": [{"edges": [[0,1],[1,2],[2,3],[3,4],[4,5],[5,0],[1,4]]},
                          {"edges": [[0,2],[1,3],[2,4],[3,5],[4,0],[5,1],[0,3]]}],
                "schedule": {"kind": "periodic", "dwell": [0.5, 0.5]},
                "dos": {"windows": [[1.0, 1.3]]}},
    "attacks": [{"agent": 5, "mode": "additive", "start": 0.5,
                 "signal": {"kind": "ramp", "slope": 4.0}}],
    "detector": {"kind": "two_hop", "hv": 2.0, "sample_period": 0.05,
                 "threshold": {"kind": "constant", "value": 0.5}, "isolate": true}
  })");
}

// Five agents in the plane: one mode, agent 4 a tracking (feedback) attack, whose anchor
// p~_4(start) is linear in the state.
inline json planar_scenario() {
  return json::parse(R"({
    "name": "reach_planar", "horizon": 3.0, "seed": 5,
    "agents": {"count": 5, "dimension": 2,
               "position": [[0,0],[1,0.2],[0.4,1],[-0.6,0.8],[-0.2,-0.9]],
               "velocity": [[0.1,0],[0,0.1],[-0.1,0],[0,-0.1],[0.05,0.05]]},
    "control": {"alpha": 1.0, "gamma": 2.0},
    "network": {"modes": [{"edges": [[0,1],[1,2],[2,3],[3,4],[4,0],[0,2],[1,3]]}],
                "schedule": {"kind": "periodic", "dwell": [3.0]}},
    "attacks": [{"agent": 4, "mode": "replace", "start": 0.4, "direction": [0.6, 0.8],
                 "signal": {"kind": "feedback", "kp": 1.0, "kv": 1.0,
                            "position": {"kind": "ramp", "slope": 1.5},
                            "velocity": {"kind": "constant", "value": 1.5},
                            "feedforward": {"kind": "constant", "value": 0.0}}}],
    "detector": {"kind": "two_hop", "hv": 2.0, "sample_period": 0.05,
                 "threshold": {"kind": "constant", "value": 0.6}, "isolate": true}
  })");
}

// The same teams with their attackers tracking a reference (feedback laws, whose anchor
// p~_i(start) is linear in the state): on the line one law, in the plane one per axis.
inline json line_feedback_scenario() {
  json j = line_scenario();
  j["name"] = "reach_line_feedback";
  j["attacks"][0]["mode"] = "replace";
  j["attacks"][0]["signal"] = json::parse(R"({"kind": "feedback", "kp": 2.0, "kv": 1.0,
      "position": {"kind": "ramp", "slope": 2.0}, "velocity": {"kind": "constant", "value": 2.0},
      "feedforward": {"kind": "constant", "value": 0.0}})");
  return j;
}

inline json planar_per_axis_scenario() {
  json j = planar_scenario();
  j["name"] = "reach_planar_per_axis";
  auto& attack = j["attacks"][0];
  const json law = attack["signal"];
  attack.erase("direction");
  json other = law;
  other["position"]["slope"] = -1.2;
  other["velocity"]["value"] = -1.2;
  attack["signal"] = {law, other};
  return j;
}

inline experiments::Scenario parse(const json& j) {
  return experiments::parse_scenario(j, "<test>", ".");
}

// Writes j to dir/name; returns the path.
inline std::string write(const std::filesystem::path& dir, const std::string& name, const json& j) {
  const std::string path = (dir / name).string();
  std::ofstream(path) << j.dump();
  return path;
}

// The scenario with agents' initial state x.
inline json with_initial_state(json j, const json& x) {
  j["agents"]["position"] = x["position"];
  j["agents"]["velocity"] = x["velocity"];
  return j;
}

// What a plain run of one initial state shows: each residual test, keyed by
// (time ns, detector, neighbour), and the team's spread and speed at each sample.
struct PlainRun {
  std::map<std::tuple<events::Time, int, int>, double> residual;
  std::map<events::Time, std::pair<double, double>> team;  // spread, speed
  std::string fingerprint;
};

inline PlainRun run_plain(const json& scenario, events::Time sample_dt) {
  const experiments::Scenario sc = parse(scenario);
  experiments::RunOptions options;
  experiments::ResidualTable residuals;
  experiments::SampleTable samples;
  options.residual_table = &residuals;
  options.sample_table = &samples;
  options.sample_dt = sample_dt;
  const auto summary = experiments::run(experiments::resolve(sc), options);
  PlainRun out;
  out.fingerprint = summary.fingerprint;
  for (std::size_t k = 0; k < residuals.time.size(); ++k)
    out.residual[{events::from_seconds(residuals.time[k]), residuals.detector[k],
                  residuals.neighbour[k]}] = std::abs(residuals.residual[k]);  // signed on a line
  const auto& spec = *sc.simulation;
  const int n = spec.agents(), d = spec.dimension, width = 1 + 2 * n * d;
  for (std::size_t r = 0; r * width < samples.rows.size(); ++r) {
    const double* row = &samples.rows[r * width];
    auto p = [&](int i, int a) {
      return row[1 + i * d + a] - spec.formation[spec.coordinate(i, a)];
    };
    auto v = [&](int i, int a) { return row[1 + n * d + i * d + a]; };
    double spread = 0, speed = 0;
    for (int i = 0; i < n; ++i) {
      if (spec.malicious(i)) continue;
      double s2 = 0;
      for (int a = 0; a < d; ++a) s2 += v(i, a) * v(i, a);
      speed = std::max(speed, std::sqrt(s2));
      for (int j = i + 1; j < n; ++j) {
        if (spec.malicious(j)) continue;
        double g2 = 0;
        for (int a = 0; a < d; ++a) g2 += std::pow(p(i, a) - p(j, a), 2);
        spread = std::max(spread, std::sqrt(g2));
      }
    }
    out.team[events::from_seconds(row[0])] = {spread, speed};
  }
  return out;
}

// A point of the set drawn at random: uniform direction and radius^(1/n) scaling for a
// ball, uniform per coordinate for a box (or one of its vertices).
inline json random_point(const events::SimulationSpec& spec, const rx::InitialSet& set,
                         std::mt19937_64& rng, bool vertex = false) {
  const rx::SetGeometry g(set, spec.agents(), spec.dimension);
  Eigen::MatrixXd delta(g.columns(), g.dimension());
  std::normal_distribution<double> normal;
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  for (int k = 0; k < delta.rows(); ++k)
    for (int a = 0; a < delta.cols(); ++a) {
      if (set.kind == rx::InitialSet::Kind::ball) {
        delta(k, a) = normal(rng);
        continue;
      }
      const int c = g.coordinates()[k], n = spec.agents();
      const double w =
          c < n ? set.position_half_width[a * n + c] : set.velocity_half_width[a * n + c - n];
      delta(k, a) = w * (vertex ? (uniform(rng) < 0 ? -1.0 : 1.0) : uniform(rng));
    }
  if (set.kind == rx::InitialSet::Kind::ball) {
    const double r = set.radius * std::pow(std::uniform_real_distribution<double>(0, 1)(rng),
                                           1.0 / static_cast<double>(delta.size()));
    delta *= r / delta.norm();
  }
  return rx::initial_state_json(spec, rx::perturbed(spec, g, delta));
}

}  // namespace rescue::reach_test
