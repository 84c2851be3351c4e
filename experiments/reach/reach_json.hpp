#pragma once
// What `rescue reach` prints and writes (docs/reach.md, "Output"): the JSON object of the
// result, and the envelopes as CSV. An initial state is written in the scenario's own
// `agents` form (a number per agent with one axis, a list of d otherwise), so that putting
// it into the scenario and running `rescue run` reproduces it.
#include <nlohmann/json.hpp>

#include <ostream>

#include "experiments/reach/reach.hpp"

namespace rescue::experiments::reach {

nlohmann::ordered_json initial_state_json(const events::SimulationSpec& spec,
                                          const InitialState& x);
nlohmann::ordered_json reach_json(const ReachResult& result, const events::SimulationSpec& spec,
                                  const InitialSet& set);
// t,detector,neighbour,residual,min,max,threshold: every residual test's range over the set.
void write_test_envelopes(std::ostream& out, const ReachResult& result);
// t,spread,spread_max,speed,speed_max: the team's, at the regular instants.
void write_team_envelopes(std::ostream& out, const ReachResult& result);

}  // namespace rescue::experiments::reach
