#include "experiments/run/graph_json.hpp"

namespace rescue::experiments {

nlohmann::json metrics_to_json(const graph::Metrics& m) {
  using nlohmann::json;
  const auto& r = m.robustness;
  json witness = nullptr;
  if (!r.witness.S1.empty()) witness = {{"S1", r.witness.S1}, {"S2", r.witness.S2}};
  return {{"nodes", m.nodes},
          {"edges", m.edges},
          {"lambda2", m.lambda2 ? json(*m.lambda2) : json(nullptr)},
          {"vertex_connectivity", m.vertex_connectivity},
          {"edge_connectivity", m.edge_connectivity},
          {"min_degree", m.min_degree},
          {"connected", m.connected},
          {"robustness",
           {{"value", r.value ? json(*r.value) : json(nullptr)},
            {"exact", r.exact},
            {"lower", r.lower},
            {"upper", r.upper},
            {"witness", witness},
            {"witness_value", r.witness_value},
            {"search_nodes", r.search_nodes}}}};
}

nlohmann::ordered_json pe_to_json(const graph::PeReport& r,
                                  const std::vector<std::pair<double, double>>& induced_mu_t) {
  using nlohmann::ordered_json;
  auto pairs = [](const std::vector<std::pair<double, double>>& v) {
    ordered_json a = ordered_json::array();
    for (auto [t, mu] : v) a.push_back({t, mu});
    return a;
  };
  ordered_json edges = ordered_json::array(), weights = ordered_json::array();
  for (const auto& e : r.pe_edges) {
    edges.push_back({e.edge.i, e.edge.j});
    weights.push_back(e.min_weight);
  }
  ordered_json j;
  j["window"] = r.window;
  j["horizon"] = r.horizon;
  j["mu"] = r.mu.mu;
  j["mu_argmin"] = r.mu.argmin;
  j["mu_t"] = pairs(r.mu_t);
  j["delta"] = r.delta;
  j["pe_edges"] = edges;
  j["pe_edge_min_weights"] = weights;
  j["pe_metrics"] = metrics_to_json(r.pe_metrics);
  j["pe_graph_bounds_hold"] = r.pe_graph_bounds_hold;
  j["adversaries"] = r.adversaries;
  j["induced"] = {{"nodes", r.induced_ids},
                  {"mu_bar", r.mu_bar.mu},
                  {"mu_t", pairs(induced_mu_t)},
                  {"metrics", metrics_to_json(r.induced_metrics)}};
  j["disconnection_bound"] = {{"mu", r.mu.mu},
                              {"mu_bar", r.mu_bar.mu},
                              {"adversaries", r.adversaries.size()},
                              {"holds", r.disconnection_bound_holds}};
  return j;
}

}  // namespace rescue::experiments
