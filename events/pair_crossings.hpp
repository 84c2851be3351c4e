#pragma once
// When one pair's proximity link changes within a step, from the Taylor models of the
// pair's coordinate differences over the step (events/proximity.cpp finds the pairs that
// can change, these find the instant). Instants are on the 1 ns grid, counted from the
// step's start: the first n in [1, n_end] at which the link state differs from `up`.
// A link that is up goes when the distance reaches the radius; one that is down comes
// when the distance is strictly below it. What happens between two grid instants is no
// event: a pair that passes through the whole ball between two nanoseconds is not linked,
// and the search goes on from there (a later visit in the same step is found).
// With `proved`, a change counts only where the models prove it (the function past its
// threshold by more than its error): for a pair whose link has just changed, so that
// rounding cannot change it straight back.
#include <cstdint>
#include <optional>
#include <vector>

#include "core/crossings.hpp"

namespace rescue::events {

inline constexpr double kGridSeconds = 1e-9;

// On a line: d = p_j - p_i (plus the formation offsets), d0 = d(0).
std::optional<std::int64_t> pair_change(const core::TaylorModel& d, double d0, double radius,
                                        bool up, std::int64_t n_end, bool proved = false);

// In R^d: the per-axis differences, the squared distance against radius^2 (searched over
// the instants [begin, end] of the step, halved where the pair moves far).
std::optional<std::int64_t> pair_change_in_space(const std::vector<core::TaylorModel>& d,
                                                 double radius, bool up, std::int64_t n_end,
                                                 std::int64_t begin, std::int64_t end,
                                                 bool proved = false);

}  // namespace rescue::events
