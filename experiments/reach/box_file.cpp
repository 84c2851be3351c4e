#include <string>

#include "experiments/reach/initial_set.hpp"
#include "experiments/scenario/json_reader.hpp"
#include "experiments/scenario/scenario.hpp"

namespace rescue::experiments::reach {

namespace {

// Half-widths in the scenario's `agents` form: a number per agent on a line, a list of d
// per agent otherwise; stored axis by axis (axis a of agent i at a * n + i).
std::vector<double> read_half_widths(const JsonReader& r, int n, int d) {
  r.size(n, n);
  std::vector<double> w(static_cast<std::size_t>(n) * d);
  for (int i = 0; i < n; ++i) {
    const JsonReader entry = r[i];
    if (d == 1 && !entry.json().is_array()) {
      w[i] = entry.number(0, core::kMaxMagnitude);
      continue;
    }
    if (!entry.json().is_array() || entry.json().size() != static_cast<std::size_t>(d))
      entry.fail("a list of " + std::to_string(d) + " half-widths (the scenario's dimension)");
    for (int a = 0; a < d; ++a)
      w[static_cast<std::size_t>(a) * n + i] = entry[a].number(0, core::kMaxMagnitude);
  }
  return w;
}

}  // namespace

InitialSet read_box(const std::string& path, int agents, int dimension, bool positions_only) {
  return read_box(read_json_file(path), path, agents, dimension, positions_only);
}

InitialSet read_box(const nlohmann::json& j, const std::string& source, int agents, int dimension,
                    bool positions_only) {
  const JsonReader r(j, source);
  r.expect_object();
  InitialSet set;
  set.kind = InitialSet::Kind::box;
  set.positions_only = positions_only;
  if (positions_only) {
    r.allow_only({"position"});
  } else {
    r.allow_only({"position", "velocity"});
  }
  set.position_half_width = read_half_widths(r.at("position"), agents, dimension);
  if (!positions_only)
    set.velocity_half_width = read_half_widths(r.at("velocity"), agents, dimension);
  return set;
}

}  // namespace rescue::experiments::reach
