// prop:graph_bounds and thm:robustness-to-disconection (experiments/checks/checks.hpp).
#include <algorithm>
#include <cmath>
#include <string>

#include "experiments/checks/parts.hpp"
#include "experiments/run/graph_json.hpp"
#include "graph/graph.hpp"
#include "graph/metrics.hpp"

namespace rescue::experiments::checks {
namespace {

using nlohmann::ordered_json;

// The chain on one graph; the failed inequalities go to `failed`.
ordered_json bounds_of(const std::string& name, const graph::Graph& g, const graph::Metrics& m,
                       std::vector<std::string>& failed) {
  const bool complete = graph::is_complete(g);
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

}  // namespace

CheckResult graph_bounds(const Input& in) {
  CheckResult res;
  res.label = "prop:graph_bounds";
  std::vector<std::string> failed;
  ordered_json graphs = ordered_json::array();
  graphs.push_back(bounds_of("pe", in.pe.pe_graph, in.pe.pe_metrics, failed));
  const auto& topo = in.scenario.simulation->topology;
  graph::MetricsOptions options;
  options.time_limit = in.time_limit;
  bool all_exact = in.pe.pe_metrics.robustness.exact;
  for (std::size_t m = 0; m < topo.modes.size(); ++m) {
    const auto g = graph::make_graph(in.scenario.simulation->agents(), topo.modes[m]);
    const auto metrics = graph::graph_metrics(g, options);
    all_exact = all_exact && metrics.robustness.exact;
    graphs.push_back(bounds_of("mode " + std::to_string(m), g, metrics, failed));
  }
  res.status = failed.empty() ? CheckStatus::holds : CheckStatus::violated;
  if (!failed.empty()) {
    res.reason = "failed: ";
    for (std::size_t k = 0; k < failed.size(); ++k) res.reason += (k ? "; " : "") + failed[k];
  } else if (!all_exact) {
    res.reason = "some r not exact (time limit): only certified bounds were checked";
  }
  res.numbers["graphs"] = graphs;
  return res;
}

CheckResult robustness_to_disconnection(const Input& in) {
  CheckResult res;
  res.label = "thm:robustness-to-disconection";
  const int n = in.scenario.simulation->agents();
  const int a = static_cast<int>(in.adversaries.size());
  auto& num = res.numbers;
  num["adversaries"] = in.adversaries;
  num["mu"] = in.pe.mu.mu;
  num["mu_argmin"] = in.pe.mu.argmin;
  if (n - a < 2) {
    res.reason = "fewer than 2 cooperative agents: mu_bar is not defined";
    return res;
  }
  const double mu = in.pe.mu.mu, mu_bar = in.pe.mu_bar.mu;
  num["mu_bar"] = mu_bar;
  num["mu_bar_argmin"] = in.pe.mu_bar.argmin;
  num["bound"] = mu_bar + a;
  num["pe_connected"] = mu > 1e-9;
  num["pe_connectivity_survives"] = mu_bar > 1e-9;
  // Attacker neighbours of each cooperative agent in E_T^mu(delta).
  std::vector<int> count(n, 0);
  auto bad = [&](int i) {
    return std::binary_search(in.adversaries.begin(), in.adversaries.end(), i);
  };
  for (const auto& e : in.pe.pe_edges) {
    if (bad(e.edge.i) && !bad(e.edge.j)) ++count[e.edge.j];
    if (bad(e.edge.j) && !bad(e.edge.i)) ++count[e.edge.i];
  }
  int worst = 0;
  for (int i = 0; i < n; ++i)
    if (!bad(i)) worst = std::max(worst, count[i]);
  num["F"] = in.F;
  num["F_total"] = a <= in.F;
  num["max_attacker_neighbours"] = worst;
  num["F_local"] = worst <= in.F;
  num["induced_pe_metrics"] = metrics_to_json(in.pe.induced_metrics);
  const bool ok = mu <= mu_bar + a + 1e-9;
  res.status = ok ? CheckStatus::holds : CheckStatus::violated;
  if (!ok) res.reason = "mu > mu_bar + |A|";
  return res;
}

}  // namespace rescue::experiments::checks
