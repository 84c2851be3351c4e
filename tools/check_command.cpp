// `rescue check SCENARIO.json`: the paper's theorem checks on a scenario
// (experiments/checks/checks.hpp). Parse, call experiments, print. Exit 0 whatever the verdicts.
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <string>

#include "experiments/checks/checks.hpp"
#include "tools/commands.hpp"
#include "tools/warnings.hpp"

namespace rescue::tools {
namespace {

struct CheckArgs {
  std::string scenario, for_all;
  experiments::CheckOptions options;
  double window = 0, beta = 0, lambda_x = 0;
  int F = 0;
  bool json = false, graph_only = false;
};

const char* kHelp =
    "Checks the paper's results (by LaTeX label) on a scenario, with the paper's constants\n"
    "computed from it (nothing fitted to a run). Each check reports its premise (met, or the\n"
    "parts that failed, with numbers) and its conclusion (holds / violated / not_evaluated);\n"
    "the status is holds (premise met, conclusion holds), violated (premise met, conclusion\n"
    "fails: a finding, or a bug), not_applicable (premise not met; the conclusion says\n"
    "whether it held anyway) or consistency (true of every input: it tests our own\n"
    "computations). The exit status is 0 whatever the verdicts (2 for bad input).\n"
    "T is --window (default: one period of a periodic schedule, else horizon/10), delta is\n"
    "--delta; mu = inf_t lambda2((1/T) int_t^{t+T} L_sigma), E_T^mu(delta) the PE edge set.\n"
    "\n"
    "  prop:graph_bounds  (consistency) ceil(lambda2/2 - 1e-9) <= r <= kappa <= N-1 and\n"
    "      lambda2 <= kappa unless complete, on the UNWEIGHTED PE graph and every mode graph.\n"
    "  thm:robustness-to-disconection  premise: mu > 0, A (the attackers) (kappa-1)-total or\n"
    "      (r-1)-local in the PE graph (--F: a stated F). Conclusion: mu_bar > 0 and\n"
    "      mu <= mu_bar + |A| (1e-9 slack), mu_bar of the signal without A.\n"
    "  lemma:net_level_obs  premise: attackers within that bound, fixed modes, continuous\n"
    "      protocol. Conclusion: no attack stays invisible across all modes (pencil\n"
    "      [lambda I - A_sigma, -B_A; C, 0]; common weakly unobservable subspace {0}).\n"
    "  prop:observability_local  (consistency: every position is measured) PBH test of each\n"
    "      cooperative agent's local pair (A^I, C) in every mode.\n"
    "  prop:convergence_PE_like  the scenario run attack-free. eta = -(1/(2T)) ln(1 -\n"
    "      ((alpha/gamma) mu T)/(1 + (alpha/gamma)^2 N^2 T^2)), lambda_chi = eta e^{-2 eta T}.\n"
    "      Premise: mu > 0, DoS covers less than T of every window T, eq. PD_aux feasible\n"
    "      (else gamma_min, the least gamma for which it is). Conclusion: eq.\n"
    "      formation_consensus_expo at every sample, |p~_i - p~_j| <= sqrt(2) kappa_x\n"
    "      e^{-lambda_x t} ||x(0)||, |v_i| <= kappa_x e^{-lambda_x t} ||x(0)||, with the\n"
    "      (beta, lambda_x) that makes the bound smallest at the horizon (--beta, --lambda-x\n"
    "      override them; the report says so).\n"
    "  thm:detectability_local  the same run: every residual |r^{i,j}| <= eps^{i,j}_sigma of\n"
    "      eq. res_threshold, kappa_x, lambda_x from above, kappa_e = cond of the observer\n"
    "      matrix's eigenvectors, lambda_e = minus its spectral abscissa, w_I at a reset\n"
    "      kappa_x e^{-lambda_x t_k} ||x(0)|| (the reset leaves only unmeasured velocities).\n"
    "      Premise: the proposition's, observers, no noise, a connected PE graph. With\n"
    "      additive signal attacks, also the attacked run against eq.\n"
    "      detectability_local_st2 (sup ||u_a|| bounded from the signals' formulas).\n"
    "  alg:rescue  the attacked run. Premise: attackers within the bound, lemma:net_level_obs\n"
    "      holds, prop:convergence_PE_like's premise, Hurwitz observers that isolate.\n"
    "      Conclusion: every adversary cut from every\n"
    "      cooperative neighbour, no cooperative agent flagged, the cooperative agents PE\n"
    "      connected after the last isolation, their disagreement smaller at the horizon.";

void run_check(CheckArgs& a, const CLI::App& cmd) {
  const auto sc = experiments::load_scenario(a.scenario);
  report_warnings(sc.warnings);
  auto& o = a.options;
  if (cmd.count("--window")) o.window = a.window;
  if (cmd.count("--F")) o.F = a.F;
  if (cmd.count("--beta")) o.beta = a.beta;
  if (cmd.count("--lambda-x")) o.lambda_x = a.lambda_x;
  o.dynamics = !a.graph_only;
  o.for_all = cmd.count("--for-all") > 0;
  if (!a.for_all.empty()) {
    std::size_t used = 0;
    double r = 0;
    try {
      r = std::stod(a.for_all, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used != a.for_all.size() || !(r > 0) || !std::isfinite(r))
      throw core::InputError(core::kCommandLine, "--for-all",
                             "a radius > 0 after --for-all (or none), got \"" + a.for_all + "\"");
    o.for_all_radius = r;
  }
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
    for (const auto& f : c.premise_failed) std::printf("  premise not met: %s\n", f.c_str());
    if (!c.premise_met)
      std::printf("  conclusion anyway: %s\n", experiments::conclusion_name(c.conclusion));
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
                  "beta of eq. PD_aux (> 0; default: the best pair, see below)");
  cmd->add_option("--lambda-x", args->lambda_x,
                  "lambda_x of eq. state_bounds (> 0; default: the best for beta)");
  cmd->add_option("--for-all", args->for_all,
                  "prop:convergence_PE_like and thm:detectability_local for every x(0) at once; "
                  "with R (--for-all=R) also the attacked run's bound for every x(0) within R "
                  "of the scenario's (docs/checks.md, For every initial state)")
      ->expected(0, 1);
  cmd->add_flag("--graph-only", args->graph_only,
                "Only the graph checks (no attack-free run; the two dynamic checks are left out)");
  cmd->add_flag("--json", args->json, "Print JSON: {scenario, window, delta, checks, violations}");
  add_warnings_as_errors_flag(*cmd);
  cmd->callback([args, cmd] { run_check(*args, *cmd); });
}

}  // namespace rescue::tools
