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

void add_reach_metrics(RunMetrics& m, const reach::ReachResult& r, const Scenario& scenario) {
  m.reach_decisions = r.certified() ? "certified" : "undecided";
  m.reach_certified_until = events::to_seconds(r.end);
  m.reach_disagreement_max = r.disagreement.value;
  m.reach_speed_max = r.speed.value;
  const auto start = attack_starts(scenario);
  std::map<int, double> first;  // per adversary, its first guaranteed detection once attacking
  for (const auto& d : r.detections) {
    const auto it = start.find(d.neighbour);
    const double t = events::to_seconds(d.time);
    if (it != start.end() && t >= it->second) first.try_emplace(d.neighbour, t);
  }
  m.reach_guaranteed_adversaries = static_cast<double>(first.size());
  for (const auto& [agent, t] : first)
    if (!m.reach_first_guaranteed_detection || t < *m.reach_first_guaranteed_detection)
      m.reach_first_guaranteed_detection = t;
}

RunMetrics run_metrics(const RunSummary& summary, const Scenario& scenario) {
  RunMetrics m;
  m.adversaries = summary.adversaries;
  const auto start = attack_starts(scenario);
  double first = std::numeric_limits<double>::infinity(), delay_sum = 0;
  for (const auto& d : summary.detections) {
    const auto it = start.find(d.suspect);
    if (it == start.end()) continue;  // a false alarm, counted by the run
    const double t = events::to_seconds(d.time);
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
  m.true_pairs = summary.adversary_links;
  for (std::size_t k = 0; k < m.adversaries.size() && k < summary.adversary_links_each.size(); ++k)
    if (const auto it = start.find(m.adversaries[k]); it != start.end() && it->second > 0)
      m.pre_attack_links += summary.adversary_links_each[k];
  m.cooperative_links = summary.cooperative_links;
  m.false_alarms = summary.false_alarms;
  m.missed = static_cast<int>(summary.missed.size());
  m.isolated_all = m.missed == 0;
  m.cooperative_consensus_error = summary.cooperative_consensus_error;
  m.detects = summary.detects;
  if (m.detects) {
    if (m.true_pairs > 0) m.detection_rate = static_cast<double>(m.detected_pairs) / m.true_pairs;
    const int chances = 2 * m.cooperative_links + m.pre_attack_links;
    if (chances > 0)
      m.false_alarm_rate_with_early =
          static_cast<double>(m.false_alarms + m.early_detections) / chances;
    m.isolation_correct = m.missed == 0 && m.false_alarms == 0 ? 1.0 : 0.0;
  }
  m.fingerprint = summary.fingerprint;
  std::string modes;
  for (const auto& mode : scenario.simulation->topology.modes) {
    for (const auto& e : mode) modes += std::to_string(e.i) + "-" + std::to_string(e.j) + ",";
    modes += ";";
  }
  std::string dos;
  for (const auto& [from, to] : summary.dos_windows)
    dos += std::to_string(from) + ":" + std::to_string(to) + ";";
  m.graph_fingerprint = sha256_hex(modes).substr(0, 16);
  m.dos_fingerprint = sha256_hex(dos).substr(0, 16);
  return m;
}

namespace {

// A field's JSON, and back.
struct ToJson {
  ordered_json& j;
  template <class T>
  void operator()(const char* name, const T& value) {
    j[name] = value;
  }
  void operator()(const char* name, const std::optional<double>& value) {
    j[name] = optional_number(value);
  }
};
struct FromJson {
  const ordered_json& j;
  template <class T>
  void operator()(const char* name, T& value) {
    value = j.at(name).get<T>();
  }
  void operator()(const char* name, std::optional<double>& value) {
    value = number_or_empty(j.at(name));
  }
};

}  // namespace

std::vector<std::string> metric_names() {
  std::vector<std::string> names;
  RunMetrics().visit([&](const char* name, const auto&) { names.emplace_back(name); });
  return names;
}

ordered_json metrics_to_json(const RunMetrics& m) {
  ordered_json j;
  m.visit(ToJson{j});
  if (m.checks) j["checks"] = outcomes_to_json(*m.checks);
  return j;
}

RunMetrics metrics_from_json(const ordered_json& j) {
  RunMetrics m;
  m.visit(FromJson{j});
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
