#pragma once
// The campaign's tables, written from the results store: DIR/results.csv (one row per
// run, in run order) and DIR/summary.json (per sweep point: runs, failures, and every
// metric's mean with a 95% interval: Wilson score for rates, Student t for means).
// Neither holds anything that depends on threads or ranks except results.csv's last
// column, wall_time_s.
#include <nlohmann/json.hpp>

#include "core/output_file.hpp"

#include <filesystem>
#include <string>
#include <vector>

#include "experiments/campaign/results_store.hpp"

namespace rescue::experiments {

std::string results_csv(const CampaignInfo& info, const std::vector<RunRecord>& records);
nlohmann::ordered_json campaign_summary(const CampaignInfo& info,
                                        const std::vector<RunRecord>& records);

// DIR/results.csv and DIR/summary.json, opened (so checked) before the first run and
// written from the store at the end.
struct CampaignOutputs {
  explicit CampaignOutputs(const std::filesystem::path& dir);
  core::OutputFile results, summary;
};
void write_campaign_outputs(CampaignOutputs& outputs, const ResultsStore& store);

}  // namespace rescue::experiments
