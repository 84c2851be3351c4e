#include "experiments/campaign/store_check.hpp"

#include <algorithm>
#include <charconv>
#include <climits>
#include <cmath>
#include <map>
#include <stdexcept>

#include "core/input_error.hpp"
#include "experiments/campaign/checks.hpp"
#include "experiments/campaign/store_format.hpp"
#include "experiments/scenario/scenario.hpp"

namespace rescue::experiments {
namespace {

using nlohmann::ordered_json;

[[noreturn]] void refuse(const sqlite::Database& db, const std::string& where,
                         const std::string& expected) {
  throw core::InputError(db.path(), where, expected);
}

// A text from the store as a message quotes it: shortened, as a JSON string (so bytes that
// are no UTF-8 are replaced, and the message stays one line of UTF-8).
std::string as_quoted(const std::string& text) {
  return ordered_json(text.size() > 40 ? text.substr(0, 37) + "..." : text)
      .dump(-1, ' ', false, ordered_json::error_handler_t::replace);
}

bool utf8(const std::string& text) {
  try {
    (void)ordered_json(text).dump();
    return true;
  } catch (const nlohmann::json::type_error&) {
    return false;
  }
}

// A row of a statement with the storage class of each column, taken before any value is
// read (reading one may convert it, and sqlite3_column_type is undefined after that).
struct Row {
  explicit Row(const sqlite::Statement& statement, int columns) : s(statement) {
    for (int k = 0; k < columns; ++k) types.push_back(s.type(k));
  }
  int type(int at) const { return types.at(static_cast<std::size_t>(at)); }
  bool number(int at) const { return type(at) == SQLITE_FLOAT || type(at) == SQLITE_INTEGER; }
  const sqlite::Statement& s;
  std::vector<int> types;
};

// The value of column `at` as a message shows it.
std::string shown(const Row& row, int at) {
  switch (row.type(at)) {
    case SQLITE_NULL:
      return "NULL";
    case SQLITE_INTEGER:
      return std::to_string(row.s.integer(at));
    case SQLITE_FLOAT:
      return ordered_json(row.s.real(at)).dump();
    case SQLITE_BLOB:
      return "a blob";
  }
  return as_quoted(row.s.text(at));
}

// Decimal digits without sign, space or leading zero, that fit: what std::to_string writes.
bool strict_unsigned(const std::string& text, std::uint64_t& value) {
  if (text.empty() || (text.size() > 1 && text[0] == '0') ||
      !std::all_of(text.begin(), text.end(), [](char c) { return c >= '0' && c <= '9'; }))
    return false;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  return ec == std::errc() && end == text.data() + text.size();
}

bool is_sha256(const std::string& text) {
  return text.size() == 64 && std::all_of(text.begin(), text.end(), [](char c) {
           return (c >= '0' && c <= '9') || (c >= 'a' && c <= 'f');
         });
}

// ---- the database file and its tables ----------------------------------------------------

void pages_intact(sqlite::Database& db) {
  sqlite::Statement s(db, "PRAGMA integrity_check(1)");  // the first problem is enough
  std::string verdict = s.step() ? s.text(0) : "no verdict";
  if (verdict == "ok") return;
  constexpr const char* kHeading = "*** in database main ***\n";  // before the problem
  if (verdict.rfind(kHeading, 0) == 0) verdict.erase(0, std::string(kHeading).size());
  verdict = verdict.substr(0, verdict.find('\n'));
  if (verdict.size() > 100) verdict = verdict.substr(0, 97) + "...";
  refuse(db, "",
         "damaged database file (SQLite integrity_check: " + verdict +
             "); a damaged store is never used: rerun the campaign into another --out "
             "directory");
}

void table_as_written(sqlite::Database& db, const char* name, const std::string& sql) {
  sqlite::Statement s(db, "SELECT sql FROM sqlite_master WHERE type = 'table' AND name = ?");
  s.bind(1, std::string(name));
  if (!s.step())
    refuse(db, "",
           std::string("not a campaign results database (no ") + name +
               " table); choose another --out directory or remove the file");
  if (s.text(0) != sql)
    refuse(db, std::string(name) + " table",
           "expected the columns rescue-sim creates, got " + as_quoted(s.text(0)));
}

// ---- meta -----------------------------------------------------------------------------

std::map<std::string, std::string> read_meta_rows(sqlite::Database& db) {
  const auto& known = store::meta_keys();
  sqlite::Statement s(db, "SELECT key, value FROM meta");
  std::map<std::string, std::string> meta;
  while (s.step()) {
    const Row row(s, 2);
    const std::string key = row.type(0) == SQLITE_TEXT ? s.text(0) : std::string();
    if (std::find(known.begin(), known.end(), key) == known.end())
      refuse(db, "meta",
             "unknown key " + shown(row, 0) +
                 " (a campaign store has the keys format, name, file, sha256, text, runs, points, "
                 "repetitions, sweep, checks and inputs)");
    if (row.type(1) != SQLITE_TEXT)
      refuse(db, "meta." + key, "expected a text value, got " + shown(row, 1));
    meta[key] = s.text(1);
  }
  return meta;
}

std::uint64_t meta_count(sqlite::Database& db, const std::map<std::string, std::string>& meta,
                         const char* key, std::uint64_t max, const char* what) {
  std::uint64_t n = 0;
  const std::string& text = meta.at(key);
  if (!strict_unsigned(text, n) || n < 1 || n > max)
    refuse(db, std::string("meta.") + key,
           std::string("expected ") + what + ", a decimal integer from 1 to " +
               std::to_string(max) + ", got " + as_quoted(text));
  return n;
}

ordered_json meta_json(sqlite::Database& db, const std::map<std::string, std::string>& meta,
                       const char* key, const char* expected) {
  ordered_json j = ordered_json::parse(meta.at(key), nullptr, false);
  if (j.is_discarded() || !j.is_array())
    refuse(db, std::string("meta.") + key,
           std::string("expected ") + expected + ", got " + as_quoted(meta.at(key)));
  return j;
}

std::vector<std::string> distinct_strings(sqlite::Database& db,
                                          const std::map<std::string, std::string>& meta,
                                          const char* key, const char* expected) {
  const ordered_json j = meta_json(db, meta, key, expected);
  std::vector<std::string> out;
  for (const auto& v : j) {
    if (!v.is_string() || v.get<std::string>().empty() ||
        std::find(out.begin(), out.end(), v.get<std::string>()) != out.end())
      refuse(db, std::string("meta.") + key,
             std::string("expected ") + expected + ", got " + as_quoted(v.dump()) + " in it");
    out.push_back(v.get<std::string>());
  }
  return out;
}

StoredCampaign read_meta(sqlite::Database& db) {
  std::map<std::string, std::string> meta = read_meta_rows(db);
  const std::string format = meta.count("format") ? meta["format"] : "";
  if (format != store::kFormat)
    refuse(db, "meta.format",
           "expected \"" + std::string(store::kFormat) + "\", got " + as_quoted(format) +
               (format.rfind("rescue-campaign-results ", 0) == 0
                    ? " (written by an earlier rescue-sim: rerun the campaign into another --out "
                      "directory)"
                    : ""));
  for (const auto& key : store::meta_keys())
    if (!meta.count(key) && key != "checks" && key != "inputs")
      refuse(db, "meta." + key, "missing: a campaign store records it");
  StoredCampaign stored;
  CampaignInfo& info = stored.info;
  info.name = meta["name"];
  info.file = meta["file"];
  info.text = meta["text"];
  info.sha256 = meta["sha256"];
  for (const char* key : {"name", "text"})  // JSON texts once (the file is a path, any bytes)
    if (!utf8(meta[key])) refuse(db, std::string("meta.") + key, "expected UTF-8 text");
  if (!is_sha256(info.sha256))
    refuse(db, "meta.sha256",
           "expected 64 lowercase hexadecimal digits, got " + as_quoted(info.sha256));
  info.points = meta_count(db, meta, "points", kMaxPoints, "the number of sweep points");
  info.repetitions = static_cast<int>(
      meta_count(db, meta, "repetitions", kMaxRepetitions, "the repetitions per point"));
  info.runs = meta_count(db, meta, "runs", kMaxRuns, "the number of runs");
  if (info.runs != info.points * static_cast<std::size_t>(info.repetitions))
    refuse(db, "meta.runs",
           "expected points x repetitions = " +
               std::to_string(info.points * static_cast<std::size_t>(info.repetitions)) + ", got " +
               std::to_string(info.runs));
  info.sweep = distinct_strings(db, meta, "sweep", "a JSON array of distinct swept paths");
  if (meta.count("checks"))
    info.checks = distinct_strings(db, meta, "checks", "a JSON array of distinct check labels");
  stored.has_inputs = meta.count("inputs") > 0;
  if (stored.has_inputs)
    for (const auto& f : meta_json(db, meta, "inputs", "a JSON array of {path, sha256}")) {
      if (!f.is_object() || f.size() != 2 || !f.contains("path") || !f.at("path").is_string() ||
          !f.contains("sha256") || !f.at("sha256").is_string() ||
          !is_sha256(f.at("sha256").get<std::string>()))
        refuse(db, "meta.inputs",
               "expected {\"path\": file, \"sha256\": 64 hexadecimal digits}, got " +
                   as_quoted(f.dump()));
      info.inputs.push_back({f.at("path").get<std::string>(), f.at("sha256").get<std::string>()});
    }
  return stored;
}

// ---- runs -------------------------------------------------------------------------------

// A metric column's value, as store::MetricColumns declares it: its first problem, if any.
// In a failed run (no metrics) every metric column is NULL.
struct MetricProblem {
  const Row& row;
  int at;
  bool has_metrics;
  std::string problem;

