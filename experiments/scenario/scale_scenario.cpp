#include "experiments/scenario/scale_scenario.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "core/input_error.hpp"
#include "core/random.hpp"
#include "experiments/scenario/scenario.hpp"
#include "graph/connectivity.hpp"
#include "graph/generators.hpp"

namespace rescue::experiments {
namespace {

using nlohmann::ordered_json;

// A connected random geometric graph on the unit torus with mean degree about
// `degree` at every n (no boundary to thin it): new draws until one is connected,
// the radius grown by 3% only after every 16 failed draws (sparse small teams).
graph::Graph connected_geometric(int n, double degree, std::uint64_t seed) {
  double radius = std::min(0.5, std::sqrt(degree / (std::numbers::pi * (n - 1))));
  for (int attempt = 0;; ++attempt) {
    graph::Graph g = graph::random_geometric_torus(
        n, radius, core::derive_seed(seed, {static_cast<std::uint64_t>(attempt)}));
    if (graph::is_connected(g)) return g;
    if (attempt % 16 == 15) radius = std::min(0.5, radius * 1.03);
  }
}

ordered_json edges_json(const graph::Graph& g) {
  ordered_json e = ordered_json::array();
  for (const auto& x : g.edges) e.push_back({x.i, x.j});
  return e;
}

void require(bool ok, const char* option, const std::string& expected) {
  if (!ok) throw core::InputError(core::kCommandLine, option, expected);
}

}  // namespace

ordered_json scale_scenario(const ScaleOptions& o) {
  // Each rule as !(x >= a) where it can: a NaN breaks it.
  require(o.agents >= 4 && o.agents <= kMaxAgents, "--agents",
          "expected 4.." + std::to_string(kMaxAgents) + " agents, got " + std::to_string(o.agents));
  require(o.degree >= 1 && o.degree < o.agents, "--degree",
          "expected a mean degree of at least 1 and less than --agents");
  require(o.modes >= 1, "--modes", "expected at least 1 mode");
  // The loader's limit on links over all modes, decided before drawing them.
  require(0.5 * o.modes * o.agents * o.degree <= static_cast<double>(kMaxTotalLinks), "--modes",
          "expected at most about " + std::to_string(kMaxTotalLinks) +
              " links over all modes (modes * agents * degree / 2)");
  require(o.adversaries >= 0 && o.adversaries < o.agents, "--adversaries",
          "expected 0 <= adversaries < agents");
  require(o.dos_p >= 0 && o.dos_p <= 1, "--dos-p", "expected a probability in [0, 1]");
  require(o.horizon > 0, "--horizon", "expected a positive horizon in seconds");
  require(o.sample_period > 0, "--sample-period", "expected a positive sample period in seconds");
  require(o.network_events >= 2, "--events",
          "expected at least 2 network events (half of them switches, half DoS window ends)");
  require(o.dimension >= 1 && o.dimension <= 3, "--dimension", "expected 1, 2 or 3");
  require(o.kind == "geometric" || o.kind == "attachment", "--kind",
          "expected geometric or attachment");
  core::RandomStream rng(o.seed, {static_cast<std::uint64_t>(core::Stream::generator), 0});
  ordered_json modes = ordered_json::array();
  for (int m = 0; m < o.modes; ++m) {
    const std::uint64_t s = core::derive_seed(
        o.seed,
        {static_cast<std::uint64_t>(core::Stream::generator), 1, static_cast<std::uint64_t>(m)});
    const graph::Graph g = o.kind == "geometric" ? connected_geometric(o.agents, o.degree, s)
                                                 : graph::preferential_attachment_robust(
                                                       o.agents, std::max(1, int(o.degree / 2)), s);
    modes.push_back({{"edges", edges_json(g)}});
  }
  // Half the network events from switching, half from DoS windows (two ends each,
  // about trials * p * (1 - p) windows once consecutive slots merge).
  const double switches = o.network_events / 2.0;
  const double dwell = o.horizon / switches;
  const int trials = std::max(
      1, int(std::lround(o.network_events / (4.0 * std::max(1e-3, o.dos_p * (1 - o.dos_p))))));
  ordered_json positions = ordered_json::array(), zeros = ordered_json::array();
  for (int i = 0; i < o.agents; ++i) {
    positions.push_back(10.0 * rng.uniform());
    zeros.push_back(0.0);
  }
  // Adversaries: a random F-subset, each a replace-mode ramp of random slope.
  std::vector<int> ids(o.agents);
  for (int i = 0; i < o.agents; ++i) ids[i] = i;
  for (int k = 0; k < o.adversaries; ++k) std::swap(ids[k], ids[k + rng.below(o.agents - k)]);
  std::sort(ids.begin(), ids.begin() + o.adversaries);
  ordered_json attacks = ordered_json::array();
  for (int k = 0; k < o.adversaries; ++k) {
    const double slope = (rng.uniform() < 0.5 ? -1 : 1) * (0.05 + 0.45 * rng.uniform());
    attacks.push_back({{"agent", ids[k]},
                       {"mode", "replace"},
                       {"start", 0.0},
                       {"signal", {{"kind", "ramp"}, {"slope", slope}}}});
  }
  ordered_json sc;
  sc["name"] =
      "scale-" + o.kind + "-n" + std::to_string(o.agents) + "-seed" + std::to_string(o.seed);
  sc["description"] = "Generated by `rescue scenario generate` (see README, Large teams).";
  sc["horizon"] = o.horizon;
  sc["seed"] = std::to_string(o.seed);  // a string: jq and JSON readers of doubles keep it
  if (o.dimension > 1) {
    // The other axes from a stream of their own: every d = 1 draw above is unchanged.
    core::RandomStream axes(o.seed, {static_cast<std::uint64_t>(core::Stream::generator), 2});
    for (int i = 0; i < o.agents; ++i) {
      ordered_json p = ordered_json::array({positions[i]}), v = ordered_json::array({0.0});
      for (int a = 1; a < o.dimension; ++a) {
        p.push_back(10.0 * axes.uniform());
        v.push_back(0.0);
      }
      positions[i] = p;
      zeros[i] = v;
    }
    for (auto& attack : attacks) {  // a random direction (normal draws, normalised on load)
      ordered_json u = ordered_json::array();
      for (int a = 0; a < o.dimension; ++a) u.push_back(axes.normal());
      attack["direction"] = u;
    }
  }
  sc["agents"] = {{"count", o.agents}, {"position", positions}, {"velocity", zeros}};
  if (o.dimension > 1) sc["agents"]["dimension"] = o.dimension;
  sc["control"] = {{"alpha", 1.0}, {"gamma", 3.0}};
  std::vector<double> dwells(o.modes, dwell);
  sc["network"] = {{"modes", modes},
                   {"schedule", {{"kind", "periodic"}, {"dwell", dwells}}},
                   {"dos", {{"bernoulli", {{"trials", trials}, {"p", o.dos_p}}}}}};
  sc["attacks"] = attacks;
  sc["detector"] = {
      {"kind", "two_hop"},
      {"hv", 2.0},
      {"sample_period", o.sample_period},
      {"threshold",
       {{"kind", "exponential"}, {"k", 10.0}, {"rate", 1.0}, {"floor", 0.95}, {"since", "start"}}},
      {"isolate", true}};
  return sc;
}

std::string scale_option_at(const ScaleOptions& o, const std::string& where) {
  // Longest first: network.dos.bernoulli.p before network.dos.
  static const std::pair<const char*, const char*> kParts[] = {
      {"network.dos.bernoulli.p", "--dos-p"},
      {"network.dos", "--events"},
      {"network.schedule", "--events"},
      {"network.modes", "--degree"},
      {"detector", "--sample-period"},
      {"horizon", "--horizon"},
      {"seed", "--seed"},
      {"agents", "--agents"},
      {"attacks", "--adversaries"}};
  for (const auto& [path, option] : kParts)
    if (where.rfind(path, 0) == 0) return option;
  // The scenario as a whole (its count of scheduled events): detector samples or
  // network events, whichever it has more of.
  return o.horizon / o.sample_period >= o.network_events / 2.0 ? "--sample-period" : "--events";
}

}  // namespace rescue::experiments
