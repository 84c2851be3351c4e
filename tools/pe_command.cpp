// `rescue graph pe SCENARIO.json --window T`: (mu, T)-PE connectivity of the
// switching signal the scenario's run applies. Parse, call experiments/graph, print.
#include <cstdio>
#include <iostream>
#include <memory>

#include "core/input_error.hpp"
#include "experiments/run/pe_report.hpp"
#include "tools/commands.hpp"
#include "tools/option_values.hpp"
#include "tools/warnings.hpp"

namespace rescue::tools {
namespace {

struct PeArgs {
  std::string scenario;
  double window = 0, delta = 1e-9, time_limit = 60;
  int grid = 201;
  bool json = false, isolations = false;
  std::vector<int> adversaries;
  bool adversaries_given = false;
};

void run_pe(const PeArgs& a) {
  const auto sc = experiments::load_scenario(a.scenario);
  report_warnings(sc.warnings);
  experiments::PeRequest request;
  request.window = a.window;
  request.delta = a.delta;
  request.grid = a.grid;
  request.time_limit = a.time_limit;
  request.isolations = a.isolations;
  if (a.adversaries_given) request.adversaries = a.adversaries;
  const auto result = experiments::pe_report(sc, request);
  const graph::PeReport& report = result.report;
  if (a.json) {
    std::cout << result.json.dump() << "\n";
    return;
  }
  const auto& m = report.pe_metrics;
  std::printf("scenario             %s\n", sc.name.c_str());
  std::printf("window T             %g s\n", a.window);
  std::printf("mu = inf_t mu(t)     %.12g  (at t = %g s)\n", report.mu.mu, report.mu.argmin);
  std::printf("PE edges (delta=%g)  %zu\n", a.delta, report.pe_edges.size());
  std::printf("PE graph             lambda2 %s, kappa %d, r %s%s\n",
              m.lambda2 ? std::to_string(*m.lambda2).c_str() : "-", m.vertex_connectivity,
              m.robustness.value ? std::to_string(*m.robustness.value).c_str() : "?",
              m.robustness.exact ? "" : " (bounds only)");
  std::printf("without adversaries  mu_bar %.12g; mu <= mu_bar + |A| %s\n", report.mu_bar.mu,
              report.disconnection_bound_holds ? "holds" : "VIOLATED");
  std::printf(
      "mu(t) on %d points   min %.6g\n", a.grid, report.mu_t.empty() ? 0.0 : [&] {
        double lo = report.mu_t.front().second;
        for (auto [t, mu] : report.mu_t) lo = std::min(lo, mu);
        return lo;
      }());
}

}  // namespace

void add_pe_command(CLI::App& graph) {
  auto args = std::make_shared<PeArgs>();
  auto* cmd = graph.add_subcommand(
      "pe",
      "(mu, T)-PE connectivity of a scenario's switching signal (paper def:comm_capability): mu(t) "
      "=\n"
      "lambda2 of the window-averaged Laplacian, its exact infimum, the PE edge set E_T^mu(delta) "
      "and its\n"
      "metrics, and the network without the adversaries (thm:robustness-to-disconection).");
  cmd->add_option("scenario", args->scenario, "Scenario JSON file")->required();
  cmd->add_option("--window", args->window, "Window length T in seconds")->required();
  cmd->add_option("--delta", args->delta,
                  "PE threshold: edges whose average weight over every window is >= delta")
      ->capture_default_str();
  cmd->add_option("--grid", args->grid, "Points of the mu(t) grid over [0, horizon - T]")
      ->check(CLI::Range(1, 100000))
      ->capture_default_str();
  cmd->add_option("--time-limit", args->time_limit,
                  "Seconds for exact r-robustness (then certified bounds)")
      ->capture_default_str();
  cmd->add_flag("--isolations", args->isolations,
                "Run the scenario's detector so its isolations enter the signal");
  add_id_list_option(*cmd, "--adversaries", args->adversaries,
                     "Adversary set A, comma-separated ids (default: the scenario's attackers)")
      ->each([args](const std::string&) { args->adversaries_given = true; });
  cmd->add_flag("--json", args->json, "Print JSON (keys: docs/graphs.md)");
  add_warnings_as_errors_flag(*cmd);
  cmd->callback([args] { run_pe(*args); });
}

}  // namespace rescue::tools