  void operator()(const char* name, const std::vector<int>&) {
    check(name, "a JSON array of agent ids", [&] {
      if (row.type(at) != SQLITE_TEXT) return false;
      const ordered_json ids = ordered_json::parse(row.s.text(at), nullptr, false);
      return ids.is_array() && std::all_of(ids.begin(), ids.end(), [](const ordered_json& id) {
               return id.is_number_unsigned() && id.get<std::uint64_t>() < kMaxAgents;
             });
    });
  }
  void operator()(const char* name, int) {
    check(name, "a count (an integer >= 0)", [&] {
      return row.type(at) == SQLITE_INTEGER && row.s.integer(at) >= 0 &&
             row.s.integer(at) <= INT_MAX;
    });
  }
  void operator()(const char* name, bool) {
    check(name, "0 or 1", [&] {
      return row.type(at) == SQLITE_INTEGER && (row.s.integer(at) == 0 || row.s.integer(at) == 1);
    });
  }
  void operator()(const char* name, const std::optional<double>&) {
    check(name, "a finite number or NULL",
          [&] { return row.type(at) == SQLITE_NULL || finite_number(); });
  }
  void operator()(const char* name, double) {
    check(name, "a finite number", [&] { return finite_number(); });
  }
  void operator()(const char* name, const std::string&) {
    check(name, "a text", [&] { return row.type(at) == SQLITE_TEXT; });
  }

