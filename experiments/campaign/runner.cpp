#include "experiments/campaign/runner.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <optional>
#include <sstream>
#include <thread>

#include "core/input_error.hpp"
#include "core/output_file.hpp"
#include "core/parallel.hpp"
#include "core/stop.hpp"
#include "experiments/campaign/checks.hpp"
#include "experiments/campaign/cluster.hpp"
#include "experiments/campaign/progress.hpp"
#include "experiments/campaign/report.hpp"
#include "experiments/campaign/resolve.hpp"
#include "experiments/campaign/results_store.hpp"
#include "experiments/campaign/run_pool.hpp"
#include "experiments/run/run.hpp"

namespace rescue::experiments {
namespace {

using Clock = std::chrono::steady_clock;
constexpr auto kCollectWait = std::chrono::milliseconds(5);
constexpr auto kForwardInterval = std::chrono::milliseconds(250);
constexpr auto kIdle = std::chrono::milliseconds(2);

// After a collective check: the lowest failing rank rethrows its error, the others
// throw PeerFailure, so exactly one line is printed.
void agree(Cluster& cluster, const std::exception_ptr& error) {
  const int first = cluster.first_failure(error != nullptr);
  if (first == cluster.size()) return;
  if (first == cluster.rank()) std::rethrow_exception(error);
  throw PeerFailure(2);
}

std::string encode(const std::vector<std::size_t>& runs) {
  std::string bytes(runs.size() * sizeof(std::size_t), '\0');
  std::copy_n(reinterpret_cast<const char*>(runs.data()), bytes.size(), bytes.data());
  return bytes;
}

std::vector<std::size_t> decode(const std::string& bytes) {
  std::vector<std::size_t> runs(bytes.size() / sizeof(std::size_t));
  std::copy_n(bytes.data(), bytes.size(), reinterpret_cast<char*>(runs.data()));
  return runs;
}

// Static interleaving of the missing runs over the ranks.
std::vector<std::size_t> share_of(const std::vector<std::size_t>& runs, const Cluster& cluster) {
  std::vector<std::size_t> mine;
  for (std::size_t k = cluster.rank(); k < runs.size(); k += cluster.size())
    mine.push_back(runs[k]);
  return mine;
}

// Every rank read the input files itself: they must have read the same bytes as rank 0,
// whose hashes the store keeps.
std::exception_ptr same_inputs_as_rank_0(Cluster& cluster, const Campaign& c) {
  std::string hashes;
  for (const auto& f : c.inputs) hashes += f.path + '\n' + f.sha256 + '\n';
  std::string root = hashes;
  cluster.broadcast(root);
  if (root == hashes) return nullptr;
  for (const auto& f : c.inputs)
    if (root.find(f.path + '\n' + f.sha256 + '\n') == std::string::npos)
      return std::make_exception_ptr(core::InputError(
          f.path, "",
          "changed while the campaign started: rank " + std::to_string(cluster.rank()) +
              " read other bytes than rank 0 (sha256 " + f.sha256.substr(0, 12) +
              "...); leave the campaign's files alone while it runs"));
  return std::make_exception_ptr(
      core::InputError(c.file, "",
                       "rank " + std::to_string(cluster.rank()) +
                           " found other input files than rank 0; leave the campaign's files alone "
                           "while it runs"));
}

int default_jobs(const Cluster& cluster) {
  const int cores = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  return std::max(1, cores / cluster.ranks_on_this_node());
}

// Rank 0: stores every record (its own and the other ranks') as it arrives.
class Collector {
 public:
  Collector(ResultsStore& store, const std::filesystem::path& out, Progress& progress,
            CampaignRunReport& report, const CampaignRunOptions& options)
      : store_(store), out_(out), progress_(progress), report_(report), options_(options) {
    tell();
  }

