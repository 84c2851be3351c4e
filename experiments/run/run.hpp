#pragma once
// One run of a scenario, end to end: wire the Scenario into a Simulator with its
// schedules and defence, run it, and summarise (docs/outputs.md).
#include <nlohmann/json.hpp>

#include <ostream>
#include <vector>

#include "core/propagator.hpp"
#include "experiments/scenario/scenario.hpp"

namespace rescue::experiments {

struct RunOptions {
  core::PropagationMethod propagation = core::PropagationMethod::automatic;
  std::ostream* trace = nullptr;    // JSON Lines, one object per applied event
  std::ostream* samples = nullptr;  // CSV of the state every sample_dt, and at the horizon
  events::Time sample_dt = 0;
  std::ostream* residuals = nullptr;  // CSV t,detector,neighbour,residual,threshold at every test
  std::vector<int> residual_agents;   // detectors whose residuals are written (empty: all)
};

// The summary object (keys in docs/outputs.md). Throws events::NumericalError
// if the trajectory goes non-finite, core::InputError for model errors found while
// running (an observer gain that is not Hurwitz).
nlohmann::ordered_json run_scenario(const Scenario& scenario, const RunOptions& options = {});

const char* version();
const char* git_commit();

}  // namespace rescue::experiments
