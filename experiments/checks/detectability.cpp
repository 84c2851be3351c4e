// thm:detectability_local with the paper's constants (experiments/checks/checks.hpp).
//
// For detector i the theorem bounds every residual on [t_k, t_{k+1}) between changes of
// its observer (eq. detectability_local_st2; with sup ||u_a|| = 0, eq. res_threshold):
//   eps(t) = kappa_e w_I e^{-lambda_e (t - t_k)}
//          + (kappa_r / lambda_e) ||x(t0)|| e^{-lambda_x t_k} (1 - e^{-lambda_e (t - t_k)})
//          + ((1 + kappa_r) / lambda_e) sup ||u_a|| (1 - e^{-lambda_e (t - t_k)}),
//   kappa_r = alpha kappa_x kappa_e,
// kappa_x, lambda_x of prop:convergence_PE_like (the pair it chose), and per observer
// matrix F = A^I - H C: kappa_e = cond(V) with F = V D V^-1, lambda_e = -max Re eig(F),
// a valid pair since ||e^{F s}|| <= cond(V) e^{-lambda_e s}. w_I must exceed ||e(t_k)||:
//   - at a reset (eq. 2hop_obs_IC: the node set changed, or k = 0) e(t_k) holds only the
//     velocities of I \ {i}, and ||v(t_k)|| <= ||Y(t_k)|| <= kappa_x e^{-lambda_x t_k}
//     ||x(t0)|| (+ kappa_u sup ||u_a|| under attack; eq. state_bounds), so w_I is that;
//   - at a change of the links alone the error is kept, and w_I = eps(t_k) of the
//     previous interval (eq. error_solution_bound bounds ||e||, not only its entries).
// Nothing is taken from the run but the residuals and the change times.
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <variant>

#include "experiments/checks/parts.hpp"

