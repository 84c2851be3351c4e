#pragma once
// From a Campaign and a run index to the fully resolved scenario of that run:
// base scenario -> sweep point values -> the run's seed -> random draws -> placement.
// Run r is repetition r % repetitions of point r / repetitions; its seed depends only on
// (campaign seed, point, repetition), so results do not depend on threads or ranks.
#include <nlohmann/json.hpp>

#include <cstdint>
#include <vector>

#include "core/input_error.hpp"
#include "experiments/campaign/campaign.hpp"
#include "experiments/scenario/scenario.hpp"

namespace rescue::experiments {

struct ResolvedRun {
  std::size_t run = 0, point = 0;
  int repetition = 0;
  std::uint64_t seed = 0;
  nlohmann::ordered_json values;    // {swept path: value}
  nlohmann::ordered_json scenario;  // complete, with "seed" = seed: `rescue run` reruns it
};

std::uint64_t run_seed(const Campaign& campaign, std::size_t point, int repetition);

// Throws core::InputError naming the campaign file and the run.
ResolvedRun resolve_run(const Campaign& campaign, std::size_t run);

// The validated Scenario of a resolved run; throws core::InputError naming the run.
Scenario parse_resolved(const Campaign& campaign, const ResolvedRun& run);

// Reads every file the runs' scenarios name once, into campaign.inputs (hashed, in order
// of first appearance) and campaign.input_bytes (which every later parse uses), then
// resolves and validates repetition 0 of every sweep point, so that a bad point fails
// before any run. Throws core::InputError. Returns the warnings (docs/scenario.md,
// "Warnings") that every one of those scenarios has, once: those of the base scenario;
// the swept values a sweep chooses on purpose.
std::vector<core::InputWarning> validate_campaign(Campaign& campaign);

}  // namespace rescue::experiments
