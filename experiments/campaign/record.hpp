#pragma once
// What one run of a campaign produced: its identity (run, point, repetition, seed), the
// swept values, the metrics of results.csv, and the texts kept in the results store
// (the resolved scenario, so `campaign show` can print it, and the run's summary).
#include <nlohmann/json.hpp>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "experiments/campaign/checks.hpp"
#include "experiments/reach/reach.hpp"
#include "experiments/run/summary.hpp"
#include "experiments/scenario/scenario.hpp"

namespace rescue::experiments {

struct RunMetrics {
  std::vector<int> adversaries;
  int detected_pairs = 0;     // detections of an adversary once its attack had started
  int early_detections = 0;   // detections of an adversary before its attack started
  int true_pairs = 0;         // links between an adversary and a cooperative agent that existed
  int pre_attack_links = 0;   // those of adversaries whose attack starts after t = 0: where an
                              // early detection could happen
  int false_alarms = 0;       // detections of a cooperative agent
  int cooperative_links = 0;  // links between two cooperative agents that existed
  int missed = 0;             // adversaries still linked to a cooperative agent at the horizon
  bool isolated_all = false;  // no adversary missed
  std::optional<double> first_detection_time;    // first detection of an attacking adversary, s
  std::optional<double> mean_time_to_detection;  // over detected pairs: time - attack start >= 0
  double cooperative_consensus_error = 0;
  std::string fingerprint;
  // The theorem checks of the run's scenario, in report order, when the campaign asks for
  // them ("checks"); absent otherwise.
  std::optional<std::vector<CheckOutcome>> checks;
  // Per run, as the summary's pooled rates define them (docs/campaign.md, "Metrics"); empty
  // where they do not apply: a defence that tests for nothing (sampled protocols, none)
  // has no detection or false-alarm rate, and a rate needs a nonzero denominator.
  bool detects = false;                               // the defence tests for attacks
  std::optional<double> detection_rate;               // detected_pairs / true_pairs
  std::optional<double> false_alarm_rate_with_early;  // (false_alarms + early) / (2 coop + pre)
  std::optional<double> isolation_correct;            // 1: missed = 0 and no false alarm, else 0
  // SHA-256 (first 16 hex digits) of what the run's draws made: the topology's modes (edge
  // lists, generated ones included) and the windows of DoS on every link. Equal across the
  // values of a paired sweep (common_random_numbers) within a replicate.
  std::string graph_fingerprint, dos_fingerprint;
  // With the scenario's initial_set, the run for every x(0) of the set (docs/reach.md):
  // "certified" or "undecided" ("" and the rest empty without a set), the instant up to
  // which every decision holds for the whole set (the horizon when certified), the largest
  // disagreement max_ij ||p~_i - p~_j|| and speed over the set, how many adversaries
  // every x(0) detects after their attack starts, and the first such guaranteed detection.
  std::string reach_decisions;
  std::optional<double> reach_certified_until, reach_disagreement_max, reach_speed_max,
      reach_guaranteed_adversaries, reach_first_guaranteed_detection;

  // Every field above but the checks, once, with its name, in results.csv's order: the
  // results store's columns, results.csv, the records sent between ranks and Python's
  // DataFrame are all written from this one list.
  template <class Visitor>
  void visit(Visitor&& v) {
    fields(*this, v);
  }
  template <class Visitor>
  void visit(Visitor&& v) const {
    fields(*this, v);
  }

 private:
  template <class Self, class Visitor>
  static void fields(Self& m, Visitor& v) {
    v("adversaries", m.adversaries);
    v("detected_pairs", m.detected_pairs);
    v("early_detections", m.early_detections);
    v("true_pairs", m.true_pairs);
    v("pre_attack_links", m.pre_attack_links);
    v("false_alarms", m.false_alarms);
    v("cooperative_links", m.cooperative_links);
    v("missed", m.missed);
    v("isolated_all", m.isolated_all);
    v("first_detection_time", m.first_detection_time);
    v("mean_time_to_detection", m.mean_time_to_detection);
    v("cooperative_consensus_error", m.cooperative_consensus_error);
    v("detects", m.detects);
    v("detection_rate", m.detection_rate);
    v("false_alarm_rate_with_early", m.false_alarm_rate_with_early);
    v("isolation_correct", m.isolation_correct);
    v("fingerprint", m.fingerprint);
    v("graph_fingerprint", m.graph_fingerprint);
    v("dos_fingerprint", m.dos_fingerprint);
    v("reach_decisions", m.reach_decisions);
    v("reach_certified_until", m.reach_certified_until);
    v("reach_disagreement_max", m.reach_disagreement_max);
    v("reach_speed_max", m.reach_speed_max);
    v("reach_guaranteed_adversaries", m.reach_guaranteed_adversaries);
    v("reach_first_guaranteed_detection", m.reach_first_guaranteed_detection);
  }
};

// The names of RunMetrics' fields, in order.
std::vector<std::string> metric_names();

// The metrics of a run from its typed summary (experiments/run/summary.hpp) and its
// scenario (without checks and reach: the runner adds them).
RunMetrics run_metrics(const RunSummary& summary, const Scenario& scenario);

// The reach_* metrics from the run for every x(0) of the scenario's initial_set.
void add_reach_metrics(RunMetrics& m, const reach::ReachResult& result, const Scenario& scenario);

struct RunRecord {
  std::size_t run = 0, point = 0;
  int repetition = 0;
  std::uint64_t seed = 0;
  nlohmann::ordered_json values = nlohmann::ordered_json::object();  // {swept path: value}
  std::optional<RunMetrics> metrics;                                 // absent when the run failed
  std::string error;  // why it failed ("" if it did not)
  double wall_time_s = 0;
  std::string scenario;  // the resolved scenario, JSON text ("" if resolution failed)
  std::string summary;   // the run's summary, JSON text ("" if it failed)
  std::string trace;     // JSON Lines of the applied events, when traces were asked for
};

nlohmann::ordered_json metrics_to_json(const RunMetrics& metrics);
RunMetrics metrics_from_json(const nlohmann::ordered_json& j);

// One line of JSON, for sending a record between MPI ranks.
std::string serialize(const RunRecord& record);
RunRecord deserialize(const std::string& text);

}  // namespace rescue::experiments
