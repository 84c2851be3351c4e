// prop:graph_bounds and thm:robustness-to-disconection (experiments/checks/checks.hpp).
#include <algorithm>
#include <cmath>
#include <string>

#include "experiments/checks/parts.hpp"
#include "experiments/run/graph_json.hpp"
#include "graph/graph.hpp"
#include "graph/metrics.hpp"

namespace rescue::experiments::checks {

using nlohmann::ordered_json;

ordered_json graph_bounds_of(const std::string& name, bool complete, const graph::Metrics& m,
                             std::vector<std::string>& failed) {
  const auto& r = m.robustness;
  const int r_lo = r.exact ? *r.value : r.lower, r_hi = r.exact ? *r.value : r.upper;
  const int kappa = m.vertex_connectivity;
  std::vector<std::string> bad;
  ordered_json j;
  j["graph"] = name;
  j["nodes"] = m.nodes;
  j["edges"] = m.edges;
  j["complete"] = complete;
  j["lambda2"] = m.lambda2 ? ordered_json(*m.lambda2) : ordered_json(nullptr);
  j["vertex_connectivity"] = kappa;
  j["robustness"] = {{"value", r.value ? ordered_json(*r.value) : ordered_json(nullptr)},
                     {"exact", r.exact},
                     {"lower", r.lower},
                     {"upper", r.upper}};
  if (m.lambda2) {
    const int lo = static_cast<int>(std::ceil(*m.lambda2 / 2 - 1e-9));
    j["ceil_lambda2_half"] = lo;
    if (lo > r_hi) bad.push_back("ceil(lambda2/2) <= r");
    if (!complete && *m.lambda2 > kappa + 1e-9) bad.push_back("lambda2 <= kappa");
  }
  if (r_lo > kappa) bad.push_back("r <= kappa");
  if (m.nodes >= 1 && kappa > m.nodes - 1) bad.push_back("kappa <= N-1");
  j["status"] = bad.empty() ? "holds" : "violated";
  j["failed"] = bad;
  for (const auto& b : bad) failed.push_back(name + ": " + b);
  return j;
}

void require_adversary_bound(const Input& in, CheckResult& c) {
  const int n = in.scenario.simulation->agents();
  const auto& m = in.pe.pe_metrics;
  const int kappa = m.vertex_connectivity;
  const int r = m.robustness.exact ? *m.robustness.value : m.robustness.lower;  // certified
  std::vector<int> count(n, 0);  // attacker neighbours of each agent in E_T^mu(delta)
  const auto bad = [&](int i) {
    return std::binary_search(in.adversaries.begin(), in.adversaries.end(), i);
  };
  for (const auto& e : in.pe.pe_edges) {
    if (bad(e.edge.i) && !bad(e.edge.j)) ++count[e.edge.j];
    if (bad(e.edge.j) && !bad(e.edge.i)) ++count[e.edge.i];
  }
  int local = 0;
  for (int i = 0; i < n; ++i)
    if (!bad(i)) local = std::max(local, count[i]);
  const int total = static_cast<int>(in.adversaries.size());
  auto& num = c.numbers;
  num["pe_vertex_connectivity"] = kappa;
  num["pe_robustness_certified"] = r;
  num["F_total_of_A"] = total;
  num["F_local_of_A"] = local;
  // With --F the stated F must bound A and meet the bound; else A's own F of each kind.
  const int f_total = in.F.value_or(total), f_local = in.F.value_or(local);
  if (in.F) num["F"] = *in.F;
  const bool total_ok = total <= f_total && f_total <= kappa - 1;
  const bool local_ok = local <= f_local && f_local <= r - 1;
  num["F_total_bound_met"] = total_ok;
  num["F_local_bound_met"] = local_ok;
  if (!total_ok && !local_ok)
    c.fail_premise("A is " + std::to_string(total) + "-total and " + std::to_string(local) +
                   "-local" + (in.F ? " (F = " + std::to_string(*in.F) + ")" : "") +
                   ": neither F-total with F <= kappa - 1 = " + std::to_string(kappa - 1) +
                   " nor F-local with F <= r - 1 = " + std::to_string(r - 1) + " (PE graph)");
}

void graph_bounds_list(const std::vector<GraphEntry>& entries, CheckResult& c) {
  c.consistency = true;
  std::vector<std::string> failed;
  ordered_json graphs = ordered_json::array();
  bool all_exact = true;
  for (const auto& e : entries) {
    if (e.metrics.nodes < 2) {
      c.fail_premise(e.name + " has fewer than 2 nodes");
      continue;
    }
    all_exact = all_exact && e.metrics.robustness.exact;
    graphs.push_back(graph_bounds_of(e.name, e.complete, e.metrics, failed));
  }
  c.numbers["graphs"] = graphs;
  if (graphs.empty()) return;
  c.conclusion = failed.empty() ? Conclusion::holds : Conclusion::violated;
  if (!failed.empty()) {
    c.reason = "failed: ";
    for (std::size_t k = 0; k < failed.size(); ++k) c.reason += (k ? "; " : "") + failed[k];
  } else if (!all_exact) {
    c.reason = "some r not exact (time limit): only certified bounds were checked";
  }
}

CheckResult graph_bounds(const Input& in) {
  CheckResult res;
  res.label = "prop:graph_bounds";
  std::vector<GraphEntry> entries;
  entries.push_back({"pe", graph::is_complete(in.pe.pe_graph), in.pe.pe_metrics});
  const auto& topo = in.scenario.simulation->topology;
  graph::MetricsOptions options;
  options.time_limit = in.time_limit;
  for (std::size_t m = 0; m < topo.modes.size(); ++m) {
    const auto g = graph::make_graph(in.scenario.simulation->agents(), topo.modes[m]);
    entries.push_back(
        {"mode " + std::to_string(m), graph::is_complete(g), graph::graph_metrics(g, options)});
  }
  graph_bounds_list(entries, res);
  return res;
}

CheckResult robustness_to_disconnection(const Input& in) {
  CheckResult res;
  res.label = "thm:robustness-to-disconection";
  const int n = in.scenario.simulation->agents();
  const int a = static_cast<int>(in.adversaries.size());
  auto& num = res.numbers;
  num["adversaries"] = in.adversaries;
  const double mu = in.pe.mu.mu;
  num["mu"] = mu;
  num["mu_argmin"] = in.pe.mu.argmin;
  if (!(mu > 1e-9)) res.fail_premise("not (mu, T)-PE connected: mu = " + std::to_string(mu));
  require_adversary_bound(in, res);
  if (n - a < 2) {
    res.fail_premise("fewer than 2 cooperative agents: mu_bar is not defined");
    return res;
  }
  const double mu_bar = in.pe.mu_bar.mu;
  num["mu_bar"] = mu_bar;
  num["mu_bar_argmin"] = in.pe.mu_bar.argmin;
  num["bound"] = mu_bar + a;
  num["pe_connectivity_survives"] = mu_bar > 1e-9;
  num["induced_pe_metrics"] = metrics_to_json(in.pe.induced_metrics);
  std::vector<std::string> failed;
  if (!(mu <= mu_bar + a + 1e-9)) failed.push_back("mu > mu_bar + |A|");
  if (!(mu_bar > 1e-9)) failed.push_back("the induced network is not PE connected (mu_bar = 0)");
  res.conclusion = failed.empty() ? Conclusion::holds : Conclusion::violated;
  for (const auto& f : failed) res.reason += (res.reason.empty() ? "" : "; ") + f;
  return res;
}

}  // namespace rescue::experiments::checks
