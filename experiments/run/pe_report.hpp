#pragma once
// `rescue graph pe` and `rescue.pe` (Python): the (mu, T)-PE analysis of the switching
// signal a scenario's run applies (paper def:comm_capability), with the network
// without the adversaries (thm:robustness-to-disconection). One request struct, one
// function, one JSON (keys: docs/graphs.md), whichever front end asks.
#include <nlohmann/json.hpp>

#include <optional>
#include <string>
#include <vector>

#include "core/input_error.hpp"
#include "experiments/scenario/scenario.hpp"
#include "graph/pe.hpp"

namespace rescue::experiments {

struct PeRequest {
  double window = 0;  // T, in (0, horizon]
  double delta = 1e-9;
  int grid = 201;  // points of mu(t) over [0, horizon - T]
  double time_limit = 60;
  bool isolations = false;                      // run the detector so its isolations count
  std::optional<std::vector<int>> adversaries;  // default: the scenario's attackers
};

struct PeResult {
  graph::PeReport report;
  nlohmann::ordered_json json;  // what `rescue graph pe --json` prints
};

// Throws core::InputError, naming the argument, for a request that does not fit the
// scenario, before any work.
PeResult pe_report(const Scenario& scenario, const PeRequest& request,
                   const core::ArgumentNames& names = {});

}  // namespace rescue::experiments
