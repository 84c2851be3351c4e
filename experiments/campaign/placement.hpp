#pragma once
// Placement of adversaries for a campaign run (docs/campaign.md, "placement"):
// which agents attack, and which of the base scenario's attack templates each runs.
#include <nlohmann/json.hpp>

#include <vector>

#include "core/graph_types.hpp"
#include "core/random.hpp"
#include "experiments/scenario/scenario.hpp"

namespace rescue::experiments {

struct Placement {
  enum class Kind {
    random_f_total,  // F agents drawn uniformly at random
    max_degree,      // the F agents of highest degree in the reference edge set (ties: lower id)
    random_f_local,  // `count` agents at random such that no cooperative agent has more than F
                     // adversarial neighbours in the reference edge set
  };
  Kind kind = Kind::random_f_total;
  int F = 0;
  int count = 0;  // random_f_local only
  // random_f_local: the PE edge set E_T^mu(delta) of the run's switching signal (modes,
  // schedule, DoS, losses; no isolations) is its reference. window 0: default_pe_window
  // of experiments/checks/checks.hpp (one period of a periodic schedule, else horizon / 10).
  double window = 0, delta = 1e-9;

  const char* name() const;
};

// The adversaries (ascending ids) for `agents` agents. Throws std::invalid_argument when
// the placement cannot be met (F or count too large, no F-local set found).
std::vector<int> place_adversaries(const Placement& placement, int agents,
                                   const core::EdgeList& reference, core::RandomStream& random);

// Rewrites `attacks` (the templates, in order) into one attack per adversary: adversary k
// (ascending) gets template k mod templates.size() with its "agent" replaced.
nlohmann::ordered_json assign_attacks(const nlohmann::ordered_json& templates,
                                      const std::vector<int>& adversaries);

// The edge set a placement is judged against: for random_f_local the PE edge set
// (paper assum:adversary_bound is stated on it), for the others the union of the
// scenario's topology modes (empty for a proximity schedule). Throws
// std::invalid_argument for a window longer than the horizon.
core::EdgeList placement_reference_edges(const Scenario& scenario, const Placement& placement);

}  // namespace rescue::experiments
