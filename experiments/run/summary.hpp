#pragma once
// What one run gave, typed: the summary of docs/outputs.md as a struct, built once at the
// end of the run and read by every consumer (the summary JSON of `rescue run`, campaign
// metrics and the results store, the Python package). JSON only at the edge: summary_json.
#include <nlohmann/json.hpp>

#include <array>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "detectors/defence.hpp"
#include "events/event_types.hpp"

namespace rescue::experiments {

struct Provenance {
  std::string version, git, scenario_sha256;
};

struct RunSummary {
  std::string scenario;  // its name
  double horizon = 0;    // seconds
  int agents = 0, dimension = 1;
  std::string detector;          // the defence's kind (or an external detector's name)
  std::string protocol;          // an external control law's name ("": the scenario's)
  bool detects = false;          // the defence tests for attacks (residual tests, a detector)
  std::vector<int> adversaries;  // ascending
  // At the horizon, agent i's axis a at [i * dimension + a]; positions with the offsets.
  std::vector<double> final_position, final_velocity;
  std::vector<detectors::Detection> detections;  // first per (detector, suspect), by time
  std::vector<detectors::Isolation> isolations;
  int false_alarms = 0;     // detections of a cooperative agent
  std::vector<int> missed;  // adversaries still linked to a cooperative agent at the end
  int adversary_links = 0;  // links between an adversary and a cooperative agent that existed
  std::vector<int> adversary_links_each;   // the same per adversary, in `adversaries` order
  int cooperative_links = 0;               // links between two cooperative agents that existed
  double cooperative_consensus_error = 0;  // max - min (the diameter in R^d) of p~ at the end
  // The windows [start, end) of DoS cutting every link, by start (overlapping ones merged):
  // the run's own, so readers need not rebuild them from the trace.
  std::vector<std::pair<events::Time, events::Time>> dos_windows;
  std::array<std::int64_t, events::kEventTypes> events{};  // applied events, by type
  std::int64_t total_events = 0;
  std::string fingerprint;  // SHA-256 of the applied event sequence
  std::string propagation;  // the propagator that ran ("sparse", "cascade", "dense")
  Provenance provenance;
  double wall_time_s = 0;
};

// The summary object of docs/outputs.md, keys in that order.
nlohmann::ordered_json summary_json(const RunSummary& summary);

}  // namespace rescue::experiments