  bool finite_number() const { return row.number(at) && std::isfinite(row.s.real(at)); }
  template <class Valid>
  void check(const char* name, const char* expected, Valid valid) {
    if (problem.empty()) {
      if (!has_metrics && row.type(at) != SQLITE_NULL)
        problem = std::string("column ") + name +
                  ": expected NULL in a failed run (has_metrics 0), got " + shown(row, at);
      else if (has_metrics && !valid())
        problem =
            std::string("column ") + name + ": expected " + expected + ", got " + shown(row, at);
    }
    ++at;
  }
};

// Every row against the campaign of the meta, in run order.
class RowChecker {
 public:
  RowChecker(sqlite::Database& db, const CampaignInfo& info) : db_(db), info_(info) {}

  // A row of "SELECT kRunColumns, metrics, checks, scenario, summary";
  // `ordinal` counts from 1.
  void check(const Row& row, std::size_t ordinal) {
    where_ = "runs row " + std::to_string(ordinal) + " (run " + shown(row, 0) + ")";
    if (row.type(0) != SQLITE_INTEGER || row.s.integer(0) < 0 ||
        static_cast<std::uint64_t>(row.s.integer(0)) >= info_.runs)
      fail("expected a run index below " + std::to_string(info_.runs));
    const auto run = static_cast<std::uint64_t>(row.s.integer(0));
    const auto reps = static_cast<std::uint64_t>(info_.repetitions);
    const std::string of =
        "(run " + std::to_string(run) + " of " + std::to_string(reps) + " repetitions per point)";
    expect_integer(row, 1, "point", run / reps, of);
    expect_integer(row, 2, "repetition", run % reps, of);
    std::uint64_t seed = 0;
    if (row.type(3) != SQLITE_TEXT || !strict_unsigned(row.s.text(3), seed))
      fail("column seed: expected the run's seed, a decimal unsigned 64-bit integer, got " +
           shown(row, 3));
    sweep_values(row, run / reps);
    if (row.type(5) != SQLITE_TEXT) fail("column error: expected a text, got " + shown(row, 5));
    if (!row.number(6) || !std::isfinite(row.s.real(6)) || row.s.real(6) < 0)
      fail("column wall_time_s: expected a number of seconds >= 0, got " + shown(row, 6));
    if (row.type(7) != SQLITE_INTEGER || (row.s.integer(7) != 0 && row.s.integer(7) != 1))
      fail("column has_metrics: expected 0 or 1, got " + shown(row, 7));
    const bool has_metrics = row.s.integer(7) == 1;
    MetricProblem metrics{row, store::kRunColumnCount, has_metrics, {}};
    RunMetrics().visit(metrics);
    if (!metrics.problem.empty()) fail(metrics.problem);
    checks(row, metrics.at, has_metrics);
    // `campaign show` prints the scenario; a run that finished has both texts.
    json_object_text(row, metrics.at + 1, "scenario", "the run's resolved scenario", has_metrics);
    json_object_text(row, metrics.at + 2, "summary", "the run's summary", has_metrics);
  }

