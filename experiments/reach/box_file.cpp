#include <string>

#include "experiments/reach/reach.hpp"
#include "experiments/scenario/agents_form.hpp"
#include "experiments/scenario/json_reader.hpp"
#include "experiments/scenario/scenario.hpp"

namespace rescue::experiments::reach {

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
  set.position_half_width =
      read_agents_form(r.at("position"), agents, dimension, 0, core::kMaxMagnitude);
  if (!positions_only)
    set.velocity_half_width =
        read_agents_form(r.at("velocity"), agents, dimension, 0, core::kMaxMagnitude);
  return set;
}

}  // namespace rescue::experiments::reach
