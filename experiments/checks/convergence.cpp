// prop:convergence_PE_like with the paper's constants (experiments/checks/checks.hpp):
// the premise from the scenario, the conclusion eq. formation_consensus_expo at every
// sample of the attack-free run.
#include <cmath>
#include <string>

#include "experiments/checks/parts.hpp"
#include "experiments/run/theorem_threshold.hpp"

namespace rescue::experiments::checks {

core::ConvergenceConstants convergence_of(const ConvergenceInput& in, CheckResult& c) {
  auto& n = c.numbers;
  n["alpha"] = in.alpha;
  n["gamma"] = in.gamma;
  n["N"] = in.agents;
  n["mu"] = in.mu;
  n["T"] = in.window;
  core::ConvergenceConstants k =
      core::convergence_constants(in.alpha, in.gamma, in.agents, in.mu, in.window, in.horizon);
  n["eta"] = k.eta;
  n["lambda_chi"] = k.lambda_chi;
  n["gamma_min"] = std::isfinite(k.gamma_min) ? nlohmann::ordered_json(k.gamma_min)
                                              : nlohmann::ordered_json(nullptr);
  n["pd_aux_feasible"] = k.feasible;
  n["dos_time_in_window"] = in.dos_in_window;
  n["x0_norm"] = in.x0;
  for (const auto& f :
       convergence_premise_failures(in.sampled, in.mu, in.window, in.dos_in_window, in.gamma, k))
    c.fail_premise(f);
  if (!k.feasible) return k;
  // The pair: the best one, or the overrides (reported as such).
  auto overrides = nlohmann::ordered_json::array();
  if (in.beta) {
    overrides.push_back("beta");
    k.beta = *in.beta;
    k.lambda_x =
        core::pd_aux_lambda_sup(in.alpha, in.gamma, in.agents, k.lambda_chi, k.beta) * (1 - 1e-9);
  }
  const double sup = core::pd_aux_lambda_sup(in.alpha, in.gamma, in.agents, k.lambda_chi, k.beta);
  if (in.lambda_x) {
    overrides.push_back("lambda_x");
    k.lambda_x = *in.lambda_x;
  }
  if (auto why = pair_outside_pd_aux(k.beta, k.lambda_x, sup)) c.fail_premise(*why);
  k.kappa_x = core::kappa_x_of(in.alpha, in.gamma, in.agents, k.lambda_chi, k.beta);
  k.kappa_u = k.lambda_x > 0 ? core::kappa_u_of(in.alpha, in.gamma, in.agents, k.lambda_chi, k.beta,
                                                k.lambda_x)
                             : INFINITY;
  n["beta"] = k.beta;
  n["lambda_x"] = k.lambda_x;
  n["lambda_x_sup"] = sup;
  n["kappa_x"] = k.kappa_x;
  n["kappa_u"] = k.kappa_u;
  n["norm_C"] = k.norms.c;
  n["norm_C_inverse"] = k.norms.c_inverse;
  n["pair"] =
      overrides.empty() ? "smallest kappa_x exp(-lambda_x horizon) under eq. PD_aux" : "overridden";
  if (!overrides.empty()) n["overrides"] = overrides;
  if (in.states.empty()) return k;
  // eq. formation_consensus_expo at every sample, with a round-off allowance.
  double worst = 0;
  StateSample at;
  std::string quantity;
  long long over = 0;
  std::vector<double> position_ratios, velocity_ratios;  // bound / measured, for_all
  double bound_at_worst = 0;
  for (const auto& s : in.states) {
    const double b = k.kappa_x * std::exp(-k.lambda_x * s.t) * in.x0;
    for (const auto& [what, measured, bound] :
         {std::tuple{"position", s.spread, std::sqrt(2.0) * b},
          std::tuple{"velocity", s.speed, b}}) {
      const double allowed = bound * (1 + 1e-9) + 1e-12 * in.x0;
      const double ratio = allowed > 0 ? measured / allowed : (measured > 0 ? INFINITY : 0.0);
      if (ratio > worst) worst = ratio, at = s, quantity = what, bound_at_worst = bound;
      over += measured > allowed;
      if (in.for_all && measured > 0)
        (what == std::string("position") ? position_ratios : velocity_ratios)
            .push_back(bound / measured);
    }
  }
  if (in.for_all) {
    std::vector<double> all = position_ratios;
    all.insert(all.end(), velocity_ratios.begin(), velocity_ratios.end());
    n["conservatism"] = {{"position", ratio_summary(position_ratios)},
                         {"velocity", ratio_summary(velocity_ratios)},
                         {"all", ratio_summary(all)}};
  }
  n["samples"] = in.states.size();
  n["above_bound"] = over;
  n["worst_ratio"] = worst;
  if (!quantity.empty())
    n["worst_at"] = {{"t", at.t},
                     {"quantity", quantity},
                     {"measured", quantity == "position" ? at.spread : at.speed},
                     {"bound", bound_at_worst}};
  c.conclusion = over == 0 ? Conclusion::holds : Conclusion::violated;
  if (over) c.reason = "the attack-free run leaves the bound of eq. formation_consensus_expo";
  return k;
}

CheckResult convergence_pe_like(const Input& in, const RecordedRun& run,
                                core::ConvergenceConstants& constants) {
  CheckResult res;
  res.label = "prop:convergence_PE_like";
  const auto& spec = *in.scenario.simulation;
  ConvergenceInput c;
  c.alpha = spec.protocol.alpha;
  c.gamma = spec.protocol.gamma;
  c.agents = spec.agents();
  c.sampled = spec.protocol.sampled;
  c.mu = in.mu_attack_free;
  res.numbers["mu_of_the_run"] = run.mu;  // with the isolations of its false alarms, if any
  c.window = in.window;
  c.horizon = in.horizon;
  c.dos_in_window = dos_time_in_window(events::dos_windows(spec), in.window);
  c.x0 = run.x0;
  c.states = run.states;
  c.beta = in.beta;
  c.lambda_x = in.lambda_x;
  c.for_all = run.for_all;
  if (run.for_all)
    res.numbers["evaluated"] = "every x(0): the exact maximum over ||x(0)|| <= 1 at every sample";
  constants = convergence_of(c, res);
  return res;
}

}  // namespace rescue::experiments::checks
