#pragma once
// Theorem checks of `rescue check SCENARIO.json` (docs/checks.md; the paper's results are
// named by their LaTeX labels). A report is a list of check results, one per label, in a
// fixed order. Each result states its PREMISE (met, or which parts failed, with numbers)
// and its CONCLUSION (holds, violated, not evaluated) separately; its status follows from
// them in one place (decide_status). Constants are the paper's, computed from the
// scenario (core/convergence_bounds.hpp); nothing is fitted to a run.
//
// Checks, in report order (the table of registry.cpp; graph.cpp, stealth.cpp,
// observability.cpp, convergence.cpp, detectability.cpp, rescue.cpp in this folder;
// docs/checks.md gives each premise):
//   prop:graph_bounds               consistency: the chain on the PE graph and every mode
//   thm:robustness-to-disconection  mu <= mu_bar + |A| and mu_bar > 0
//   lemma:net_level_obs             no attack invisible across the modes
//   prop:observability_local        consistency (every position is measured): PBH
//   prop:convergence_PE_like        eq. formation_consensus_expo on the attack-free run
//   thm:detectability_local         eq. res_threshold on the attack-free run's residuals
//   alg:rescue                      the attacked run's outcome: isolated, no false flags,
//                                   still PE connected, disagreement shrinking
#include <nlohmann/json.hpp>

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "core/input_error.hpp"
#include "experiments/run/resolution.hpp"

namespace rescue::experiments {

enum class CheckStatus {
  holds,           // premise met, conclusion holds
  violated,        // premise met, conclusion fails: a finding about the scenario, or a bug
  not_applicable,  // premise not met (`conclusion` says whether it held anyway), or premise
                   // met and nothing to evaluate
  consistency,     // true of every input: the check tests our own computations
};
const char* status_name(CheckStatus s);

enum class Conclusion { holds, violated, not_evaluated };
const char* conclusion_name(Conclusion c);

struct CheckResult {
  std::string label;         // the paper's LaTeX label, e.g. "prop:graph_bounds"
  bool consistency = false;  // a result true of every input (see CheckStatus::consistency)
  bool premise_met = true;
  std::vector<std::string> premise_failed;  // each failed part, with its numbers
  Conclusion conclusion = Conclusion::not_evaluated;
  CheckStatus status = CheckStatus::not_applicable;  // decide_status of the fields above
  std::string reason;                                // why (always for not_applicable and violated)
  nlohmann::ordered_json numbers = nlohmann::ordered_json::object();  // the check's values

  // Records a failed part of the premise.
  void fail_premise(const std::string& what);
};

// The one rule: premise not met -> not_applicable; else conclusion violated -> violated,
// holds -> consistency or holds, not evaluated -> not_applicable.
CheckStatus decide_status(const CheckResult& c);

struct CheckOptions {
  std::optional<double> window;  // T, s; default: default_pe_window (run/theorem_threshold.hpp)
  double delta = 1e-9;           // PE edge threshold, (0, 1]
  std::optional<int> F;          // F-total / F-local; default |A|
  double time_limit = 60;        // s, per r-robustness search
  // Overrides of prop:convergence_PE_like's pair (beta, lambda_x), for exploration; the
  // report lists them under "overrides". Default: the pair that makes the bound smallest
  // at the horizon (core/convergence_bounds.hpp).
  std::optional<double> beta;      // > 0; lambda_x then the best for this beta
  std::optional<double> lambda_x;  // > 0
  bool dynamics = true;            // false: only the graph checks (no simulation)
  // prop:convergence_PE_like and thm:detectability_local for every x(0) at once
  // (parts.hpp: for_all_run), each with its conservatism and any counterexample.
  bool for_all = false;
  // With for_all: thm:detectability_local's attacked run (eq. detectability_local_st2) for
  // every x(0) within this distance of the scenario's (parts.hpp: attacked_set_run).
  std::optional<double> for_all_radius;
  // Only these labels, in report order (empty: all); a check listed without one it rests
  // on is an error.
  std::vector<std::string> only;
  core::ArgumentNames names;  // how errors name the options above
};

struct CheckReport {
  std::string scenario;
  double window = 0, delta = 0;
  std::vector<CheckResult> checks;
  int violations() const;
};

namespace checks {
struct Input;
class Shared;
}  // namespace checks

// The checks, in one registration table (experiments/checks/registry.cpp), in report order:
// a check is declared once, with its label, what it says, whether it needs the runs, and
// its evaluation. run_checks, campaigns (check_labels) and the docs (`rescue reference`)
// all take the list from there.
struct CheckKind {
  std::string label;     // the paper's LaTeX label
  std::string summary;   // one line: what it checks
  bool dynamics = true;  // needs the recorded runs (false: one of the graph checks)
  std::function<CheckResult(const checks::Input&, checks::Shared&)> evaluate;
};
const std::vector<CheckKind>& check_kinds();
// docs/reference.md's section on the checks.
std::string check_reference();

// The labels run_checks reports, in report order: the graph checks, then with `dynamics`
// those that need the runs.
std::vector<std::string> check_labels(bool dynamics);

// Runs every check. Throws core::InputError for bad options (window outside
// (0, horizon], delta outside (0, 1], F < 0, beta <= 0, lambda_x <= 0).
CheckReport run_checks(const Scenario& scenario, const CheckOptions& options = {});
// The same on a scenario already resolved; with `dynamics` it must have been resolved
// with its attack-free links (ResolveOptions::attack_free_links).
CheckReport run_checks(const ResolvedScenario& scenario, const CheckOptions& options);

// {"scenario", "window", "delta", "checks": [{"label", "status", "premise": {"met",
//  "failed"}, "conclusion", "reason"?, ...numbers}], "violations"}
nlohmann::ordered_json checks_to_json(const CheckReport& report);

}  // namespace rescue::experiments
