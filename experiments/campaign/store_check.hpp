#pragma once
// Whether a results store (DIR/results.sqlite) can be trusted, decided before anything
// uses it -- `campaign show`, `status`, the reports, or `run --resume`, which writes to
// it: SQLite's integrity_check over every page, the two tables rescue-sim creates, every
// meta key, and every runs row against the campaign the meta describes (run and point
// ranges, seeds, typed metric and check columns). A store that fails is a
// core::InputError naming the store and the first bad key or row. The check only reads:
// give it a read-only connection.
#include "experiments/campaign/results_store.hpp"
#include "experiments/campaign/sqlite_db.hpp"

namespace rescue::experiments {

struct StoredCampaign {
  CampaignInfo info;
  bool has_inputs = false;  // meta key "inputs" (absent from stores of rescue-sim before it)
};

StoredCampaign checked_store(sqlite::Database& db);

}  // namespace rescue::experiments
