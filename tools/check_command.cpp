// `rescue check SCENARIO.json`: the paper's theorem checks on a scenario
// (experiments/checks/checks.hpp). Parse, call experiments, print. Exit 0 whatever the verdicts.
#include <cstdio>
#include <iostream>
#include <memory>

#include "experiments/checks/checks.hpp"
#include "tools/commands.hpp"

namespace rescue::tools {
namespace {

struct CheckArgs {
  std::string scenario;
  experiments::CheckOptions options;
  double window = 0, beta = 0, lambda_x = 0;
  int F = 0;
  bool json = false, graph_only = false;
};

const char* kHelp =
    "Checks the paper's results (by LaTeX label) on a scenario. Each check reports holds,\n"
    "violated or not_applicable (with the reason) and its numbers. A violation is a finding,\n"
    "not an error: the exit status is 0 whatever the verdicts (2 for bad input).\n"
    "T is --window (default: one period of a periodic schedule, else horizon/10), delta is\n"
    "--delta; mu = inf_t lambda2((1/T) int_t^{t+T} L_sigma), E_T^mu(delta) the PE edge set.\n"
    "\n"
    "  prop:graph_bounds  ceil(lambda2/2 - 1e-9) <= r <= kappa <= N-1, lambda2 <= kappa unless\n"
    "      complete, on the UNWEIGHTED PE graph (V, E_T^mu(delta)) with its own lambda2, and\n"
    "      on every mode graph. r is exact unless --time-limit hits (then certified bounds).\n"
    "  thm:robustness-to-disconection  mu <= mu_bar + |A| (1e-9 slack), A = the scenario's\n"
    "      attackers, mu_bar of the signal without A. Also: PE connectivity survives\n"
    "      (mu_bar > 0), F-total |A| <= F, F-local (each cooperative agent has <= F attacker\n"
    "      neighbours in E_T^mu(delta)) for --F (default |A|).\n"
    "  prop:observability_local  (sanity) PBH test of every cooperative agent's local pair\n"
    "      (A^I, C) in every mode: rank [lambda I - A^I; C] = 2n at each eigenvalue (SVD,\n"
    "      relative tolerance 1e-9). Holds by construction.\n"
    "  prop:convergence_PE_like  (sanity) runs the scenario attack-free (attacks removed;\n"
    "      switching, DoS, packet loss, detector kept); measured rate = -(least-squares slope\n"
    "      of ln ||chi(t)||), chi = disagreement [p~ - mean; v - mean]; holds iff measured >=\n"
    "      lambda_chi = eta exp(-2 eta T). eta is OUR choice, not the paper's:\n"
    "      eta = (gamma - Re sqrt(gamma^2 - 4 alpha mu)) / 2, the slowest decay rate of\n"
    "      p'' + gamma p' + alpha mu p = 0, with mu of the attack-free signal.\n"
    "  thm:detectability_local  ORACLE check on the same attack-free run: every tested\n"
    "      residual |r^{i,j}(t)| <= kappa_e [e^{-lambda_e (t - t_m)} E_m + kappa_x ||chi(0)||\n"
    "      int_{t_m}^t e^{-lambda_e (t-s)} c(s) e^{-lambda_x s} ds], kappa_e = cond of the\n"
    "      eigenvectors of the observer matrix A^I - HC, lambda_e = minus its spectral\n"
    "      abscissa, E_m = w_I = ||[p~_I; v_I]|| at the last reset (or the bound carried over\n"
    "      an edge-only model change at t_m), c = alpha sigma_max of the plant's links missing\n"
    "      from the model, ||chi(t)|| <= kappa_x e^{-lambda_x t} ||chi(0)||. Constants:\n"
    "      --lambda-x (default lambda_chi), --beta = kappa_x (default: the smallest value that\n"
    "      fits the run). --tight-reset: E_m = ||e(t_reset)|| = ||v_others|| (exact) instead\n"
    "      of the full local state. not_applicable without observers, with noise, mu = 0,\n"
    "      or a non-Hurwitz observer matrix.\n"
    "  lemma:net_level_obs  pencil [lambda I - A_sigma, -B_A; C, 0] of each mode: A_sigma with\n"
    "      replace-mode rows, B_A the attackers' inputs, C what the cooperative agents measure\n"
    "      (2-hop, or 1-hop, positions and own velocities). holds iff no attack stays\n"
    "      invisible across all modes (the common weakly unobservable subspace is {0});\n"
    "      violated = a stealthy zero-dynamics attack exists (signal kind \"zda\" builds one).";

void run_check(CheckArgs& a, const CLI::App& cmd) {
  const auto sc = experiments::load_scenario(a.scenario);
  auto& o = a.options;
  if (cmd.count("--window")) o.window = a.window;
  if (cmd.count("--F")) o.F = a.F;
  if (cmd.count("--beta")) o.beta = a.beta;
  if (cmd.count("--lambda-x")) o.lambda_x = a.lambda_x;
  o.dynamics = !a.graph_only;
  const auto report = experiments::run_checks(sc, o);
  if (a.json) {
    std::cout << experiments::checks_to_json(report).dump() << "\n";
    return;
  }
  std::printf("scenario %s   window T = %g s   delta = %g\n", report.scenario.c_str(),
              report.window, report.delta);
  std::printf("%-34s %-15s %s\n", "check", "status", "numbers");
  for (const auto& c : report.checks) {
    std::string nums;
    for (const auto& [k, v] : c.numbers.items()) {
      if (v.is_structured()) continue;  // lists and objects: see --json
      nums += (nums.empty() ? "" : ", ") + k + " " + v.dump();
    }
    std::printf("%-34s %-15s %s\n", c.label.c_str(), experiments::status_name(c.status),
                nums.c_str());
    if (c.numbers.contains("graphs"))
      for (const auto& g : c.numbers["graphs"]) {
        const auto& r = g["robustness"];
        std::printf("  %-32s %-15s lambda2 %s, r %s%s, kappa %d, N %d\n",
                    g["graph"].get<std::string>().c_str(), g["status"].get<std::string>().c_str(),
                    g["lambda2"].dump().c_str(),
                    r["exact"].get<bool>() ? r["value"].dump().c_str() : "?",
                    r["exact"].get<bool>()
                        ? ""
                        : (" in [" + r["lower"].dump() + ", " + r["upper"].dump() + "]").c_str(),
                    g["vertex_connectivity"].get<int>(), g["nodes"].get<int>());
      }
    if (!c.reason.empty()) std::printf("  %s\n", c.reason.c_str());
  }
  std::printf("violations %d\n", report.violations());
}

}  // namespace

void add_check_command(CLI::App& app) {
  auto args = std::make_shared<CheckArgs>();
  auto* cmd = app.add_subcommand("check", "Theorem checks of the paper on a scenario");
  cmd->footer(kHelp);
  cmd->add_option("scenario", args->scenario, "Scenario JSON file")->required();
  cmd->add_option("--window", args->window, "Window T in seconds (default: see below)");
  cmd->add_option("--delta", args->options.delta,
                  "PE threshold: edges whose average weight over every window is >= delta")
      ->capture_default_str();
  cmd->add_option("--F", args->F, "F of F-total / F-local (default |A|)");
  cmd->add_option("--time-limit", args->options.time_limit,
                  "Seconds per exact r-robustness search (then certified bounds)")
      ->capture_default_str();
  cmd->add_option("--beta", args->beta,
                  "kappa_x of thm:detectability_local (>= 1; default: fitted to the run)");
  cmd->add_option("--lambda-x", args->lambda_x,
                  "lambda_x of thm:detectability_local (>= 0; default lambda_chi)");
  cmd->add_flag(
      "--tight-reset", args->options.tight_reset,
      "thm:detectability_local: w_I = ||e|| just after the reset (the velocities it zeroes)\n"
      "instead of the full local state ||[p~_I; v_I]||");
  cmd->add_flag("--graph-only", args->graph_only,
                "Only the graph checks (no attack-free run; the two dynamic checks are left out)");
  cmd->add_flag("--json", args->json, "Print JSON: {scenario, window, delta, checks, violations}");
  cmd->callback([args, cmd] { run_check(*args, *cmd); });
}

}  // namespace rescue::tools
