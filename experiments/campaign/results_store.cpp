#include "experiments/campaign/results_store.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <map>

#include "core/input_error.hpp"
#include "core/output_file.hpp"
#include "experiments/campaign/sqlite_db.hpp"
#include "experiments/campaign/store_check.hpp"
#include "experiments/campaign/store_format.hpp"

namespace rescue::experiments {
namespace {

using nlohmann::ordered_json;

using store::kFormat;
using store::kRunColumnCount;
using store::kRunColumns;
using store::metric_columns;

// Binds a run's metrics from `first` on, in column order.
struct BindMetric {
  sqlite::Statement& s;
  int at;
  void operator()(const char*, const std::vector<int>& ids) {
    s.bind(at++, ordered_json(ids).dump());
  }
  void operator()(const char*, int x) { s.bind(at++, static_cast<std::int64_t>(x)); }
  void operator()(const char*, bool x) { s.bind(at++, static_cast<std::int64_t>(x)); }
  void operator()(const char*, const std::optional<double>& x) {
    if (x)
      s.bind(at++, *x);
    else
      s.bind_null(at++);
  }
  void operator()(const char*, double x) { s.bind(at++, x); }
  void operator()(const char*, const std::string& x) { s.bind(at++, x); }
};

// Reads a run's metrics from column `at` on.
struct ReadMetric {
  const sqlite::Statement& s;
  int at;
  void operator()(const char*, std::vector<int>& ids) {
    ids = ordered_json::parse(s.text(at++)).get<std::vector<int>>();
  }
  void operator()(const char*, int& x) { x = static_cast<int>(s.integer(at++)); }
  void operator()(const char*, bool& x) { x = s.integer(at++) != 0; }
  void operator()(const char*, std::optional<double>& x) {
    if (s.is_null(at))
      x.reset();
    else
      x = s.real(at);
    ++at;
  }
  void operator()(const char*, double& x) { x = s.real(at++); }
  void operator()(const char*, std::string& x) { x = s.text(at++); }
};

// An exclusive flock on DIR/results.lock, released when the process ends (even by kill -9).
class DirectoryLock {
 public:
  explicit DirectoryLock(const std::filesystem::path& dir) {
    const std::string path = (dir / "results.lock").string();
    fd_ = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (fd_ < 0)
      throw core::InputError(
          dir.string(), "--out",
          "cannot write in the directory (" + path + ": " + std::strerror(errno) + ")");
    if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
      ::close(fd_);
      throw core::InputError((dir / "results.sqlite").string(), "",
                             "another `rescue campaign run` is writing this directory");
    }
  }
  ~DirectoryLock() { ::close(fd_); }
  DirectoryLock(const DirectoryLock&) = delete;
  DirectoryLock& operator=(const DirectoryLock&) = delete;

