#pragma once
// A campaign file (docs/campaign.md) loaded into an immutable,
// validated Campaign: a base scenario, sweep axes (cartesian product, first key slowest),
// per-run random draws, an optional adversary placement and optional theorem checks.
// Errors are core::InputError naming the campaign file, the key (e.g.
// sweep["network.dos.bernoulli.p"]) and what was expected.
//
// "checks" (optional, default false): run experiments/checks/checks.hpp's run_checks on every
// run's resolved scenario and record each check's status as a metric.
//   true   the graph checks only (CheckOptions.dynamics = false: no second simulation):
//          prop:graph_bounds, thm:robustness-to-disconection, lemma:net_level_obs,
//          prop:observability_local;
//   {"dynamics": bool, "window": s, "delta": d, "F": n, "time_limit": s}
//          the same with CheckOptions set (dynamics, default false, adds
//          prop:convergence_PE_like and thm:detectability_local, which simulate the run
//          again attack-free; window <= every run's horizon, delta in (0, 1], F >= 0,
//          time_limit > 0 s per exact r-robustness search, default 60).
// results.csv then has a column check:LABEL per check (holds / violated /
// not_applicable) and summary.json a holds rate per check (experiments/campaign/report.hpp).
// A check that throws fails its run (a row with the error), never the campaign.
#include <nlohmann/json.hpp>

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "core/random.hpp"
#include "experiments/campaign/placement.hpp"
#include "experiments/checks/checks.hpp"
#include "experiments/scenario/json_path.hpp"

namespace rescue::experiments {

inline constexpr int kMaxRepetitions = 10'000'000;
inline constexpr std::size_t kMaxPoints = 100'000;
inline constexpr std::size_t kMaxRuns = 10'000'000;

struct SweepAxis {
  JsonPath path;
  std::vector<nlohmann::ordered_json> values;
  bool placement =
      false;  // a path inside the campaign's "placement" (placement.F), not the scenario's
};

// The index of sweep point `point` over the axes that are not `paired` (the point's cell),
// the last axis varying fastest as for points; `sizes` are the axes' value counts.
std::size_t unpaired_index(const std::vector<std::size_t>& sizes, const std::vector<bool>& paired,
                           std::size_t point);

struct Distribution {
  enum class Kind { uniform, normal, choice };
  Kind kind = Kind::uniform;
  double a = 0, b = 0;                          // uniform [a, b); normal mean a, deviation b
  std::vector<nlohmann::ordered_json> choices;  // choice: equally likely

  nlohmann::ordered_json draw(core::RandomStream& random) const;
  bool numeric() const { return kind != Kind::choice; }
};

struct Randomization {
  JsonPath path;
  Distribution distribution;
};

// A file that a campaign's scenarios name (a graph file, a samples CSV) and the
// sha256 of the bytes its runs parse: part of the campaign's identity for --resume.
struct InputFile {
  std::string path, sha256;
};

struct Campaign {
  std::string name;
  std::string file;    // the campaign file, as given
  std::string text;    // its bytes
  std::string sha256;  // identity for --resume: of the campaign text and the base scenario's text
  nlohmann::ordered_json base;         // the base scenario with "set" applied
  std::string scenario_file;           // names the base scenario in errors
  std::filesystem::path scenario_dir;  // relative paths inside the scenario resolve here
  int repetitions = 1;
  std::uint64_t seed = 0;
  std::vector<SweepAxis> sweep;
  std::vector<Randomization> randomize;
  std::optional<Placement> placement;
  nlohmann::ordered_json placement_json;  // as written: what sweeps of placement.* edit
  // "common_random_numbers": sweep paths that do not enter a run's seed, so every value of
  // them meets the same draws in each repetition (docs/campaign.md, "Paired comparisons").
  std::vector<std::string> common_random_numbers;
  std::optional<CheckOptions> checks;  // theorem checks on every run (absent: none)
  // Filled by validate_campaign before a run: every file the runs name, hashed, and its
  // bytes, read once, which every run parses (a file edited meanwhile changes nothing).
  std::vector<InputFile> inputs;
  PinnedFiles input_bytes;

  std::size_t points() const;  // product of the sweep axes' sizes (1 without a sweep)
  std::size_t runs() const { return points() * static_cast<std::size_t>(repetitions); }
  std::vector<std::string> sweep_paths() const;
  std::vector<std::size_t> sweep_sizes() const;
  std::vector<bool> paired_axes() const;  // per axis: listed in common_random_numbers
  // {path: value} of sweep point `point`, in the file's key order.
  nlohmann::ordered_json point_values(std::size_t point) const;
  // The point's index over the sweep axes that are not paired: what its seed follows.
  std::size_t cell(std::size_t point) const;
  // The placement of point `point`: "placement" with the point's placement.* values.
  Placement placement_at(std::size_t point) const;
};

Campaign load_campaign(const std::string& path);
// The same from the file's bytes (a relative base scenario resolves against path's folder).
Campaign load_campaign_text(const std::string& text, const std::string& path);

}  // namespace rescue::experiments
