#pragma once
// Helpers of the planar (R^d) tests: a scenario run from inline JSON with every output in
// memory, and the network sequence its trace records.
#include <nlohmann/json.hpp>

#include <map>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "experiments/run/run.hpp"
#include "experiments/scenario/scenario.hpp"

namespace rescue::test_support::planar {

struct RunRecord {
  nlohmann::json summary;
  std::string trace;
  experiments::SampleTable samples;
  experiments::ResidualTable residuals;
};

inline RunRecord run(const nlohmann::json& scenario, double sample_dt,
                     core::PropagationMethod method = core::PropagationMethod::automatic) {
  const experiments::Scenario sc = experiments::parse_scenario(scenario, "inline.json", ".");
  RunRecord out;
  std::ostringstream trace;
  experiments::RunOptions options;
  options.propagation = method;
  options.trace = &trace;
  if (sample_dt > 0) {
    options.sample_table = &out.samples;
    options.sample_dt = events::from_seconds(sample_dt);
  }
  if (sc.detector.observers()) options.residual_table = &out.residuals;
  out.summary = nlohmann::json::parse(experiments::run_scenario(sc, options).dump());
  out.trace = trace.str();
  return out;
}

// The links in use from each instant on (the trace's "network" lines; of several at one
// instant, the last), in time order.
inline std::vector<std::pair<double, core::EdgeList>> network_steps(const std::string& trace) {
  std::map<long long, core::EdgeList> at;
  std::istringstream in(trace);
  std::string line;
  while (std::getline(in, line)) {
    const auto j = nlohmann::json::parse(line);
    if (j["type"] != "network") continue;
    core::EdgeList edges;
    for (const auto& l : j["links"]) edges.emplace_back(l[0].get<int>(), l[1].get<int>());
    at[j["t_ns"].get<long long>()] = edges;
  }
  std::vector<std::pair<double, core::EdgeList>> out;
  for (const auto& [ns, edges] : at) out.emplace_back(events::to_seconds(ns), edges);
  return out;
}

}  // namespace rescue::test_support::planar
