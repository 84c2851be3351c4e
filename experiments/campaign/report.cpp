#include "experiments/campaign/report.hpp"

#include <algorithm>
#include <charconv>
#include <functional>
#include <iterator>
#include <map>
#include <optional>
#include <tuple>

#include "core/output_file.hpp"
#include "experiments/campaign/checks.hpp"
#include "experiments/campaign/stats.hpp"

namespace rescue::experiments {
namespace {

using nlohmann::ordered_json;

// The shortest text that reads back as the same double.
std::string number(double x) {
  char buf[32];
  const auto [end, ec] = std::to_chars(buf, buf + sizeof buf, x);
  return std::string(buf, end);
}

std::string number(const std::optional<double>& x) {
  return x ? number(*x) : std::string();
}

std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\n\r") == std::string::npos) return s;
  std::string quoted = "\"";
  for (char c : s) {
    if (c == '"') quoted += '"';
    quoted += c == '\n' || c == '\r' ? ' ' : c;
  }
  return quoted + "\"";
}

void append_row(std::string& out, const std::vector<std::string>& fields) {
  for (std::size_t k = 0; k < fields.size(); ++k)
    out.append(k ? "," : "").append(csv_field(fields[k]));
  out += '\n';
}

std::string join_ids(const std::vector<int>& ids) {
  std::string s;
  for (int i : ids) s.append(s.empty() ? "" : " ").append(std::to_string(i));
  return s;
}

// A field as results.csv writes it: ids space-separated, booleans 1 or 0, an absent
// number empty, a number as the shortest text that reads back the same.
struct CsvField {
  std::vector<std::string>& out;
  void operator()(const char*, const std::vector<int>& ids) { out.push_back(join_ids(ids)); }
  void operator()(const char*, int x) { out.push_back(std::to_string(x)); }
  void operator()(const char*, bool x) { out.push_back(x ? "1" : "0"); }
  void operator()(const char*, const std::optional<double>& x) { out.push_back(number(x)); }
  void operator()(const char*, double x) { out.push_back(number(x)); }
  void operator()(const char*, const std::string& s) { out.push_back(s); }
};

std::vector<std::string> metric_fields(const RunMetrics& m) {
  std::vector<std::string> out;
  m.visit(CsvField{out});
  return out;
}

// {interval, <part>: part, <whole>: whole, mean: part / whole, ci95}; mean and ci95 are
// null when whole is 0.
ordered_json ratio_with_interval(const char* interval, const char* part_key, double part,
                                 const char* whole_key, double whole,
                                 Interval (*ci95)(double, double)) {
  ordered_json j = {{"interval", interval}, {part_key, part}, {whole_key, whole}};
  if (whole > 0) {
    const Interval ci = ci95(part, whole);
    j["mean"] = part / whole;
    j["ci95"] = {ci.lo, ci.hi};
  } else {
    j["mean"] = nullptr;
    j["ci95"] = nullptr;
  }
  return j;
}

ordered_json rate(double successes, double trials) {
  return ratio_with_interval("wilson", "successes", successes, "trials", trials, wilson95);
}

// The mean count per run with its exact Poisson interval (never below zero).
ordered_json count(double total, double runs) {
  return ratio_with_interval("poisson", "total", total, "runs", runs, poisson95);
}

ordered_json mean(const std::vector<double>& samples) {
  ordered_json j = {{"interval", "student_t"}, {"n", samples.size()}};
  if (samples.empty()) {
    j["mean"] = nullptr;
    j["sd"] = nullptr;
    j["ci95"] = nullptr;
    return j;
  }
  const MeanEstimate e = student_t95(samples);
  j["mean"] = e.mean;
  j["sd"] = e.sd;
  j["ci95"] = {e.ci95.lo, e.ci95.hi};
  return j;
}

using Getter = std::function<std::optional<double>(const RunMetrics&)>;

const std::vector<std::pair<const char*, std::function<int(const RunMetrics&)>>>& count_metrics() {
  static const std::vector<std::pair<const char*, std::function<int(const RunMetrics&)>>> metrics =
      {
          {"detected_pairs", [](const RunMetrics& m) { return m.detected_pairs; }},
          {"early_detections", [](const RunMetrics& m) { return m.early_detections; }},
          {"true_pairs", [](const RunMetrics& m) { return m.true_pairs; }},
          {"false_alarms", [](const RunMetrics& m) { return m.false_alarms; }},
          {"missed", [](const RunMetrics& m) { return m.missed; }},
      };
  return metrics;
}

const std::vector<std::pair<const char*, Getter>>& mean_metrics() {
  static const std::vector<std::pair<const char*, Getter>> metrics = {
      {"first_detection_time", [](const RunMetrics& m) { return m.first_detection_time; }},
      {"mean_time_to_detection", [](const RunMetrics& m) { return m.mean_time_to_detection; }},
      {"cooperative_consensus_error",
       [](const RunMetrics& m) { return m.cooperative_consensus_error; }},
  };
  return metrics;
}

// Per check: the runs where it holds, holds as a consistency check, is violated, does not
// apply, and the rate of holds (either kind) over the runs where it applies (Wilson).
void add_check_rates(ordered_json& j, const std::vector<std::string>& labels,
                     const std::vector<const RunMetrics*>& runs) {
  for (const auto& label : labels) {
    double holds = 0, consistency = 0, violated = 0, not_applicable = 0;
    for (const RunMetrics* m : runs) {
      const std::string s = check_field(m->checks, label);
      holds += s == "holds";
      consistency += s == "consistency";
      violated += s == "violated";
      not_applicable += s == "not_applicable";
    }
    ordered_json r = rate(holds + consistency, holds + consistency + violated);
    r["holds"] = holds;
    r["consistency"] = consistency;
    r["violated"] = violated;
    r["not_applicable"] = not_applicable;
    j[check_column(label)] = std::move(r);
  }
}

// Each metric's mean over the runs where it has a value.
void add_means(ordered_json& j, const std::vector<std::pair<const char*, Getter>>& metrics,
               const std::vector<const RunMetrics*>& runs) {
  for (const auto& [name, get] : metrics) {
    std::vector<double> samples;
    for (const RunMetrics* m : runs)
      if (auto x = get(*m)) samples.push_back(*x);
    j[name] = mean(samples);
  }
}

// With an initial_set: the rate of runs whose every decision is certified for the whole
// set, and the means of the reach_* numbers (absent from points without a set).
void add_reach_summary(ordered_json& j, const std::vector<const RunMetrics*>& runs) {
  double reached = 0, certified = 0;
  for (const RunMetrics* m : runs) {
    reached += !m->reach_decisions.empty();
    certified += m->reach_decisions == "certified";
  }
  if (reached == 0) return;
  j["reach_certified_rate"] = rate(certified, reached);
  const std::vector<std::pair<const char*, Getter>> numbers = {
      {"reach_certified_until", [](const RunMetrics& m) { return m.reach_certified_until; }},
      {"reach_disagreement_max", [](const RunMetrics& m) { return m.reach_disagreement_max; }},
      {"reach_speed_max", [](const RunMetrics& m) { return m.reach_speed_max; }},
      {"reach_guaranteed_adversaries",
       [](const RunMetrics& m) { return m.reach_guaranteed_adversaries; }},
      {"reach_first_guaranteed_detection",
       [](const RunMetrics& m) { return m.reach_first_guaranteed_detection; }},
  };
  add_means(j, numbers, runs);
}

ordered_json point_metrics(const std::vector<const RunMetrics*>& runs,
                           const std::vector<std::string>& checks) {
  double detected = 0, early = 0, early_chances = 0, exposed = 0, alarms = 0, alarm_chances = 0,
         alarmed_runs = 0, isolated = 0;
  for (const RunMetrics* m : runs) {
    detected += m->detected_pairs;
    early += m->early_detections;
    early_chances += m->pre_attack_links;
    exposed += m->true_pairs;
    alarms += m->false_alarms;
    alarm_chances += 2.0 * m->cooperative_links;  // each cooperative link, both directions
    alarmed_runs += m->false_alarms > 0;
    isolated += m->isolated_all;
  }
  const double n = static_cast<double>(runs.size());
  ordered_json j;
  j["detection_rate"] = rate(detected, exposed);
  j["false_alarm_rate"] = rate(alarms, alarm_chances);
  // Early detections counted as false alarms: alarms on agents not attacking at the time,
  // over the link directions where one could be raised (cooperative links both ways, the
  // links of adversaries that start after t = 0 from the cooperative side).
  j["false_alarm_rate_with_early"] = rate(alarms + early, alarm_chances + early_chances);
  j["false_alarm_run_rate"] = rate(alarmed_runs, n);
  j["isolation_rate"] = rate(isolated, n);
  for (const auto& [name, get] : count_metrics()) {
    double total = 0;
    for (const RunMetrics* m : runs) total += get(*m);
    j[name] = count(total, n);
  }
  add_means(j, mean_metrics(), runs);
  add_check_rates(j, checks, runs);
  add_reach_summary(j, runs);
  // A defence that tests for nothing (a sampled protocol, none) has no detection or alarm
  // rates: not 0, which would read as a detector that never fires.
  const bool detects =
      std::any_of(runs.begin(), runs.end(), [](const RunMetrics* m) { return m->detects; });
  if (!runs.empty() && !detects)
    for (const char* name : {"detection_rate", "false_alarm_rate", "false_alarm_rate_with_early",
                             "false_alarm_run_rate", "isolation_rate", "first_detection_time",
                             "mean_time_to_detection"}) {
      j[name]["mean"] = nullptr;
      j[name]["ci95"] = nullptr;
      j[name]["applicable"] = false;
    }
  return j;
}

bool is_paired(const CampaignInfo& info) {
  return std::find(info.paired.begin(), info.paired.end(), true) != info.paired.end();
}

// Runs that share a pair key met the same draws: the same cell (the point without its
// paired axes) and the same repetition.
std::size_t pair_key(const CampaignInfo& info, const RunRecord& r) {
  return unpaired_index(info.sweep_sizes, info.paired, r.point) *
             static_cast<std::size_t>(info.repetitions) +
         static_cast<std::size_t>(r.repetition);
}

// Every numeric metric of a run by name (counts, flags, numbers; absent where empty).
struct NumericFields {
  std::vector<std::pair<const char*, std::optional<double>>> out;
  void operator()(const char*, const std::vector<int>&) {}
  void operator()(const char*, const std::string&) {}
  void operator()(const char* name, int x) { out.emplace_back(name, x); }
  void operator()(const char* name, bool x) { out.emplace_back(name, x ? 1.0 : 0.0); }
  void operator()(const char* name, double x) { out.emplace_back(name, x); }
  void operator()(const char* name, const std::optional<double>& x) { out.emplace_back(name, x); }
};

// For each cell and each combination of the paired axes' values after the first (the
// reference), the paired differences of every numeric metric over the repetitions where
// both runs have it.
ordered_json paired_differences(const CampaignInfo& info, const std::vector<RunRecord>& records) {
  std::vector<std::size_t> paired_sizes;
  std::vector<bool> all_paired;
  for (std::size_t k = 0; k < info.sweep_sizes.size(); ++k)
    if (info.paired[k]) paired_sizes.push_back(info.sweep_sizes[k]);
  all_paired.assign(paired_sizes.size(), false);
  // (cell, combination, repetition) -> the run's record
  std::map<std::tuple<std::size_t, std::size_t, int>, const RunRecord*> at;
  std::vector<bool> unpaired(info.paired.size());
  for (std::size_t k = 0; k < info.paired.size(); ++k) unpaired[k] = !info.paired[k];
  for (const auto& r : records)
    at[{unpaired_index(info.sweep_sizes, info.paired, r.point),
        unpaired_index(info.sweep_sizes, unpaired, r.point), r.repetition}] = &r;
  const auto values_of = [&](const RunRecord& r, bool paired_ones) {
    ordered_json v = ordered_json::object();
    for (std::size_t k = 0; k < info.sweep.size(); ++k)
      if (info.paired[k] == paired_ones && r.values.contains(info.sweep[k]))
        v[info.sweep[k]] = r.values[info.sweep[k]];
    return v;
  };
  ordered_json comparisons = ordered_json::array();
  ordered_json reference = nullptr;
  for (const auto& [key, run] : at) {
    const auto [cell, combination, repetition] = key;
    if (combination == 0 && reference.is_null()) reference = values_of(*run, true);
    if (combination == 0 || repetition != 0) continue;
    // The first repetition's entry stands for (cell, combination): gather every repetition.
    std::vector<std::pair<std::string, std::vector<double>>> differences;
    std::size_t pairs = 0;
    for (int rep = 0; rep < info.repetitions; ++rep) {
      const auto a = at.find({cell, combination, rep}), b = at.find({cell, 0, rep});
      if (a == at.end() || b == at.end() || !a->second->metrics || !b->second->metrics) continue;
      ++pairs;
      NumericFields x, y;
      a->second->metrics->visit(x);
      b->second->metrics->visit(y);
      if (differences.empty())
        for (const auto& [name, v] : x.out) differences.emplace_back(name, std::vector<double>{});
      for (std::size_t m = 0; m < x.out.size(); ++m)
        if (x.out[m].second && y.out[m].second)
          differences[m].second.push_back(*x.out[m].second - *y.out[m].second);
    }
    ordered_json metrics = ordered_json::object();
    for (const auto& [name, d] : differences) metrics[name] = mean(d);
    comparisons.push_back({{"cell", values_of(*run, false)},
                           {"values", values_of(*run, true)},
                           {"pairs", pairs},
                           {"differences", std::move(metrics)}});
  }
  return {{"axes",
           [&] {
             ordered_json axes = ordered_json::array();
             for (std::size_t k = 0; k < info.sweep.size(); ++k)
               if (info.paired[k]) axes.push_back(info.sweep[k]);
             return axes;
           }()},
          {"reference", reference},
          {"interval",
           "95% Student t interval of the mean paired difference: for each repetition k of a "
           "cell (the other sweep values) where both runs have the metric, d_k = m(values, k) "
           "- m(reference, k); mean +- t(0.975, n-1) sd / sqrt(n)"},
          {"comparisons", std::move(comparisons)}};
}

}  // namespace

