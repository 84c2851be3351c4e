#pragma once
// Proximity switching's state-dependent events: the first nanosecond at which some
// pair's link changes (|p_i - p_j| < radius starts or stops holding), certified on the
// closed-form plant trajectory (core/crossings.hpp). Only pairs whose distance can
// reach the radius within a step, by a bound on how far each agent can move, are
// examined: agents are sorted by position and each looks up the few it can meet.
#include <optional>

#include "core/crossings.hpp"
#include "events/simulator.hpp"

namespace rescue::events {

// The links |p_i - p_j| < radius of the present positions (true positions, with offsets).
core::EdgeList links_within_radius(const Context& c);

struct ProximityChange {
  Time time = 0;
  core::EdgeList links;  // every pair whose link state changes at `time`
};

// The first such instant in (t0, t1] of the trajectory from the present state (t0 =
// c.now()), or none. Excursions across the radius no deeper than the topology's
// crossing_tolerance times the radius may be passed over; deeper ones never are.
// What depends on the model alone (its balanced log norm), kept between calls by the
// caller and recomputed when the model's revision changes.
struct ProximityMemo {
  std::uint64_t revision = 0;
  bool valid = false;
  core::LogNormScaling scaling;
};
std::optional<ProximityChange> first_proximity_change(Context& c, Time t1, ProximityMemo& memo);

}  // namespace rescue::events
