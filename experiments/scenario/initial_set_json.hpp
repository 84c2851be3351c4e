#pragma once
// The scenario's `initial_set` (docs/reach.md, "In a scenario"): the initial states around
// the scenario's own x(0) that `rescue reach` and a campaign's runs take at once.
//   {"ball": R, "positions_only": false}
//   {"box": {"position": W, "velocity": W}, "positions_only": false}
// with W the half-widths (>= 0) in the `agents` form (velocity absent with positions_only).
#include "core/initial_set.hpp"
#include "experiments/scenario/json_reader.hpp"

namespace rescue::experiments {

// Throws core::InputError naming the file and the JSON path.
core::InitialSet read_initial_set(const JsonReader& r, int agents, int dimension);

// A box's half-widths {"position": W, "velocity": W}, as read by read_initial_set and by
// `rescue reach --box FILE`.
core::InitialSet read_box_half_widths(const JsonReader& r, int agents, int dimension,
                                      bool positions_only);

}  // namespace rescue::experiments
