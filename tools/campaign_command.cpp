// rescue campaign run|show|status|plot: Monte-Carlo campaigns (docs/campaign.md).
#include <spawn.h>
#include <sys/wait.h>

#include <cstdlib>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "core/input_error.hpp"
#include "core/output_file.hpp"
#include "experiments/campaign/results_store.hpp"
#include "experiments/campaign/runner.hpp"
#include "tools/commands.hpp"
#include "tools/warnings.hpp"

extern char** environ;

namespace rescue::tools {
namespace {

using nlohmann::ordered_json;

struct CampaignRunArgs {
  experiments::CampaignRunOptions options;
  std::string out;
  bool quiet = false;
};

void run_campaign_file(CampaignRunArgs& a) {
  a.options.out_dir = a.out;
  a.options.progress = !a.quiet;
  a.options.on_warnings = report_warnings;
  experiments::CampaignRunReport report;
  try {
    report = experiments::run_campaign(a.options);
  } catch (const experiments::PeerFailure& e) {
    throw CLI::RuntimeError(e.status);  // another rank printed the error
  }
  if (!report.wrote_outputs) return;
  std::cout
      << ordered_json{{"runs", report.runs},
                      {"skipped", report.skipped},
                      {"ran", report.ran},
                      {"failed", report.failed},
                      {"ranks", report.ranks},
                      {"jobs", report.jobs},
                      {"results", core::utf8_path((a.options.out_dir / "results.csv").string())},
                      {"summary", core::utf8_path((a.options.out_dir / "summary.json").string())},
                      {"wall_time_s", report.wall_time_s}}
             .dump()
      << "\n";
}

void show(const std::string& dir, std::size_t run) {
  const auto store = experiments::ResultsStore::open_for_reading(dir);
  const auto scenario = store.scenario(run);
  if (!scenario || scenario->empty())
    throw core::InputError(
        store.path(), "--run",
        "run " + std::to_string(run) +
            (scenario
                 ? " failed before its scenario was resolved"
                 : " is not stored (" + std::to_string(store.stored_runs()) + " of " +
                       std::to_string(store.info().runs) + " runs are; run numbers start at 0)"));
  std::cout << ordered_json::parse(*scenario).dump(1) << "\n";
}

void status(const std::string& dir) {
  const auto store = experiments::ResultsStore::open_for_reading(dir);
  std::cout << ordered_json{{"campaign", store.info().name},
                            {"runs", store.info().runs},
                            {"stored", store.stored_runs()},
                            {"failed", store.failed_runs()}}
                   .dump()
            << "\n";
}

struct PlotArgs {
  std::string dir, x, y, output, labels;
  bool roc = false;
};

// The figure is drawn by tools/plot (Python, matplotlib); this runs it and passes its status on.
void plot(const PlotArgs& a) {
  if (!a.roc && a.y.empty())
    throw core::InputError(core::kCommandLine, "--y",
                           "expected a metric of summary.json (or --roc)");
  if (a.roc && a.x.rfind("detector.threshold.", 0) != 0)
    throw core::InputError(core::kCommandLine, "--x",
                           "--roc needs a swept threshold parameter (a path under "
                           "detector.threshold., such as detector.threshold.value), got \"" +
                               a.x + "\"");
  const char* python = std::getenv("RESCUE_PYTHON") ? std::getenv("RESCUE_PYTHON") : RESCUE_PYTHON;
  std::vector<std::string> args = {python, RESCUE_PLOT_SCRIPT, "campaign", a.dir, "--x", a.x};
  if (!a.y.empty()) args.insert(args.end(), {"--y", a.y});
  if (!a.output.empty()) args.insert(args.end(), {"-o", a.output});
  if (!a.labels.empty()) args.insert(args.end(), {"--labels", a.labels});
  if (a.roc) args.push_back("--roc");
  std::vector<char*> argv;
  for (auto& s : args) argv.push_back(s.data());
  argv.push_back(nullptr);
  pid_t pid;
  if (posix_spawn(&pid, python, nullptr, nullptr, argv.data(), environ) != 0)
    throw std::runtime_error(std::string("cannot start ") + python +
                             " (set RESCUE_PYTHON to a Python 3 with matplotlib)");
  int status = 0;
  waitpid(pid, &status, 0);
  const int code = WIFEXITED(status) ? WEXITSTATUS(status) : 1;
  if (code != 0) throw CLI::RuntimeError(code);
}

}  // namespace

void add_campaign_commands(CLI::App& app) {
  auto* campaign = app.add_subcommand(
      "campaign",
      "Monte-Carlo campaigns: sweeps and random draws over a scenario (docs/campaign.md)");
  campaign->require_subcommand(1);

  auto run_args = std::make_shared<CampaignRunArgs>();
  auto* r = campaign->add_subcommand(
      "run",
      "Run every run of a campaign on threads (and MPI ranks under mpirun/srun); each finished "
      "run is committed to DIR/results.sqlite, then DIR/results.csv and DIR/summary.json are "
      "written.\nExit status: 0 done (runs that failed are rows with an error), 2 bad campaign "
      "or directory (one line on stderr, before any run).");
  r->add_option("campaign", run_args->options.campaign_file, "Campaign JSON file")->required();
  r->add_option("--out", run_args->out, "Output directory (created if missing)")
      ->required()
      ->check(kOutputName);
  r->add_option("--jobs", run_args->options.jobs,
                "Threads per process (default: the cores, shared among the MPI ranks of a node)")
      ->check(CLI::Range(1, 4096));
  r->add_flag("--resume", run_args->options.resume,
              "Continue the campaign stored in DIR: run only the runs it lacks");
  r->add_flag("--traces", run_args->options.traces, "Write DIR/traces/run-K.jsonl for every run");
  r->add_flag("--quiet", run_args->quiet, "No progress on stderr");
  add_warnings_as_errors_flag(*r);
  r->callback([run_args] { run_campaign_file(*run_args); });

  auto show_dir = std::make_shared<std::string>();
  auto show_run = std::make_shared<std::size_t>(0);
  auto* s = campaign->add_subcommand(
      "show", "Print the fully resolved scenario of run K (rerun it alone with `rescue run`)");
  s->add_option("dir", *show_dir, "Campaign output directory")->required();
  s->add_option("--run", *show_run, "Run number (the `run` column of results.csv)")->required();
  s->callback([show_dir, show_run] { show(*show_dir, *show_run); });

  auto status_dir = std::make_shared<std::string>();
  auto* st = campaign->add_subcommand("status", "Print how many runs are stored, as JSON");
  st->add_option("dir", *status_dir, "Campaign output directory")->required();
  st->callback([status_dir] { status(*status_dir); });

  auto plot_args = std::make_shared<PlotArgs>();
  auto* p = campaign->add_subcommand(
      "plot",
      "Plot a metric of DIR/summary.json (mean and 95% interval) against a swept value, one "
      "line per value of the other swept paths; over methods (a swept detector, or several "
      "metrics), the comparison figure: a panel per metric, n/a where one does not apply, "
      "and the paired differences of a paired campaign; or, with --roc, the ROC curve of a "
      "threshold sweep and the time-to-detection distribution. Writes FILE.png and FILE.pdf.");
  p->add_option("dir", plot_args->dir, "Campaign output directory")->required();
  p->add_option("--x", plot_args->x, "Swept path on the x axis (e.g. network.dos.bernoulli.p)")
      ->required();
  p->add_option("--y", plot_args->y,
                "Metric of summary.json, e.g. detection_rate, false_alarm_rate, "
                "mean_time_to_detection, cooperative_consensus_error, or with \"checks\" "
                "check:LABEL (the rate at which a theorem check holds), e.g. "
                "check:prop:graph_bounds; several separated by commas");
  p->add_option("--labels", plot_args->labels,
                "Names of the values at --x: a JSON object {\"value\": \"name\"}, or a file "
                "holding one (e.g. experiments/compare/labels.json)");
  p->add_option("-o,--output", plot_args->output, "Output file stem (default DIR/<metric>)");
  p->add_flag("--roc", plot_args->roc, "ROC curve over the threshold swept at --x");
  p->callback([plot_args] { plot(*plot_args); });
}

}  // namespace rescue::tools