  void store(std::vector<RunRecord>& batch) {
    if (batch.empty()) {
      tell();  // a poll even when nothing finished: on_progress may be asked to stop
      return;
    }
    std::size_t failed = 0;
    for (const auto& r : batch) {
      if (!r.trace.empty())
        core::write_output_file(
            (out_ / "traces" / ("run-" + std::to_string(r.run) + ".jsonl")).string(), "--traces",
            r.trace);
      failed += !r.metrics;
    }
    store_.insert(batch);
    report_.ran += batch.size();
    report_.failed += failed;
    progress_.advance(batch.size(), failed);
    batch.clear();
    tell();
  }

 private:
  void tell() const {
    if (options_.on_progress)
      options_.on_progress(report_.skipped + report_.ran, report_.failed, report_.runs);
  }

  ResultsStore& store_;
  const std::filesystem::path& out_;
  Progress& progress_;
  CampaignRunReport& report_;
  const CampaignRunOptions& options_;
};

void collect_at_root(RunPool& pool, Cluster& cluster, Collector& collector) {
  int peers_running = cluster.size() - 1;
  bool local_running = true;
  std::vector<RunRecord> batch;
  std::string lines;
  while (local_running || peers_running > 0) {
    if (local_running) local_running = pool.collect(batch, kCollectWait);
    bool heard = false;
    for (Cluster::Message m;
         peers_running > 0 && (m = cluster.poll(lines)) != Cluster::Message::none;) {
      heard = true;
      if (m == Cluster::Message::done) --peers_running;
      std::istringstream in(lines);
      for (std::string line; std::getline(in, line);) batch.push_back(deserialize(line));
    }
    if (!local_running && !heard && batch.empty()) std::this_thread::sleep_for(kIdle);
    collector.store(batch);
  }
}

// Ranks > 0 send their records in batches (one per kForwardInterval), so that few
// messages cross the network whatever the run time.
void forward_to_root(RunPool& pool, Cluster& cluster) {
  std::vector<RunRecord> batch;
  std::string lines;
  auto last_send = Clock::now();
  for (bool running = true; running;) {
    running = pool.collect(batch, kCollectWait);
    for (const auto& r : batch) lines += serialize(r) + '\n';
    batch.clear();
    if (!lines.empty() && (!running || Clock::now() - last_send >= kForwardInterval)) {
      cluster.send_records(std::move(lines));
      lines.clear();
      last_send = Clock::now();
    }
    cluster.progress();
  }
  cluster.send_done();
}

}  // namespace

RunRecord execute_run(const Campaign& c, std::size_t run, bool trace,
                      const ExternalDefences& external) {
  const auto start = Clock::now();
  RunRecord record;
  record.run = run;
  record.point = run / static_cast<std::size_t>(c.repetitions);
  record.repetition = static_cast<int>(run % static_cast<std::size_t>(c.repetitions));
  record.seed = run_seed(c, record.point, record.repetition);
  try {
    record.values = c.point_values(record.point);
    const ResolvedRun resolved = resolve_run(c, run);
    record.scenario = resolved.scenario.dump();
    // One resolution for the run and its checks (the attack-free links once).
    const ResolvedScenario ready =
        resolve(std::make_shared<const Scenario>(parse_resolved(c, resolved)),
                {.attack_free_links = c.checks && c.checks->dynamics});
    const Scenario& scenario = ready.source();
    std::ostringstream trace_text;
    RunOptions options;
    if (trace) options.trace = &trace_text;
    options.external = external;
    const RunSummary summary = experiments::run(ready, options);
    RunMetrics metrics = run_metrics(summary, scenario);
    if (c.checks) metrics.checks = campaign_checks(ready, *c.checks);
    if (scenario.initial_set) {  // one thread: the campaign's runs share the cores
      reach::ReachOptions set;
      set.set = *scenario.initial_set;
      add_reach_metrics(metrics, reach::reach(ready, set), scenario);
    }
    record.metrics = std::move(metrics);
    record.summary = summary_json(summary).dump();
    record.trace = trace_text.str();
  } catch (const core::StopRequest&) {
    throw;
  } catch (const std::exception& e) {
    record.metrics.reset();
    record.error = e.what();
  } catch (...) {
    record.metrics.reset();
    record.error = "unknown error";
  }
  record.wall_time_s = std::chrono::duration<double>(Clock::now() - start).count();
  return record;
}

// The campaign's own files (the campaign, its base scenario, the files its scenarios
// name) must not be among its outputs.
void refuse_outputs_over_inputs(const Campaign& c, const std::filesystem::path& out) {
  std::vector<std::pair<std::string, std::string>> files{{c.file, "the campaign file"}};
  std::error_code ec;
  if (std::filesystem::is_regular_file(c.scenario_file, ec))
    files.emplace_back(c.scenario_file, "the base scenario");
  for (const auto& f : c.inputs) files.emplace_back(f.path, "a file the scenarios name");
  for (const char* name :
       {"results.csv", "summary.json", "results.sqlite", "results.sqlite.new", "results.lock"})
    files.emplace_back((out / name).string(), "--out");
  core::refuse_same_file(files);
}

CampaignRunReport run_campaign(const CampaignRunOptions& options) {
  const auto start = Clock::now();
  core::keep_freed_memory();
  const auto cluster = Cluster::join();
  const bool root = cluster->rank() == 0;

  std::optional<Campaign> campaign;
  std::exception_ptr error;
  if (options.external.any() && (options.jobs > 1 || cluster->size() > 1))
    throw core::InputError("rescue.campaign.run", "jobs",
                           "expected 1 with Python participants (protocol=, detector=): every "
                           "run calls the same objects, one run at a time, in one process");
  try {
    campaign.emplace(load_campaign(options.campaign_file));
    const auto warnings = validate_campaign(*campaign);
    if (root && options.on_warnings) options.on_warnings(warnings);
  } catch (...) {
    error = std::current_exception();
  }
  agree(*cluster, error);
  agree(*cluster, same_inputs_as_rank_0(*cluster, *campaign));

  std::optional<ResultsStore> store;
  std::optional<CampaignOutputs> outputs;
  std::string missing_bytes;
  if (root) {
    try {
      refuse_outputs_over_inputs(*campaign, options.out_dir);
      core::make_output_directory(options.out_dir.string(), "--out");
      if (options.traces)
        core::make_output_directory((options.out_dir / "traces").string(), "--traces");
      outputs.emplace(options.out_dir);  // checked now, written at the end
      store.emplace(ResultsStore::open_for_writing(options.out_dir, describe_campaign(*campaign),
                                                   options.resume));
      missing_bytes = encode(store->missing_runs());
    } catch (...) {
      error = std::current_exception();
    }
  }
  agree(*cluster, error);
  cluster->broadcast(missing_bytes);
  const std::vector<std::size_t> missing = decode(missing_bytes);

  CampaignRunReport report;
  report.wrote_outputs = root;
  report.runs = campaign->runs();
  report.skipped = report.runs - missing.size();
  report.ranks = cluster->size();
  report.jobs = options.jobs > 0 ? options.jobs : default_jobs(*cluster);
  if (options.external.any()) report.jobs = 1;
  try {
    RunPool pool(share_of(missing, *cluster), report.jobs, [&](std::size_t run) {
      return execute_run(*campaign, run, options.traces, options.external);
    });
    if (root) {
      Progress progress(report.runs, report.skipped, stderr, options.progress);
      Collector collector(*store, options.out_dir, progress, report, options);
      collect_at_root(pool, *cluster, collector);
      write_campaign_outputs(*outputs, *store);
      progress.finish();
      cluster->release();
    } else {
      forward_to_root(pool, *cluster);
      cluster->wait_for_release();
    }
  } catch (const std::exception& e) {
    if (cluster->size() == 1) throw;
    std::fprintf(stderr, "rescue: error on rank %d: %s\n", cluster->rank(), e.what());
    cluster->abort(1);
  }
  report.wall_time_s = std::chrono::duration<double>(Clock::now() - start).count();
  return report;
}

}  // namespace rescue::experiments