 private:
  int fd_ = -1;
};

void write_meta(sqlite::Database& db, const CampaignInfo& info) {
  sqlite::Statement s(db, "INSERT INTO meta (key, value) VALUES (?, ?)");
  const auto put = [&](const char* key, const std::string& value) {
    s.bind(1, std::string(key)).bind(2, value);
    s.step();
    s.reset();
  };
  put("format", kFormat);
  put("name", info.name);
  put("file", info.file);
  put("sha256", info.sha256);
  put("text", info.text);
  put("runs", std::to_string(info.runs));
  put("points", std::to_string(info.points));
  put("repetitions", std::to_string(info.repetitions));
  put("sweep", ordered_json(info.sweep).dump());
  if (!info.checks.empty()) put("checks", ordered_json(info.checks).dump());
  ordered_json inputs = ordered_json::array();
  for (const auto& f : info.inputs)
    inputs.push_back({{"path", core::utf8_path(f.path)}, {"sha256", f.sha256}});
  put("inputs", inputs.dump());
}

// --resume continues only the same campaign on the same inputs: a changed input
// file is named, then any other difference in the campaign or scenario text.
void refuse_other_campaign(const std::string& store, const CampaignInfo& stored,
                           const CampaignInfo& now, bool stored_has_inputs) {
  if (!stored_has_inputs && !now.inputs.empty())
    throw core::InputError(store, "meta.inputs",
                           "was written by an older rescue-sim that did not record the files "
                           "the scenarios name (" +
                               now.inputs.front().path +
                               ", ...), so --resume cannot tell whether they changed: choose "
                               "another --out directory");
  for (const auto& f : now.inputs) {
    const auto was =
        std::find_if(stored.inputs.begin(), stored.inputs.end(),
                     [&](const InputFile& s) { return s.path == core::utf8_path(f.path); });
    if (was == stored.inputs.end())
      throw core::InputError(f.path, "",
                             "is named by the campaign now but was not when " + store +
                                 " was started; --resume continues only the same campaign: "
                                 "choose another --out directory");
    if (was->sha256 != f.sha256)
      throw core::InputError(f.path, "",
                             "changed since the campaign in " + store + " started (sha256 " +
                                 was->sha256.substr(0, 12) + "... then, " + f.sha256.substr(0, 12) +
                                 "... now); --resume would mix results of both versions: "
                                 "restore the file or choose another --out directory");
  }
  if (stored.sha256 != now.sha256 || stored.inputs.size() != now.inputs.size())
    throw core::InputError(store, "",
                           "holds a different campaign (\"" + stored.name + "\" from " +
                               stored.file +
                               "; the campaign or its scenario changed); --resume continues "
                               "only the same campaign: choose another --out directory");
  // The same campaign text, so the same counts: unless the meta was damaged.
  const auto same = [&](const char* key, const std::string& was, const std::string& is) {
    if (was != is)
      throw core::InputError(store, std::string("meta.") + key,
                             "expected " + is + " (the campaign's), got " + was +
                                 ": the store is damaged; rerun the campaign into another --out "
                                 "directory");
  };
  same("runs", std::to_string(stored.runs), std::to_string(now.runs));
  same("points", std::to_string(stored.points), std::to_string(now.points));
  same("repetitions", std::to_string(stored.repetitions), std::to_string(now.repetitions));
  same("sweep", ordered_json(stored.sweep).dump(), ordered_json(now.sweep).dump());
  same("checks", ordered_json(stored.checks).dump(), ordered_json(now.checks).dump());
}

// A row of "SELECT kRunColumns, metrics, checks".
RunRecord read_record(const sqlite::Statement& s) {
  RunRecord r;
  r.run = static_cast<std::size_t>(s.integer(0));
  r.point = static_cast<std::size_t>(s.integer(1));
  r.repetition = static_cast<int>(s.integer(2));
  r.seed = std::stoull(s.text(3));
  r.values = ordered_json::parse(s.text(4));
  r.error = s.text(5);
  r.wall_time_s = s.real(6);
  if (s.integer(7) != 0) {
    RunMetrics m;
    ReadMetric read{s, kRunColumnCount};
    m.visit(read);
    if (!s.is_null(read.at)) m.checks = outcomes_from_json(ordered_json::parse(s.text(read.at)));
    r.metrics = std::move(m);
  }
  return r;
}

// Whether DIR/results.sqlite is there; anything there but a non-empty file is refused.
bool store_exists(const std::string& path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::file_status status = fs::status(path, ec);
  if (status.type() == fs::file_type::not_found) return false;
  if (ec) throw core::InputError(path, "", "cannot inspect it: " + ec.message());
  const char* what = fs::is_directory(status)       ? "is a directory"
                     : !fs::is_regular_file(status) ? "is not a regular file"
                     : fs::file_size(path, ec) == 0 ? "is an empty file"
                                                    : nullptr;
  if (what)
    throw core::InputError(path, "",
                           std::string(what) +
                               ", not a campaign results database (rescue-sim creates its store "
                               "whole); remove it or choose another --out directory");
  return true;
}

// With `sole`, no one else has the store open (we hold its lock) and, without a -wal
// file, everything is in the file: it is then opened immutable, so that checking it
// creates nothing beside it.
std::unique_ptr<sqlite::Database> open_read_only(const std::string& path, bool sole = false) {
  using Mode = sqlite::Database::Mode;
  std::error_code ec;
  const bool whole = sole && !std::filesystem::exists(path + "-wal", ec) && !ec;
  try {
    return std::make_unique<sqlite::Database>(path, whole ? Mode::immutable : Mode::read_only);
  } catch (const std::runtime_error& e) {
    throw core::InputError(
        path, "", std::string("cannot open the campaign results database (") + e.what() + ")");
  }
}

// A new store appears whole: written as results.sqlite.new, then renamed, so that a
// campaign killed as it starts leaves no empty or half-made results.sqlite.
void create_store(const std::string& path, const CampaignInfo& info) {
  const std::string fresh = path + ".new";
  std::error_code ec;
  for (const char* suffix : {"", "-wal", "-shm", "-journal"})
    std::filesystem::remove(fresh + suffix, ec);  // left by a campaign killed here
  {
    sqlite::Database db(fresh, false);
    db.exec("PRAGMA journal_mode = WAL");
    db.exec("BEGIN IMMEDIATE");
    db.exec((store::meta_table_sql() + ";\n" + store::runs_table_sql() + ";").c_str());
    write_meta(db, info);
    db.exec("COMMIT");
  }  // closed: checkpointed, its -wal and -shm removed
  std::filesystem::rename(fresh, path);
}

}  // namespace

