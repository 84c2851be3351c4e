// The registration table of the theorem checks (checks.hpp: CheckKind): one entry per
// check in report order, each with its label, what it says, whether it needs the runs and
// how it is evaluated from what the report shares.
#include <algorithm>
#include <stdexcept>

#include "experiments/scenario/agents_form.hpp"

#include "experiments/checks/parts.hpp"

namespace rescue::experiments {

using checks::Shared;

const std::vector<CheckKind>& check_kinds() {
  static const std::vector<CheckKind> table = {
      {"prop:graph_bounds",
       "the chain ceil(lambda2/2) <= r <= kappa <= N - 1 and lambda2 <= kappa on the PE graph "
       "and every mode (a consistency check)",
       false, [](const checks::Input& in, Shared&) { return checks::graph_bounds(in); }},
      {"thm:robustness-to-disconection",
       "mu <= mu_bar + #A, and mu_bar > 0: the network without the adversaries A stays PE "
       "connected",
       false,
       [](const checks::Input& in, Shared&) { return checks::robustness_to_disconnection(in); }},
      {"lemma:net_level_obs",
       "no attack is invisible to the cooperative agents' measurements across the modes", false,
       [](const checks::Input& in, Shared&) { return checks::net_level_obs(in); }},
      {"prop:observability_local",
       "every local pair (A^I, C) is observable (PBH; a consistency check when every position "
       "is measured)",
       false, [](const checks::Input& in, Shared&) { return checks::observability_local(in); }},
      {"prop:convergence_PE_like",
       "eq. formation_consensus_expo on the attack-free run, with the paper's constants", true,
       [](const checks::Input& in, Shared& s) {
         if (!in.for_all) return checks::convergence_pe_like(in, s.attack_free(), s.constants);
         // The constants first: without them there is nothing to bound, and no run is made.
         CheckResult c = checks::convergence_pe_like(in, s.for_all_stub(in), s.constants);
         if (s.constants.feasible) c = checks::convergence_pe_like(in, s.for_all(), s.constants);
         if (c.numbers.contains("worst_at")) {
           const auto& w = c.numbers["worst_at"];
           s.add_counterexample(c, {w["t"].get<double>(), w["quantity"] == "position"
                                                              ? checks::Capture::What::spread
                                                              : checks::Capture::What::speed});
         }
         return c;
       }},
      {"thm:detectability_local", "eq. res_threshold bounds every residual of the attack-free run",
       true,
       [](const checks::Input& in, Shared& s) {
         if (!in.for_all)
           return checks::detectability_local(in, s.attack_free(), s.attacked(),
                                              s.result("prop:convergence_PE_like"), s.constants);
         // For every x(0): attack-free over the unit ball, and with --for-all R the attacked
         // run's bound over the ball of radius R around the scenario's x(0).
         const bool bounded = s.constants.feasible && s.constants.lambda_x > 0;
         CheckResult c = checks::detectability_local(
             in, bounded ? s.for_all() : s.for_all_stub(in), bounded ? s.attacked_set() : nullptr,
             s.result("prop:convergence_PE_like"), s.constants);
         const auto worst = c.numbers.value("worst_at", nlohmann::ordered_json());
         const auto st2 = c.numbers.value("attacked_run", nlohmann::ordered_json());
         if (c.numbers.contains("residuals_tested")) {
           // The attack-free part's own conclusion (a violation under attack has its own).
           CheckResult free = c;
           free.conclusion = c.numbers["above_bound"].get<long long>() > 0 ? Conclusion::violated
                                                                           : Conclusion::holds;
           s.add_counterexample(free,
                                {worst["t"].get<double>(), checks::Capture::What::residual,
                                 worst["detector"].get<int>(), worst["neighbour"].get<int>()});
           c.numbers["counterexample"] = free.numbers["counterexample"];
         }
         if (st2.is_object() && st2.contains("counterexample_at")) s.add_set_counterexample(c);
         return c;
       }},
      {"alg:rescue",
       "the attacked run's outcome: adversaries isolated, no false flags, still PE connected, "
       "disagreement shrinking",
       true,
       [](const checks::Input& in, Shared& s) {
         return checks::rescue_outcome(in, s.result("lemma:net_level_obs"),
                                       s.result("prop:convergence_PE_like"), s.attacked_or_free());
       }},
  };
  return table;
}

std::string check_reference() {
  std::string out =
      "## Theorem checks (`rescue check`, campaigns' `checks`)\n\n"
      "In report order; [checks.md](checks.md) gives each premise and its numbers.\n\n"
      "| label | needs the runs | what it checks |\n|---|---|---|\n";
  for (const auto& k : check_kinds())
    out += "| `" + k.label + "` | " + (k.dynamics ? "yes" : "no (graph checks)") + " | " +
           k.summary + " |\n";
  return out;
}

namespace checks {

const RecordedRun& Shared::attack_free() {
  if (!free_) free_ = recorded_run(scenario_, in_.window, /*attacks=*/false);
  return *free_;
}

const RecordedRun* Shared::attacked() {
  if (in_.adversaries.empty()) return nullptr;
  if (!attacked_) attacked_ = recorded_run(scenario_, in_.window, /*attacks=*/true);
  return &*attacked_;
}

const RecordedRun& Shared::for_all() {
  if (!for_all_) for_all_ = for_all_run(scenario_, in_.window);
  return *for_all_;
}

const RecordedRun* Shared::attacked_set() {
  if (in_.adversaries.empty() || !in_.for_all_radius) return nullptr;
  if (!attacked_set_) attacked_set_ = attacked_set_run(scenario_, in_.window, *in_.for_all_radius);
  return &*attacked_set_;
}

void Shared::add_set_counterexample(CheckResult& c) {
  auto& a = c.numbers["attacked_run"];
  const auto at = a["counterexample_at"];
  if (at.is_null()) {
    a["counterexample"] = nullptr;
    return;
  }
  const Capture capture{at["t"].get<double>(), Capture::What::residual, at["detector"].get<int>(),
                        at["neighbour"].get<int>()};
  const auto [position, velocity] =
      worst_set_x0(scenario_, in_.window, *in_.for_all_radius, capture);
  a["counterexample"] = {{"x0", initial_state_json(scenario_.spec(), position, velocity)},
                         {"time", capture.t},
                         {"bound", at["bound"]},
                         {"value", at["value"]},
                         {"reproduce", "the scenario with these agents, as given"}};
}

const RecordedRun& Shared::for_all_stub(const Input& in) {
  if (!stub_) {
    stub_.emplace();
    stub_->for_all = true;
    stub_->x0 = 1;
    stub_->mu = in.mu_attack_free;  // its signal: the attack-free one, never an isolation
    stub_->observers = in.scenario.detector.observers();
  }
  return *stub_;
}

void Shared::add_counterexample(CheckResult& c, const Capture& worst) {
  if (c.conclusion != Conclusion::violated) {
    c.numbers["counterexample"] = nullptr;
    return;
  }
  const Eigen::VectorXd x = worst_unit_x0(scenario_, in_.window, worst);
  const auto& spec = scenario_.spec();
  const int n = spec.agents();
  std::vector<double> position = spec.formation, velocity(spec.velocity.size(), 0.0);
  for (int i = 0; i < n; ++i) {
    position[spec.coordinate(i, 0)] += x[i];
    velocity[spec.coordinate(i, 0)] = x[n + i];
  }
  const auto& w = c.numbers["worst_at"];
  const bool residual = worst.what == Capture::What::residual;
  c.numbers["counterexample"] = {
      {"x0", initial_state_json(spec, position, velocity)},
      {"time", worst.t},
      {"bound", residual ? w["eps"].get<double>() : w["bound"].get<double>()},
      {"value", residual ? w["residual"].get<double>() : w["measured"].get<double>()},
      {"reproduce",
       "the scenario without its attacks, with these agents (||x(0)|| = 1) and "
       "\"isolate\": false"}};
}

nlohmann::ordered_json ratio_summary(std::vector<double> ratios) {
  if (ratios.empty()) return nullptr;
  std::sort(ratios.begin(), ratios.end());
  const std::size_t m = ratios.size() / 2;
  const double median = ratios.size() % 2 ? ratios[m] : 0.5 * (ratios[m - 1] + ratios[m]);
  return {{"min", ratios.front()}, {"median", median}, {"max", ratios.back()}};
}

const CheckResult& Shared::result(const std::string& label) const {
  for (const auto& r : results)
    if (r.label == label) return r;
  throw std::logic_error("check " + label + " asked for before it ran");
}

}  // namespace checks
}  // namespace rescue::experiments