std::string results_csv(const CampaignInfo& info, const std::vector<RunRecord>& records) {
  const bool paired = is_paired(info);
  std::vector<std::string> row = {"run", "point", "repetition", "seed"};
  if (paired) row.insert(row.end(), {"replicate", "pair_key"});
  row.insert(row.end(), info.sweep.begin(), info.sweep.end());
  // The reach_* columns only where some run had an initial_set, as check columns only
  // with checks (the store keeps every column).
  const bool reach = std::any_of(records.begin(), records.end(), [](const RunRecord& r) {
    return r.metrics && !r.metrics->reach_decisions.empty();
  });
  const std::vector<std::string> names = metric_names();
  std::vector<std::size_t> shown;
  for (std::size_t k = 0; k < names.size(); ++k)
    if (reach || names[k].rfind("reach_", 0) != 0) shown.push_back(k);
  for (std::size_t k : shown) row.push_back(names[k]);
  for (const auto& label : info.checks) row.push_back(check_column(label));
  row.insert(row.end(), {"error", "wall_time_s"});
  std::string out;
  append_row(out, row);
  for (const auto& r : records) {
    row = {std::to_string(r.run), std::to_string(r.point), std::to_string(r.repetition),
           std::to_string(r.seed)};
    if (paired)
      row.insert(row.end(), {std::to_string(r.repetition), std::to_string(pair_key(info, r))});
    for (const auto& path : info.sweep)
      row.push_back(r.values.contains(path) ? r.values[path].dump() : "");
    const auto fields = r.metrics ? metric_fields(*r.metrics)
                                  : std::vector<std::string>(names.size(), std::string());
    for (std::size_t k : shown) row.push_back(fields[k]);
    for (const auto& label : info.checks)
      row.push_back(r.metrics ? check_field(r.metrics->checks, label) : "");
    row.push_back(r.error);
    row.push_back(number(r.wall_time_s));
    append_row(out, row);
  }
  return out;
}

