#pragma once
// `rescue campaign run`: every run of a campaign on a thread pool, on one process or
// across MPI ranks, each finished run committed to DIR/results.sqlite as it finishes,
// then DIR/results.csv and DIR/summary.json. Killed and rerun with resume, it runs only
// the missing runs.
#include <cstddef>
#include <filesystem>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/input_error.hpp"
#include "experiments/campaign/campaign.hpp"
#include "experiments/campaign/record.hpp"
#include "experiments/run/assembly.hpp"

namespace rescue::experiments {

struct CampaignRunOptions {
  std::string campaign_file;
  std::filesystem::path out_dir;
  int jobs = 0;          // threads per process; 0: this node's cores shared among its ranks
  bool resume = false;   // continue the campaign stored in out_dir
  bool traces = false;   // write out_dir/traces/run-K.jsonl
  bool progress = true;  // on stderr, from rank 0
  // Polled on rank 0's calling thread every few milliseconds while runs are going,
  // once before the first: runs done so far (this session and earlier ones), how many
  // of this session's failed, and the total. It may throw to stop the campaign: no
  // further run starts, the running ones finish and are stored, and results.csv and
  // summary.json are not written (resume continues).
  std::function<void(std::size_t done, std::size_t failed, std::size_t total)> on_progress;
  // Called on rank 0 with the campaign's warnings (validate_campaign) once it is validated,
  // before the output directory is touched; it may throw (an InputError: nothing is
  // written, no run starts).
  std::function<void(const std::vector<core::InputWarning>&)> on_warnings;
  // Participants in place of each run's defence (the Python package's rescue.Protocol and
  // rescue.Detector): the runs then go one at a time (jobs must be 1, one process), since
  // every run calls the same objects.
  ExternalDefences external;
};

struct CampaignRunReport {
  bool wrote_outputs = false;  // this process is rank 0, which alone writes out_dir
  std::size_t runs = 0;        // in the campaign
  std::size_t skipped = 0;     // already stored (--resume)
  std::size_t ran = 0, failed = 0;
  int ranks = 1, jobs = 1;
  double wall_time_s = 0;
};

// A failure that another rank reports; this rank exits with `status`, silently.
class PeerFailure : public std::runtime_error {
 public:
  explicit PeerFailure(int status) : std::runtime_error("failed on another rank"), status(status) {}
  int status;
};

// Throws core::InputError for a bad campaign or output directory before any run (on the
// lowest rank that found it; the others throw PeerFailure).
CampaignRunReport run_campaign(const CampaignRunOptions& options);

// One run, end to end: resolve, validate, simulate, measure (and the theorem checks when
// the campaign asks for them). A failure becomes the record's error; only a
// core::StopRequest (a user's callback raised) is thrown, and stops the campaign.
RunRecord execute_run(const Campaign& campaign, std::size_t run, bool trace,
                      const ExternalDefences& external = {});

}  // namespace rescue::experiments
