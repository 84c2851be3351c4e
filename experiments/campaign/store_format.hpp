#pragma once
// The layout of a results store, DIR/results.sqlite (docs/campaign.md, "Outputs"): shared
// by its writer (results_store.cpp) and its checker (store_check.cpp), so that what one
// writes is what the other accepts.
#include <optional>
#include <string>
#include <vector>

#include "experiments/campaign/record.hpp"

namespace rescue::experiments::store {

// 2: early_detections, and detections before an attack's start no longer in detected_pairs.
// 3: the metrics as typed columns (RunMetrics::visit), no longer one JSON text.
// 4: per-run detects, detection_rate, false_alarm_rate_with_early, isolation_correct.
// 5: the reach_* metrics of a scenario with an initial_set.
inline constexpr const char* kFormat = "rescue-campaign-results 5";

// The meta keys: every one required but "checks" (campaigns without checks) and "inputs"
// (stores of rescue-sim before it recorded them).
inline const std::vector<std::string>& meta_keys() {
  static const std::vector<std::string> keys = {"format", "name",   "file",   "sha256",
                                                "text",   "runs",   "points", "repetitions",
                                                "sweep",  "checks", "inputs"};
  return keys;
}

// The runs table's columns, the metrics' from RunMetrics::visit: a list of ids as JSON text,
// integers and flags as INTEGER, numbers as REAL (NULL when absent), texts as TEXT; every
// metric NULL in a failed run (has_metrics 0).
struct MetricColumns {
  void operator()(const char* name, const std::vector<int>&) { add(name, "TEXT"); }
  void operator()(const char* name, int) { add(name, "INTEGER"); }
  void operator()(const char* name, bool) { add(name, "INTEGER"); }
  void operator()(const char* name, const std::optional<double>&) { add(name, "REAL"); }
  void operator()(const char* name, double) { add(name, "REAL"); }
  void operator()(const char* name, const std::string&) { add(name, "TEXT"); }
  void add(const char* name, const char* type) {
    names += std::string(", ") + name;
    declarations += std::string(", ") + name + " " + type;
  }
  std::string names, declarations;
};

inline const MetricColumns& metric_columns() {
  static const MetricColumns columns = [] {
    MetricColumns c;
    RunMetrics().visit(c);
    return c;
  }();
  return columns;
}

// The run's own columns, then the metrics', then the checks (JSON text, NULL without).
inline constexpr const char* kRunColumns =
    "run, point, repetition, seed, sweep_values, error, wall_time_s, has_metrics";
inline constexpr int kRunColumnCount = 8;

// The two tables' CREATE statements, as SQLite keeps them in sqlite_master.
inline std::string meta_table_sql() {
  return "CREATE TABLE meta (key TEXT PRIMARY KEY, value TEXT NOT NULL)";
}
inline std::string runs_table_sql() {
  return "CREATE TABLE runs (run INTEGER PRIMARY KEY, point INTEGER NOT NULL, repetition INTEGER "
         "NOT NULL, seed TEXT NOT NULL, sweep_values TEXT NOT NULL, error TEXT NOT NULL, "
         "wall_time_s REAL NOT NULL, has_metrics INTEGER NOT NULL" +
         metric_columns().declarations +
         ", checks TEXT, scenario TEXT NOT NULL, summary TEXT NOT NULL)";
}

}  // namespace rescue::experiments::store
