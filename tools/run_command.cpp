// rescue run SCENARIO.json: one simulation, summary JSON on stdout.
#include <spdlog/spdlog.h>

#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>

#include "core/input_error.hpp"
#include "core/output_file.hpp"
#include "core/parallel.hpp"
#include "experiments/run/run.hpp"
#include "tools/commands.hpp"
#include "tools/option_values.hpp"
#include "tools/warnings.hpp"

namespace rescue::tools {
namespace {

struct RunArgs {
  std::string scenario, out_dir, trace, samples, residuals, propagation = "auto";
  double sample_dt = 0;
  bool sample_dt_given = false;
  int threads = 1;
  std::vector<int> residual_agents;
};

// --out DIR: a directory this run creates is removed again if the run fails (it
// would hold nothing); one that existed is left as it was.
class OutDirectory {
 public:
  explicit OutDirectory(const std::string& dir) {
    if (dir.empty()) return;
    created_ = core::make_output_directory(dir, "--out");
    for (const auto& p : created_) slots_.push_back(core::remove_on_signal_if_empty(p));
  }
  ~OutDirectory() {
    for (int slot : slots_) core::forget_on_signal(slot);
    std::error_code ec;
    if (!kept_)
      for (const auto& p : created_) std::filesystem::remove(p, ec);  // only if empty
  }
  void keep() { kept_ = true; }

 private:
  std::vector<std::string> created_;  // innermost first
  std::vector<int> slots_;
  bool kept_ = false;
};

void run_scenario_file(const RunArgs& a) {
  if (!a.samples.empty() && !(a.sample_dt > 0))
    throw core::InputError(core::kCommandLine, "--sample-dt",
                           "expected a positive sampling interval in seconds with --samples");
  if (a.samples.empty() && a.sample_dt_given)  // whatever its value: it would be ignored
    throw core::InputError(core::kCommandLine, "--samples",
                           "expected a CSV file name with --sample-dt");
  if (a.residuals.empty() && !a.residual_agents.empty())  // never empty when given
    throw core::InputError(core::kCommandLine, "--residuals",
                           "expected a CSV file name with --residual-agents");
  const experiments::Scenario sc = experiments::load_scenario(a.scenario);
  experiments::check_output_request(sc, a.samples.empty() ? 0.0 : a.sample_dt, !a.residuals.empty(),
                                    a.residual_agents);
  experiments::RunOptions options;
  options.propagation = core::propagation_method(a.propagation).value();  // CLI11 checked it
  options.execution.threads = a.threads;
  const std::string summary_path =
      a.out_dir.empty() ? "" : (std::filesystem::path(a.out_dir) / "summary.json").string();
  std::vector<std::pair<std::string, std::string>> files{{a.scenario, "the scenario"}};
  for (const auto& [path, option] : {std::pair{a.trace, "--trace"},
                                     {a.samples, "--samples"},
                                     {a.residuals, "--residuals"},
                                     {summary_path, "--out"}})
    if (!path.empty()) files.emplace_back(path, option);
  core::refuse_same_file(files);
  report_warnings(sc.warnings);
  // Every output is opened before the run: a path that cannot be written stops us now.
  OutDirectory out_dir(a.out_dir);
  std::optional<core::OutputFile> trace, samples, residuals, summary_file;
  if (!a.out_dir.empty()) summary_file.emplace(summary_path, "--out");
  if (!a.trace.empty()) options.trace = &trace.emplace(a.trace, "--trace").stream();
  if (!a.residuals.empty()) {
    options.residuals = &residuals.emplace(a.residuals, "--residuals").stream();
    options.residual_agents = a.residual_agents;
  }
  if (!a.samples.empty()) {
    options.samples = &samples.emplace(a.samples, "--samples").stream();
    options.sample_dt = events::from_seconds(a.sample_dt);
  }
  spdlog::info("running {} ({} agents, horizon {} s)", sc.name, sc.simulation->agents(),
               events::to_seconds(sc.simulation->horizon));
  const auto summary = experiments::run_scenario(sc, options);
  if (trace) trace->commit();
  if (samples) samples->commit();
  if (residuals) residuals->commit();
  const std::string text = summary.dump(2) + "\n";
  if (summary_file) {
    summary_file->stream() << text;
    summary_file->commit();
  }
  out_dir.keep();
  std::cout << text;
  spdlog::info("done in {:.3f} s, {} events", summary["wall_time_s"].get<double>(),
               summary["events"]["total"].get<long>());
}

}  // namespace

void add_run_command(CLI::App& app) {
  auto args = std::make_shared<RunArgs>();
  auto* cmd = app.add_subcommand(
      "run",
      "Run one scenario exactly (closed-form between events) and print its summary JSON on "
      "stdout.\n"
      "Exit status: 0 done, 1 the run failed numerically, 2 bad input (one line on stderr).");
  cmd->add_option("scenario", args->scenario, "Scenario JSON file (format: docs/scenario.md)")
      ->required();
  cmd->add_option("--out", args->out_dir, "Also write DIR/summary.json (created if missing)")
      ->check(kOutputName);
  cmd->add_option("--trace", args->trace,
                  "Write one JSON line per applied event to FILE (docs/outputs.md, Trace)")
      ->check(kOutputName);
  cmd->add_option("--samples", args->samples,
                  "Write the state every --sample-dt seconds to FILE.csv")
      ->check(kOutputName);
  cmd->add_option("--sample-dt", args->sample_dt, "Sampling interval of --samples, in seconds")
      ->each([args](const std::string&) { args->sample_dt_given = true; });
  cmd->add_option(
         "--threads", args->threads,
         "Threads for the per-agent work of large systems (results are identical for any count)")
      ->check(CLI::Range(1, 256))
      ->capture_default_str();
  cmd->add_option("--residuals", args->residuals,
                  "Write every residual test to FILE.csv: t,detector,neighbour,residual,threshold")
      ->check(kOutputName);
  add_id_list_option(*cmd, "--residual-agents", args->residual_agents,
                     "Only these detectors' residuals (comma-separated ids; default all)");
  cmd->add_option("--propagation", args->propagation,
                  "Closed-form propagation: dense (cached joint expm), cascade (plant-to-observer "
                  "blocks), sparse (Taylor expm action, no matrix formed), auto (per network "
                  "configuration, whichever needs fewer multiply-adds per step; cascade only up "
                  "to 400 states)")
      ->check(CLI::IsMember({"auto", "dense", "cascade", "sparse"}))
      ->capture_default_str();
  add_warnings_as_errors_flag(*cmd);
  cmd->callback([args] { run_scenario_file(*args); });
}

}  // namespace rescue::tools