  // A row of "SELECT" the columns above has this many.
  static int columns() {
    return store::kRunColumnCount + static_cast<int>(metric_names().size()) + 3;
  }

 private:
  [[noreturn]] void fail(const std::string& expected) const { refuse(db_, where_, expected); }

  void expect_integer(const Row& row, int at, const char* name, std::uint64_t want,
                      const std::string& why) const {
    if (row.type(at) != SQLITE_INTEGER || row.s.integer(at) < 0 ||
        static_cast<std::uint64_t>(row.s.integer(at)) != want)
      fail(std::string("column ") + name + ": expected " + std::to_string(want) + " " + why +
           ", got " + shown(row, at));
  }

  void json_object_text(const Row& row, int at, const char* name, const char* what,
                        bool required) const {
    const std::string text = row.type(at) == SQLITE_TEXT ? row.s.text(at) : std::string();
    const auto start = text.find_first_not_of(" \t\n\r");
    const bool ok = row.type(at) == SQLITE_TEXT &&
                    (text.empty() ? !required
                                  : start != std::string::npos && text[start] == '{' &&
                                        ordered_json::accept(text));
    if (!ok)
      fail(std::string("column ") + name + ": expected " + what + " as a JSON object" +
           (required ? "" : " or \"\"") + ", got " + shown(row, at));
  }

  // {swept path: value} of the point: the campaign's swept paths, in order, and the same
  // values in every run of the point.
  void sweep_values(const Row& row, std::uint64_t point) {
    const std::string text = row.type(4) == SQLITE_TEXT ? row.s.text(4) : std::string();
    const ordered_json values = ordered_json::parse(text, nullptr, false);
    bool keys = values.is_object() && values.size() == info_.sweep.size();
    std::size_t k = 0;
    for (auto it = values.begin(); keys && it != values.end(); ++it, ++k)
      keys = it.key() == info_.sweep[k];
    if (!keys)
      fail("column sweep_values: expected a JSON object of the swept paths " +
           as_quoted(ordered_json(info_.sweep).dump()) + ", got " + shown(row, 4));
    const auto [first, fresh] = point_values_.emplace(point, text);
    if (!fresh && first->second != text)
      fail("column sweep_values: expected " + as_quoted(first->second) +
           " as in the other runs of point " + std::to_string(point) + ", got " + shown(row, 4));
  }

  void checks(const Row& row, int at, bool has_metrics) const {
    if (!has_metrics || info_.checks.empty()) {
      if (row.type(at) != SQLITE_NULL)
        fail(std::string("column checks: expected NULL ") +
             (has_metrics ? "(the campaign runs no checks)" : "in a failed run") + ", got " +
             shown(row, at));
      return;
    }
    std::vector<std::string> labels;
    if (row.type(at) == SQLITE_TEXT) try {
        for (const auto& o : outcomes_from_json(ordered_json::parse(row.s.text(at))))
          labels.push_back(o.label);
      } catch (const std::exception&) {
        labels.clear();
      }
    if (labels != info_.checks)
      fail("column checks: expected a JSON list of the outcomes of the checks " +
           as_quoted(ordered_json(info_.checks).dump()) + ", got " + shown(row, at));
  }

  sqlite::Database& db_;
  const CampaignInfo& info_;
  std::string where_;
  std::map<std::uint64_t, std::string> point_values_;
};

void rows_fit(sqlite::Database& db, const CampaignInfo& info) {
  const std::string sql = std::string("SELECT ") + store::kRunColumns +
                          store::metric_columns().names +
                          ", checks, scenario, summary FROM runs ORDER BY run";
  sqlite::Statement s(db, sql.c_str());
  RowChecker checker(db, info);
  for (std::size_t ordinal = 1; s.step(); ++ordinal)
    checker.check(Row(s, RowChecker::columns()), ordinal);
}

}  // namespace

StoredCampaign checked_store(sqlite::Database& db) {
  try {
    pages_intact(db);
    table_as_written(db, "meta", store::meta_table_sql());
    StoredCampaign stored = read_meta(db);
    table_as_written(db, "runs", store::runs_table_sql());
    rows_fit(db, stored.info);
    return stored;
  } catch (const core::InputError&) {
    throw;
  } catch (const std::runtime_error& e) {  // SQLite's own refusal: not a database, or damaged
    refuse(db, "",
           std::string("not a readable campaign results database (") + e.what() +
               "); choose another --out directory or remove the file");
  }
}

}  // namespace rescue::experiments
