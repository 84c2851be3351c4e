#pragma once
// Reproducible large scenarios for the scale figures: N agents on M connected
// sparse modes (random geometric on the torus, mean degree about `degree` at every N;
// or r-robust preferential attachment), periodic
// switching, Bernoulli DoS, F ramp attackers and the 2-hop detector.
#include <nlohmann/json.hpp>

#include <cstdint>
#include <string>

namespace rescue::experiments {

struct ScaleOptions {
  int agents = 1000;
  double degree = 8;  // mean degree of each mode
  int modes = 4;
  double dos_p = 0.3;  // probability a DoS slot is down
  int adversaries = 10;
  std::uint64_t seed = 1;
  double horizon = 100;  // seconds
  double sample_period = 0.01;
  int network_events = 1000;       // about: switches plus DoS window ends
  std::string kind = "geometric";  // or "attachment"
  int dimension = 1;  // agents in R^d; d > 1 adds axes, leaving every d = 1 choice as it is
};

// The scenario as JSON (docs/scenario.md). Throws core::InputError naming the option
// as `rescue scenario generate` spells it ("--events") for a bad one.
nlohmann::ordered_json scale_scenario(const ScaleOptions& options);

// The option that set the part of the scenario at JSON path `where` (the place of the
// loader's error when it refuses the scenario), as the command line spells it.
std::string scale_option_at(const ScaleOptions& options, const std::string& where);

}  // namespace rescue::experiments
