#pragma once
// A proximity scenario run from inline JSON with its link events read back from the
// trace (link_up, link_down), for the tests that compare them with the reference.
#include <nlohmann/json.hpp>

#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include "experiments/run/run.hpp"

namespace rescue::testing {

using nlohmann::json;

struct LinkEvent {
  double time;
  int i, j;
  bool up;
};

struct Simulated {
  std::vector<LinkEvent> events;
  json summary;
};

// With `sample_dt` > 0 the run also writes samples (readouts, which change nothing).
inline Simulated simulate(const json& scenario, events::Time sample_dt = 0,
                          core::PropagationMethod method = core::PropagationMethod::automatic) {
  const experiments::Scenario sc =
      experiments::parse_scenario(scenario, "<test>", std::filesystem::current_path());
  std::ostringstream trace, samples;
  experiments::RunOptions options;
  options.trace = &trace;
  options.propagation = method;
  if (sample_dt > 0) {
    options.samples = &samples;
    options.sample_dt = sample_dt;
  }
  Simulated out{{}, json(experiments::run_scenario(sc, options))};
  std::istringstream lines(trace.str());
  for (std::string line; std::getline(lines, line);) {
    const json e = json::parse(line);
    const std::string type = e["type"];
    if (type != "link_up" && type != "link_down") continue;
    for (const auto& l : e["links"])
      out.events.push_back(
          {e["t_ns"].get<double>() * 1e-9, l[0].get<int>(), l[1].get<int>(), type == "link_up"});
  }
  return out;
}

}  // namespace rescue::testing
