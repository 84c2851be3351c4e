#pragma once
// Graph results as the JSON users read (docs/graphs.md).
#include <nlohmann/json.hpp>

#include "graph/metrics.hpp"
#include "graph/pe.hpp"

namespace rescue::experiments {

// The keys of `rescue graph metrics --json`; also `pe_metrics` of `rescue graph pe`.
nlohmann::json metrics_to_json(const graph::Metrics& m);

// `rescue graph pe --json`: window, mu, mu_t, delta, pe_edges, pe_metrics, and the
// network without the adversaries under "induced" (mu_bar, its mu_t, metrics).
nlohmann::ordered_json pe_to_json(const graph::PeReport& report,
                                  const std::vector<std::pair<double, double>>& induced_mu_t);

}  // namespace rescue::experiments
