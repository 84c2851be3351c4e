#include "experiments/scenario/initial_set_json.hpp"

#include "core/parameters.hpp"
#include "experiments/scenario/agents_form.hpp"

namespace rescue::experiments {

core::InitialSet read_box_half_widths(const JsonReader& r, int agents, int dimension,
                                      bool positions_only) {
  r.expect_object();
  if (positions_only && r.has("velocity"))
    r.at("velocity")
        .fail(
            "no velocity half-widths with positions_only (the velocities stay at "
            "the scenario's)");
  r.allow_only({"position", "velocity"});
  core::InitialSet set;
  set.kind = core::InitialSet::Kind::box;
  set.positions_only = positions_only;
  set.position_half_width =
      read_agents_form(r.at("position"), agents, dimension, 0, core::kMaxMagnitude);
  if (!positions_only)
    set.velocity_half_width =
        read_agents_form(r.at("velocity"), agents, dimension, 0, core::kMaxMagnitude);
  return set;
}

core::InitialSet read_initial_set(const JsonReader& r, int agents, int dimension) {
  r.expect_object();
  r.allow_only({"ball", "box", "positions_only"});
  const bool positions_only = r.has("positions_only") && r.at("positions_only").boolean();
  if (r.has("ball") == r.has("box"))
    r.fail("expected exactly one of \"ball\" (a radius) and \"box\" (half-widths)");
  if (r.has("box")) return read_box_half_widths(r.at("box"), agents, dimension, positions_only);
  core::InitialSet set;
  set.radius = r.at("ball").positive(core::kMaxMagnitude);
  set.positions_only = positions_only;
  return set;
}

}  // namespace rescue::experiments
