// The results store's check (experiments/campaign/store_check.hpp): a valid store that a
// small campaign wrote (at start-up, with the CLI's own runner), damaged as the input says
// -- SQL changes to run rows and meta values, then bytes written over the file -- and
// opened as `campaign show`/`status`/the reports open it, then as `run --resume` does.
// Whatever the damage: no crash, no hang, no exception but a one-line core::InputError
// naming a file; a refused store's bytes unchanged; a store accepted for reading usable
// to the end (every record, results.csv, summary.json, every shown scenario); and no store
// accepted for --resume that reading refuses.
//
// Input: a count of SQL changes (0..7), each an operation byte, a choice byte and a value
// (fuzz/store.dict); then, while bytes remain, overwrites: an offset, a length and bytes.
#include <fuzzer/FuzzedDataProvider.h>
#include <sqlite3.h>

#include <unistd.h>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "experiments/campaign/campaign.hpp"
#include "experiments/campaign/record.hpp"
#include "experiments/campaign/report.hpp"
#include "experiments/campaign/resolve.hpp"
#include "experiments/campaign/results_store.hpp"
#include "experiments/campaign/runner.hpp"
#include "fuzz/fuzz_support.hpp"

namespace {

namespace fs = std::filesystem;
using namespace rescue;
using namespace rescue::experiments;

std::string bytes_of(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

void write_bytes(const fs::path& p, const std::string& bytes) {
  std::ofstream(p, std::ios::binary | std::ios::trunc) << bytes;
}

// The store of docs/examples/first_campaign.json at 2 repetitions (6 runs), written once.
struct Pristine {
  fs::path dir;
  std::string image;  // results.sqlite's bytes
  CampaignInfo campaign;

  Pristine() {
    dir = fs::temp_directory_path() / ("rescue_store_fuzz_" + std::to_string(::getpid()));
    fs::remove_all(dir);
    fs::create_directories(dir / "built");
    nlohmann::json c =
        nlohmann::json::parse(bytes_of(RESCUE_SOURCE_DIR "/docs/examples/first_campaign.json"));
    c["scenario"] = RESCUE_SOURCE_DIR "/docs/examples/first.json";
    c["repetitions"] = 2;
    write_bytes(dir / "campaign.json", c.dump());
    CampaignRunOptions options;
    options.campaign_file = (dir / "campaign.json").string();
    options.out_dir = dir / "built";
    options.jobs = 1;
    options.progress = false;
    run_campaign(options);
    image = bytes_of(dir / "built" / "results.sqlite");  // closed: checkpointed, one file
    Campaign loaded = load_campaign(options.campaign_file);
    validate_campaign(loaded);
    campaign = describe_campaign(loaded);
    fs::create_directories(dir / "store");
  }
};

// The runs table's columns (experiments/campaign/store_format.hpp).
const std::vector<std::string>& run_columns() {
  static const std::vector<std::string> columns = [] {
    std::vector<std::string> c = {"run",          "point", "repetition",  "seed",
                                  "sweep_values", "error", "wall_time_s", "has_metrics"};
    for (const auto& m : metric_names()) c.push_back(m);
    c.insert(c.end(), {"checks", "scenario", "summary"});
    return c;
  }();
  return columns;
}
const std::vector<const char*> kMetaKeys = {"format", "name",   "file",   "sha256",
                                            "text",   "runs",   "points", "repetitions",
                                            "sweep",  "checks", "inputs", "colour"};

// Binds a value the input chooses: NULL, an integer, a real, a text or a blob.
void bind_value(FuzzedDataProvider& in, sqlite3_stmt* s, int at) {
  switch (in.ConsumeIntegralInRange<int>(0, 4)) {
    case 0:
      sqlite3_bind_null(s, at);
      break;
    case 1:
      sqlite3_bind_int64(s, at, in.ConsumeIntegral<std::int64_t>());
      break;
    case 2:
      sqlite3_bind_double(s, at, in.ConsumeFloatingPoint<double>());
      break;
    default: {
      const std::string v = in.ConsumeRandomLengthString(64);
      if (in.ConsumeBool())
        sqlite3_bind_text(s, at, v.data(), static_cast<int>(v.size()), SQLITE_TRANSIENT);
      else
        sqlite3_bind_blob(s, at, v.data(), static_cast<int>(v.size()), SQLITE_TRANSIENT);
    }
  }
}

// One SQL change; one the database refuses (a duplicate run, a NULL where NOT NULL) is
// simply not made.
void sql_change(FuzzedDataProvider& in, sqlite3* db) {
  const int op = in.ConsumeIntegralInRange<int>(0, 4);
  std::string sql;
  const std::string& column =
      run_columns()[in.ConsumeIntegralInRange<std::size_t>(0, run_columns().size() - 1)];
  const std::string key =
      kMetaKeys[in.ConsumeIntegralInRange<std::size_t>(0, kMetaKeys.size() - 1)];
  switch (op) {
    case 0:
      sql = "UPDATE runs SET " + column + " = ?1 WHERE run = ?2";
      break;
    case 1:
      sql = "UPDATE meta SET value = ?1 WHERE key = '" + key + "'";
      break;
    case 2:
      sql = "INSERT OR REPLACE INTO meta (key, value) VALUES ('" + key + "', ?1)";
      break;
    case 3:
      sql = "DELETE FROM runs WHERE run = ?2";
      break;
    default:
      sql = "DELETE FROM meta WHERE key = '" + key + "'";
      break;
  }
  sqlite3_stmt* s = nullptr;
  if (sqlite3_prepare_v2(db, sql.c_str(), -1, &s, nullptr) != SQLITE_OK) fuzz::bug("sql", sql);
  if (sqlite3_bind_parameter_count(s) >= 1 && op != 3) bind_value(in, s, 1);
  if (sqlite3_bind_parameter_count(s) >= 2)
    sqlite3_bind_int64(s, 2, in.ConsumeIntegralInRange<int>(0, 6));
  sqlite3_step(s);
  sqlite3_finalize(s);
}

// The pristine store with the input's SQL changes, edited in memory (SQLite's memdb; the
// WAL flag of the header is lifted for it, as memdb has no WAL, and put back after).
std::string with_sql_changes(FuzzedDataProvider& in, const std::string& image) {
  const int changes = in.ConsumeIntegralInRange<int>(0, 7);
  if (changes == 0) return image;
  sqlite3* db = nullptr;
  sqlite3_open(":memory:", &db);
  auto* buffer = static_cast<unsigned char*>(sqlite3_malloc64(image.size()));
  std::copy(image.begin(), image.end(), buffer);
  buffer[18] = buffer[19] = 1;  // legacy journal, for memdb
  if (sqlite3_deserialize(db, "main", buffer, static_cast<sqlite3_int64>(image.size()),
                          static_cast<sqlite3_int64>(image.size()),
                          SQLITE_DESERIALIZE_FREEONCLOSE | SQLITE_DESERIALIZE_RESIZEABLE) !=
      SQLITE_OK)
    fuzz::bug("sqlite3_deserialize", sqlite3_errmsg(db));
  for (int k = 0; k < changes; ++k) sql_change(in, db);
  sqlite3_int64 size = 0;
  unsigned char* out = sqlite3_serialize(db, "main", &size, 0);
  std::string edited(reinterpret_cast<const char*>(out), static_cast<std::size_t>(size));
  sqlite3_free(out);
  sqlite3_close(db);
  edited[18] = edited[19] = 2;  // WAL, as rescue-sim writes it
  return edited;
}

void one_line_naming_a_file(const core::InputError& e) {
  const std::string what = e.what();
  if (what.find('\n') != std::string::npos) fuzz::bug("InputError message spans lines", what);
  if (e.file().empty()) fuzz::bug("InputError names no file", what);
}

// Everything show, status and the reports do with a store they opened.
void use_to_the_end(const ResultsStore& store) {
  const CampaignInfo& info = store.info();
  const auto records = store.records();
  if (records.size() > info.runs || store.stored_runs() != records.size())
    fuzz::bug("accepted store", "more records than runs");
  for (const auto& r : records) {
    if (r.run >= info.runs || r.point != r.run / static_cast<std::size_t>(info.repetitions))
      fuzz::bug("accepted store", "a record outside the campaign");
    if (const auto text = store.scenario(r.run); text && !text->empty())
      (void)nlohmann::ordered_json::parse(*text).dump(1);  // as `campaign show` prints it
  }
  (void)store.missing_runs();
  (void)store.failed_runs();
  (void)results_csv(info, records);
  (void)campaign_summary(info, records).dump(2);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const Pristine pristine;
  FuzzedDataProvider in(data, size);
  std::string image = with_sql_changes(in, pristine.image);
  for (int k = 0; k < 16 && in.remaining_bytes() > 0; ++k) {
    const auto at = in.ConsumeIntegralInRange<std::size_t>(0, image.size() - 1);
    const auto length = in.ConsumeIntegralInRange<std::size_t>(1, 4096);
    const std::string bytes = in.ConsumeBytesAsString(std::min(length, image.size() - at));
    image.replace(at, bytes.size(), bytes);
  }
  const fs::path dir = pristine.dir / "store", file = dir / "results.sqlite";
  for (const char* suffix : {"-wal", "-shm"}) fs::remove(file.string() + suffix);
  write_bytes(file, image);

  bool readable = false, resumable = false;
  try {
    const auto store = ResultsStore::open_for_reading(dir);
    readable = true;
    use_to_the_end(store);
  } catch (const core::InputError& e) {
    if (readable) fuzz::bug("an accepted store failed in use", e.what());
    one_line_naming_a_file(e);
  } catch (const std::exception& e) {
    fuzz::bug(
        readable ? "an accepted store failed in use" : "exception other than core::InputError",
        e.what());
  }
  if (bytes_of(file) != image) fuzz::bug("reading the store", "changed its bytes");
  try {
    const auto store = ResultsStore::open_for_writing(dir, pristine.campaign, true);
    resumable = true;
  } catch (const core::InputError& e) {
    one_line_naming_a_file(e);
    if (bytes_of(file) != image) fuzz::bug("--resume refused the store", "and changed its bytes");
  } catch (const std::exception& e) {
    fuzz::bug("exception other than core::InputError", e.what());
  }
  if (resumable && !readable) fuzz::bug("--resume accepted a store", "that reading refuses");
  return 0;
}