namespace rescue::experiments::checks {

std::vector<double> residual_bounds(const ResidualBoundInput& in) {
  const core::StateBound state{in.kappa_x, in.lambda_x, in.x0};
  std::map<int, std::optional<core::ResidualThreshold>> bounds;
  std::map<int, std::size_t> next;
  std::vector<double> out;
  out.reserve(in.residuals.size());
  for (const auto& s : in.residuals) {
    auto& b = bounds[s.detector];
    const auto& list = in.changes.at(s.detector);
    auto& k = next[s.detector];
    while (k < list.size() && list[k].t <= s.t) {
      const auto& ch = list[k++];
      const bool reset = ch.kind == ObserverChange::Kind::reset || !b;
      // Under attack ||v(t_k)|| <= ||Y(t_k)|| also carries kappa_u sup ||u_a|| (eq. state_bounds).
      const double w = reset ? state.at(ch.t) + in.kappa_u * in.sup_attack : b->at(ch.t);
      b = core::residual_threshold(ch.t, w, {ch.kappa, ch.lambda_e}, in.alpha, state,
                                   in.sup_attack);
    }
    if (!b) throw std::logic_error("a residual before its observer's first change");
    out.push_back(b->at(s.t));
  }
  return out;
}

void residual_bound_of(const ResidualBoundInput& in, CheckResult& c) {
  auto& num = c.numbers;
  double min_lambda_e = INFINITY, max_kappa = 0;
  for (const auto& [i, list] : in.changes)
    for (const auto& ch : list) {
      min_lambda_e = std::min(min_lambda_e, ch.lambda_e);
      max_kappa = std::max(max_kappa, ch.kappa);
    }
  num["min_lambda_e"] = min_lambda_e;
  num["max_kappa_e"] = max_kappa;
  num["kappa_e"] = "cond(V), F = V D V^-1; lambda_e = -max Re eig(F)";
  num["w_I"] =
      "reset: kappa_x e^{-lambda_x t_k} ||x(t0)|| (+ kappa_u sup ||u_a||); links only: eps(t_k) "
      "carried";
  num["sup_attack"] = in.sup_attack;
  if (!(min_lambda_e > 0) || !std::isfinite(max_kappa)) {
    c.fail_premise("an observer matrix A^I - H C is not Hurwitz (or not diagonalizable)");
    return;
  }
  const std::vector<double> bound = residual_bounds(in);
  double worst = 0;
  ResidualSample at_worst;
  double bound_at_worst = 0;
  long long over = 0;
  std::vector<double> ratios;  // eps / |r|, for_all
  for (std::size_t q = 0; q < in.residuals.size(); ++q) {
    const ResidualSample& s = in.residuals[q];
    const double eps = bound[q];
    const double allowed = eps * (1 + 1e-9) + 1e-12 * in.x0;  // round-off slack
    const double ratio = allowed > 0 ? s.r / allowed : (s.r > 0 ? INFINITY : 0.0);
    if (ratio > worst) worst = ratio, at_worst = s, bound_at_worst = eps;
    over += s.r > allowed;
    if (in.for_all && s.r > 0) ratios.push_back(eps / s.r);
  }
  if (in.for_all) num["conservatism"] = ratio_summary(ratios);
  num["residuals_tested"] = in.residuals.size();
  num["above_bound"] = over;
  num["worst_ratio"] = worst;
  num["worst_at"] = {{"t", at_worst.t},
                     {"detector", at_worst.detector},
                     {"neighbour", at_worst.neighbour},
                     {"residual", at_worst.r},
                     {"eps", bound_at_worst}};
  if (in.residuals.empty()) {
    c.reason = "no residual was tested";
    return;
  }
  c.conclusion = over == 0 ? Conclusion::holds : Conclusion::violated;
  if (over) c.reason = "a residual exceeds eps^{i,j}_sigma of eq. res_threshold";
}

void residual_bound_over_set(const ResidualBoundInput& in, double x0_min, CheckResult& c) {
  // At the smallest ||x(0)|| of the ball the bound is smallest: every maximum within it
  // holds for every x(0) of the ball.
  ResidualBoundInput low = in;
  low.x0 = x0_min;
  residual_bound_of(low, c);
  auto& num = c.numbers;
  num["x0_min"] = x0_min;
  num["holds_for_all"] = c.conclusion == Conclusion::holds;
  num["counterexample_at"] = nullptr;
  if (!c.premise_met || in.residuals.empty() || c.conclusion == Conclusion::holds) return;
  // The bound is affine in ||x(0)|| (every term of eq. detectability_local_st2 and w_I is
  // linear in ||x(0)|| and sup ||u_a||): its value at each maximiser's own norm.
  ResidualBoundInput one_more = low;
  one_more.x0 = x0_min + 1;
  const std::vector<double> at_min = residual_bounds(low), slope_base = residual_bounds(one_more);
  double worst = 1;
  for (std::size_t q = 0; q < in.residuals.size(); ++q) {
    const ResidualSample& s = in.residuals[q];
    const double eps = at_min[q] + (slope_base[q] - at_min[q]) * (s.x0 - x0_min);
    const double allowed = eps * (1 + 1e-9) + 1e-12 * s.x0;  // round-off slack, as above
    if (!(s.r > allowed) || s.r / allowed <= worst) continue;
    worst = s.r / allowed;
    num["counterexample_at"] = {
        {"t", s.t},     {"detector", s.detector}, {"neighbour", s.neighbour},
        {"value", s.r}, {"bound", eps},           {"x0_norm", s.x0}};
  }
  if (!num["counterexample_at"].is_null()) {
    c.conclusion = Conclusion::violated;
    c.reason =
        "the residual of an x(0) of the ball exceeds eq. detectability_local_st2 at its "
        "own ||x(0)||";
    return;
  }
  c.conclusion = Conclusion::not_evaluated;
  c.reason =
      "a residual's maximum over the ball exceeds the bound at the ball's smallest "
      "||x(0)|| but not at its own x(0)'s: neither holds for every x(0) nor refuted";
}

namespace {

// An upper bound of sup ||u_a(t)|| over the horizon, or the reason there is none: the
// theorem's u_a is added to eq. ctrl_proto, so a replace-mode or feedback attack (whose
// input depends on the state) has no bound known before the run.
std::optional<double> sup_attack_bound(const events::SimulationSpec& spec, std::string& why) {
  std::map<int, double> per_agent;
  const double horizon = events::to_seconds(spec.horizon);
  for (const auto& a : spec.attacks)
    for (const auto& law : a.laws) {  // per axis: ||u_a||^2 is the sum over axes and agents
      const auto* signal = std::get_if<core::Signal>(&law);
      if (a.mode != core::AttackMode::additive || !signal) {
        why = "agent " + std::to_string(a.agent) +
              "'s attack is replace-mode or feedback: sup ||u_a|| is not known before the run";
        return std::nullopt;
      }
      const double b = core::magnitude_bound(*signal, horizon - events::to_seconds(a.start));
      per_agent[a.agent] += b * b;
    }
  double s = 0;
  for (const auto& [agent, b2] : per_agent) s += b2;
  return std::sqrt(s);
}

}  // namespace

CheckResult detectability_local(const Input& in, const RecordedRun& run,
                                const RecordedRun* attacked, const CheckResult& convergence,
                                const core::ConvergenceConstants& k) {
  CheckResult res;
  res.label = "thm:detectability_local";
  auto& num = res.numbers;
  num["evaluated"] = run.for_all ? "eq. res_threshold for every x(0): the exact maximum of each "
                                   "residual over ||x(0)|| <= 1, attack-free (A = {})"
                                 : "eq. res_threshold on the attack-free run (A = {})";
  for (const auto& f : convergence.premise_failed)
    res.fail_premise("prop:convergence_PE_like: " + f);
  if (!run.observers) {
    res.fail_premise("the defence runs no observers (kind " + in.scenario.detector.name() + ")");
    return res;
  }
  if (in.scenario.detector.as<detectors::ObserverParameters>().noise_std > 0)
    res.fail_premise("measurement noise: the theorem's residuals are noise-free");
  const int kappa = in.pe.pe_metrics.vertex_connectivity;
  num["pe_vertex_connectivity"] = kappa;
  if (kappa < 1) res.fail_premise("the PE graph is not connected (kappa = 0)");
  if (!k.feasible || !(k.lambda_x > 0)) return res;  // no kappa_x, lambda_x to bound with
  num["kappa_x"] = k.kappa_x;
  num["lambda_x"] = k.lambda_x;
  num["x0_norm"] = run.x0;
  ResidualBoundInput r;
  r.alpha = in.scenario.simulation->protocol.alpha;
  r.kappa_x = k.kappa_x;
  r.lambda_x = k.lambda_x;
  r.x0 = run.x0;
  r.changes = run.changes;
  r.residuals = run.residuals;
  r.for_all = run.for_all;
  residual_bound_of(r, res);
  if (!attacked) return res;
  // With attacks: eq. detectability_local_st2 on the attacked run, where it applies.
  CheckResult st2;
  require_adversary_bound(in, st2);
  std::string why;
  const auto sup = sup_attack_bound(*in.scenario.simulation, why);
  if (!sup) st2.fail_premise(why);
  if (!st2.premise_met) {
    num["attacked_run"] = "not evaluated: " + st2.premise_failed.front();
    num["attacked_run_conclusion"] = conclusion_name(Conclusion::not_evaluated);
    return res;
  }
  r.sup_attack = *sup;
  r.kappa_u = k.kappa_u;
  r.changes = attacked->changes;
  r.residuals = attacked->residuals;
  r.for_all = false;
  const bool over_set = attacked->set_radius > 0;
  if (over_set)
    residual_bound_over_set(r, attacked->x0_min, st2);
  else
    residual_bound_of(r, st2);
  num["attacked_run"] = {{"evaluated", "eq. detectability_local_st2"},
                         {"sup_attack_bound", *sup},
                         {"residuals_tested", st2.numbers["residuals_tested"]},
                         {"above_bound", st2.numbers["above_bound"]},
                         {"worst_ratio", st2.numbers["worst_ratio"]},
                         {"conclusion", conclusion_name(st2.conclusion)}};
  if (over_set) {
    auto& a = num["attacked_run"];
    a["evaluated"] =
        "eq. detectability_local_st2 for every x(0) with ||x(0) - x̄(0)|| <= radius: each "
        "residual's maximum over the ball";
    a["radius"] = attacked->set_radius;
    a["x0_min"] = attacked->x0_min;
    a["holds_for_all"] = st2.numbers["holds_for_all"];
    a["counterexample_at"] = st2.numbers["counterexample_at"];
    a["certified_until"] = attacked->undecided_at ? *attacked->undecided_at : in.horizon;
    if (!st2.reason.empty()) a["reason"] = st2.reason;
  }
  num["attacked_run_conclusion"] = conclusion_name(st2.conclusion);  // a scalar for campaigns
  if (st2.conclusion == Conclusion::violated) {
    res.conclusion = Conclusion::violated;
    res.reason += (res.reason.empty() ? "" : "; ") +
                  std::string("an attacked-run residual exceeds eq. detectability_local_st2");
  }
  return res;
}

}  // namespace rescue::experiments::checks
