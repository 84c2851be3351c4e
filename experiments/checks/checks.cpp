// run_checks: resolve the options, compute what the checks share, run the list.
#include "experiments/checks/checks.hpp"

#include <algorithm>
#include <cmath>

#include "core/input_error.hpp"
#include "experiments/checks/parts.hpp"
#include "experiments/run/switching.hpp"
#include "experiments/run/theorem_threshold.hpp"

namespace rescue::experiments {

const char* status_name(CheckStatus s) {
  switch (s) {
    case CheckStatus::holds:
      return "holds";
    case CheckStatus::violated:
      return "violated";
    case CheckStatus::consistency:
      return "consistency";
    case CheckStatus::not_applicable:
      break;
  }
  return "not_applicable";
}

const char* conclusion_name(Conclusion c) {
  switch (c) {
    case Conclusion::holds:
      return "holds";
    case Conclusion::violated:
      return "violated";
    case Conclusion::not_evaluated:
      break;
  }
  return "not_evaluated";
}

void CheckResult::fail_premise(const std::string& what) {
  premise_met = false;
  premise_failed.push_back(what);
}

CheckStatus decide_status(const CheckResult& c) {
  if (!c.premise_met) return CheckStatus::not_applicable;
  switch (c.conclusion) {
    case Conclusion::violated:
      return CheckStatus::violated;
    case Conclusion::holds:
      return c.consistency ? CheckStatus::consistency : CheckStatus::holds;
    case Conclusion::not_evaluated:
      break;
  }
  return CheckStatus::not_applicable;
}

int CheckReport::violations() const {
  return static_cast<int>(std::count_if(checks.begin(), checks.end(), [](const CheckResult& c) {
    return c.status == CheckStatus::violated;
  }));
}

std::vector<std::string> check_labels(bool dynamics) {
  std::vector<std::string> labels;
  for (const auto& k : check_kinds())
    if (dynamics || !k.dynamics) labels.push_back(k.label);
  return labels;
}

CheckReport run_checks(const Scenario& sc, const CheckOptions& opt) {
  return run_checks(resolve(sc, {.attack_free_links = opt.dynamics}), opt);
}

CheckReport run_checks(const ResolvedScenario& resolved, const CheckOptions& opt) {
  const Scenario& sc = resolved.source();
  const auto& spec = *sc.simulation;
  const double horizon = events::to_seconds(spec.horizon);
  const double window = opt.window.value_or(default_pe_window(sc));
  auto refuse = [&](const char* option, const std::string& expected) {
    return core::InputError(opt.names.source, opt.names(option), expected);
  };
  if (!(window > 0) || window > horizon)
    throw refuse("window", "expected a window in (0, horizon = " + std::to_string(horizon) + "] s");
  if (window < 1e-9) throw refuse("window", "expected a window of at least 1 ns");
  if (!(opt.delta > 0) || opt.delta > 1) throw refuse("delta", "expected a weight in (0, 1]");
  if (opt.F && *opt.F < 0) throw refuse("F", "expected F >= 0");
  if (opt.beta && !(*opt.beta > 0 && std::isfinite(*opt.beta)))
    throw refuse("beta", "expected a finite beta > 0");
  if (opt.lambda_x && !(*opt.lambda_x > 0 && std::isfinite(*opt.lambda_x)))
    throw refuse("lambda-x", "expected a finite lambda_x > 0");
  if (!(opt.time_limit >= 0) || !std::isfinite(opt.time_limit))
    throw refuse("time-limit", "expected finite seconds >= 0 (0: no limit)");

  checks::Input in(sc);
  in.window = window, in.delta = opt.delta, in.horizon = horizon, in.time_limit = opt.time_limit;
  in.adversaries = sc.adversaries();
  in.F = opt.F;
  in.beta = opt.beta;
  in.lambda_x = opt.lambda_x;
  if (opt.for_all_radius &&
      !(*opt.for_all_radius > 0 && std::isfinite(*opt.for_all_radius) && opt.for_all))
    throw refuse("for-all", "expected a radius > 0 (the ball of x(0) around the scenario's)");
  in.for_all = opt.for_all;
  in.for_all_radius = opt.for_all_radius;
  in.pieces = switching_signal(resolved, /*with_defence=*/false);
  graph::MetricsOptions metrics;
  metrics.time_limit = opt.time_limit;
  in.pe = graph::pe_analysis(spec.agents(), in.pieces, horizon, window, opt.delta, in.adversaries,
                             {}, metrics);

  if (opt.dynamics) in.mu_attack_free = attack_free_mu(resolved, window);

  CheckReport report;
  report.scenario = sc.name;
  report.window = window;
  report.delta = opt.delta;
  checks::Shared shared(resolved, in);
  for (const auto& kind : check_kinds()) {
    if (kind.dynamics && !opt.dynamics) continue;
    if (!opt.only.empty() &&
        std::find(opt.only.begin(), opt.only.end(), kind.label) == opt.only.end())
      continue;
    CheckResult c = kind.evaluate(in, shared);
    c.status = decide_status(c);
    shared.results.push_back(std::move(c));
  }
  report.checks = std::move(shared.results);
  return report;
}

nlohmann::ordered_json checks_to_json(const CheckReport& report) {
  nlohmann::ordered_json j;
  j["scenario"] = report.scenario;
  j["window"] = report.window;
  j["delta"] = report.delta;
  auto list = nlohmann::ordered_json::array();
  for (const auto& c : report.checks) {
    nlohmann::ordered_json o;
    o["label"] = c.label;
    o["status"] = status_name(c.status);
    o["premise"] = {{"met", c.premise_met}, {"failed", c.premise_failed}};
    o["conclusion"] = conclusion_name(c.conclusion);
    if (c.consistency) o["consistency"] = true;
    if (!c.reason.empty()) o["reason"] = c.reason;
    for (const auto& [k, v] : c.numbers.items()) o[k] = v;
    list.push_back(o);
  }
  j["checks"] = list;
  j["violations"] = report.violations();
  return j;
}

}  // namespace rescue::experiments
