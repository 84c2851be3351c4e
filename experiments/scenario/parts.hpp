#pragma once
// Internal pieces of the scenario loader (one per part of the file).
#include <filesystem>
#include <vector>

#include "core/input_error.hpp"
#include "detectors/spec.hpp"

#include "events/spec.hpp"
#include "experiments/scenario/input_files.hpp"
#include "experiments/scenario/json_reader.hpp"
#include "experiments/scenario/zda.hpp"

namespace rescue::experiments::detail {

events::Time read_time(const JsonReader& r, double horizon, bool allow_horizon = true);
// `seconds` (read at r) as nanoseconds, refused at r unless it is on the grid
// (events::off_grid: the one rule for every time).
events::Time grid_time(const JsonReader& r, double seconds);
// A file named inside a scenario (a mode's graph file, an attack's samples), the string
// at r: an absolute path as given, a relative one against the scenario's folder. The one
// place such names become paths: a name holding a NUL (which the file system would end
// there, opening another file) is refused at r.
std::filesystem::path input_path(const JsonReader& r, const std::filesystem::path& base_dir);
core::Edge read_edge(const JsonReader& r, int agents);
core::EdgeList read_edge_list(const JsonReader& r, int agents);

void read_network(const JsonReader& r, const InputFiles& files, events::SimulationSpec& spec);
// `segments`: the sample times after 0 of the samples signals the attacks name (each an
// event, attack_segment; SamplesRead).
std::vector<events::AttackSpec> read_attacks(const JsonReader& r, const InputFiles& files,
                                             const events::SimulationSpec& spec,
                                             std::vector<ZdaUse>* zda, double* segments);

// The warnings of a scenario read from `scenario` (its top level) into `spec` and
// `detector` (warnings.cpp; docs/scenario.md, "Warnings").
std::vector<core::InputWarning> scenario_warnings(const JsonReader& scenario,
                                                  const events::SimulationSpec& spec,
                                                  const detectors::DetectorSpec& detector);

}  // namespace rescue::experiments::detail
