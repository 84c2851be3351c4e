#pragma once
// Theorem checks of `rescue check SCENARIO.json` (docs/checks.md;
// the paper's results are named by their LaTeX labels). A report is a list of check
// results, one per label, in a fixed order; each says holds / violated /
// not_applicable (with the reason) and carries its numbers as JSON.
//
// Checks, in report order (graph.cpp, dynamics.cpp, oracle.cpp in this folder):
//
//  prop:graph_bounds  ceil(lambda2/2 - 1e-9) <= r <= kappa <= N-1, and lambda2 <= kappa
//    (1e-9 slack) unless complete, on the UNWEIGHTED PE graph G_T^mu = (V, E_T^mu(delta))
//    with its own lambda2, and on every mode graph of the topology. r is the exact
//    r-robustness; when its search hits --time-limit, only what is certified is
//    checked (r's lower bound against kappa, r's upper bound against lambda2/2; both
//    bounds are themselves derived from those inequalities, so that part is weak).
//
//  thm:robustness-to-disconection  mu <= mu_bar + |A| (+1e-9), mu = inf_t lambda2 of the
//    window-averaged Laplacian of the whole signal, mu_bar the same for the signal
//    induced on V \ A (A = the scenario's attackers). Also reports whether PE
//    connectivity survives (mu_bar > 0), F-total (|A| <= F) and F-local (every
//    cooperative agent has at most F attacker neighbours in E_T^mu(delta)) for --F
//    (default |A|), and the largest number of attacker neighbours. Only the bound
//    decides the status.
//
//  lemma:net_level_obs  (stealth.cpp) the network-level attacked system of each
//    mode (experiments/scenario/attacked_system.hpp: A_sigma with replace-mode rows, B_A the
//    adversaries' inputs, C what the cooperative agents measure: the positions of their
//    2-hop (one_hop: 1-hop) sets and their own velocities). Reports per mode the
//    pencil [lambda I - A, -B_A; C, 0]'s normal rank and the dimension of the weakly
//    unobservable subspace, and over all modes the largest subspace that stays in every
//    ker C_m and that the attack can hold under every A_m (core/zero_dynamics.hpp).
//    holds iff that common subspace is {0}: no attack stays invisible across the
//    switching. violated: a stealthy (zero-dynamics) attack exists -- a finding about the
//    scenario, not a bug (see the signal kind "zda"). DoS windows (no links) are not
//    counted as modes. not_applicable: no adversaries, a proximity topology, DP-MSR,
//    more than 400 agents.
//
//  prop:convergence_PE_like  (sanity) the scenario run attack-free (attacks removed,
//    schedules, DoS, packet loss and the detector kept). Measured rate = minus the
//    least-squares slope of ln ||chi(t)|| over the run, chi = [P p~; P v] with
//    P = I - 11'/N (the disagreement of all agents: with the attacks removed every
//    agent cooperates). Also reported: the rate between t = 0 and the horizon.
//    Bound lambda_chi = eta exp(-2 eta T), with this project's eta (not the paper's):
//        eta = (gamma - Re sqrt(gamma^2 - 4 alpha mu)) / 2,
//    the decay rate of the slowest non-consensus mode of the window-averaged system
//    p'' + gamma p' + alpha mu p = 0 (mu of the attack-free signal, --window T). This is
//    OUR choice, not a constant of the paper. holds iff measured >= bound;
//    not_applicable if mu <= 0 (not PE-connected), the protocol is sampled (DP-MSR),
//    or the disagreement is already below 1e-12 at t = 0.
//
//  prop:observability_local  (sanity) for every cooperative agent and every mode
//    graph, PBH observability of its local pair (2-hop, or 1-hop with the one_hop
//    detector): rank [lambda I - A^I; C] = 2n at every eigenvalue lambda of A^I,
//    A^I = [[0, I], [-alpha L_local, -gamma I]], C = [[I_n, 0], [0, e_1']], rank by
//    SVD with tolerance 1e-9 * largest singular value (at least 1e-12).
//
//  thm:detectability_local  ORACLE bound on every residual of the attack-free run
//    (same run as prop:convergence_PE_like). See oracle.cpp for the exact bound.
#include <nlohmann/json.hpp>

#include <optional>
#include <string>
#include <vector>

#include "experiments/scenario/scenario.hpp"

namespace rescue::experiments {

enum class CheckStatus { holds, violated, not_applicable };
const char* status_name(CheckStatus s);

struct CheckResult {
  std::string label;  // the paper's LaTeX label, e.g. "prop:graph_bounds"
  CheckStatus status = CheckStatus::not_applicable;
  std::string reason;  // why (always for not_applicable)
  nlohmann::ordered_json numbers = nlohmann::ordered_json::object();  // the check's values
};

struct CheckOptions {
  std::optional<double> window;  // T, s; default: default_window()
  double delta = 1e-9;           // PE edge threshold, (0, 1]
  std::optional<int> F;          // F-total / F-local; default |A|
  double time_limit = 60;        // s, per r-robustness search
  // Oracle constants of thm:detectability_local: ||chi(t)|| <= beta e^{-lambda_x t} ||chi(0)||.
  std::optional<double> beta;      // default: the smallest beta fitting the run's samples
  std::optional<double> lambda_x;  // default: lambda_chi of prop:convergence_PE_like
  // w_I of thm:detectability_local: false, ||[p~_I; v_I]|| at the last reset (the full
  // local state); true, ||e|| just after it (the velocities the reset sets to 0).
  bool tight_reset = false;
  bool dynamics = true;  // false: only the graph checks (no simulation)
};

struct CheckReport {
  std::string scenario;
  double window = 0, delta = 0;
  std::vector<CheckResult> checks;
  int violations() const;
};

// The default window T: one period of a periodic schedule (sum of its dwell times),
// else horizon / 10; never more than the horizon.
double default_window(const Scenario& scenario);

// The labels run_checks reports, in report order: the four graph checks, then with
// `dynamics` prop:convergence_PE_like and thm:detectability_local.
std::vector<std::string> check_labels(bool dynamics);

// Runs every check. Throws core::InputError for bad options (window outside
// (0, horizon], delta outside (0, 1], F < 0, beta < 1, lambda_x < 0).
CheckReport run_checks(const Scenario& scenario, const CheckOptions& options = {});

// {"scenario", "window", "delta", "checks": [{"label", "status", "reason"?, ...numbers}],
//  "violations"}
nlohmann::ordered_json checks_to_json(const CheckReport& report);

}  // namespace rescue::experiments