struct ResultsStore::Impl {
  std::unique_ptr<DirectoryLock> lock;  // writers only; taken before the database is opened
  std::unique_ptr<sqlite::Database> db;
  CampaignInfo info;
};

CampaignInfo describe_campaign(const Campaign& c) {
  return {c.name,
          c.file,
          c.sha256,
          c.text,
          c.runs(),
          c.points(),
          c.repetitions,
          c.sweep_paths(),
          c.checks ? check_labels(c.checks->dynamics) : std::vector<std::string>{},
          c.inputs,
          c.sweep_sizes(),
          c.paired_axes()};
}

ResultsStore::ResultsStore(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
ResultsStore::ResultsStore(ResultsStore&&) noexcept = default;
ResultsStore& ResultsStore::operator=(ResultsStore&&) noexcept = default;
ResultsStore::~ResultsStore() = default;

ResultsStore ResultsStore::open_for_writing(const std::filesystem::path& dir,
                                            const CampaignInfo& info, bool resume) {
  auto impl = std::make_unique<Impl>();
  impl->lock = std::make_unique<DirectoryLock>(dir);
  const std::string path = (dir / "results.sqlite").string();
  if (store_exists(path)) {
    StoredCampaign stored = checked_store(*open_read_only(path, true));  // before any write
    if (!resume)
      throw core::InputError(path, "",
                             "holds the results of an earlier campaign run; pass --resume to "
                             "continue it, or choose another --out directory");
    refuse_other_campaign(path, stored.info, info, stored.has_inputs);
    impl->info = std::move(stored.info);
    impl->info.sweep_sizes = info.sweep_sizes;  // the same campaign text: the same sweep
    impl->info.paired = info.paired;
  } else {
    create_store(path, info);
    impl->info = info;
  }
  // A store whose every row checks out may still refuse writes (a header that declares a
  // newer write format makes SQLite open it read-only): refused here, before any run.
  try {
    impl->db = std::make_unique<sqlite::Database>(path, false);
    impl->db->exec("PRAGMA journal_mode = WAL; PRAGMA synchronous = NORMAL;");
    // Opening and the pragmas succeed on such a header; the first write is what fails.
    impl->db->exec(
        "SAVEPOINT write_probe; CREATE TABLE write_probe(x); ROLLBACK TO write_probe; "
        "RELEASE write_probe;");
  } catch (const std::runtime_error& e) {
    throw core::InputError(path, "", std::string("cannot be opened for writing: ") + e.what());
  }
  return ResultsStore(std::move(impl));
}

ResultsStore ResultsStore::open_for_reading(const std::filesystem::path& dir) {
  const std::string path = (dir / "results.sqlite").string();
  if (!store_exists(path))
    throw core::InputError(path, "", "no campaign results here (run `rescue campaign run` first)");
  auto impl = std::make_unique<Impl>();
  impl->db = open_read_only(path);
  impl->info = checked_store(*impl->db).info;
  return ResultsStore(std::move(impl));
}

const CampaignInfo& ResultsStore::info() const {
  return impl_->info;
}

const std::string& ResultsStore::path() const {
  return impl_->db->path();
}

void ResultsStore::insert(const std::vector<RunRecord>& records) {
  auto& db = *impl_->db;
  db.exec("BEGIN IMMEDIATE");
  try {
    const int metrics = static_cast<int>(metric_names().size());
    std::string marks;
    for (int k = 0; k < kRunColumnCount + metrics + 3; ++k) marks += k ? ",?" : "?";
    const std::string sql = std::string("INSERT INTO runs (") + kRunColumns +
                            metric_columns().names + ", checks, scenario, summary) VALUES (" +
                            marks + ")";
    sqlite::Statement s(db, sql.c_str());
    for (const auto& r : records) {
      s.bind(1, static_cast<std::int64_t>(r.run))
          .bind(2, static_cast<std::int64_t>(r.point))
          .bind(3, static_cast<std::int64_t>(r.repetition))
          .bind(4, std::to_string(r.seed))
          .bind(5, r.values.dump())
          .bind(6, r.error)
          .bind(7, r.wall_time_s)
          .bind(8, static_cast<std::int64_t>(r.metrics.has_value()));
      int at = kRunColumnCount + 1;
      if (r.metrics) {
        BindMetric bind{s, at};
        r.metrics->visit(bind);
        at = bind.at;
        if (r.metrics->checks)
          s.bind(at, outcomes_to_json(*r.metrics->checks).dump());
        else
          s.bind_null(at);
        ++at;
      } else {
        for (int k = 0; k <= metrics; ++k) s.bind_null(at++);
      }
      s.bind(at, r.scenario).bind(at + 1, r.summary);
      s.step();
      s.reset();
    }
  } catch (...) {
    sqlite3_exec(db.handle(), "ROLLBACK", nullptr, nullptr, nullptr);
    throw;
  }
  db.exec("COMMIT");
}

std::vector<std::size_t> ResultsStore::missing_runs() const {
  std::vector<char> done(impl_->info.runs, 0);
  sqlite::Statement s(*impl_->db, "SELECT run FROM runs");
  while (s.step()) {
    const auto run = static_cast<std::size_t>(s.integer(0));
    if (run < done.size()) done[run] = 1;
  }
  std::vector<std::size_t> missing;
  for (std::size_t k = 0; k < done.size(); ++k)
    if (!done[k]) missing.push_back(k);
  return missing;
}

std::size_t ResultsStore::stored_runs() const {
  sqlite::Statement s(*impl_->db, "SELECT COUNT(*) FROM runs");
  s.step();
  return static_cast<std::size_t>(s.integer(0));
}

std::size_t ResultsStore::failed_runs() const {
  sqlite::Statement s(*impl_->db, "SELECT COUNT(*) FROM runs WHERE has_metrics = 0");
  s.step();
  return static_cast<std::size_t>(s.integer(0));
}

std::vector<RunRecord> ResultsStore::records() const {
  const std::string sql = std::string("SELECT ") + kRunColumns + metric_columns().names +
                          ", checks FROM runs ORDER BY run";
  sqlite::Statement s(*impl_->db, sql.c_str());
  std::vector<RunRecord> out;
  try {
    while (s.step()) out.push_back(read_record(s));
  } catch (const std::exception& e) {  // a row some other program wrote or damaged
    throw core::InputError(impl_->db->path(), "runs, row " + std::to_string(out.size() + 1),
                           std::string("damaged run record: ") + e.what());
  }
  return out;
}

namespace {
std::optional<std::string> column_of_run(sqlite::Database& db, const char* sql, std::size_t run) {
  sqlite::Statement s(db, sql);
  s.bind(1, static_cast<std::int64_t>(run));
  if (!s.step()) return std::nullopt;
  return s.text(0);
}
}  // namespace

std::optional<std::string> ResultsStore::scenario(std::size_t run) const {
  return column_of_run(*impl_->db, "SELECT scenario FROM runs WHERE run = ?", run);
}

std::optional<std::string> ResultsStore::summary(std::size_t run) const {
  return column_of_run(*impl_->db, "SELECT summary FROM runs WHERE run = ?", run);
}

}  // namespace rescue::experiments
