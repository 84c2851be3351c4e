#include "experiments/campaign/resolve.hpp"

#include <algorithm>

#include <stdexcept>

#include "core/input_error.hpp"
#include "experiments/reach/reach.hpp"
#include "experiments/run/resolution.hpp"
#include "experiments/scenario/json_reader.hpp"
#include "graph/io.hpp"

namespace rescue::experiments {
namespace {

using nlohmann::ordered_json;

enum CampaignStream : std::uint64_t { kRandomize = 1, kPlacement = 2 };

std::string shortened(const ordered_json& v) {
  std::string text = v.dump();
  return text.size() > 40 ? text.substr(0, 37) + "..." : text;
}

std::string describe(const ResolvedRun& r) {
  std::string values;
  for (const auto& [path, v] : r.values.items())
    values.append(values.empty() ? "" : ", ").append(path).append("=").append(shortened(v));
  return "run " + std::to_string(r.run) + " (point " + std::to_string(r.point) +
         (values.empty() ? std::string() : " {" + values + "}") + ", repetition " +
         std::to_string(r.repetition) + ")";
}

void draw_into(ordered_json& target, const Randomization& rnd, core::RandomStream& random) {
  const auto draw_one = [&](ordered_json& slot) {
    if (rnd.distribution.numeric() && !slot.is_number())
      throw std::invalid_argument("randomize[\"" + rnd.path.text() +
                                  "\"]: expected numbers at this path, got " + shortened(slot));
    slot = rnd.distribution.draw(random);
  };
  if (!target.is_array()) return draw_one(target);
  for (auto& element : target) draw_one(element);
}

void place(const Campaign& c, ResolvedRun& r) {
  const Placement placement = c.placement_at(r.point);
  ordered_json without_attacks = r.scenario;
  without_attacks.erase("attacks");
  const Scenario topology = parse_scenario(nlohmann::json(without_attacks), c.scenario_file,
                                           c.scenario_dir, &c.input_bytes);
  core::RandomStream random(r.seed,
                            {static_cast<std::uint64_t>(core::Stream::campaign), kPlacement});
  const auto adversaries =
      place_adversaries(placement, topology.simulation->agents(),
                        placement_reference_edges(topology, placement), random);
  const auto templates = r.scenario.find("attacks");
  if (templates == r.scenario.end() || !templates->is_array() || templates->empty())
    throw std::invalid_argument(
        "placement: expected the scenario's \"attacks\" to be a non-empty array of attack "
        "templates (placement assigns them to the chosen agents), got " +
        (templates == r.scenario.end() ? std::string("none") : shortened(*templates)));
  for (const auto& t : *templates)
    if (!t.is_object())
      throw std::invalid_argument(
          "placement: expected every attack template to be an object, got " + shortened(t));
  r.scenario["attacks"] = assign_attacks(*templates, adversaries);
}

}  // namespace

std::uint64_t run_seed(const Campaign& c, std::size_t point, int repetition) {
  return core::derive_seed(c.seed, {static_cast<std::uint64_t>(core::Stream::campaign),
                                    c.cell(point), static_cast<std::uint64_t>(repetition)});
}

namespace {

// The run's scenario; with `placed`, after the placement too (which reads the scenario's
// files: the others only name them).
ResolvedRun resolve_with(const Campaign& c, std::size_t run, bool placed) {
  ResolvedRun r;
  r.run = run;
  r.point = run / static_cast<std::size_t>(c.repetitions);
  r.repetition = static_cast<int>(run % static_cast<std::size_t>(c.repetitions));
  r.seed = run_seed(c, r.point, r.repetition);
  r.values = c.point_values(r.point);
  r.scenario = c.base;
  try {
    for (const auto& axis : c.sweep)
      if (!axis.placement) axis.path.find(r.scenario) = r.values[axis.path.text()];
    r.scenario["seed"] = std::to_string(r.seed);  // a string: jq keeps it whole
    for (std::size_t k = 0; k < c.randomize.size(); ++k) {
      core::RandomStream random(
          r.seed, {static_cast<std::uint64_t>(core::Stream::campaign), kRandomize, k});
      draw_into(c.randomize[k].path.find(r.scenario), c.randomize[k], random);
    }
    if (c.placement && placed) place(c, r);
  } catch (const std::invalid_argument& e) {
    throw core::InputError(c.file, describe(r), e.what());
  } catch (const core::InputError& e) {
    throw core::InputError(c.file, describe(r), e.what());
  } catch (const nlohmann::json::exception& e) {  // a swept value of the wrong JSON type
    throw core::InputError(
        c.file, describe(r),
        std::string("the swept or randomised values do not fit the scenario (") + e.what() + ")");
  }
  return r;
}

// Reads the files `scenario` names that are not pinned yet. One that cannot be read is
// left out: parsing the scenario then names it with its place in the scenario.
void pin_files(Campaign& c, const ordered_json& scenario) {
  for (const auto& path : input_files_of(nlohmann::json(scenario), c.scenario_dir)) {
    if (c.input_bytes.count(path)) continue;
    std::string bytes;
    try {
      bytes = read_text_file(path, graph::kMaxGraphFileBytes);  // the largest input limit
    } catch (const core::InputError&) {
      continue;
    }
    c.inputs.push_back({path, sha256_hex(bytes)});
    c.input_bytes.emplace(path, std::move(bytes));
  }
}

}  // namespace

ResolvedRun resolve_run(const Campaign& c, std::size_t run) {
  return resolve_with(c, run, true);
}

Scenario parse_resolved(const Campaign& c, const ResolvedRun& r) {
  try {
    return parse_scenario(nlohmann::json(r.scenario), c.scenario_file, c.scenario_dir,
                          &c.input_bytes);
  } catch (const core::InputError& e) {
    throw core::InputError(c.file, describe(r), e.what());
  }
}

namespace {

// The warnings every sweep point has (at the same place; worded as the first point words
// them): those of the base scenario and its "set". One that only some points have comes
// from the swept values, which a sweep chooses on purpose (a never-switching dwell to
// compare with switching, thresholds down into the noise for an ROC curve).
std::vector<core::InputWarning> campaign_warnings(
    const std::vector<std::vector<core::InputWarning>>& by_point) {
  std::vector<core::InputWarning> out;
  if (by_point.empty()) return out;
  for (const auto& w : by_point.front()) {
    const auto same_place = [&](const core::InputWarning& o) {
      return o.file == w.file && o.where == w.where;
    };
    if (std::all_of(by_point.begin(), by_point.end(), [&](const auto& warnings) {
          return std::any_of(warnings.begin(), warnings.end(), same_place);
        }))
      out.push_back(w);
  }
  return out;
}

}  // namespace

std::vector<core::InputWarning> validate_campaign(Campaign& c) {
  c.inputs.clear();
  c.input_bytes.clear();
  // Every file is read here, once, before anything parses it. Draws ("randomize") may
  // name other files in later repetitions: then every run is resolved (its JSON only).
  const std::size_t step = c.randomize.empty() ? static_cast<std::size_t>(c.repetitions) : 1;
  for (std::size_t run = 0; run < c.runs(); run += step)
    pin_files(c, resolve_with(c, run, false).scenario);
  std::vector<std::vector<core::InputWarning>> warnings;
  for (std::size_t point = 0; point < c.points(); ++point) {
    const ResolvedRun r = resolve_run(c, point * static_cast<std::size_t>(c.repetitions));
    const Scenario scenario = parse_resolved(c, r);
    warnings.push_back(scenario.warnings);
    try {  // the theorem threshold's premise and what reach refuses, before any run
      const ResolvedScenario resolved = resolve(scenario);
      if (scenario.initial_set) reach::refuse_undecidable(resolved);
    } catch (const core::InputError& e) {
      throw core::InputError(c.file, describe(r), e.what());
    }
    const double horizon = events::to_seconds(scenario.simulation->horizon);
    if (c.checks && c.checks->window && *c.checks->window > horizon)
      throw core::InputError(c.file, "checks.window",
                             "expected a window no longer than the horizon of every run; " +
                                 describe(r) + " has horizon " + ordered_json(horizon).dump() +
                                 " s");
  }
  return campaign_warnings(warnings);
}

}  // namespace rescue::experiments
