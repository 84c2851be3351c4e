#pragma once
// A campaign's results, never lost: DIR/results.sqlite (SQLite, WAL journal), one row per
// finished run, committed as it finishes by a single writer. It also holds the campaign's
// text and identity hash, so --resume refuses a different campaign. A lock file
// (DIR/results.lock, flock) keeps a second writer out. An existing store is checked whole
// (store_check.hpp) before it is read or written; a new one appears whole (written aside,
// then renamed).
#include <cstddef>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "experiments/campaign/campaign.hpp"
#include "experiments/campaign/record.hpp"

namespace rescue::experiments {

// What the store records about its campaign.
struct CampaignInfo {
  std::string name, file, sha256, text;
  std::size_t runs = 0, points = 0;
  int repetitions = 0;
  std::vector<std::string> sweep;  // swept paths, in the file's order
  // Labels of the theorem checks every run records, in report order; empty when the
  // campaign runs none (meta key "checks", absent from stores of such campaigns).
  std::vector<std::string> checks;
  // The files its scenarios name, with their sha256 (meta key "inputs"): --resume
  // refuses a store whose inputs changed, naming the file.
  std::vector<InputFile> inputs;
  // From the campaign file (so not kept in the meta, whose text holds them): the sweep's
  // value counts, and the axes "common_random_numbers" pairs.
  std::vector<std::size_t> sweep_sizes;
  std::vector<bool> paired;
};

CampaignInfo describe_campaign(const Campaign& campaign);

class ResultsStore {
 public:
  // For `campaign run`: creates DIR/results.sqlite; with `resume`, reopens it instead and
  // refuses one of a different campaign. Throws core::InputError (exists without resume,
  // damaged, different campaign, locked by another writer) or std::runtime_error (SQLite
  // failure).
  static ResultsStore open_for_writing(const std::filesystem::path& dir, const CampaignInfo& info,
                                       bool resume);
  // For show, status and reports: an existing store, checked, read only. Throws
  // core::InputError.
  static ResultsStore open_for_reading(const std::filesystem::path& dir);

  ResultsStore(ResultsStore&&) noexcept;
  ResultsStore& operator=(ResultsStore&&) noexcept;
  ~ResultsStore();

  const CampaignInfo& info() const;
  const std::string& path() const;

  void insert(const std::vector<RunRecord>& records);  // one transaction
  std::vector<std::size_t> missing_runs() const;       // ascending
  std::size_t stored_runs() const;
  std::size_t failed_runs() const;
  // Every stored run in run order, without the scenario and summary texts.
  std::vector<RunRecord> records() const;
  std::optional<std::string> scenario(std::size_t run) const;
  std::optional<std::string> summary(std::size_t run) const;

 private:
  struct Impl;
  explicit ResultsStore(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace rescue::experiments
