#pragma once
// Per-agent values as the scenario's `agents` takes them (docs/scenario.md): a
// number per agent with one axis, a list of d numbers per agent in R^d. The inverse of
// the loader's reading, and the writing for outputs that a user puts back into a scenario (an
// initial state found by `rescue reach` or `rescue check --for-all`).
#include <nlohmann/json.hpp>

#include <vector>

#include "core/parameters.hpp"
#include "events/spec.hpp"
#include "experiments/scenario/json_reader.hpp"

namespace rescue::experiments {

// Reads n agents' values in that form (each in [lo, hi]) into the spec's layout.
// Throws core::InputError naming the entry.
std::vector<double> read_agents_form(const JsonReader& r, int n, int d,
                                     double lo = -core::kMaxMagnitude,
                                     double hi = core::kMaxMagnitude);

// `values` in the spec's layout (axis a of agent i at spec.coordinate(i, a)).
nlohmann::ordered_json agents_form(const events::SimulationSpec& spec,
                                   const std::vector<double>& values);

// {"position": ..., "velocity": ...} of an initial state.
nlohmann::ordered_json initial_state_json(const events::SimulationSpec& spec,
                                          const std::vector<double>& position,
                                          const std::vector<double>& velocity);

}  // namespace rescue::experiments
