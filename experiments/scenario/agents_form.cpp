#include "experiments/scenario/agents_form.hpp"

namespace rescue::experiments {

std::vector<double> read_agents_form(const JsonReader& r, int n, int d, double lo, double hi) {
  r.size(n, n);
  std::vector<double> v(static_cast<std::size_t>(n) * d);
  for (int i = 0; i < n; ++i) {
    const JsonReader entry = r[i];
    if (d == 1 && !entry.json().is_array()) {
      v[i] = entry.number(lo, hi);
      continue;
    }
    if (!entry.json().is_array())
      entry.fail("expected a list of " + std::to_string(d) + " numbers (agents.dimension is " +
                 std::to_string(d) + ")");
    if (entry.json().size() != static_cast<std::size_t>(d))
      entry.fail("expected " + std::to_string(d) + " coordinates (agents.dimension is " +
                 std::to_string(d) + "), got " + std::to_string(entry.json().size()));
    for (int a = 0; a < d; ++a) v[static_cast<std::size_t>(a) * n + i] = entry[a].number(lo, hi);
  }
  return v;
}

nlohmann::ordered_json agents_form(const events::SimulationSpec& spec,
                                   const std::vector<double>& values) {
  nlohmann::ordered_json out = nlohmann::ordered_json::array();
  for (int i = 0; i < spec.agents(); ++i) {
    if (spec.dimension == 1) {
      out.push_back(values[i]);
      continue;
    }
    nlohmann::ordered_json axes = nlohmann::ordered_json::array();
    for (int a = 0; a < spec.dimension; ++a) axes.push_back(values[spec.coordinate(i, a)]);
    out.push_back(std::move(axes));
  }
  return out;
}

nlohmann::ordered_json initial_state_json(const events::SimulationSpec& spec,
                                          const std::vector<double>& position,
                                          const std::vector<double>& velocity) {
  return {{"position", agents_form(spec, position)}, {"velocity", agents_form(spec, velocity)}};
}

}  // namespace rescue::experiments
