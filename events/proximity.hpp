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

// The smallest radius a scenario may give, in units in the last place of the largest
// coordinate of the initial positions: below it a distance near the radius takes only a
// handful of representable values (a radius of 1e-12 at |p| = 1e4, whose last place is
// 1.8e-12, is under one), and the links would follow rounding. The loader refuses it.
inline constexpr double kRadiusInUlps = 8;

// What depends on the model alone, kept between calls by the caller and recomputed when
// the model's revision changes: its balanced log norm, and whether a common translation
// of every position leaves the plant's motion unchanged (M e_p = 0 exactly, true of the
// cooperative protocols, whose inputs are position differences).
struct ProximityMemo {
  std::uint64_t revision = 0;
  bool valid = false;
  core::LogNormScaling scaling;
  bool translation_invariant = false;
  // The pairs whose links changed at `changed_at` (set by the schedule that applies a
  // change): from that instant a pair changes back only once the distance is proved past
  // the radius, beyond the rounding band of its models, so rounding in the state the run
  // reached there (which differs in its last bits between propagators) cannot make the
  // link flicker.
  Time changed_at = -1;
  core::EdgeList changed;
};

// The first such instant in (t0, t1] of the trajectory from the present state (t0 =
// c.now()), or none. Excursions across the radius no deeper than the topology's
// crossing_tolerance times the radius may be passed over; deeper ones never are, above
// the rounding floor: where the plant is translation invariant the search follows the
// positions relative to the team's centre on each axis, so the floor scales with the
// team's extent, not with its distance from the origin.
std::optional<ProximityChange> first_proximity_change(Context& c, Time t1, ProximityMemo& memo);

}  // namespace rescue::events
