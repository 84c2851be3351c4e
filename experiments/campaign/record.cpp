#include "experiments/campaign/record.hpp"

#include <algorithm>
#include <limits>
#include <map>

namespace rescue::experiments {
namespace {

using nlohmann::ordered_json;

// Attack start per adversary (the earliest of its attacks), in seconds.
std::map<int, double> attack_starts(const Scenario& scenario) {
  std::map<int, double> start;
  for (const auto& a : scenario.simulation->attacks) {
    const double s = events::to_seconds(a.start);
    auto [it, fresh] = start.emplace(a.agent, s);
    if (!fresh) it->second = std::min(it->second, s);
  }
  return start;
}

ordered_json optional_number(const std::optional<double>& x) {
  return x ? ordered_json(*x) : ordered_json(nullptr);
}

std::optional<double> number_or_empty(const ordered_json& j) {
  if (j.is_null()) return std::nullopt;
  return j.get<double>();
}

}  // namespace

RunMetrics run_metrics(const ordered_json& summary, const Scenario& scenario) {
  RunMetrics m;
  m.adversaries = summary.at("adversaries").get<std::vector<int>>();
  const auto start = attack_starts(scenario);
  double first = std::numeric_limits<double>::infinity(), delay_sum = 0;
  for (const auto& d : summary.at("detections")) {
    const auto it = start.find(d.at("suspect").get<int>());
    if (it == start.end()) continue;  // a false alarm, counted by the run
    const double t = d.at("time").get<double>();
    if (t < it->second) {  // it was not attacking yet: not a detection of its attack
      ++m.early_detections;
      continue;
    }
    ++m.detected_pairs;
    first = std::min(first, t);
    delay_sum += t - it->second;
  }
  if (m.detected_pairs > 0) {
    m.first_detection_time = first;
    m.mean_time_to_detection = delay_sum / m.detected_pairs;
  }
  m.true_pairs = summary.at("adversary_links").get<int>();
  const auto links_each = summary.at("adversary_links_each").get<std::vector<int>>();
  for (std::size_t k = 0; k < m.adversaries.size() && k < links_each.size(); ++k)
    if (const auto it = start.find(m.adversaries[k]); it != start.end() && it->second > 0)
      m.pre_attack_links += links_each[k];
  m.cooperative_links = summary.at("cooperative_links").get<int>();
  m.false_alarms = summary.at("false_alarms").get<int>();
  m.missed = static_cast<int>(summary.at("missed").size());
  m.isolated_all = m.missed == 0;
  m.cooperative_consensus_error = summary.at("cooperative_consensus_error").get<double>();
  m.fingerprint = summary.at("fingerprint").get<std::string>();
  return m;
}

ordered_json metrics_to_json(const RunMetrics& m) {
  ordered_json j = {{"adversaries", m.adversaries},
                    {"detected_pairs", m.detected_pairs},
                    {"early_detections", m.early_detections},
                    {"true_pairs", m.true_pairs},
                    {"pre_attack_links", m.pre_attack_links},
                    {"false_alarms", m.false_alarms},
                    {"cooperative_links", m.cooperative_links},
                    {"missed", m.missed},
                    {"isolated_all", m.isolated_all},
                    {"first_detection_time", optional_number(m.first_detection_time)},
                    {"mean_time_to_detection", optional_number(m.mean_time_to_detection)},
                    {"cooperative_consensus_error", m.cooperative_consensus_error},
                    {"fingerprint", m.fingerprint}};
  if (m.checks) j["checks"] = outcomes_to_json(*m.checks);
  return j;
}

RunMetrics metrics_from_json(const ordered_json& j) {
  RunMetrics m;
  m.adversaries = j.at("adversaries").get<std::vector<int>>();
  m.detected_pairs = j.at("detected_pairs").get<int>();
  m.early_detections = j.at("early_detections").get<int>();
  m.true_pairs = j.at("true_pairs").get<int>();
  m.pre_attack_links = j.at("pre_attack_links").get<int>();
  m.false_alarms = j.at("false_alarms").get<int>();
  m.cooperative_links = j.at("cooperative_links").get<int>();
  m.missed = j.at("missed").get<int>();
  m.isolated_all = j.at("isolated_all").get<bool>();
  m.first_detection_time = number_or_empty(j.at("first_detection_time"));
  m.mean_time_to_detection = number_or_empty(j.at("mean_time_to_detection"));
  m.cooperative_consensus_error = j.at("cooperative_consensus_error").get<double>();
  m.fingerprint = j.at("fingerprint").get<std::string>();
  if (j.contains("checks")) m.checks = outcomes_from_json(j.at("checks"));
  return m;
}

std::string serialize(const RunRecord& r) {
  return ordered_json{{"run", r.run},
                      {"point", r.point},
                      {"repetition", r.repetition},
                      {"seed", r.seed},
                      {"values", r.values},
                      {"metrics", r.metrics ? metrics_to_json(*r.metrics) : ordered_json()},
                      {"error", r.error},
                      {"wall_time_s", r.wall_time_s},
                      {"scenario", r.scenario},
                      {"summary", r.summary},
                      {"trace", r.trace}}
      .dump();
}

RunRecord deserialize(const std::string& text) {
  const ordered_json j = ordered_json::parse(text);
  RunRecord r;
  r.run = j.at("run").get<std::size_t>();
  r.point = j.at("point").get<std::size_t>();
  r.repetition = j.at("repetition").get<int>();
  r.seed = j.at("seed").get<std::uint64_t>();
  r.values = j.at("values");
  if (!j.at("metrics").is_null()) r.metrics = metrics_from_json(j.at("metrics"));
  r.error = j.at("error").get<std::string>();
  r.wall_time_s = j.at("wall_time_s").get<double>();
  r.scenario = j.at("scenario").get<std::string>();
  r.summary = j.at("summary").get<std::string>();
  r.trace = j.at("trace").get<std::string>();
  return r;
}

}  // namespace rescue::experiments