ordered_json campaign_summary(const CampaignInfo& info, const std::vector<RunRecord>& records) {
  ordered_json j;
  j["campaign"] = info.name;
  j["file"] = core::utf8_path(info.file);
  j["campaign_sha256"] = info.sha256;
  j["runs"] = info.runs;
  j["finished"] = records.size();
  std::size_t failures = 0;
  for (const auto& r : records) failures += !r.metrics;
  j["failures"] = failures;
  j["repetitions"] = info.repetitions;
  j["sweep"] = info.sweep;
  j["intervals"] = {
      {"wilson",
       std::string("95% Wilson score interval of a proportion: detection_rate = detected_pairs / "
                   "true_pairs, false_alarm_rate = false_alarms / (2 cooperative_links) and "
                   "false_alarm_rate_with_early = (false_alarms + early_detections) / (2 "
                   "cooperative_links + pre_attack_links), pooled over the point's runs; "
                   "false_alarm_run_rate and isolation_rate per run") +
           (info.checks.empty() ? ""
                                : "; check:LABEL = runs where the theorem check holds / runs "
                                  "where it applies (holds or violated)")},
      {"poisson",
       "exact (Garwood) 95% Poisson interval of the mean count per run: detected_pairs, "
       "early_detections, true_pairs, false_alarms, missed; never below zero"},
      {"student_t",
       "95% Student t interval of a mean over the point's runs that have a value: mean +- "
       "t(0.975, n-1) sd / sqrt(n)"}};
  ordered_json points = ordered_json::array();
  std::size_t k = 0;
  for (std::size_t point = 0; point < info.points; ++point) {
    std::vector<const RunMetrics*> ok;
    ordered_json p = {{"point", point}, {"values", ordered_json::object()}};
    std::size_t runs = 0, failed = 0;
    for (; k < records.size() && records[k].point == point; ++k) {
      p["values"] = records[k].values;
      ++runs;
      if (records[k].metrics)
        ok.push_back(&*records[k].metrics);
      else
        ++failed;
    }
    if (runs == 0) continue;
    p["runs"] = runs;
    p["failures"] = failed;
    p["metrics"] = point_metrics(ok, info.checks);
    points.push_back(std::move(p));
  }
  j["points"] = std::move(points);
  if (is_paired(info)) j["paired"] = paired_differences(info, records);
  return j;
}

CampaignOutputs::CampaignOutputs(const std::filesystem::path& dir)
    : results((dir / "results.csv").string(), "--out"),
      summary((dir / "summary.json").string(), "--out") {}

void write_campaign_outputs(CampaignOutputs& outputs, const ResultsStore& store) {
  const auto records = store.records();
  outputs.results.stream() << results_csv(store.info(), records);
  outputs.results.commit();
  outputs.summary.stream() << campaign_summary(store.info(), records).dump(2) << "\n";
  outputs.summary.commit();
}

}  // namespace rescue::experiments
